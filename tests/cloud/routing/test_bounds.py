"""The goal-directed planner's parts against plain Dijkstra: lower bounds, exact balls, tight
walks on grids (many tied routes, no U-turns), pruned searches in both bound modes."""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest
from scipy.sparse.csgraph import dijkstra

from smdt.cloud.routing import Tuning, descent, pruned
from smdt.cloud.routing import csr as rc
from smdt.cloud.routing import planner as pl
from smdt.cloud.routing.bounds import Landmarks
from smdt.cloud.routing.graph import LinkGraph

PENALTY = Tuning().block_penalty_s  # per blocked link in the fallback


def grid_graph(k: int) -> LinkGraph:
    """k x k nodes, a link each way between neighbours, every turn but the U-turn."""
    node = np.arange(k * k).reshape(k, k)
    pairs = [(node[i, j], node[i + di, j + dj]) for i in range(k) for j in range(k)
             for di, dj in ((0, 1), (1, 0), (0, -1), (-1, 0))
             if 0 <= i + di < k and 0 <= j + dj < k]
    frm, to = np.array(pairs).T
    a, b = np.nonzero((to[:, None] == frm[None, :]) & (frm[:, None] != to[None, :]))
    return LinkGraph.build(frm.size, k * k, (frm, to), (a, b, np.zeros(a.size)))


def fastest(graph: LinkGraph, weights: np.ndarray, origin: np.ndarray, dest: np.ndarray
            ) -> np.ndarray:
    dist = dijkstra(graph.forward(weights), indices=origin)
    return dist[np.arange(origin.size), dest]


def test_bounds_are_lower_bounds_in_both_modes(random_graph: Any) -> None:
    rng = np.random.default_rng(3)
    graph = random_graph(rng, 50, 160, keep=0.9)
    t_free = rng.uniform(1, 60, graph.n_links)
    full = dijkstra(graph.forward(graph.weights(t_free)))
    a, b = rng.integers(0, graph.n_links, 400), rng.integers(0, graph.n_links, 400)
    for exact_max in (0, 10_000):
        lm = Landmarks.build(graph, t_free,
                             tuning=Tuning(n_landmarks=4, exact_max_links=exact_max))
        inside = lm.in_scc[a] & lm.in_scc[b]
        bound = lm.lower_bound(a[inside], b[inside])
        truth = full[a[inside], b[inside]]
        assert np.all(bound <= truth + 1e-9)
        assert np.array_equal(np.isfinite(bound), np.isfinite(truth))
    exact = Landmarks.build(graph, t_free).exact
    assert exact is not None
    fin = np.isfinite(full)
    assert np.all(full[fin] - exact.between(*np.nonzero(fin)) <= 2 * exact.step)


def test_balls_are_exact_even_where_they_touch() -> None:
    graph = grid_graph(8)
    w = graph.weights(np.full(graph.n_links, 7.0))
    sources = np.array([0, 1, 2, 40, 41, 100])  # neighbours: their balls overlap
    balls = descent.Balls(graph.forward(w), graph.fwd_ptr, graph.conn_to, w, sources)
    dist = dijkstra(graph.forward(w), indices=sources, limit=Tuning().ball_s)
    for i, s in enumerate(sources.tolist()):
        b = int(np.searchsorted(balls.sources, s))
        members = balls.link[balls.ptr[b] : balls.ptr[b + 1]]
        assert sorted(members.tolist()) == np.flatnonzero(np.isfinite(dist[i])).tolist()
        assert np.allclose(balls.dist[balls.ptr[b] : balls.ptr[b + 1]], dist[i, members])
        p, links = balls.path(np.full(members.size, b), members)
        for j, m in enumerate(members.tolist()):
            route = links[p[j] : p[j + 1]][::-1]  # source ... member
            assert route[0] == s
            assert route[-1] == m
            assert graph.path_cost(route, np.full(graph.n_links, 7.0)) == pytest.approx(
                dist[i, m])


