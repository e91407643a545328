"""CAN vehicle interface: python-can bus + cantools DBC; reads speed, gear, autonomy; writes mode.

Signal names are those of the example DBC `deploy/field_vehicle.dbc` (VEHICLE_SPEED,
GEAR_STATE, AUTONOMY_STATE from the vehicle; SMDT_MODE_CMD written by SMDT). A real
vehicle's vendor DBC is mapped onto these names in the deployment's DBC file.
"""

from __future__ import annotations

import logging
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass, replace

import can
import cantools
from cantools.database.can import Database

from smdt.config import CanConfig
from smdt.errors import SmdtError
from smdt.logs import EveryMinute

log = logging.getLogger(__name__)

SPEED_FRAME = "VEHICLE_SPEED"
GEAR_FRAME = "GEAR_STATE"
AUTONOMY_FRAME = "AUTONOMY_STATE"
MODE_FRAME = "SMDT_MODE_CMD"
MODE_CODES = {"manual": 0, "autonomous": 1, "standalone": 2}


class CanError(SmdtError, OSError):
    """The CAN bus cannot be opened or written, or the DBC lacks a frame SMDT needs."""


@dataclass(frozen=True)
class VehicleStatus:
    """What the vehicle last said; `*_at` are monotonic receive times (0: never)."""

    speed_mps: float = 0.0
    speed_valid: bool = False
    speed_at: float = 0.0
    gear: str = ""
    gear_at: float = 0.0
    autonomy: str = ""
    driver_override: bool = False
    autonomy_at: float = 0.0

    def speed_fresh(self, now: float, max_age_s: float = 0.5) -> bool:
        return self.speed_valid and self.speed_at > 0 and now - self.speed_at <= max_age_s


def load_dbc(path: str) -> Database:
    """Load a DBC and check it has the frames SMDT reads and writes."""
    try:
        db = cantools.database.load_file(path)
    except (OSError, cantools.database.UnsupportedDatabaseFormatError) as err:
        raise CanError(f"{path}: cannot load DBC: {err}") from err
    if not isinstance(db, Database):
        raise CanError(f"{path}: not a CAN database")
    names = {m.name for m in db.messages}
    missing = sorted({SPEED_FRAME, GEAR_FRAME, AUTONOMY_FRAME, MODE_FRAME} - names)
    if missing:
        raise CanError(f"{path}: DBC has no frame(s) {', '.join(missing)}")
    return db


def open_bus(cfg: CanConfig) -> can.BusABC:
    """The configured python-can bus (socketcan on the vehicle, virtual or udp_multicast with a
    fake ECU)."""
    try:
        return can.Bus(interface=cfg.interface, channel=cfg.channel, bitrate=cfg.bitrate)
    except (can.CanError, OSError, ValueError) as err:
        raise CanError(f"cannot open CAN {cfg.interface}:{cfg.channel}: {err}") from err


class CanVehicle:
    """Decodes vehicle frames on a python-can Notifier thread; `send_mode` writes the mode frame."""

    def __init__(self, bus: can.BusABC, db: Database,
                 clock: Callable[[], float] = time.monotonic) -> None:
        self.bus = bus
        self.db = db
        self.clock = clock
        self.bad_frames = 0
        self.frames = 0
        self._status = VehicleStatus()
        self._lock = threading.Condition()
        self._counter = 0
        self._mode_msg = db.get_message_by_name(MODE_FRAME)
        self._ids = {db.get_message_by_name(n).frame_id: n
                     for n in (SPEED_FRAME, GEAR_FRAME, AUTONOMY_FRAME)}
        self._throttle = EveryMinute()
        self._notifier: can.Notifier | None = None

    @classmethod
    def open(cls, cfg: CanConfig) -> CanVehicle:
        return cls(open_bus(cfg), load_dbc(str(cfg.dbc)))

    def start(self) -> None:
        self._notifier = can.Notifier(self.bus, [self.on_frame], timeout=0.1)

    def status(self) -> VehicleStatus:
        with self._lock:
            return self._status

    def wait_status(self, pred: Callable[[VehicleStatus], bool],
                    timeout: float) -> VehicleStatus | None:
        """Block until the status satisfies `pred` (None on timeout)."""
        with self._lock:
            ok = self._lock.wait_for(lambda: pred(self._status), timeout)
            return self._status if ok else None

    def on_frame(self, frame: can.Message) -> None:
        """Decode one received frame; a malformed one is counted and logged, never raised."""
        name = self._ids.get(frame.arbitration_id)
        if name is None or frame.is_error_frame:
            return
        try:
            sig = self.db.decode_message(frame.arbitration_id, bytes(frame.data),
                                         decode_choices=False)
        except (ValueError, KeyError, cantools.database.DecodeError) as err:
            self.bad_frames += 1
            if self._throttle.allow(name):
                log.warning("bad CAN frame %s (0x%x, %d bytes): %s", name,
                            frame.arbitration_id, len(frame.data), err)
            return
        now = self.clock()
        self.frames += 1
        with self._lock:
            self._status = self._apply(self._status, name, sig, now)
            self._lock.notify_all()

    def _apply(self, st: VehicleStatus, name: str, sig: dict, now: float) -> VehicleStatus:
        msg = self.db.get_message_by_name(name)
        if name == SPEED_FRAME:
            return replace(st, speed_mps=float(sig["speed_kph"]) / 3.6,
                            speed_valid=bool(sig.get("speed_valid", 1)), speed_at=now)
        if name == GEAR_FRAME:
            return replace(st, gear=_choice(msg, "gear", sig["gear"]), gear_at=now)
        return replace(st, autonomy=_choice(msg, "autonomy_state", sig["autonomy_state"]),
                        driver_override=bool(sig.get("driver_override", 0)), autonomy_at=now)

    def send_mode(self, mode: str, *, standalone: bool, link_up: bool, route_version: int) -> None:
        """Write SMDT_MODE_CMD (mode name of smdt.messages.Mode); raises CanError on failure."""
        self._counter = (self._counter + 1) % 16
        data = self._mode_msg.encode({
            "mode": MODE_CODES[mode], "standalone": int(standalone), "link_up": int(link_up),
            "route_version": route_version % 65536, "counter": self._counter,
        })
        frame = can.Message(arbitration_id=self._mode_msg.frame_id, data=data,
                            is_extended_id=self._mode_msg.is_extended_frame)
        try:
            self.bus.send(frame, timeout=0.05)
        except can.CanError as err:
            raise CanError(f"cannot send {MODE_FRAME}: {err}") from err

    def close(self) -> None:
        if self._notifier is not None:
            self._notifier.stop()
        self.bus.shutdown()


def _choice(msg: cantools.database.can.Message, signal: str, raw: float) -> str:
    choices = msg.get_signal_by_name(signal).choices or {}
    value = choices.get(int(raw))
    return str(value) if value is not None else str(int(raw))

