"""Grid connected components, extra links, roof joins and grouping."""

from __future__ import annotations

import numpy as np

from smdt.agents.rsu.detector.cluster import group, join_roofs, label_cells, merge_linked


def _blob(cx: float, cy: float, n: int = 40, size: float = 0.5) -> np.ndarray:
    g = np.linspace(-size / 2, size / 2, int(np.sqrt(n)))
    xx, yy = np.meshgrid(g, g)
    return np.column_stack((xx.ravel() + cx, yy.ravel() + cy))


def test_blobs_apart_are_apart_and_touching_ones_join() -> None:
    pts = np.vstack((_blob(0, 0), _blob(2.0, 0), _blob(2.6, 0)))
    labels, n = label_cells(pts[:, 0], pts[:, 1], 0.25)
    assert n == 2
    first = labels[: len(pts) // 3]
    assert np.unique(first).size == 1
    assert np.unique(labels[len(pts) // 3 :]).size == 1
    assert first[0] != labels[-1]


def test_map_frame_coordinates_far_from_the_origin_work() -> None:
    pts = np.vstack((_blob(351000.0, 4012000.0), _blob(351003.0, 4012000.0)))
    _, n = label_cells(pts[:, 0], pts[:, 1], 0.25)
    assert n == 2


def test_links_join_components_and_group_filters_sizes() -> None:
    pts = np.vstack((_blob(0, 0, 36), _blob(5, 0, 36), _blob(10, 0, 4, size=0.2)))
    labels, n = label_cells(pts[:, 0], pts[:, 1], 0.25)
    assert n == 3
    joined, m = merge_linked(labels, n, np.array([0]), np.array([40]))
    assert m == 2
    clusters = group(joined, m, min_points=10, max_points=100)
    assert len(clusters) == 1
    assert clusters.counts.tolist() == [72]
    assert set(clusters.order.tolist()) == set(range(72))


def test_roofs_join_at_the_top_and_within_one_vehicle_span() -> None:
    # Fragment 0 a body 1.5 m tall; 1 its roof stripe 2 m on; 2 a second car 7 m on.
    body = np.column_stack((np.zeros(20), np.linspace(-0.9, 0.9, 20), np.linspace(0.3, 1.5, 20)))
    stripe = np.column_stack((np.full(10, 2.0), np.linspace(-0.9, 0.9, 10), np.full(10, 1.5)))
    other = np.column_stack((np.full(10, 7.0), np.linspace(-0.9, 0.9, 10), np.full(10, 1.5)))
    pts = np.vstack((body, stripe, other))
    labels = np.repeat([0, 1, 2], [20, 10, 10])
    top_of_body, on_stripe, low_on_body = 19, 25, 0
    a = np.array([top_of_body, low_on_body, on_stripe])
    b = np.array([on_stripe, 35, 35])
    joined, n = join_roofs(labels, 3, (pts[:, 0], pts[:, 1], pts[:, 2]), (a, b),
                           top_band=0.2, max_union=6.5)  # fmt: skip
    assert n == 2
    assert joined[top_of_body] == joined[on_stripe]
    assert joined[35] != joined[0]
