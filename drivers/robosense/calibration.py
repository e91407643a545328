"""Per-channel angle calibration: vertical angles, horizontal offsets, ring order; CSV I/O."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from smdt.drivers.robosense.errors import CalibrationError
from smdt.drivers.robosense.models import LidarModel

# The DIFOP format's own validity range for an angle (facts: −90.00..179.99°).
ANGLE_MIN_DEG = -90.0
ANGLE_MAX_DEG = 179.99


@dataclass(frozen=True, eq=False)
class Calibration:
    """Angles of each channel (index = channel in the packet), in degrees.

    `ring[c]` is the rank of channel c's vertical angle, ascending (ring 0 = lowest beam).
    """

    vert_deg: np.ndarray
    horiz_deg: np.ndarray
    source: str = "?"

    def __post_init__(self) -> None:
        vert = np.asarray(self.vert_deg, dtype=np.float64).reshape(-1)
        horiz = np.asarray(self.horiz_deg, dtype=np.float64).reshape(-1)
        if vert.shape != horiz.shape:
            raise CalibrationError(self.source, f"{vert.size} vertical vs {horiz.size} horizontal")
        for name, table in (("vertical", vert), ("horizontal", horiz)):
            bad = ~np.isfinite(table) | (table < ANGLE_MIN_DEG) | (table > ANGLE_MAX_DEG)
            if bad.any():
                i = int(np.flatnonzero(bad)[0])
                raise CalibrationError(
                    self.source, f"{name} angle of channel {i} = {table[i]} outside -90..179.99°"
                )
        vert.flags.writeable = False
        horiz.flags.writeable = False
        object.__setattr__(self, "vert_deg", vert)
        object.__setattr__(self, "horiz_deg", horiz)

    @property
    def channels(self) -> int:
        return int(self.vert_deg.size)

    @property
    def ring(self) -> np.ndarray:
        order = np.argsort(self.vert_deg, kind="stable")
        ring = np.empty(order.size, dtype=np.uint16)
        ring[order] = np.arange(order.size, dtype=np.uint16)
        return ring

    def same_angles(self, other: Calibration | None) -> bool:
        return (
            other is not None
            and np.array_equal(self.vert_deg, other.vert_deg)
            and np.array_equal(self.horiz_deg, other.horiz_deg)
        )

    def check_model(self, model: LidarModel) -> Calibration:
        if self.channels != model.channels:
            raise CalibrationError(
                self.source, f"{self.channels} channels, {model.name} has {model.channels}"
            )
        return self


def parse_angle_csv(text: str, source: str = "<csv>") -> Calibration:
    """Parse "vert_deg,horiz_deg" lines (blank lines and `#` comments skipped)."""
    vert: list[float] = []
    horiz: list[float] = []
    for lineno, raw in enumerate(text.splitlines(), start=1):
        line = raw.split("#", 1)[0].strip()
        if not line:
            continue
        cells = [c.strip() for c in line.split(",")]
        if len(cells) != 2:
            raise CalibrationError(
                f"{source}:{lineno}", f"expected 'vert_deg,horiz_deg', got {raw!r}"
            )
        try:
            vert.append(float(cells[0]))
            horiz.append(float(cells[1]))
        except ValueError:
            raise CalibrationError(f"{source}:{lineno}", f"not a number in {raw!r}") from None
    if not vert:
        raise CalibrationError(source, "no angle lines")
    return Calibration(np.array(vert), np.array(horiz), source=source)


def load_angle_csv(path: str | Path, model: LidarModel | None = None) -> Calibration:
    """Read a per-unit angle CSV; with `model`, also check its channel count."""
    try:
        text = Path(path).read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as err:
        raise CalibrationError(str(path), f"cannot read angle file: {err}") from err
    calib = parse_angle_csv(text, source=str(path))
    return calib.check_model(model) if model is not None else calib


def format_angle_csv(calib: Calibration) -> str:
    rows = zip(calib.vert_deg, calib.horiz_deg, strict=True)
    return "".join(f"{v:.3f},{h:.3f}\n" for v, h in rows)


def write_angle_csv(path: str | Path, calib: Calibration) -> None:
    Path(path).write_text(format_angle_csv(calib), encoding="utf-8")
