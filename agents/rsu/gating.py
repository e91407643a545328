"""Admission of sensor input into the RSU's main loop: at most `rate_hz`, never a backlog.

`RateGate` is pure (time is an argument); `LatestSlot` hands the newest item from a driver
thread to the main loop, replacing one that was not taken yet (the loop was busy).
"""

from __future__ import annotations

import math
import threading
from typing import Generic, TypeVar

T = TypeVar("T")

JITTER_SHARE = 0.25  # a frame this share of a period early still counts as on time
MAX_JITTER_S = 0.02


class RateGate:
    """Admits at most `rate_hz` items per second on average.

    An item may arrive up to a jitter (a quarter period, at most 20 ms) before its slot and
    still be admitted; the schedule then advances by one period from the slot, not from the
    arrival, so the long-run rate never exceeds `rate_hz`.
    """

    def __init__(self, rate_hz: float) -> None:
        if not rate_hz > 0:
            raise ValueError("RateGate.rate_hz must be positive")
        self.period = 1.0 / rate_hz
        self.jitter = min(JITTER_SHARE * self.period, MAX_JITTER_S)
        self._due = -math.inf

    def admit(self, now: float) -> bool:
        if now < self._due - self.jitter:
            return False
        self._due = max(self._due, now) + self.period
        return True


class LatestSlot(Generic[T]):
    """A one-item mailbox between threads: `put` replaces, `take` waits."""

    def __init__(self) -> None:
        self._item: T | None = None
        self._full = threading.Condition()

    def put(self, item: T) -> bool:
        """Store `item`; True when it replaced one that was never taken."""
        with self._full:
            replaced = self._item is not None
            self._item = item
            self._full.notify()
        return replaced

    def take(self, timeout: float | None = None) -> T | None:
        """The stored item (emptying the slot), or None after `timeout` seconds."""
        with self._full:
            if self._item is None:
                self._full.wait(timeout)
            item, self._item = self._item, None
        return item
