"""MSOP decoding, vectorized over every channel of every block of many packets at once."""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass

import numpy as np

from smdt.drivers.robosense.calibration import Calibration
from smdt.drivers.robosense.errors import (
    BadBlockFlagError,
    BadFieldError,
    BadMagicError,
    PacketError,
    WrongLengthError,
)
from smdt.drivers.robosense.layout import PacketView, block_flag_value, magic_value
from smdt.drivers.robosense.models import (
    DISTANCE_UNIT_M,
    ONE_TURN,
    PACKET_LEN,
    LidarModel,
    ReturnMode,
)
from smdt.drivers.robosense.timestamps import calendar_zone, packet_times, timestamps_valid

# classify() codes, and the error each one raises in decode().
OK, BAD_MAGIC, BAD_BLOCK_FLAG, BAD_AZIMUTH, BAD_TIMESTAMP = range(5)
_PROBLEMS: dict[int, tuple[type[PacketError], str]] = {
    BAD_MAGIC: (BadMagicError, "magic bytes are not the model's MSOP magic"),
    BAD_BLOCK_FLAG: (BadBlockFlagError, "a block does not start with the block flag"),
    BAD_AZIMUTH: (BadFieldError, "a block azimuth is 360.00° or more"),
    BAD_TIMESTAMP: (BadFieldError, "the timestamp fields are out of range"),
}
BLIND_ZONE_DIFF = 100  # a block-to-block azimuth step above 1° is a gap, not rotation
CHUNK_POINTS = 1 << 16  # points per inner step: big batches stay cache-sized


@dataclass(frozen=True, eq=False)
class PointBatch:
    """Points of a run of packets (sensor frame, m) plus the blocks they came from.

    `block[i]` indexes `block_azimuth` / `block_time`, which list every block of the batch in
    order, including blocks whose points were all filtered out (frame splitting needs them).
    """

    x: np.ndarray
    y: np.ndarray
    z: np.ndarray
    intensity: np.ndarray
    ring: np.ndarray
    t: np.ndarray
    block: np.ndarray
    block_azimuth: np.ndarray
    block_time: np.ndarray

    def __len__(self) -> int:
        return int(self.x.size)


def packet_array(packets: bytes | Iterable[bytes] | np.ndarray) -> np.ndarray:
    """Stack payloads into a (P, 1248) uint8 array; raises WrongLengthError naming the packet."""
    if isinstance(packets, np.ndarray):
        arr = np.ascontiguousarray(packets, dtype=np.uint8)
        if arr.ndim == 1:
            arr = arr.reshape(1, -1)
        if arr.ndim != 2 or arr.shape[1] != PACKET_LEN:
            shape = f"array of shape {arr.shape}, expected (P, {PACKET_LEN})"
            raise WrongLengthError("MSOP", shape)
        return arr
    if isinstance(packets, bytes | bytearray | memoryview):
        packets = [bytes(packets)]
    rows = list(packets)
    for i, row in enumerate(rows):
        if len(row) != PACKET_LEN:
            raise WrongLengthError("MSOP", f"{len(row)} bytes, expected {PACKET_LEN}", index=i)
    return np.frombuffer(b"".join(rows), dtype=np.uint8).reshape(len(rows), PACKET_LEN)


def classify(packets: np.ndarray | PacketView, model: LidarModel) -> np.ndarray:
    """Per-packet problem code (OK, BAD_MAGIC, ...) of a (P, 1248) array; first problem wins."""
    view = packets if isinstance(packets, PacketView) else PacketView(packets, model)
    code = np.full(view.count, OK, dtype=np.uint8)
    checks = (
        (BAD_TIMESTAMP, ~timestamps_valid(view, model)),
        (BAD_AZIMUTH, (view.block("azimuth") >= ONE_TURN).any(axis=1)),
        (BAD_BLOCK_FLAG, (view.block("flag") != block_flag_value(model)).any(axis=1)),
        (BAD_MAGIC, view.header("magic") != magic_value(model)),
    )
    for problem, bad in checks:  # later checks overwrite: magic is reported before the rest
        code[bad] = problem
    return code


def raise_for_code(code: int, index: int | None = None) -> None:
    if code != OK:
        error, detail = _PROBLEMS[int(code)]
        raise error("MSOP", detail, index=index)


def check_range(
    model: LidarModel, min_range: float | None, max_range: float | None
) -> tuple[float, float]:
    """The distance filter, defaulting to the model's range; ValueError if outside it."""
    lo = model.min_range if min_range is None else float(min_range)
    hi = model.max_range if max_range is None else float(max_range)
    if not model.min_range <= lo <= hi <= model.max_range:
        raise ValueError(
            f"range {lo}..{hi} m is not inside {model.name}'s "
            f"{model.min_range}..{model.max_range} m"
        )
    return lo, hi


