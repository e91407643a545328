"""DIFOP (device info) decoding: rpm, return mode, serial, the diagnosis block (diagnosis.py)
and the unit's angle tables."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from smdt.drivers.robosense.calibration import ANGLE_MAX_DEG, ANGLE_MIN_DEG, Calibration
from smdt.drivers.robosense.diagnosis import Diagnosis, decode_diagnosis
from smdt.drivers.robosense.errors import BadMagicError, WrongLengthError
from smdt.drivers.robosense.models import DIFOP_MAGIC, PACKET_LEN, LidarModel, ReturnMode

RPM_OFFSET = 8
SERIAL_OFFSET = 292
SERIAL_LEN = 6
RETURN_MODE_OFFSET = 300
INVALID_SIGN = 0xFF


@dataclass(frozen=True, eq=False)
class DifopInfo:
    """What one DIFOP packet says. An angle table is None when the packet marks it invalid."""

    model: str
    rpm: int
    return_mode: ReturnMode
    return_code: int
    serial: str
    vert_deg: np.ndarray | None
    horiz_deg: np.ndarray | None
    vert_problem: str | None
    horiz_problem: str | None
    diagnosis: Diagnosis

    @property
    def calibration(self) -> Calibration | None:
        """Both tables as a Calibration, or None when either is invalid."""
        if self.vert_deg is None or self.horiz_deg is None:
            return None
        return Calibration(self.vert_deg, self.horiz_deg, source=f"DIFOP of {self.serial}")


def _angle_table(
    data: bytes, offset: int, count: int, unit_deg: float
) -> tuple[np.ndarray | None, str | None]:
    raw = np.frombuffer(data, dtype=np.uint8, count=3 * count, offset=offset).reshape(count, 3)
    sign = raw[:, 0]
    value = (raw[:, 1].astype(np.int32) << 8) | raw[:, 2]
    if (sign == INVALID_SIGN).any():
        return None, f"channel {int(np.flatnonzero(sign == INVALID_SIGN)[0])} has sign 0xFF"
    angles = np.where(sign == 0, value, -value) * unit_deg
    bad = (angles < ANGLE_MIN_DEG) | (angles > ANGLE_MAX_DEG)
    if bad.any():
        i = int(np.flatnonzero(bad)[0])
        return None, f"channel {i} angle {angles[i]:.3f}° outside -90..179.99°"
    return angles, None


def decode_difop(data: bytes, model: LidarModel) -> DifopInfo:
    """Decode one DIFOP payload; raises WrongLengthError or BadMagicError for bad bytes."""
    if len(data) != PACKET_LEN:
        raise WrongLengthError("DIFOP", f"{len(data)} bytes, expected {PACKET_LEN}")
    if data[: len(DIFOP_MAGIC)] != DIFOP_MAGIC:
        raise BadMagicError("DIFOP", f"magic {data[:8].hex()} is not {DIFOP_MAGIC.hex()}")
    data = bytes(data)
    rpm = int.from_bytes(data[RPM_OFFSET : RPM_OFFSET + 2], "big") or 600
    code = data[RETURN_MODE_OFFSET]
    vert, vert_problem = _angle_table(
        data, model.difop_vert_offset, model.channels, model.difop_angle_unit_deg
    )
    horiz, horiz_problem = _angle_table(
        data, model.difop_horiz_offset, model.channels, model.difop_angle_unit_deg
    )
    if vert is not None and not vert.any():
        # An all-zero vertical table is what an uncalibrated unit sends: every ring would tie.
        vert, vert_problem = None, "all vertical angles are zero"
    return DifopInfo(
        model=model.name,
        rpm=rpm,
        return_mode=model.return_mode(code),
        return_code=code,
        serial=data[SERIAL_OFFSET : SERIAL_OFFSET + SERIAL_LEN].hex().upper(),
        vert_deg=vert,
        horiz_deg=horiz,
        vert_problem=vert_problem,
        horiz_problem=horiz_problem,
        diagnosis=decode_diagnosis(data),
    )
