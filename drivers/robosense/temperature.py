"""The unit's temperature from the MSOP header (°C): what rs_driver's `getTemperature()` reports.

Encodings from rs_driver `basic_attr.hpp` (`parseTempInLe` for the RS32's bytes 38-39,
`parseTempInBe` for the RS80's bytes 8-9), 0.0625 °C a step, sign-and-magnitude.
"""

from __future__ import annotations

import numpy as np

from smdt.drivers.robosense.layout import PacketView
from smdt.drivers.robosense.models import LidarModel, TimestampKind

STEP_C = 0.0625


def temperatures_c(view: PacketView, model: LidarModel) -> np.ndarray:
    """Per packet, the header temperature in °C (float64)."""
    raw = view.header("temperature").astype(np.int32)
    b0, b1 = raw[:, 0], raw[:, 1]
    if model.timestamp_kind is TimestampKind.CALENDAR:  # RS32: | lsb 5 | pad 3 | neg 1 | msb 7 |
        neg = (b1 & 0x80) != 0
        value = ((b1 & 0x7F) << 5) + (b0 >> 3)
    else:  # RS80: | neg 1 | msb 7 | lsb 4 | pad 4 |
        neg = (b0 & 0x80) != 0
        value = ((b0 & 0x7F) << 4) + (b1 >> 4)
    return np.where(neg, -value, value) * STEP_C


def encode_temperature(model: LidarModel, celsius: float) -> tuple[int, int]:
    """The two header bytes for `celsius` (nearest step): what a unit writes."""
    steps = round(abs(celsius) / STEP_C)
    bits = 12 if model.timestamp_kind is TimestampKind.CALENDAR else 11
    if steps >= 1 << bits:
        raise ValueError(f"{celsius} °C does not fit the {model.name} temperature field")
    neg = 0x80 if celsius < 0 and steps else 0
    if model.timestamp_kind is TimestampKind.CALENDAR:
        return (steps & 0x1F) << 3, neg | (steps >> 5) & 0x7F
    return neg | (steps >> 4) & 0x7F, (steps & 0x0F) << 4
