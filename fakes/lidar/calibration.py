"""Default per-unit angle tables for the fake RS32 and RS80: shaped like a real unit's, not a copy.

Vertical -25..+15° with beams packed near the horizon, channels interleaved (ring != channel),
small horizontal offsets; values are exact in DIFOP units so a DIFOP round trip is lossless.
"""

from __future__ import annotations

from importlib import resources

import numpy as np

from smdt.drivers.robosense import LidarModel
from smdt.drivers.robosense.calibration import Calibration, parse_angle_csv

_RS32_SORTED = np.concatenate(
    [
        [-25.0, -19.5, -14.6, -11.3, -8.8, -7.2, -6.1, -5.3],  # sparse towards the ground
        np.round(np.linspace(-4.333, 1.667, 19), 3),  # 1/3° steps around the horizon
        [2.333, 3.333, 5.0, 8.0, 15.0],
    ]
)
_HORIZ_PATTERN = {"RS32": (-7.8, -2.6, 2.6, 7.8), "RS80": (-3.2, -1.1, 1.1, 3.2)}


def _rs80_sorted() -> np.ndarray:
    s = np.linspace(0.0, 1.0, 12)
    low = -6.4 - 18.6 * (1.0 - s) ** 2  # sparse towards the ground below the unit
    mid = np.linspace(-6.0, 1.5, 56)  # dense around the horizon, where far objects are
    high = 1.8 + 13.2 * s**2
    return np.round(np.concatenate([low, mid, high]), 2)


def _interleave(count: int) -> np.ndarray:
    """Sorted rank of each channel: two firing groups alternate, as on the real heads."""
    half = count // 2
    channel = np.arange(count)
    return 2 * (channel % half) + channel // half


def default_calibration(model: LidarModel) -> Calibration:
    """The fake unit's own angle table for `model` (what its DIFOP carries)."""
    sorted_vert = np.asarray(_RS32_SORTED if model.name == "RS32" else _rs80_sorted())
    if sorted_vert.size != model.channels or np.any(np.diff(sorted_vert) <= 0):
        raise AssertionError(f"default {model.name} table is not {model.channels} rising angles")
    vert = sorted_vert[_interleave(model.channels)]
    pattern = np.asarray(_HORIZ_PATTERN[model.name])
    horiz = pattern[np.arange(model.channels) % pattern.size]
    unit = model.difop_angle_unit_deg
    return Calibration(
        np.round(vert / unit) * unit, np.round(horiz / unit) * unit, source=f"fake {model.name}"
    )


def default_angle_csv(model: LidarModel) -> Calibration:
    """The shipped per-unit CSV of the fake unit (fakes/<model>_angles.csv)."""
    name = f"{model.name.lower()}_angles.csv"
    text = resources.files("smdt.fakes.lidar").joinpath(name).read_text(encoding="utf-8")
    return parse_angle_csv(text, source=name)
