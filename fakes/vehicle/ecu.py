"""Fake vehicle ECU on a python-can bus: sends speed, gear and autonomy; receives the mode frame.

It speaks the vehicle's DBC through the deployment's mapping (`smdt.drivers.can.mapping`), as
the real vehicle would: its frames carry the rolling counters and checksums the deployment
names, and it refuses a mode frame whose checksum is wrong or whose counter repeats (counted in
`refused`), as a vendor gateway does. `faults` makes it misbehave on purpose: "checksum" sends
wrong checksums, "stuck_counter" repeats the counter.
"""

from __future__ import annotations

import threading
from collections import Counter as Tally
from collections.abc import Callable
from dataclasses import dataclass

import can
import cantools

from smdt.drivers.can.mapping import IntegrityError, VehicleMap, encode


@dataclass(frozen=True)
class ModeCommand:
    """One mode frame as the ECU decoded it."""

    mode: str
    standalone: bool
    link_up: bool
    route_version: int
    counter: int


class FakeEcu:
    """Sends the vehicle frames at `rate_hz` on its own bus object; records SMDT's mode frames."""

    def __init__(self, bus: can.BusABC, vehicle_map: VehicleMap, *, rate_hz: float = 50.0,
                 on_mode: Callable[[ModeCommand], None] | None = None) -> None:
        self.bus = bus
        self.map = vehicle_map
        self.period_s = 1.0 / rate_hz
        self.on_mode = on_mode
        self.speed_kph = 0.0
        self.speed_valid = True
        self.gear = "D"
        self.autonomy = "AUTONOMOUS"
        self.driver_override = False
        self.faults: set[str] = set()
        self.modes: list[ModeCommand] = []
        self.refused: Tally[str] = Tally()
        self.changed = threading.Condition()
        self._stop = threading.Event()
        self._counter = 0
        assert vehicle_map.output is not None
        self._mode_id = vehicle_map.output.message.frame_id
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

    def frames(self) -> list[can.Message]:
        """One of each vehicle frame with the current state, counters stepped."""
        if "stuck_counter" not in self.faults:
            self._counter += 1
        values = {"speed": self.speed_kph / 3.6, "speed_valid": self.speed_valid,
                  "gear": self.gear, "autonomy": self.autonomy,
                  "driver_override": self.driver_override}
        out = []
        for entry in self.map.frames.values():
            frame_id, data, extended = encode(entry, self.map.signals, values, self._counter)
            if "checksum" in self.faults and entry.checksum_byte is not None:
                data = bytearray(data)
                data[entry.checksum_byte] ^= 0x5A
                data = bytes(data)
            out.append(can.Message(arbitration_id=frame_id, data=data, is_extended_id=extended))
        return out

    def _send_loop(self) -> None:
        while not self._stop.wait(self.period_s):
            for frame in self.frames():
                try:
                    self.bus.send(frame)
                except can.CanError:
                    return

    def _recv_loop(self) -> None:
        while not self._stop.is_set():
            frame = self.bus.recv(timeout=0.1)
            if frame is None or frame.arbitration_id != self._mode_id:
                continue
            try:
                sig = self.map.read_mode(bytes(frame.data))
            except IntegrityError as err:
                self.refused[err.reason] += 1
                continue
            except (ValueError, KeyError, cantools.database.DecodeError):
                self.refused["decode"] += 1
                continue
            counter = self.map.output.counter if self.map.output is not None else None
            cmd = ModeCommand(mode=str(sig["mode"]), standalone=bool(sig.get("standalone")),
                              link_up=bool(sig.get("link_up")),
                              route_version=int(sig.get("route_version", 0)),
                              counter=counter.last if counter and counter.last is not None
                              else 0)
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
