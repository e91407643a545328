"""What zenoh delivered and the engine has not taken yet: bounded per source, newest kept.

The zenoh callbacks put arrivals here; each DT step drains them. When the engine falls behind
(a city's worth of RSUs on one core), a source's oldest pending object lists are shed first:
the DT wants every source's newest view, not a backlog of old ones, so it never falls behind
for good and memory stays bounded (at most `per_source` lists for each of at most
`max_sources` sources). A CAV's states and an RSU's health are not shed that way: a CAV that
comes back from standalone flushes its whole offline queue at once, and none of it may be lost;
they are bounded by `backlog` per source instead (the CAV outbox's own size). Shed arrivals
are counted per stream, and a small record of each (`summarize`: e.g. its stream, source, seq
and stamp, never the payload) is handed over (`take_shed`, at most `max_shed` between two
steps) so the cloud counts it as delivered: shedding is the cloud's choice, not a loss on the
network, and a source's PDR must not say otherwise. Arrivals
of a source beyond `max_sources` are counted as `overflow` (an id flood cannot grow the queue).
"""

from __future__ import annotations

import threading
from collections import Counter, OrderedDict, deque
from collections.abc import Callable
from typing import Any, Generic, Protocol, TypeVar


class Keyed(Protocol):
    """An arrival: its sender's role, the topic (`objects` lists are the sheddable ones) and
    device."""

    role: str
    topic: str
    device: str


A = TypeVar("A", bound=Keyed)


class IngestQueue(Generic[A]):
    """Thread-safe: `put` from the transport's threads, `drain` from the DT loop."""

    def __init__(self, per_source: int = 4, max_sources: int = 10_000,
                 backlog: int = 10_000, max_shed: int = 20_000,
                 summarize: Callable[[A], Any] | None = None) -> None:
        if per_source < 1 or max_sources < 1 or backlog < 1:
            raise ValueError("per_source, max_sources and backlog must be at least 1")
        self.per_source = per_source
        self.backlog = backlog
        self.max_sources = max_sources
        self.shed: Counter[str] = Counter()  # by stream ("rsu/objects"), and "overflow"
        self._pending: OrderedDict[tuple[str, str, str], deque[A]] = OrderedDict()
        self._summarize = summarize
        self._shed: deque[Any] = deque(maxlen=max_shed)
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
            bound = self.per_source if arrival.topic == "objects" else self.backlog
            if len(waiting) >= bound:
                dropped = waiting.popleft()
                if self._summarize is not None:
                    self._shed.append(self._summarize(dropped))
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

    def take_shed(self) -> list[Any]:
        """The records of the arrivals shed since the last call, oldest first (to count)."""
        with self._lock:
            shed = list(self._shed)
            self._shed.clear()
        return shed

    def empty(self) -> bool:
        return len(self) == 0

    def __len__(self) -> int:
        with self._lock:
            return self._count
