"""Standalone mode: no radio link up for `after_s` -> standalone; a link up again -> back. Pure.

mwan3 leaves this case open (nothing recovers once every interface is offline); a vehicle
needs a defined behaviour, so the daemon keeps the last confirmed route, says so to Autoware,
the vehicle (CAN) and on its state messages, and queues its uplink on disk.
"""

from __future__ import annotations

from typing import Literal

Transition = Literal["enter", "leave"]


class StandaloneTracker:
    def __init__(self, after_s: float, now: float) -> None:
        self.after_s = after_s
        self.standalone = False
        self.last_up_at = now  # start-up counts as "up": a CAV without links goes standalone
        self.changed_at = now

    def update(self, any_link_up: bool, now: float) -> Transition | None:
        if any_link_up:
            self.last_up_at = now
            if self.standalone:
                self.standalone, self.changed_at = False, now
                return "leave"
            return None
        if not self.standalone and now - self.last_up_at >= self.after_s:
            self.standalone, self.changed_at = True, now
            return "enter"
        return None
