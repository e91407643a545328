"""The receive pipeline of one unit, without I/O: validate, count, order, decode, assemble frames.

Every LiDAR source (UDP, pcap replay, fakes) hands payloads to a LidarStream; it never raises
on bad input, it counts it.

A running stream trusts only the first DIFOP: rs_driver (`decoder_RS80.hpp`, `difop_flag_`) takes
the angle tables once and never again; here rpm and return mode are locked the same way, so a
forged DIFOP can change neither the geometry nor the frame timing (issue 13's attack). A DIFOP
that differs is counted (`difop_calibration_changed`, `difop_rpm_changed`), logged once a
minute, and not applied; a unit that really was reconfigured needs its receiver restarted.
"""

from __future__ import annotations

import logging
from collections.abc import Sequence
from dataclasses import asdict, dataclass

import numpy as np

from smdt.drivers.robosense.calibration import Calibration
from smdt.drivers.robosense.diagnosis import Diagnosis
from smdt.drivers.robosense.difop import DifopInfo, decode_difop
from smdt.drivers.robosense.errors import PacketError
from smdt.drivers.robosense.frames import FrameAssembler, LidarFrame
from smdt.drivers.robosense.layout import PacketView
from smdt.drivers.robosense.models import PACKET_LEN, LidarModel, ReturnMode, model_by_name
from smdt.drivers.robosense.msop import (
    BAD_AZIMUTH,
    BAD_BLOCK_FLAG,
    BAD_MAGIC,
    BAD_TIMESTAMP,
    MsopDecoder,
    check_range,
    classify,
)
from smdt.drivers.robosense.temperature import temperatures_c
from smdt.drivers.robosense.timestamps import calendar_zone, packet_times
from smdt.logs import EveryMinute

log = logging.getLogger(__name__)

# How far back a packet's timestamp may be and still count as reordered (dropped) rather than as
# the unit having reset its clock (accepted, and the new time becomes the reference).
REORDER_WINDOW_S = 2.0


@dataclass
class LidarCounters:
    """What a stream has seen; `packets` counts every payload from the unit, good or bad, on
    either port; `wrong_source` counts those from any other address (not in `packets`)."""

    packets: int = 0
    msop: int = 0
    difop: int = 0
    wrong_length: int = 0
    bad_magic: int = 0
    bad_block_flag: int = 0
    bad_field: int = 0
    out_of_order: int = 0
    uncalibrated: int = 0
    difop_invalid_angles: int = 0
    difop_calibration_changed: int = 0
    difop_rpm_changed: int = 0
    wrong_source: int = 0
    frames: int = 0
    points: int = 0

    def as_dict(self) -> dict[str, int]:
        return asdict(self)


