"""Fake vehicle ECU on a python-can bus: sends speed, gear and autonomy; receives the mode frame.

It speaks the same DBC as the real vehicle (`deploy/field_vehicle.dbc`). Speed and states can
be changed at runtime; every decoded SMDT_MODE_CMD is kept (and handed to `on_mode`).
"""

from __future__ import annotations

import threading
from collections.abc import Callable
from dataclasses import dataclass

import can
from cantools.database.can import Database

from smdt.drivers.can.vehicle import (
    AUTONOMY_FRAME,
    GEAR_FRAME,
    MODE_CODES,
    MODE_FRAME,
    SPEED_FRAME,
)

MODE_NAMES = {code: name for name, code in MODE_CODES.items()}
GEARS = {"P": 0, "R": 1, "N": 2, "D": 3, "B": 4}
AUTONOMY = {"MANUAL": 0, "READY": 1, "AUTONOMOUS": 2, "FAULT": 3}


@dataclass(frozen=True)
class ModeCommand:
    """One SMDT_MODE_CMD as the ECU decoded it."""

    mode: str
    standalone: bool
    link_up: bool
    route_version: int
    counter: int


class FakeEcu:
    """Sends the vehicle frames at `rate_hz` on its own bus object; records SMDT's mode frames."""

    def __init__(self, bus: can.BusABC, db: Database, *, rate_hz: float = 50.0,
                 on_mode: Callable[[ModeCommand], None] | None = None) -> None:
        self.bus = bus
        self.db = db
        self.period_s = 1.0 / rate_hz
        self.on_mode = on_mode
        self.speed_kph = 0.0
        self.speed_valid = True
        self.gear = "D"
        self.autonomy = "AUTONOMOUS"
        self.driver_override = False
        self.modes: list[ModeCommand] = []
        self.changed = threading.Condition()
        self._stop = threading.Event()
        self._counter = 0
        self._mode_id = db.get_message_by_name(MODE_FRAME).frame_id
        self._threads: list[threading.Thread] = []

    def start(self) -> FakeEcu:
        for target in (self._send_loop, self._recv_loop):
            t = threading.Thread(target=target, name=f"fake-ecu-{target.__name__}", daemon=True)
            t.start()
            self._threads.append(t)
        return self

    def last_mode(self) -> ModeCommand | None:
        with self.changed:
            return self.modes[-1] if self.modes else None

    def wait_mode(self, pred: Callable[[ModeCommand], bool], timeout: float) -> ModeCommand | None:
        """Block until a received mode frame satisfies `pred`; None on timeout."""
        with self.changed:
            ok = self.changed.wait_for(lambda: any(pred(m) for m in self.modes), timeout)
            return next((m for m in reversed(self.modes) if pred(m)), None) if ok else None

    def _frame(self, name: str, signals: dict[str, float]) -> can.Message:
        msg = self.db.get_message_by_name(name)
        return can.Message(arbitration_id=msg.frame_id, data=msg.encode(signals),
                           is_extended_id=msg.is_extended_frame)

    def _send_loop(self) -> None:
        while not self._stop.wait(self.period_s):
            self._counter = (self._counter + 1) % 16
            frames = [
                self._frame(SPEED_FRAME, {"speed_kph": self.speed_kph,
                                          "speed_valid": int(self.speed_valid),
                                          "counter": self._counter}),
                self._frame(GEAR_FRAME, {"gear": GEARS[self.gear], "counter": self._counter}),
                self._frame(AUTONOMY_FRAME, {"autonomy_state": AUTONOMY[self.autonomy],
                                             "driver_override": int(self.driver_override),
                                             "counter": self._counter}),
            ]
            for frame in frames:
                try:
                    self.bus.send(frame)
                except can.CanError:
                    return

    def _recv_loop(self) -> None:
        while not self._stop.is_set():
            frame = self.bus.recv(timeout=0.1)
            if frame is None or frame.arbitration_id != self._mode_id:
                continue
            sig = self.db.decode_message(frame.arbitration_id, bytes(frame.data),
                                         decode_choices=False)
            cmd = ModeCommand(mode=MODE_NAMES.get(int(sig["mode"]), str(sig["mode"])),
                              standalone=bool(sig["standalone"]), link_up=bool(sig["link_up"]),
                              route_version=int(sig["route_version"]),
                              counter=int(sig["counter"]))
            with self.changed:
                self.modes.append(cmd)
                del self.modes[:-1000]
                self.changed.notify_all()
            if self.on_mode is not None:
                self.on_mode(cmd)

    def stop(self) -> None:
        self._stop.set()
        for t in self._threads:
            t.join(timeout=1.0)
        self.bus.shutdown()
