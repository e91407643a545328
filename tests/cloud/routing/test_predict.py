"""Journey times ahead (routing.predict): a queue far ahead fades by the time the user is there,
one at the next junction does not; without a fade the plan is today's."""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest
from scipy.sparse.csgraph import dijkstra

from smdt.cloud.routing import Tuning, predict
from smdt.cloud.routing import planner as pl
from smdt.cloud.routing.graph import LinkGraph


def two_routes() -> tuple[LinkGraph, np.ndarray]:
    """In (0) -> a (1, 100 s) -> a2 (2, 10 s) -> out (5), or in -> b (3, 30 s) -> b2 (4,
    100 s) -> out: a is 120 s at free flow (from the end of in), b 140 s; a user on in
    reaches a2 after 100 s."""
    graph = LinkGraph.build(6, 7, ([0, 1, 2, 1, 4, 3], [1, 2, 3, 4, 3, 5]),
                            ([0, 1, 2, 0, 3, 4], [1, 2, 5, 3, 4, 5], [0.0] * 6))
    return graph, np.array([10.0, 100.0, 10.0, 30.0, 100.0, 10.0])


def test_reach_is_the_free_flow_time_from_the_nearest_origin(random_graph: Any) -> None:
    rng = np.random.default_rng(2)
    graph = random_graph(rng, 30, 90)
    t_free = rng.uniform(5, 50, graph.n_links)
    origin = rng.integers(0, graph.n_links, 5)
    dist = dijkstra(graph.forward(graph.weights(t_free)), indices=origin).min(axis=0)
    want = np.maximum(dist - t_free, 0.0)
    want[origin] = 0.0
    got = predict.reach(graph, t_free, origin)
    assert np.array_equal(np.isfinite(got), np.isfinite(want))
    assert got[np.isfinite(got)] == pytest.approx(want[np.isfinite(want)])


def test_ahead_fades_the_delay_with_the_time_to_get_there() -> None:
    t_free, t_now = np.array([10.0, 10.0, 10.0]), np.array([40.0, 40.0, 8.0])
    out = predict.ahead(t_now, t_free, np.array([0.0, 60.0, 0.0]), 60.0)
    assert out == pytest.approx([40.0, 10 + 30 / np.e, 10.0])  # never below free flow
    assert predict.ahead(t_now, t_free, np.zeros(3), np.inf) == pytest.approx([40, 40, 10])


def test_a_queue_far_ahead_is_taken_one_at_hand_is_avoided() -> None:
    graph, t_free = two_routes()
    fade = Tuning(queue_fade_s=20.0)
    far, near = t_free.copy(), t_free.copy()
    far[2] += 60.0  # on a2, 100 s ahead: gone (60 e^-5 s left) when the user gets there
    near[1] += 60.0  # on a, where the user turns next: still there
    for t in (far, near):
        assert pl.plan_routes(graph, [0], [5], t).route(0).tolist() == [0, 3, 4, 5]
    ahead = pl.plan_routes(graph, [0], [5], far, t_free=t_free, tuning=fade)
    assert ahead.route(0).tolist() == [0, 1, 2, 5]
    assert ahead.cost[0] == pytest.approx(120.0 + 60.0 * np.exp(-5.0))
    ahead = pl.plan_routes(graph, [0], [5], near, t_free=t_free, tuning=fade)
    assert ahead.route(0).tolist() == [0, 3, 4, 5]
    assert ahead.cost[0] == pytest.approx(140.0)


def test_no_fade_is_the_plain_plan(random_graph: Any) -> None:
    rng = np.random.default_rng(4)
    graph = random_graph(rng, 30, 90)
    t_free = rng.uniform(5, 50, graph.n_links)
    t = t_free * rng.uniform(1, 3, graph.n_links)
    origin, dest = rng.integers(0, graph.n_links, 40), rng.integers(0, graph.n_links, 40)
    plain = pl.plan_routes(graph, origin, dest, t)
    same = pl.plan_routes(graph, origin, dest, t, t_free=t_free)
    assert same.cost == pytest.approx(plain.cost)
    faded = pl.plan_routes(graph, origin, dest, t, t_free=t_free,
                           tuning=Tuning(queue_fade_s=30.0))
    reachable = np.isfinite(plain.cost)
    assert np.all(faded.cost[reachable] <= plain.cost[reachable] + 1e-9)
