"""What the cloud gave each CAV: every route reply it served over HTTP or pushed over zenoh, kept
for the daemon's run (bounded per CAV, oldest dropped first), so "was cav-1 given Route #2"
is answered from the cloud's own record (`GET /v1/cavs/{id}/routes`), not from a timing window.
"""

from __future__ import annotations

import threading
from collections import deque
from dataclasses import asdict, dataclass
from typing import Any, Literal

from smdt.messages import RouteReply

MAX_PER_CAV = 10_000  # hours of rounds at the field's rates; a replan storm cannot grow it

How = Literal["served", "pushed"]


@dataclass(frozen=True)
class Given:
    """One route reply as the cloud gave it."""

    at: float  # the reply's stamp (cloud clock, s since epoch)
    how: How
    route_id: str
    version: int
    status: str
    reason: str
    links: tuple[str, ...]
    avoided_events: tuple[str, ...]

    def as_dict(self) -> dict[str, Any]:
        out = asdict(self)
        out["links"], out["avoided_events"] = list(self.links), list(self.avoided_events)
        return out


class RouteLog:
    """Every reply per CAV, in the order given; thread-safe (HTTP and the loop both add)."""

    def __init__(self, max_per_cav: int = MAX_PER_CAV) -> None:
        self._max = max_per_cav
        self._by_cav: dict[str, deque[Given]] = {}
        self._dropped: dict[str, int] = {}
        self._lock = threading.Lock()

    def add(self, reply: RouteReply, how: How) -> Given:
        given = Given(reply.stamp, how, reply.route_id, reply.version, reply.status,
                      reply.reason, tuple(reply.links), tuple(reply.avoided_events))
        with self._lock:
            log = self._by_cav.setdefault(reply.cav_id, deque())
            if len(log) >= self._max:
                log.popleft()
                self._dropped[reply.cav_id] = self._dropped.get(reply.cav_id, 0) + 1
            log.append(given)
        return given

    def of(self, cav_id: str, since: float = 0.0) -> list[Given]:
        with self._lock:
            return [g for g in self._by_cav.get(cav_id, ()) if g.at >= since]

    def dropped(self, cav_id: str) -> int:
        with self._lock:
            return self._dropped.get(cav_id, 0)