@pytest.mark.parametrize("seed", range(4))
def test_tight_walks_on_a_grid_prove_fastest_routes(seed: int) -> None:
    rng = np.random.default_rng(seed)
    graph = grid_graph(14)
    t = np.full(graph.n_links, 7.2)  # all tied: the case the walks are for
    lm = Landmarks.build(graph, t, tuning=Tuning(exact_max_links=0))
    blocked = rng.random(graph.n_links) < 0.01
    w = graph.weights(np.where(blocked, t + PENALTY, t))
    origin, dest = rng.integers(0, graph.n_links, 60), rng.integers(0, graph.n_links, 60)
    ok, ptr, links = descent.prove(lm, graph, w, origin, dest)
    assert ok.mean() > 0.7  # most walks get through
    want = fastest(graph, w, origin, dest)
    cost = rc.route_weights(graph, w, ptr, links)
    for i in np.flatnonzero(ok):
        route = links[ptr[i] : ptr[i + 1]]
        assert route[0] == origin[i]
        assert route[-1] == dest[i]
        assert cost[i] == pytest.approx(want[i])


@pytest.mark.parametrize(("seed", "exact_max"), [(s, m) for s in range(4) for m in (0, 10_000)])
def test_pruned_search_equals_dijkstra(seed: int, exact_max: int, random_graph: Any,
                                      plan_both: Any) -> None:
    rng = np.random.default_rng(50 + seed)
    graph = grid_graph(10) if seed % 2 else random_graph(rng, 60, 200, keep=0.9)
    t_free = rng.uniform(5, 20, graph.n_links)
    lm = Landmarks.build(graph, t_free,
                             tuning=Tuning(n_landmarks=4, exact_max_links=exact_max))
    t = t_free * rng.uniform(1.0, 2.0, graph.n_links)
    both = plan_both(rng, graph, t, lm)
    origin, dest, blocked, plain = both.origin, both.dest, both.blocked, both.plain
    for hint in (plain.cost * 0.9, plain.cost * 1.5, np.full(80, np.nan)):
        again = pl.plan_routes(graph, origin, dest, t, blocked=blocked, landmarks=lm, hint=hint)
        assert again.cost == pytest.approx(plain.cost)
    # a tiny first bound forces the later rounds (grown bound, found route as bound, trees)
    w = graph.weights(np.where(blocked, t + PENALTY, t))
    inside = np.flatnonzero(lm.in_scc[origin] & lm.in_scc[dest])
    floor = np.where(blocked[dest[inside]] & (origin[inside] != dest[inside]),
                     PENALTY, 0.0)
    c, _, _, done = pruned.search(lm, graph, w, origin[inside], dest[inside],
                                  blocked=blocked, floor=floor, hint=np.zeros(inside.size))
    penalised = fastest(graph, w, origin[inside], dest[inside])
    assert c[done] == pytest.approx(penalised[done])


def test_route_csr_helpers() -> None:
    ptr, links = np.array([0, 2, 2, 5]), np.array([1, 2, 3, 4, 5])
    assert rc.reverse(ptr, links).tolist() == [2, 1, 5, 4, 3]
    p, x = rc.concat([(ptr, links), (np.array([0, 1, 2, 2]), np.array([9, 8]))])
    assert p.tolist() == [0, 3, 4, 7]
    assert x.tolist() == [1, 2, 9, 8, 3, 4, 5]
    p, x = rc.merge(4, [(np.array([3, 0]), np.array([0, 1, 3]), np.array([7, 6, 6]))])
    assert p.tolist() == [0, 2, 2, 2, 3]
    assert x.tolist() == [6, 6, 7]
    pred = np.array([0, 0, 1, 2, 3, 4, 5, 6, 7, 8])
    for many in (1, 100):  # the Python walk and the numpy one
        start = np.tile([9, 3, 0], many)
        p, x = rc.walk(pred, start, np.zeros(start.size, np.int64))
        assert x[p[0] : p[1]].tolist() == list(range(9, -1, -1))
        assert x[p[2] : p[3]].tolist() == [0]
