"""Ground removal: a RANSAC plane refined by least squares, robust to sensor height and tilt."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

Array = NDArray[np.float64]

MIN_GROUND_POINTS = 50
REFIT_POINTS = 8000  # the least-squares refit needs no more to be exact to a millimetre
CANDIDATE_CELL = 2.0  # m, squares whose lowest sampled point seeds RANSAC


@dataclass(frozen=True, slots=True)
class GroundPlane:
    """The plane n . p = offset with unit normal n pointing up; `fitted` is False when the
    frame had too little ground and the prior plane was used instead."""

    normal: Array
    offset: float
    inliers: int
    fitted: bool

    @classmethod
    def horizontal(cls, z: float) -> GroundPlane:
        return cls(np.array([0.0, 0.0, 1.0]), float(z), 0, False)

    @property
    def tilt_deg(self) -> float:
        """Angle between the plane's normal and the vertical."""
        return math.degrees(math.acos(min(1.0, float(self.normal[2]))))

    def height(self, x: Array, y: Array, z: Array) -> Array:
        """Signed height of points above the plane (m)."""
        nx, ny, nz = self.normal
        return nx * x + ny * y + nz * z - self.offset

    def z_at(self, x: Array, y: Array) -> Array:
        """Plane height under the given map positions."""
        nx, ny, nz = self.normal
        return (self.offset - nx * x - ny * y) / nz


def _hypotheses(sample: Array, count: int, rng: np.random.Generator) -> tuple[Array, Array]:
    """Planes through `count` random point triples: unit normals (k, 3) flipped up, offsets."""
    idx = rng.integers(0, sample.shape[0], size=(count, 3))
    p0, p1, p2 = sample[idx[:, 0]], sample[idx[:, 1]], sample[idx[:, 2]]
    normals = np.cross(p1 - p0, p2 - p0)
    norm = np.linalg.norm(normals, axis=1)
    good = norm > 1e-9
    normals = normals[good] / norm[good, None]
    normals *= np.where(normals[:, 2] < 0, -1.0, 1.0)[:, None]
    return normals, np.einsum("ij,ij->i", normals, p0[good])


def _refit(x: Array, y: Array, z: Array, limit: int) -> tuple[Array, Array]:
    """Total-least-squares plane of (at most `limit`, evenly strided) points: normal, centroid."""
    step = max(1, x.shape[0] // limit)
    pts = np.column_stack((x[::step], y[::step], z[::step]))
    centroid = pts.mean(axis=0)
    centred = pts - centroid
    _, vectors = np.linalg.eigh(np.einsum("ni,nj->ij", centred, centred))
    normal = vectors[:, 0]
    return (normal if normal[2] >= 0 else -normal), centroid


def _lowest_per_cell(x: Array, y: Array, z: Array, pick: NDArray[np.int64]) -> Array:
    """The lowest of the picked points in each CANDIDATE_CELL square, as (k, 3).

    Walls and vehicles stand on the road, so the lowest return of a square is road
    almost everywhere, even where most returns are walls: RANSAC triples drawn from these
    hit the road, where triples from all points (a quarter road in a street canyon)
    mostly would not.
    """
    px, py, pz = x[pick], y[pick], z[pick]
    i = np.floor(px / CANDIDATE_CELL).astype(np.int64)
    j = np.floor(py / CANDIDATE_CELL).astype(np.int64)
    key = (i - i.min()) * (int(j.max() - j.min()) + 1) + (j - j.min())
    # One float sort instead of a two-key lexsort: the height rides below the key's unit.
    span = float(pz.max() - pz.min()) + 1.0
    order = np.argsort(key + (pz - pz.min()) / span)
    first = np.ones(order.shape[0], bool)
    first[1:] = key[order[1:]] != key[order[:-1]]
    low = order[first]
    return np.column_stack((px[low], py[low], pz[low]))


def fit_ground(
    x: Array,
    y: Array,
    z: Array,
    *,
    tolerance: float = 0.2,
    max_tilt_deg: float = 12.0,
    hypotheses: int = 64,
    sample_size: int = 8000,
    prior: GroundPlane | None = None,
    seed: int = 0,
) -> GroundPlane:
    """Fit the dominant near-horizontal plane of map-frame points.

    RANSAC over `hypotheses` random triples from the lowest point of each square of a
    `sample_size` subsample (the prior plane, e.g. last frame's, competes as one more
    hypothesis), scored by those points within `tolerance` and restricted to normals within
    `max_tilt_deg` of vertical; then a total-least-squares refit on all inliers. Falls back
    to `prior` (or z = 0) with too little ground. Deterministic for a given `seed`.
    """
    fallback = prior if prior is not None else GroundPlane.horizontal(0.0)
    n = x.shape[0]
    if n < MIN_GROUND_POINTS:
        return GroundPlane(fallback.normal, fallback.offset, 0, False)
    rng = np.random.default_rng(seed)
    sample = _lowest_per_cell(x, y, z, rng.integers(0, n, size=min(sample_size, n)))
    normals, offsets = _hypotheses(sample, hypotheses, rng)
    if prior is not None:
        normals = np.vstack((normals, prior.normal))
        offsets = np.append(offsets, prior.offset)
    upright = normals[:, 2] >= math.cos(math.radians(max_tilt_deg))
    normals, offsets = normals[upright], offsets[upright]
    if normals.shape[0] == 0:
        return GroundPlane(fallback.normal, fallback.offset, 0, False)
    residual = (
        sample[:, :1] * normals[:, 0] + sample[:, 1:2] * normals[:, 1]
        + sample[:, 2:] * normals[:, 2] - offsets
    )  # fmt: skip
    scores = np.count_nonzero(np.abs(residual) < tolerance, axis=0)
    best = int(np.argmax(scores))
    if scores[best] < min(MIN_GROUND_POINTS, sample.shape[0] // 2):
        return GroundPlane(fallback.normal, fallback.offset, 0, False)
    nx, ny, nz = normals[best]
    inlier = np.abs(nx * x + ny * y + nz * z - offsets[best]) < tolerance
    count = int(np.count_nonzero(inlier))
    normal, centroid = _refit(x[inlier], y[inlier], z[inlier], REFIT_POINTS)
    if normal[2] < math.cos(math.radians(max_tilt_deg)):
        normal = normals[best]
    return GroundPlane(normal, float(normal @ centroid), count, True)
