"""What goes where: live messages on the active link, the rest into the disk queue, none lost.

At least once, in order. A message put on a link stays *in flight* until a probe that was sent
on the same link after it has been answered (the path carried both). When traffic leaves a
link (switch, or no link left), its in-flight messages are sent again on the new link, or put
back into the queue at their place, ahead of anything newer. While the queue is not empty,
new messages join its tail, so a flush after an outage keeps the order. The cloud drops the
few duplicates this makes by `seq`. Times are arguments (monotonic seconds).
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass
from typing import Protocol

from smdt.agents.cav.uplink.outbox import DiskQueue

MAX_IN_FLIGHT = 10_000
FLUSH_BATCH = 200


class LinkEndpoint(Protocol):
    """One radio's zenoh endpoint as the uplink needs it."""

    name: str

    def connected(self) -> bool: ...

    def put(self, key: str, payload: bytes) -> None: ...


@dataclass(frozen=True)
class Message:
    order: int  # uplink-wide send order
    key: str
    seq: int
    payload: bytes


@dataclass
class UplinkCounters:
    sent: int = 0
    resent: int = 0  # in-flight messages sent again after a switch
    queued: int = 0
    flushed: int = 0
    requeued: int = 0  # in-flight messages put back into the queue
    dropped: int = 0  # queue overflow (oldest first)


class Uplink:
    def __init__(self, endpoints: dict[str, LinkEndpoint], queue: DiskQueue) -> None:
        self.endpoints = endpoints
        self.queue = queue
        self.active: str | None = None
        self.counters = UplinkCounters()
        self._in_flight: dict[str, deque[tuple[float, Message]]] = {n: deque() for n in endpoints}
        self._order = queue.max_order() + 1

    def _usable(self) -> LinkEndpoint | None:
        ep = self.endpoints.get(self.active) if self.active else None
        return ep if ep is not None and ep.connected() else None

    def in_flight(self, link: str) -> int:
        return len(self._in_flight[link])

    def send(self, key: str, seq: int, payload: bytes, now: float) -> str:
        """Send on the active link, or queue; returns the link name or 'queued'."""
        msg = Message(self._order, key, seq, payload)
        self._order += 1
        ep = self._usable()
        if ep is None or len(self.queue):
            self._enqueue(msg)
            self.counters.queued += 1
            return "queued"
        self._put(ep, msg, now)
        self.counters.sent += 1
        return ep.name

    def _put(self, ep: LinkEndpoint, msg: Message, now: float) -> None:
        ep.put(msg.key, msg.payload)
        flight = self._in_flight[ep.name]
        flight.append((now, msg))
        if len(flight) > MAX_IN_FLIGHT:
            flight.popleft()

    def _enqueue(self, msg: Message) -> None:
        self.counters.dropped += self.queue.push(msg.order, msg.key, msg.seq, msg.payload)

    def confirm(self, link: str, ok_sent_at: float) -> int:
        """A probe sent at `ok_sent_at` on `link` was answered: what was sent before arrived."""
        flight = self._in_flight[link]
        n = 0
        while flight and flight[0][0] <= ok_sent_at:
            flight.popleft()
            n += 1
        return n

    def switch(self, new: str | None, now: float, *, old_still_up: bool = False) -> None:
        """Move traffic to `new` (None: no link). A link that went down hands its in-flight
        messages to the new one; one that is still up keeps them until its probes confirm
        them (no duplicates for a planned switch), or until it goes down too (`link_down`)."""
        old, self.active = self.active, new
        if old is None or old == new or old_still_up:
            return
        self._move(old, now)

    def link_down(self, link: str, now: float) -> None:
        """A link that no longer carries traffic went down: its unconfirmed messages go again."""
        if link != self.active and self._in_flight[link]:
            self._move(link, now)

    def _move(self, link: str, now: float) -> None:
        tail = [m for _, m in self._in_flight[link]]
        self._in_flight[link].clear()
        ep = self._usable()
        if ep is not None and not len(self.queue):
            for msg in tail:
                self._put(ep, msg, now)
            self.counters.resent += len(tail)
            return
        for msg in tail:
            self._enqueue(msg)
        self.counters.requeued += len(tail)

    def flush(self, now: float, batch: int = FLUSH_BATCH) -> int:
        """Send up to `batch` queued messages, oldest first, on the active link."""
        ep = self._usable()
        if ep is None or not len(self.queue):
            return 0
        items = self.queue.peek(batch)
        for item in items:
            self._put(ep, Message(item.order, item.key, item.seq, item.payload), now)
        self.queue.remove([item.id for item in items])
        self.counters.flushed += len(items)
        return len(items)
