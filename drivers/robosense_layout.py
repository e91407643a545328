"""Byte layout of RS32 and RS80 MSOP packets as numpy structured dtypes (one row = one packet)."""

from __future__ import annotations

import numpy as np
from smdt.drivers.robosense_models import PACKET_LEN, RS32, RS80, LidarModel

CHANNEL = np.dtype([("distance", ">u2"), ("intensity", "u1")])

RS32_BLOCK = np.dtype(
    {
        "names": ["flag", "azimuth", "channels"],
        "formats": [">u2", ">u2", (CHANNEL, (RS32.channels,))],
        "offsets": [0, 2, 4],
        "itemsize": RS32.block_stride,
    }
)

RS32_MSOP = np.dtype(
    {
        "names": ["magic", "calendar", "ms", "us", "temperature", "blocks", "index", "tail"],
        "formats": [">u8", ("u1", (6,)), ">u2", ">u2", ("u1", (2,)),
                    (RS32_BLOCK, (RS32.blocks_per_packet,)), ">u4", ">u2"],
        "offsets": [0, 20, 26, 28, 38, RS32.header_len, 1242, 1246],
        "itemsize": PACKET_LEN,
    }
)  # fmt: skip

RS80_BLOCK = np.dtype(
    {
        "names": ["flag", "return_id", "azimuth", "channels"],
        "formats": ["u1", "u1", ">u2", (CHANNEL, (RS80.channels,))],
        "offsets": [0, 1, 2, 4],
        "itemsize": RS80.block_stride,
    }
)

RS80_MSOP = np.dtype(
    {
        "names": ["magic", "version", "wave_mode", "temperature", "sec_hi", "sec_lo", "usec",
                  "blocks"],
        "formats": [">u4", ">u2", "u1", ("u1", (2,)), ">u2", ">u4", ">u4",
                    (RS80_BLOCK, (RS80.blocks_per_packet,))],
        "offsets": [0, 4, 7, 8, 10, 12, 16, RS80.header_len],
        "itemsize": PACKET_LEN,
    }
)  # fmt: skip

LAYOUTS: dict[str, np.dtype] = {"RS32": RS32_MSOP, "RS80": RS80_MSOP}


def msop_dtype(model: LidarModel) -> np.dtype:
    return LAYOUTS[model.name]


def block_flag_value(model: LidarModel) -> int:
    return int.from_bytes(model.block_flag, "big")


def magic_value(model: LidarModel) -> int:
    return int.from_bytes(model.msop_magic, "big")


def as_records(packets: np.ndarray, model: LidarModel) -> np.ndarray:
    """View a contiguous (P, 1248) uint8 array as P structured packet records (no copy)."""
    return np.ascontiguousarray(packets).view(msop_dtype(model)).reshape(-1)
