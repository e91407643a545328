"""CAN vehicle interface: python-can bus + cantools DBC; reads speed, gear, autonomy; writes mode.

The vendor's DBC is used as it is: `drivers.can.mapping` maps SMDT's inputs and its mode
output onto the vendor's frames and signals (`cavs[].can.signals`; the defaults are the names of
the example `deploy/field_vehicle.dbc`), only those frames pass the bus filter (python-can
`can_filters`), and counters and checksums are checked where the deployment names them
(`cavs[].can.frames`). On socketcan python-can does not set the bitrate (the kernel interface
owns it, `ip link set can0 type can bitrate N`, iproute2's ip/iplink_can.c): the daemon reads
the running bitrate from `ip -details -json link show` and refuses to start on another.
"""

from __future__ import annotations

import json
import logging
import shutil
import subprocess
import threading
import time
from collections import Counter as Tally
from collections.abc import Callable
from dataclasses import dataclass, replace
from typing import Any

import can
import cantools
from cantools.database.can import Database

from smdt.config import CanConfig
from smdt.drivers.can.mapping import IntegrityError, MappingError, VehicleMap
from smdt.errors import SmdtError
from smdt.logs import EveryMinute

log = logging.getLogger(__name__)

MODE_CODES = {"manual": 0, "autonomous": 1, "standalone": 2}  # the field DBC's SMDT_MODE_CMD


class CanError(SmdtError, OSError):
    """The CAN bus cannot be opened or written, or the DBC does not fit the deployment."""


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
    """Load a DBC (what it must hold is checked against the deployment by `load_map`)."""
    try:
        db = cantools.database.load_file(path)
    except (OSError, cantools.database.UnsupportedDatabaseFormatError) as err:
        raise CanError(f"{path}: cannot load DBC: {err}") from err
    if not isinstance(db, Database):
        raise CanError(f"{path}: not a CAN database")
    return db


def load_map(cfg: CanConfig) -> VehicleMap:
    """The deployment's signal mapping on its DBC, checked (CanError names field and file)."""
    try:
        return VehicleMap.build(cfg, load_dbc(str(cfg.dbc)), cfg.dbc)
    except MappingError as err:
        raise CanError(str(err)) from err


def socketcan_bitrate(channel: str, ip_json: str | None = None) -> int | None:
    """The bitrate CHANNEL runs at (None: unknown or not a CAN interface). IP_JSON is the
    output of `ip -details -json link show dev CHANNEL`; read from `ip` when not given."""
    if ip_json is None:
        ip = shutil.which("ip")
        if ip is None:
            return None
        done = subprocess.run([ip, "-details", "-json", "link", "show", "dev", channel],
                              capture_output=True, text=True, timeout=5, check=False)
        if done.returncode != 0:
            return None
        ip_json = done.stdout
    try:
        links = json.loads(ip_json)
        rate = links[0]["linkinfo"]["info_data"]["bittiming"]["bitrate"]
    except (ValueError, LookupError, TypeError):
        return None
    return int(rate)


def open_bus(cfg: CanConfig, filters: list[dict[str, Any]] | None = None) -> can.BusABC:
    """The configured python-can bus (socketcan on the vehicle, virtual or udp_multicast with a
    fake ECU), passing only FILTERS' frames."""
    if cfg.interface == "socketcan":
        running = socketcan_bitrate(cfg.channel)
        if running is None:
            log.warning("cannot read the bitrate of %s (no `ip` or not a CAN interface); "
                        "the deployment expects %d bit/s", cfg.channel, cfg.bitrate)
        elif running != cfg.bitrate:
            raise CanError(f"{cfg.channel} runs at {running} bit/s, the deployment says "
                           f"can.bitrate {cfg.bitrate}: set it with `ip link set {cfg.channel} "
                           f"type can bitrate {cfg.bitrate}` (install.sh writes a "
                           "systemd-networkd file for it)")
    try:
        return can.Bus(interface=cfg.interface, channel=cfg.channel, bitrate=cfg.bitrate,
                       can_filters=filters)
    except (can.CanError, OSError, ValueError) as err:
        raise CanError(f"cannot open CAN {cfg.interface}:{cfg.channel}: {err}") from err


class CanVehicle:
    """Decodes vehicle frames on a python-can Notifier thread; `send_mode` writes the mode frame."""

    def __init__(self, bus: can.BusABC, vehicle_map: VehicleMap,
                 clock: Callable[[], float] = time.monotonic) -> None:
        self.bus = bus
        self.map = vehicle_map
        self.clock = clock
        self.bad_frames = 0
        self.frames = 0
        self.refused: Tally[str] = Tally()  # why frames were refused: decode, checksum, counter
        self._status = VehicleStatus()
        self._lock = threading.Condition()
        self._counter = 0
        self._throttle = EveryMinute()
        self._notifier: can.Notifier | None = None

    @classmethod
    def open(cls, cfg: CanConfig) -> CanVehicle:
        vehicle_map = load_map(cfg)
        return cls(open_bus(cfg, vehicle_map.filters()), vehicle_map)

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
        """Decode one received frame; a malformed or stale one is counted and logged, never
        raised."""
        if frame.is_error_frame or not self.map.reads(frame.arbitration_id):
            return
        try:
            values = self.map.read(frame.arbitration_id, bytes(frame.data))
        except (ValueError, KeyError, cantools.database.DecodeError) as err:
            reason = err.reason if isinstance(err, IntegrityError) else "decode"
            self.bad_frames += 1
            self.refused[reason] += 1
            if self._throttle.allow(f"{frame.arbitration_id}:{reason}"):
                log.warning("bad CAN frame 0x%x (%d bytes, %s): %s", frame.arbitration_id,
                            len(frame.data), reason, err)
            return
        now = self.clock()
        self.frames += 1
        with self._lock:
            self._status = _apply(self._status, values, now,
                                  valid_signal="speed_valid" in self.map.signals)
            self._lock.notify_all()

    def send_mode(self, mode: str, *, standalone: bool, link_up: bool, route_version: int) -> None:
        """Write the mode frame (mode name of smdt.messages.Mode); raises CanError on failure."""
        self._counter += 1
        frame_id, data, extended = self.map.mode_frame(
            {"mode": mode, "standalone": standalone, "link_up": link_up,
             "route_version": route_version % 65536}, self._counter)
        frame = can.Message(arbitration_id=frame_id, data=data, is_extended_id=extended)
        try:
            self.bus.send(frame, timeout=0.05)
        except can.CanError as err:
            raise CanError(f"cannot send the mode frame 0x{frame_id:x}: {err}") from err

    def close(self) -> None:
        if self._notifier is not None:
            self._notifier.stop()
        self.bus.shutdown()


def _apply(st: VehicleStatus, values: dict[str, Any], now: float,
           valid_signal: bool) -> VehicleStatus:
    """The status after one frame's VALUES; without a validity signal every speed is valid."""
    if "speed_valid" in values:
        st = replace(st, speed_valid=bool(values["speed_valid"]))
    if "speed" in values:
        st = replace(st, speed_mps=float(values["speed"]), speed_at=now,
                     speed_valid=st.speed_valid if valid_signal else True)
    if "gear" in values:
        st = replace(st, gear=str(values["gear"]), gear_at=now)
    if "autonomy" in values:
        st = replace(st, autonomy=str(values["autonomy"]), autonomy_at=now)
    if "driver_override" in values:
        st = replace(st, driver_override=bool(values["driver_override"]))
    return st
