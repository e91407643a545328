"""What zenoh delivered and the engine has not taken yet: bounded per source, newest kept.

The zenoh callbacks put arrivals here; each DT step drains them. When the engine falls behind
(a city's worth of RSUs on one core), a source's oldest pending lists are shed first: the DT
wants every source's newest view, not a backlog of old ones, so it never falls behind for good
and memory stays bounded (at most `per_source` arrivals for each of at most `max_sources`
sources). Shed arrivals are counted per stream; arrivals of a source beyond `max_sources` are
counted as `overflow` (an id flood cannot grow the queue).
"""

from __future__ import annotations

import threading
from collections import Counter, OrderedDict, deque
from typing import Generic, Protocol, TypeVar


class Keyed(Protocol):
    role: str
    topic: str
    device: str


A = TypeVar("A", bound=Keyed)


class IngestQueue(Generic[A]):
    """Thread-safe: `put` from the transport's threads, `drain` from the DT loop."""

    def __init__(self, per_source: int = 4, max_sources: int = 10_000) -> None:
        if per_source < 1 or max_sources < 1:
            raise ValueError("per_source and max_sources must be at least 1")
        self.per_source = per_source
        self.max_sources = max_sources
        self.shed: Counter[str] = Counter()  # by stream ("rsu/objects"), and "overflow"
        self._pending: OrderedDict[tuple[str, str, str], deque[A]] = OrderedDict()
        self._lock = threading.Lock()
        self._count = 0

    def put(self, arrival: A) -> None:
        key = (arrival.role, arrival.topic, arrival.device)
        with self._lock:
            waiting = self._pending.get(key)
            if waiting is None:
                if len(self._pending) >= self.max_sources:
                    self.shed["overflow"] += 1
                    return
                waiting = self._pending[key] = deque()
            if len(waiting) >= self.per_source:
                waiting.popleft()
                self.shed[f"{arrival.role}/{arrival.topic}"] += 1
                self._count -= 1
            waiting.append(arrival)
            self._count += 1

    def drain(self) -> list[A]:
        """Everything pending, each source's in arrival order; the queue is then empty."""
        with self._lock:
            pending, self._pending = self._pending, OrderedDict()
            self._count = 0
        return [a for waiting in pending.values() for a in waiting]

    def __len__(self) -> int:
        with self._lock:
            return self._count
