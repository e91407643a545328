"""L-shape footprint fitting over many clusters at once."""

from __future__ import annotations

import math

import numpy as np
import pytest

from smdt.agents.rsu.detector.boxfit import fit_footprints
from smdt.agents.rsu.detector.cluster import Clusters


def _l_shape(
    centre: tuple[float, float], yaw: float, length: float, width: float, rng: np.random.Generator
) -> np.ndarray:
    """Points on the two sides of a rectangle facing the origin, with 2 cm noise."""
    cx, cy = centre
    c, s = math.cos(yaw), math.sin(yaw)
    u = np.linspace(-length / 2, length / 2, 60)
    v = np.linspace(-width / 2, width / 2, 25)
    # which long and short side face the origin
    su = -np.sign(c * cx + s * cy) or 1.0
    sv = -np.sign(-s * cx + c * cy) or 1.0
    local = np.vstack((np.column_stack((u, np.full(60, sv * width / 2))),
                       np.column_stack((np.full(25, su * length / 2), v))))  # fmt: skip
    local += rng.normal(0, 0.02, local.shape)
    return local @ np.array([[c, s], [-s, c]]) + (cx, cy)


@pytest.mark.parametrize("yaw_deg", [0.0, 17.0, 45.0, 73.0, 89.0, -30.0])
def test_rectangles_are_recovered_from_their_visible_sides(yaw_deg: float) -> None:
    rng = np.random.default_rng(3)
    truths = [(12.0, 5.0, 4.6, 1.8), (-20.0, 8.0, 4.2, 1.7), (30.0, -25.0, 5.0, 1.9)]
    clouds = [_l_shape((x, y), math.radians(yaw_deg), ln, w, rng) for x, y, ln, w in truths]
    pts = np.vstack(clouds)
    counts = np.array([len(c) for c in clouds])
    clusters = Clusters(np.arange(len(pts)), np.cumsum(counts) - counts, counts)
    fp = fit_footprints(pts[:, 0], pts[:, 1], clusters)
    for k, (x, y, ln, w) in enumerate(truths):
        d = (fp.yaw[k] - math.radians(yaw_deg) + math.pi / 2) % math.pi - math.pi / 2
        assert abs(math.degrees(d)) < 1.5
        assert fp.x[k] == pytest.approx(x, abs=0.06)
        assert fp.y[k] == pytest.approx(y, abs=0.06)
        assert fp.length[k] == pytest.approx(ln, abs=0.1)
        assert fp.width[k] == pytest.approx(w, abs=0.15)
        assert -math.pi / 2 < fp.yaw[k] <= math.pi / 2


def test_no_clusters_no_boxes() -> None:
    empty = np.empty(0, np.int64)
    fp = fit_footprints(np.empty(0), np.empty(0), Clusters(empty, empty, empty))
    assert fp.x.shape == (0,)
