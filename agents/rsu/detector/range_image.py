"""Links between points that are neighbours in the LiDAR's range image (ring x azimuth column).

From a pole, a car roof is crossed by a few beams metres apart (the gap between two rings on
a horizontal surface grows with the square of the range), so footprint adjacency alone cuts
roofs into stripes. Neighbouring beams are linked when close together, and offered as flat
links when they lie as far apart as two rings on one horizontal surface can. The image is
dense (rings x columns), so every comparison is a whole-array operation.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

Array = NDArray[np.float64]
IntArray = NDArray[np.int64]

# (ring step, column step) of the neighbours compared, each with the step that must have
# failed to join first (None: always compared); the mirrored half of the neighbourhood
# comes from reading the graph as undirected.
OFFSETS: tuple[tuple[tuple[int, int], tuple[int, int] | None], ...] = (
    ((0, 1), None),
    ((1, 0), None),
    ((0, 2), (0, 1)),
    ((2, 0), (1, 0)),
    ((1, -1), None),
    ((1, 1), None),
)
PAD = 2  # largest ring or column step in OFFSETS
FLAT_SLACK = 1.15  # measured roof gaps beside the flat-surface prediction
MIN_BEAM_DEPRESSION = 1e-3  # rad: shallower beams never meet a surface below the sensor


@dataclass(frozen=True, slots=True)
class Links:
    """Point index pairs: `near` ones always join; `flat` ones only as the caller decides."""

    near_a: IntArray
    near_b: IntArray
    flat_a: IntArray
    flat_b: IntArray


def ring_elevations(x: Array, y: Array, z: Array, ring: NDArray[np.integer], n_rings: int) -> Array:
    """Mean elevation (rad, sensor frame) of each ring's points; empty rings interpolated."""
    elev = np.arctan2(z, np.hypot(x, y))
    count = np.bincount(ring, minlength=n_rings)[:n_rings]
    total = np.bincount(ring, elev, minlength=n_rings)[:n_rings]
    have = count > 0
    if not have.any():
        return np.zeros(n_rings)
    idx = np.arange(n_rings)
    return np.interp(idx, idx[have], total[have] / count[have])


def azimuth_columns(x: Array, y: Array, step_deg: float) -> tuple[IntArray, int]:
    """Range-image column of each point for a sensor sampling every `step_deg` degrees."""
    n_columns = round(360.0 / step_deg)
    az = np.arctan2(y, x) % (2 * math.pi)
    return np.rint(az / math.radians(step_deg)).astype(np.int64) % n_columns, n_columns


def _flat_gap(drop: Array, reach: Array, rise: Array) -> Array:
    """Ground distance from each point to where the beam `rise` rad higher meets the
    horizontal surface through the point (inf when that beam passes above it)."""
    shallower = np.arctan2(drop, reach) - rise
    safe = np.maximum(shallower, MIN_BEAM_DEPRESSION)
    return np.where(shallower > MIN_BEAM_DEPRESSION, drop / np.tan(safe) - reach, np.inf)


@dataclass(frozen=True, slots=True)
class ScanPoints:
    """Points placed in the range image: ring (0 = lowest beam) and column of each, the
    image width, ground positions x, y (m, map frame) and heights above the road (m)."""

    ring: NDArray[np.integer]
    column: IntArray
    n_columns: int
    x: Array
    y: Array
    height: Array


def _owner_image(points: ScanPoints, n_rings: int) -> tuple[NDArray[np.int32], IntArray, int]:
    """The flattened (rings + PAD) x (columns + 2 PAD) image of point indices (-1: empty),
    each point's pixel in it, and its width. The PAD columns each side repeat the columns
    across the seam, so a neighbour is one fixed index step away."""
    width = points.n_columns + 2 * PAD
    pixel = points.ring.astype(np.int32) * width + (points.column + PAD).astype(np.int32)
    owner = np.full((n_rings + PAD, width), -1, np.int32)
    owner.reshape(-1)[pixel] = np.arange(pixel.shape[0], dtype=np.int32)
    owner[:, :PAD] = owner[:, points.n_columns : points.n_columns + PAD]
    owner[:, -PAD:] = owner[:, PAD : 2 * PAD]
    return owner.reshape(-1), pixel, width


