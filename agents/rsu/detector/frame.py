"""One LiDAR revolution as flat point arrays, and the check every frame passes on the way in."""

from __future__ import annotations

import math
import numbers
from dataclasses import dataclass
from typing import Protocol

import numpy as np
from numpy.typing import ArrayLike, NDArray

from smdt.errors import SmdtError

# Per-point times further than this from the frame stamp mean the driver mixed clocks.
MAX_POINT_TIME_SKEW = 1.0


class PointFrameError(SmdtError, ValueError):
    """A point frame that cannot be used; `field` names the array or value at fault."""

    def __init__(self, field: str, reason: str) -> None:
        self.field = field
        self.reason = reason
        super().__init__(f"PointFrame.{field}: {reason}")


class PointFrameLike(Protocol):
    """What a LiDAR source hands the detector (the RoboSense driver produces exactly this)."""

    x: ArrayLike
    y: ArrayLike
    z: ArrayLike
    intensity: ArrayLike
    ring: ArrayLike
    t: ArrayLike
    stamp: float


@dataclass(frozen=True, slots=True)
class PointFrame:
    """Points in the sensor frame: x forward, y left, z up (m); intensity uint8; ring uint16
    (0 = lowest beam); t per point (s, same clock as stamp); stamp of the frame (s)."""

    x: NDArray[np.float64]
    y: NDArray[np.float64]
    z: NDArray[np.float64]
    intensity: NDArray[np.uint8]
    ring: NDArray[np.uint16]
    t: NDArray[np.float64]
    stamp: float

    def __len__(self) -> int:
        return int(self.x.shape[0])

    def xyz(self) -> NDArray[np.float64]:
        """The points as an (n, 3) array."""
        return np.column_stack((self.x, self.y, self.z))


def _column(frame: PointFrameLike, name: str, dtype: type[np.generic]) -> NDArray[np.generic]:
    try:
        raw = np.asarray(getattr(frame, name))
    except AttributeError as err:
        raise PointFrameError(name, "missing") from err
    if raw.ndim != 1:
        raise PointFrameError(name, f"must be a flat array, got shape {raw.shape}")
    if raw.dtype.kind not in "uif":
        raise PointFrameError(name, f"must be numeric, got dtype {raw.dtype}")
    if np.issubdtype(dtype, np.integer) and raw.dtype.kind in "ui":
        info = np.iinfo(dtype)
        if raw.size and (int(raw.min()) < info.min or int(raw.max()) > info.max):
            raise PointFrameError(name, f"values outside the {np.dtype(dtype).name} range")
    elif np.issubdtype(dtype, np.integer):
        raise PointFrameError(name, f"must be an integer array, got dtype {raw.dtype}")
    return raw.astype(dtype, copy=False)


def validate_frame(frame: PointFrameLike) -> tuple[PointFrame, int]:
    """Check a frame's arrays and drop points with a non-finite coordinate or time.

    Returns the clean frame and how many points were dropped (a dense cloud marks missing
    returns with NaN). Raises PointFrameError naming the field for anything else that is wrong.
    """
    stamp = getattr(frame, "stamp", None)
    real = isinstance(stamp, numbers.Real) and not isinstance(stamp, bool)
    if not real or not math.isfinite(float(stamp)):
        raise PointFrameError("stamp", f"must be a finite number of seconds, got {stamp!r}")
    x = _column(frame, "x", np.float64)
    cols = {
        "y": _column(frame, "y", np.float64),
        "z": _column(frame, "z", np.float64),
        "intensity": _column(frame, "intensity", np.uint8),
        "ring": _column(frame, "ring", np.uint16),
        "t": _column(frame, "t", np.float64),
    }
    for name, col in cols.items():
        if col.shape != x.shape:
            raise PointFrameError(name, f"has {col.shape[0]} points but x has {x.shape[0]}")
    ok = np.isfinite(x) & np.isfinite(cols["y"]) & np.isfinite(cols["z"]) & np.isfinite(cols["t"])
    dropped = int(ok.size - np.count_nonzero(ok))
    if dropped:
        x = x[ok]
        cols = {name: col[ok] for name, col in cols.items()}
    t = cols["t"]
    if t.size and float(np.max(np.abs(t - stamp))) > MAX_POINT_TIME_SKEW:
        raise PointFrameError("t",
                              f"point times are more than {MAX_POINT_TIME_SKEW} s from the stamp")
    clean = PointFrame(x, cols["y"], cols["z"], cols["intensity"], cols["ring"], t, float(stamp))
    return clean, dropped
