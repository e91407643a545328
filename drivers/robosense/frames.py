"""Frame assembly: cut the point stream into revolutions where block azimuth crosses the split."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from smdt.drivers.robosense.models import ONE_TURN
from smdt.drivers.robosense.msop import PointBatch

START_TOLERANCE = 100  # a stream whose first block is within 1° past the split starts a frame
_FIELDS = ("x", "y", "z", "intensity", "ring", "t")
_EMPTY = {
    "x": np.float32, "y": np.float32, "z": np.float32,
    "intensity": np.uint8, "ring": np.uint16, "t": np.float64,
}  # fmt: skip


@dataclass(frozen=True, eq=False)
class LidarFrame:
    """One revolution of points in the sensor frame (x forward, y left, z up; metres).

    `stamp` is the time (s since epoch) of the frame's first block; `t` is each point's own
    firing time. `complete` is False for a frame that did not start at the split angle (the
    first one of a stream, or the last one flushed at the end of a capture).
    """

    seq: int
    stamp: float
    x: np.ndarray
    y: np.ndarray
    z: np.ndarray
    intensity: np.ndarray
    ring: np.ndarray
    t: np.ndarray
    complete: bool = True
    model: str = ""

    def __len__(self) -> int:
        return int(self.x.size)

    def xyz(self) -> np.ndarray:
        """Points as an (N, 3) float32 array."""
        return np.stack([self.x, self.y, self.z], axis=1)


@dataclass
class FrameAssembler:
    """Stateful: push point batches in arrival order, get back every frame they complete."""

    split_deg: float = 0.0
    model: str = ""
    _split: int = field(init=False)
    _last_azimuth: int | None = field(init=False, default=None)
    _parts: list[dict[str, np.ndarray]] = field(init=False, default_factory=list)
    _stamp: float | None = field(init=False, default=None)
    _complete: bool = field(init=False, default=False)
    _seq: int = field(init=False, default=0)

    def __post_init__(self) -> None:
        if not 0.0 <= self.split_deg < 360.0:
            raise ValueError(f"split angle {self.split_deg}° is not in [0, 360)")
        self._split = round(self.split_deg * 100) % ONE_TURN

    def _crossings(self, azimuth: np.ndarray) -> np.ndarray:
        """Indices of blocks whose azimuth has just passed the split angle."""
        rel = (azimuth.astype(np.int64) - self._split) % ONE_TURN
        prev = np.empty_like(rel)
        prev[1:] = rel[:-1]
        prev[0] = rel[0] if self._last_azimuth is None else self._last_azimuth
        # A wrap is a large drop of the angle measured from the split; jitter is a small one.
        return np.flatnonzero(prev - rel > ONE_TURN // 2)

    def push(self, batch: PointBatch) -> list[LidarFrame]:
        if batch.block_azimuth.size == 0:
            return []
        cuts = self._crossings(batch.block_azimuth)
        rel = (batch.block_azimuth[-1].astype(np.int64) - self._split) % ONE_TURN
        self._last_azimuth = int(rel)
        if self._stamp is None:
            self._stamp = float(batch.block_time[0])
            first = (int(batch.block_azimuth[0]) - self._split) % ONE_TURN
            self._complete = first < START_TOLERANCE
        frames: list[LidarFrame] = []
        starts = np.searchsorted(batch.block, cuts)
        lo = 0
        for cut, start in zip(cuts, starts, strict=True):
            self._take(batch, lo, int(start))
            frames.append(self._emit())
            self._stamp = float(batch.block_time[cut])
            self._complete = True
            lo = int(start)
        self._take(batch, lo, len(batch))
        return frames

    def flush(self) -> LidarFrame | None:
        """The partial frame in progress (e.g. at the end of a capture), or None if empty."""
        if not self._parts:
            return None
        frame = self._emit(complete=False)
        self._stamp = None
        self._complete = False
        return frame

    def _take(self, batch: PointBatch, lo: int, hi: int) -> None:
        if hi > lo:
            self._parts.append({name: getattr(batch, name)[lo:hi] for name in _FIELDS})

    def _emit(self, complete: bool | None = None) -> LidarFrame:
        columns = {
            name: (
                np.concatenate([part[name] for part in self._parts])
                if self._parts
                else np.zeros(0, dtype=_EMPTY[name])
            )
            for name in _FIELDS
        }
        frame = LidarFrame(
            seq=self._seq,
            stamp=float(self._stamp if self._stamp is not None else np.nan),
            complete=self._complete if complete is None else complete,
            model=self.model,
            **columns,
        )
        self._seq += 1
        self._parts = []
        return frame
