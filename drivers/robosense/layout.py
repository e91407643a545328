"""Byte layout of RS32 and RS80 MSOP packets as numpy structured dtypes (one row = one packet).

RS32 bytes 1242-1245 are reserved in the user manual (rs_driver's RS32MsopPkt names them `index`
and never reads them; real units leave them 0): the layout calls them `reserved` and nothing
orders or drops packets by them (docs/robosense-notes.md).
"""

from __future__ import annotations

import numpy as np

from smdt.drivers.robosense.models import PACKET_LEN, RS32, RS80, LidarModel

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
        "names": ["magic", "calendar", "ms", "us", "temperature", "blocks", "reserved", "tail"],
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


def _field(dtype: np.dtype, name: str) -> tuple[np.dtype, int]:
    """(dtype, byte offset) of a field of a structured dtype."""
    fields = dtype.fields
    if fields is None or name not in fields:
        raise KeyError(f"no field {name!r} in {dtype}")
    field_dtype, offset = fields[name][:2]
    return field_dtype, int(offset)


def _element(dtype: np.dtype) -> tuple[np.dtype, tuple[int, ...]]:
    """(element dtype, shape) of a sub-array dtype such as (CHANNEL, (32,))."""
    if dtype.subdtype is None:
        return dtype, ()
    base, shape = dtype.subdtype
    return base, tuple(shape)


class PacketView:
    """Fast strided views of one field across a (P, 1248) packet array.

    Offsets come from the structured dtypes above; building plain ndarray views skips numpy's
    per-access checks on structured fields, which dominate the cost of a small batch.
    """

    def __init__(self, packets: np.ndarray, model: LidarModel) -> None:
        self.packets = np.ascontiguousarray(packets, dtype=np.uint8)
        self.count = int(self.packets.shape[0])
        self._dtype = msop_dtype(model)
        blocks_dt, self._blocks_offset = _field(self._dtype, "blocks")
        self._block_dt = _element(blocks_dt)[0]
        self._blocks = model.blocks_per_packet
        self._channels = model.channels

    def _view(
        self, dtype: np.dtype, offset: int, shape: tuple[int, ...], strides: tuple[int, ...]
    ) -> np.ndarray:
        if self.count == 0:
            return np.zeros((0, *shape), dtype=dtype)
        return np.ndarray(
            shape=(self.count, *shape), dtype=dtype, buffer=self.packets, offset=offset,
            strides=(PACKET_LEN, *strides),
        )  # fmt: skip

    def header(self, name: str) -> np.ndarray:
        """A header field: (P,) or (P, n) for the byte-array fields."""
        dtype, offset = _field(self._dtype, name)
        base, shape = _element(dtype)
        return self._view(base, offset, shape, (base.itemsize,) * len(shape))

    def block(self, name: str) -> np.ndarray:
        """A per-block field: (P, blocks)."""
        dtype, offset = _field(self._block_dt, name)
        stride = self._block_dt.itemsize
        return self._view(dtype, self._blocks_offset + offset, (self._blocks,), (stride,))

    def channel(self, name: str) -> np.ndarray:
        """A per-channel field of every block: (P, blocks, channels)."""
        channels_dt, channels_offset = _field(self._block_dt, "channels")
        dtype, offset = _field(CHANNEL, name)
        return self._view(
            dtype,
            self._blocks_offset + channels_offset + offset,
            (self._blocks, self._channels),
            (self._block_dt.itemsize, _element(channels_dt)[0].itemsize),
        )