def scan_links(
    points: ScanPoints,
    sensor: tuple[float, float, float],
    ring_elev: Array,
    *,
    near: float = 0.7,
    flat_dz: float = 0.15,
    max_gap: float = 2.5,
) -> Links:
    """Range-image neighbour links between points.

    sensor is the sensor's (x, y, height above the road), ring_elev the elevation of each
    ring (rad, see `ring_elevations`). Neighbours are near when their ground distance is at
    most `near` (a point sharing its pixel joins that pixel's owner the same way). Points of
    adjacent rings are flat neighbours when their heights differ by at most `flat_dz` and
    their ground distance is about what the upper ring's extra elevation spans on a
    horizontal surface at that height (capped at `max_gap`): two stripes of one roof, or a
    beam that grazed past one object and hit another behind it.
    """
    img = _image(points, sensor, ring_elev.shape[0])
    mine = img.owner[img.pixel]
    is_owner = mine == np.arange(mine.shape[0], dtype=np.int32)
    near2 = np.float32(near * near)

    shared = np.flatnonzero(~is_owner)
    o = mine[shared]
    close = (img.x[shared] - img.x[o]) ** 2 + (img.y[shared] - img.y[o]) ** 2 <= near2
    flat = _FlatTest(sensor[2], np.diff(ring_elev, append=ring_elev[-1]).astype(np.float32),
                     flat_dz, max_gap)
    src = np.flatnonzero(is_owner).astype(np.int32)
    near_a, near_b, flat_a, flat_b = _neighbour_links(img, src, points.ring[src], near2, flat)

    def cat(parts: list[NDArray[np.integer]]) -> IntArray:
        return np.concatenate(parts).astype(np.int64)

    return Links(cat([shared[close], *near_a]), cat([o[close], *near_b]), cat(flat_a),
                 cat(flat_b))


@dataclass(frozen=True, slots=True)
class _Image:
    """Ground positions relative to the sensor and heights (float32: small in any map frame),
    and the range image of point indices (see `_owner_image`)."""

    x: NDArray[np.float32]
    y: NDArray[np.float32]
    height: NDArray[np.float32]
    owner: NDArray[np.int32]
    pixel: IntArray
    width: int


def _image(points: ScanPoints, sensor: tuple[float, float, float], n_rings: int) -> _Image:
    owner, pixel, width = _owner_image(points, n_rings)
    return _Image((points.x - sensor[0]).astype(np.float32),
                  (points.y - sensor[1]).astype(np.float32),
                  points.height.astype(np.float32), owner, pixel, width)


@dataclass(frozen=True, slots=True)
class _FlatTest:
    """When an upper-ring neighbour that is not near is a flat one (see `scan_links`)."""

    sensor_h: float
    rise: NDArray[np.float32]  # elevation step from each ring to the next one up (rad)
    dz: float
    max_gap: float

    def matches(self, img: _Image, src: NDArray[np.int32], ring_s: NDArray[np.integer], *,
                rows: IntArray, o: NDArray[np.int32], d2: NDArray[np.float32],
                join: NDArray[np.bool_]) -> IntArray:
        """Which of the compared pairs (src[rows], o), not joined yet, are flat neighbours."""
        hs = img.height[src[rows]]
        maybe = np.flatnonzero(~join & (np.abs(hs - img.height[o]) <= self.dz))
        r = src[rows[maybe]]
        xs, ys = img.x[r], img.y[r]
        gap = _flat_gap(self.sensor_h - hs[maybe], np.sqrt(xs**2 + ys**2),
                        self.rise[ring_s[rows[maybe]]])
        ok = d2[maybe] <= np.minimum(FLAT_SLACK * gap, self.max_gap) ** 2
        return maybe[ok]


LinkParts = list[NDArray[np.integer]]


def _neighbour_links(img: _Image, src: NDArray[np.int32], ring_s: NDArray[np.integer],
                     near2: np.float32, flat: _FlatTest
                     ) -> tuple[LinkParts, LinkParts, LinkParts, LinkParts]:
    """(near_a, near_b, flat_a, flat_b) parts between each pixel owner `src` and the owners
    of the pixels at the OFFSETS steps from it."""
    pix_s = img.pixel[src]
    xs, ys = img.x[src], img.y[src]
    near_a: LinkParts = []
    near_b: LinkParts = []
    flat_a: LinkParts = []
    flat_b: LinkParts = []
    # The next pixel right and up are compared for every point; the pixel beyond, and the
    # diagonals, only where the next one did not join (a lost return, an object's edge).
    linked = {}
    for (dr, dc), after in OFFSETS:
        if after is None:
            other = img.owner[pix_s + (dr * img.width + dc)]
            rows = np.flatnonzero(other >= 0)
            o = other[rows]
        else:
            rows = np.flatnonzero(~linked[after])
            other = img.owner[pix_s[rows] + (dr * img.width + dc)]
            hit = other >= 0
            rows, o = rows[hit], other[hit]
        d2 = (xs[rows] - img.x[o]) ** 2 + (ys[rows] - img.y[o]) ** 2
        join = d2 <= near2
        near_a.append(src[rows[join]])
        near_b.append(o[join])
        if dr == 1:
            m = flat.matches(img, src, ring_s, rows=rows, o=o, d2=d2, join=join)
            flat_a.append(src[rows[m]])
            flat_b.append(o[m])
            join[m] = True
        if after is None:
            linked[dr, dc] = np.zeros(src.shape[0], bool)
            linked[dr, dc][rows[join]] = True
    return near_a, near_b, flat_a, flat_b
