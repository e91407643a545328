"""Algorithm 1's kernel against networkx on random link graphs, with blocked links and events."""

from __future__ import annotations

from typing import Any

import networkx as nx
import numpy as np
import pytest

from smdt.cloud.routing import Tuning
from smdt.cloud.routing import planner as pl
from smdt.cloud.routing.graph import LinkGraph

PENALTY = Tuning().block_penalty_s  # per blocked link in the fallback


def nx_graph(graph: LinkGraph, t: np.ndarray, blocked: np.ndarray, penalty: float = np.inf
             ) -> nx.DiGraph:
    g = nx.DiGraph()
    g.add_nodes_from(range(graph.n_links))
    t_eff = np.where(blocked, t + penalty, t)
    for i, (a, b) in enumerate(zip(graph.conn_from, graph.conn_to, strict=True)):
        w = graph.conn_time[i] + t_eff[b]
        if np.isfinite(w):
            g.add_edge(int(a), int(b), weight=float(w))
    return g


def check_route(graph: LinkGraph, route: np.ndarray, a: int, b: int) -> None:
    assert route[0] == a
    assert route[-1] == b
    assert np.all(graph.conn_index(route[:-1], route[1:]) >= 0)


@pytest.mark.parametrize("seed", range(12))
def test_routes_equal_networkx_dijkstra(seed: int, random_graph: Any) -> None:
    rng = np.random.default_rng(seed)
    n_nodes = int(rng.integers(5, 40))
    graph = random_graph(rng, n_nodes, n_nodes * 3)
    t = rng.uniform(1, 60, graph.n_links)
    blocked = rng.random(graph.n_links) < 0.1
    n = 60
    origin = rng.integers(0, graph.n_links, n)
    # few destinations for some seeds (trees per destination), many for others (per origin)
    pool = rng.integers(0, graph.n_links, n if seed % 2 else 3)
    dest = pool[rng.integers(0, pool.size, n)]
    res = pl.plan_routes(graph, origin, dest, t, blocked=blocked)
    strict = nx_graph(graph, t, blocked)
    soft = nx_graph(graph, t, blocked, PENALTY)
    for i in range(n):
        a, b = int(origin[i]), int(dest[i])
        route = res.route(i)
        try:
            want = nx.dijkstra_path_length(strict, a, b)
            assert res.status[i] == (pl.DEGRADED if blocked[a] or blocked[b] else pl.OK)
            check_route(graph, route, a, b)
            assert graph.path_cost(route, t) == pytest.approx(want)
            assert res.cost[i] == pytest.approx(want)
        except nx.NetworkXNoPath:
            try:
                nx.dijkstra_path_length(soft, a, b)
            except nx.NetworkXNoPath:
                assert res.status[i] == pl.UNREACHABLE
                assert route.size == 0
                assert res.cost[i] == np.inf
                continue
            assert res.status[i] == pl.DEGRADED
            check_route(graph, route, a, b)
            # the fallback crosses as few blocked links as there must be, then is fastest
            best_soft = nx.dijkstra_path_length(soft, a, b)
            n_blocked = int(blocked[route[1:]].sum())
            assert graph.path_cost(route, t) + n_blocked * PENALTY == pytest.approx(
                best_soft)


def test_unreachable_and_event_at_destination() -> None:
    # 0 -> 1 -> 2 and 0 -> 3 -> 2 ; 4 is isolated
    graph = LinkGraph.build(5, 5, ([0, 1, 1, 3, 4], [1, 2, 3, 2, 4]),
                            ([0, 1, 0, 3], [1, 2, 3, 2], [0.0, 0.0, 0.0, 0.0]))
    t = np.array([10.0, 10.0, 10.0, 30.0, 10.0])
    res = pl.plan_routes(graph, [0, 0], [2, 4], t)
    assert res.route(0).tolist() == [0, 1, 2]
    assert res.cost[0] == pytest.approx(20.0)
    assert res.status[1] == pl.UNREACHABLE
    # event on link 1: detour via 3
    blocked = np.zeros(5, bool)
    blocked[1] = True
    res = pl.plan_routes(graph, [0], [2], t, blocked=blocked)
    assert res.route(0).tolist() == [0, 3, 2]
    assert res.status[0] == pl.OK
    # event on the destination link itself: no way around, flagged with the best route
    blocked[:] = False
    blocked[2] = True
    res = pl.plan_routes(graph, [0], [2], t, blocked=blocked)
    assert res.status[0] == pl.DEGRADED
    assert res.route(0).tolist() == [0, 1, 2]
    assert res.cost[0] == pytest.approx(20.0)