class LidarStream:
    """Feed DIFOP and MSOP payloads in arrival order; get finished frames back.

    An angle CSV given as `calibration` wins over the DIFOP's tables (as in the vendor driver);
    without one, MSOP is dropped (and counted as `uncalibrated`) until a DIFOP with valid
    tables arrives, and those tables are then locked. rpm and return mode come from the first
    decodable DIFOP (until then from the arguments) and are locked too.
    """

    def __init__(
        self,
        model: LidarModel | str,
        *,
        calibration: Calibration | None = None,
        return_mode: ReturnMode = ReturnMode.STRONGEST,
        rpm: int = 600,
        min_range: float | None = None,
        max_range: float | None = None,
        split_deg: float = 0.0,
        calendar_tz: str = "UTC",
    ) -> None:
        self.model = model_by_name(model)
        self.calendar_tz = calendar_tz
        self._zone = calendar_zone(calendar_tz)  # fail now on an unknown zone
        self._fixed_calibration = calibration.check_model(self.model) if calibration else None
        self.calibration = self._fixed_calibration
        self.return_mode = return_mode
        self.rpm = rpm
        self.min_range, self.max_range = min_range, max_range
        check_range(self.model, min_range, max_range)  # fail now, not on the first packet
        self.counters = LidarCounters()
        self.difop: DifopInfo | None = None  # the first decodable one: its rpm/mode rule
        self.temperature_c: float | None = None  # the unit's, from the latest good packet
        # the latest DIFOP's diagnosis block, from DIFOPs that agree with the locked first one
        self.diagnosis: Diagnosis | None = None
        self._assembler = FrameAssembler(split_deg=split_deg, model=self.model.name)
        self._decoder: MsopDecoder | None = None
        self._last_key: float | None = None
        self._limiter = EveryMinute()

    @property
    def calibrated(self) -> bool:
        return self.calibration is not None

    def feed_difop(self, payload: bytes) -> DifopInfo | None:
        """Take one DIFOP payload; returns what it says, or None when it is not a DIFOP.
        Only the first one's rpm, return mode and (valid) angle tables are applied."""
        self.counters.packets += 1
        self.counters.difop += 1
        try:
            info = decode_difop(payload, self.model)
        except PacketError as err:
            self._count(err.reason)
            return None
        if info.calibration is None:
            self.counters.difop_invalid_angles += 1
        agrees = True
        if self.difop is None:
            self.difop = info
            if info.rpm != self.rpm or info.return_mode is not self.return_mode:
                self._decoder = None
            self.rpm, self.return_mode = info.rpm, info.return_mode
        elif info.rpm != self.rpm or info.return_mode is not self.return_mode:
            self.counters.difop_rpm_changed += 1
            self._reject(info, f"rpm {info.rpm}, return mode {info.return_mode.value} (locked: "
                               f"{self.rpm}, {self.return_mode.value})")  # fmt: skip
            agrees = False
        calib = info.calibration
        if calib is not None and self._fixed_calibration is None:
            if self.calibration is None:
                self.calibration = calib
                self._decoder = None
            elif not calib.same_angles(self.calibration):
                self.counters.difop_calibration_changed += 1
                self._reject(info, "angle tables that differ from the locked ones")
                agrees = False
        if agrees and info.serial == self.difop.serial:
            self.diagnosis = info.diagnosis
        return info

    def _reject(self, info: DifopInfo, what: str) -> None:
        if self._limiter.allow(what.split(" ", 1)[0]):
            log.warning("%s: DIFOP of %s says %s: not applied (a running receiver keeps its "
                        "first DIFOP; restart it if the unit was reconfigured; counted as "
                        "difop_rpm_changed %d, difop_calibration_changed %d)", self.model.name,
                        info.serial, what, self.counters.difop_rpm_changed,
                        self.counters.difop_calibration_changed)

    def count_wrong_source(self, n: int = 1) -> None:
        """Payloads a source dropped because they came from another address than the unit's."""
        self.counters.wrong_source += n

    def feed_msop(self, payloads: Sequence[bytes] | np.ndarray) -> list[LidarFrame]:
        """Take MSOP payloads (a list of bytes or a (P, 1248) array); returns finished frames."""
        if isinstance(payloads, np.ndarray):
            rows = np.ascontiguousarray(payloads, dtype=np.uint8)
            if rows.ndim == 1:
                rows = rows.reshape(1, -1)
            total = rows.shape[0] if rows.ndim == 2 else 1
            if rows.ndim != 2 or rows.shape[1] != PACKET_LEN:
                self.counters.wrong_length += total
                rows = np.zeros((0, PACKET_LEN), dtype=np.uint8)
        else:
            total = len(payloads)
            good = [p for p in payloads if len(p) == PACKET_LEN]
            self.counters.wrong_length += total - len(good)
            rows = np.frombuffer(b"".join(good), dtype=np.uint8).reshape(-1, PACKET_LEN)
        self.counters.packets += total
        self.counters.msop += total
        if rows.shape[0] == 0:
            return []
        if self.calibration is None:
            self.counters.uncalibrated += rows.shape[0]
            return []
        codes = classify(rows, self.model)
        self.counters.bad_magic += int(np.count_nonzero(codes == BAD_MAGIC))
        self.counters.bad_block_flag += int(np.count_nonzero(codes == BAD_BLOCK_FLAG))
        self.counters.bad_field += int(np.count_nonzero((codes == BAD_AZIMUTH)
                                                        | (codes == BAD_TIMESTAMP)))  # fmt: skip
        if codes.any():
            rows = rows[codes == 0]
        keep = self._in_order(rows)
        if keep is not None:
            rows = rows[keep]
        if rows.shape[0] == 0:
            return []
        self.temperature_c = float(temperatures_c(PacketView(rows[-1:], self.model),
                                                  self.model)[0])  # fmt: skip
        batch = self._get_decoder().decode(rows, check=False)
        frames = self._assembler.push(batch)
        self.counters.points += len(batch)
        self.counters.frames += len(frames)
        return frames

    def flush(self) -> list[LidarFrame]:
        """The frame in progress, if any (end of a capture)."""
        frame = self._assembler.flush()
        if frame is None:
            return []
        self.counters.frames += 1
        return [frame]

    def _count(self, reason: str) -> None:
        setattr(self.counters, reason, getattr(self.counters, reason) + 1)

    def _get_decoder(self) -> MsopDecoder:
        if self._decoder is None:
            assert self.calibration is not None
            self._decoder = MsopDecoder(
                self.model,
                self.calibration,
                return_mode=self.return_mode,
                rpm=self.rpm,
                min_range=self.min_range,
                max_range=self.max_range,
                calendar_tz=self.calendar_tz,
            )
        return self._decoder

    def _in_order(self, rows: np.ndarray) -> np.ndarray | None:
        """Mask of packets to keep, by the packet timestamp (both models); None = all.

        Never by RS32 bytes 1242-1245: reserved in the manual, zero on real units.
        """
        view = PacketView(rows, self.model)
        keys, window = packet_times(view, self.model, self._zone), REORDER_WINDOW_S
        if keys.size == 0:
            return None
        ahead = self._last_key is None or keys[0] > self._last_key
        if ahead and bool(np.all(keys[1:] > keys[:-1])):  # the usual case, without a loop
            self._last_key = float(keys[-1])
            return None
        keep = np.ones(keys.size, dtype=bool)
        last = self._last_key
        for i, key in enumerate(keys.tolist()):
            if last is not None and key <= last:
                self.counters.out_of_order += 1
                if last - key <= window:
                    keep[i] = False
                    continue
            last = key
        self._last_key = last
        return keep

