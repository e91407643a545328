"""What differs between RoboSense RS-LiDAR-32 and RS-Ruby-80: packet layout, timing, lens, range.

Firing-time tables are RoboSense's published values (rs_driver decoder_RS32.hpp / decoder_RS80.hpp).
"""

from __future__ import annotations

import enum
from dataclasses import dataclass

import numpy as np

PACKET_LEN = 1248
MSOP_PORT = 6699
DIFOP_PORT = 7788
DIFOP_MAGIC = bytes.fromhex("A5FF005A11115555")
ONE_TURN = 36000  # azimuth units (0.01°) in a revolution
DISTANCE_UNIT_M = 0.005


class ReturnMode(enum.Enum):
    """The echo the unit reports; only DUAL changes how blocks pair up."""

    STRONGEST = "strongest"
    LAST = "last"
    DUAL = "dual"
    OTHER = "other"


class TimestampKind(enum.Enum):
    CALENDAR = "calendar"  # RS32: year-2000, month, day, h, m, s, ms, us (UTC)
    SECONDS_US = "seconds_us"  # RS80: 6-byte seconds, 4-byte microseconds


@dataclass(frozen=True)
class LidarModel:
    """Constants of one RoboSense model; angles in degrees, times in microseconds, lengths in m."""

    name: str
    channels: int
    blocks_per_packet: int
    msop_magic: bytes
    block_flag: bytes
    header_len: int
    block_stride: int
    firing_us: tuple[float, ...]
    block_period_us: float
    rx: float
    rz: float
    min_range: float
    max_range: float
    timestamp_kind: TimestampKind
    difop_angle_unit_deg: float
    difop_vert_offset: int
    difop_horiz_offset: int
    return_codes: dict[int, ReturnMode]

    def return_mode(self, code: int) -> ReturnMode:
        return self.return_codes.get(code, ReturnMode.OTHER)

    def return_code(self, mode: ReturnMode) -> int:
        for code, known in self.return_codes.items():
            if known is mode:
                return code
        raise ValueError(f"{self.name} has no return mode {mode.value!r}")

    def nominal_azimuth_step(self, rpm: int) -> int:
        """Azimuth (0.01°) the head turns in one block period: 20 at 600 rpm."""
        return round(ONE_TURN * (rpm / 60.0) * self.block_period_us * 1e-6)

    def packets_per_second(self, dual: bool = False) -> float:
        """The unit's MSOP packet rate: it fires blocks back to back whatever the spin rate."""
        blocks = 1e6 / self.block_period_us * (2 if dual else 1)
        return blocks / self.blocks_per_packet

    def firing_offsets_s(self) -> np.ndarray:
        return np.asarray(self.firing_us, dtype=np.float64) * 1e-6


_RS32_FIRING_US = (
    0.00, 2.88, 5.76, 8.64, 11.52, 14.40, 17.28, 20.16,
    23.04, 25.92, 28.80, 31.68, 34.56, 37.44, 40.32, 44.64,
    1.44, 4.32, 7.20, 10.08, 12.96, 15.84, 18.72, 21.60,
    24.48, 27.36, 30.24, 33.12, 36.00, 38.88, 41.76, 46.08,
)  # fmt: skip

_RS80_FIRING_US = (
    0.00, 0.00, 0.00, 3.236, 3.236, 6.472, 6.472, 6.472,
    6.472, 9.708, 9.708, 9.708, 12.944, 12.944, 12.944, 16.18,
    16.18, 16.18, 19.416, 19.416, 19.416, 22.652, 22.652, 25.888,
    25.888, 29.124, 29.124, 32.36, 32.36, 35.596, 35.596, 38.832,
    38.832, 42.068, 42.068, 45.304, 45.304, 48.54, 48.54, 48.54,
    0.00, 0.00, 0.00, 3.236, 3.236, 3.236, 6.472, 6.472,
    6.472, 9.708, 9.708, 12.944, 12.944, 12.944, 12.944, 16.18,
    16.18, 19.416, 19.416, 19.416, 22.652, 22.652, 22.652, 25.888,
    25.888, 29.124, 29.124, 32.36, 32.36, 35.596, 35.596, 35.596,
    38.832, 38.832, 42.068, 45.304, 45.304, 48.54, 48.54, 48.54,
)  # fmt: skip

RS32 = LidarModel(
    name="RS32",
    channels=32,
    blocks_per_packet=12,
    msop_magic=bytes.fromhex("55AA050A5AA550A0"),
    block_flag=b"\xff\xee",
    header_len=42,
    block_stride=100,
    firing_us=_RS32_FIRING_US,
    block_period_us=55.52,
    rx=0.03997,
    rz=0.0,
    min_range=0.4,
    max_range=230.0,
    timestamp_kind=TimestampKind.CALENDAR,
    difop_angle_unit_deg=0.001,
    difop_vert_offset=468,
    difop_horiz_offset=564,
    return_codes={0x00: ReturnMode.DUAL, 0x01: ReturnMode.STRONGEST, 0x02: ReturnMode.LAST},
)

RS80 = LidarModel(
    name="RS80",
    channels=80,
    blocks_per_packet=4,
    msop_magic=bytes.fromhex("55AA055A"),
    block_flag=b"\xfe",
    header_len=80,
    block_stride=244,
    firing_us=_RS80_FIRING_US,
    block_period_us=55.552,
    rx=0.03615,
    rz=0.0,
    min_range=0.4,
    max_range=250.0,
    timestamp_kind=TimestampKind.SECONDS_US,
    difop_angle_unit_deg=0.01,
    difop_vert_offset=468,
    difop_horiz_offset=852,
    return_codes={0x03: ReturnMode.DUAL, 0x01: ReturnMode.STRONGEST, 0x02: ReturnMode.LAST},
)

MODELS: dict[str, LidarModel] = {m.name: m for m in (RS32, RS80)}


def model_by_name(name: str | LidarModel) -> LidarModel:
    """RS32 or RS80 (case-insensitive); a LidarModel passes through."""
    if isinstance(name, LidarModel):
        return name
    try:
        return MODELS[name.upper()]
    except KeyError:
        raise ValueError(f"unknown LiDAR model {name!r}; one of {', '.join(MODELS)}") from None


# MSOP magic -> every model rs_driver gives it (the `msop id` of each decoder's getConstParam):
# the magic tells the family, never the model, so nothing guesses a model from it.
SHARED_MAGIC: dict[bytes, tuple[str, ...]] = {
    RS32.msop_magic: ("RS16", "RS32", "RS-BP"),
    RS80.msop_magic: ("RS48", "RS80", "RS128", "Helios"),
}


def models_with_magic(msop: bytes) -> tuple[str, ...]:
    """The models whose MSOP packets start like this payload (empty: no RoboSense magic)."""
    for magic, names in SHARED_MAGIC.items():
        if msop[: len(magic)] == magic:
            return names
    return ()


def detect_model(msop: bytes) -> LidarModel | None:
    """The model a payload comes from when its magic bytes say so unambiguously; None
    otherwise, which today is always: RS32's magic is also RS16's and RS-BP's, RS80's also
    RS48's, RS128's and Helios's (see SHARED_MAGIC). Configure the model instead."""
    names = models_with_magic(msop)
    return MODELS[names[0]] if len(names) == 1 and names[0] in MODELS else None