def test_loop_route_comes_back_to_the_same_link() -> None:
    # ring 0 -> 1 -> 2 -> 0
    graph = LinkGraph.build(3, 3, ([0, 1, 2], [1, 2, 0]), ([0, 1, 2], [1, 2, 0], [1.0, 1.0, 1.0]))
    res = pl.plan_routes(graph, [0, 0], [0, 1], np.full(3, 5.0), loop=np.array([True, False]))
    assert res.route(0).tolist() == [0, 1, 2, 0]
    assert res.cost[0] == pytest.approx(18.0)
    assert res.route(1).tolist() == [0, 1]


def test_node_event_blocks_every_link_into_the_node() -> None:
    # links: 0: n0->n1, 1: n2->n1, 2: n1->n3 ; an event at n1 blocks 0 and 1, not 2
    graph = LinkGraph.build(3, 4, ([0, 2, 1], [1, 1, 3]), ([0, 1], [2, 2], [0.0, 0.0]))
    assert graph.blocked_links(np.array([1]), np.array([], int)).tolist() == [True, True, False]
    assert graph.blocked_links(np.array([], int), np.array([2])).tolist() == [False, False, True]


@pytest.mark.parametrize("seed", range(6))
def test_landmark_search_is_exact(seed: int, random_graph: Any, plan_both: Any) -> None:
    from smdt.cloud.routing.bounds import Landmarks

    rng = np.random.default_rng(100 + seed)
    graph = random_graph(rng, 60, 200, keep=0.9)
    t_free = rng.uniform(1, 60, graph.n_links)
    lm = Landmarks.build(graph, t_free, tuning=Tuning(n_landmarks=4), seed=seed)
    t = t_free * rng.uniform(1.0, 3.0, t_free.size)  # congestion only slows links down
    both = plan_both(rng, graph, t, lm)
    fast, plain, origin, dest, blocked = both.fast, both.plain, both.origin, both.dest, both.blocked
    for i in np.flatnonzero(fast.status != pl.UNREACHABLE):
        check_route(graph, fast.route(i), int(origin[i]), int(dest[i]))
    # a hint only moves where the first search stops: any hint gives the same routes
    for factor in (0.5, 0.95, 3.0):
        hinted = pl.plan_routes(graph, origin, dest, t, blocked=blocked, landmarks=lm,
                                hint=np.where(np.isfinite(plain.cost), plain.cost * factor, 1.0))
        assert hinted.cost == pytest.approx(plain.cost)
    # journey times below free flow would break the potentials: plain trees are used instead
    low = pl.plan_routes(graph, origin, dest, t_free * 0.5, landmarks=lm)
    assert low.cost == pytest.approx(pl.plan_routes(graph, origin, dest, t_free * 0.5).cost)


def test_pruned_links_estimate_counts_the_first_subgraphs(random_graph: Any) -> None:
    from smdt.cloud.routing.bounds import Landmarks

    rng = np.random.default_rng(7)
    graph = random_graph(rng, 40, 150, keep=0.9)
    t_free = rng.uniform(1, 60, graph.n_links)
    lm = Landmarks.build(graph, t_free)
    assert lm.exact is not None
    origin, dest = rng.integers(0, graph.n_links, 50), rng.integers(0, graph.n_links, 50)
    lb = lm.exact.between(origin, dest)
    ok = np.isfinite(lb)
    a, b = Tuning().slack_exact
    want = lm.exact.via(origin[ok], dest[ok], lb[ok] * (1 + a) + b).sum()
    assert 0 < pl._pruned_links(lm, origin, dest, Tuning()) == want  # all 50 sampled
    # with landmarks the subgraphs are not known beforehand: no estimate
    far = Landmarks.build(graph, t_free, tuning=Tuning(exact_max_links=0))
    assert pl._pruned_links(far, origin, dest, Tuning()) == 0.0