class MsopDecoder:
    """Decodes MSOP packets of one unit: model, calibration, return mode, rpm and range filter."""

    def __init__(
        self,
        model: LidarModel,
        calibration: Calibration,
        *,
        return_mode: ReturnMode = ReturnMode.STRONGEST,
        rpm: int = 600,
        min_range: float | None = None,
        max_range: float | None = None,
        calendar_tz: str = "UTC",
    ) -> None:
        calibration.check_model(model)
        self._zone = calendar_zone(calendar_tz)
        self.model = model
        self.calibration = calibration
        self.return_mode = return_mode
        self.rpm = rpm
        self.min_range, self.max_range = check_range(model, min_range, max_range)
        self.dual = return_mode is ReturnMode.DUAL
        self.nominal_diff = model.nominal_azimuth_step(rpm)
        period = model.block_period_us
        self._frac = (np.asarray(model.firing_us) / period).astype(np.float32)
        self._firing_s = model.firing_offsets_s()
        vert = np.radians(calibration.vert_deg)
        self._cos_v = np.cos(vert).astype(np.float32)
        self._sin_v = np.sin(vert).astype(np.float32)
        self._horiz = (calibration.horiz_deg * 100.0).astype(np.float32)
        self._ring = calibration.ring
        fire = np.arange(model.blocks_per_packet) // (2 if self.dual else 1)
        self._block_offset_s = fire * period * 1e-6
        self._raw_min = int(np.ceil(self.min_range / DISTANCE_UNIT_M - 1e-6))
        self._raw_max = int(np.floor(self.max_range / DISTANCE_UNIT_M + 1e-6))
        # Trig by table at 0.01° (as the vendor driver does); the table spans every index the
        # formulas can reach, so no modulo is needed on the hot path.
        max_diff = max(BLIND_ZONE_DIFF, self.nominal_diff)
        lo = int(np.floor(min(0.0, float(self._horiz.min())))) - 1
        hi = int(np.ceil(ONE_TURN + max_diff + max(0.0, float(self._horiz.max())))) + 2
        self._lut_offset = np.float32(0.5 - lo)
        self._horiz_lut = self._horiz + self._lut_offset
        angles = np.radians(np.arange(lo, hi) * 0.01)
        self._rot = np.exp(-1j * angles).astype(np.complex64)

    def _azimuth_diffs(self, azimuth: np.ndarray) -> np.ndarray:
        step = 2 if self.dual else 1
        firing_az = azimuth[:, ::step]
        diff = np.empty(firing_az.shape, dtype=np.int32)
        diff[:, :-1] = (firing_az[:, 1:] - firing_az[:, :-1]) % ONE_TURN
        diff[:, -1] = self.nominal_diff
        diff[diff > BLIND_ZONE_DIFF] = self.nominal_diff
        diff = diff.astype(np.float32)
        return np.repeat(diff, step, axis=1) if self.dual else diff

    def decode(self, packets: np.ndarray, *, check: bool = True) -> PointBatch:
        """Points of a (P, 1248) uint8 array. With `check`, a bad packet raises its PacketError;
        without, the caller has already dropped bad packets (see `classify`)."""
        view = PacketView(packet_array(packets), self.model)
        model = self.model
        if check:
            codes = classify(view, model)
            bad = np.flatnonzero(codes)
            if bad.size:
                raise_for_code(int(codes[bad[0]]), int(bad[0]))
        azimuth = view.block("azimuth").astype(np.int32)
        # float32 throughout: an int32 or float64 operand would silently upcast every array.
        h_block = azimuth.reshape(-1, 1).astype(np.float32)
        diff = self._azimuth_diffs(azimuth).reshape(-1, 1)
        packet_time = packet_times(view, model, self._zone)
        block_time = (packet_time[:, None] + self._block_offset_s[None, :]).ravel()
        # Chunks go by packet: the strided views cannot be reshaped across packets without a
        # full copy (the packet stride is not a multiple of the block stride).
        distance, intensity = view.channel("distance"), view.channel("intensity")
        step = max(1, CHUNK_POINTS // (model.blocks_per_packet * model.channels))
        nb = model.blocks_per_packet
        parts = [
            self._decode_blocks(
                first * nb, h_block[first * nb : (first + step) * nb],
                diff[first * nb : (first + step) * nb],
                (distance[first : first + step], intensity[first : first + step]), block_time,
            )
            for first in range(0, view.count, step)
        ]  # fmt: skip
        if len(parts) == 1:
            columns = parts[0]
        else:  # only batches bigger than a chunk pay for one concatenation
            columns = tuple(np.concatenate(col) for col in zip(*parts, strict=True))
        x, y, z, intensity, ring, t, block = columns
        return PointBatch(x, y, z, intensity, ring, t, block, azimuth.reshape(-1), block_time)

    def _decode_blocks(
        self,
        first: int,
        h_block: np.ndarray,
        diff: np.ndarray,
        channels: tuple[np.ndarray, np.ndarray],
        block_time: np.ndarray,
    ) -> tuple[np.ndarray, ...]:
        """x, y, z, intensity, ring, t, block of a run of blocks from block `first`."""
        model = self.model
        channels_n = model.channels
        distance, intensity = channels
        raw = distance.astype(np.int32).reshape(-1)
        sel = np.flatnonzero((raw >= self._raw_min) & (raw <= self._raw_max)).astype(np.int32)
        blk = sel // channels_n  # int32 division by a scalar is cheap; int64 divmod is not
        chan = sel - blk * channels_n
        blk += first
        h = (h_block + diff * self._frac).reshape(-1).take(sel)
        dist = raw.take(sel).astype(np.float32) * np.float32(DISTANCE_UNIT_M)
        h_idx = (h + self._lut_offset).astype(np.int32)
        hf_idx = (h + self._horiz_lut.take(chan)).astype(np.int32)
        dcos = dist * self._cos_v.take(chan)
        # One complex table gives (cos, -sin) in one gather: real part is x, imaginary is y.
        xy = self._rot.take(hf_idx) * dcos
        xy += self._rot.take(h_idx) * np.float32(model.rx)
        z = dist * self._sin_v.take(chan)
        if model.rz:
            z += np.float32(model.rz)
        return (
            np.ascontiguousarray(xy.real),
            np.ascontiguousarray(xy.imag),
            z,
            np.ascontiguousarray(intensity).reshape(-1).take(sel),
            self._ring.take(chan),
            block_time.take(blk) + self._firing_s.take(chan),
            blk,
        )
