"""Spreading a batch (routing.assign): a detour that all-or-nothing herds everyone onto is
slower in total than the spread; with no load the spread is the plain plan."""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest

from smdt.cloud.monitoring.traffic import journey_time
from smdt.cloud.routing import Load, Tuning, assign
from smdt.cloud.routing import planner as pl
from smdt.cloud.routing.graph import LinkGraph

FLOOR = 0.5


def two_routes() -> tuple[LinkGraph, Load]:
    """In (0) -> short (1, 200 m) -> out (4), or in -> long (2, 3: 2 x 150 m) -> out; one
    lane on the two routes (jam at 1/7.5 veh/m), ten on in and out; 10 m/s everywhere."""
    graph = LinkGraph.build(5, 6, ([0, 1, 1, 3, 2], [1, 2, 3, 2, 4]),
                            ([0, 0, 2, 1, 3], [1, 2, 3, 4, 4], [0.0] * 5))
    length = np.array([100.0, 200.0, 150.0, 150.0, 100.0])
    k_max = np.array([10, 1, 1, 1, 10]) / 7.5
    return graph, Load(length, np.full(5, 10.0), np.zeros(5), k_max, FLOOR)


def total_time(graph: LinkGraph, t: np.ndarray, load: Load, res: pl.PlanResult) -> float:
    at_once = np.ones(graph.n_links)  # all users on a link together
    return float(assign.loaded_costs(graph, t, load, (res.ptr, res.links), at_once).sum())


def test_all_or_nothing_herds_onto_the_short_route_and_is_slower_in_total() -> None:
    graph, load = two_routes()
    t = journey_time(load.length, load.v_free, load.density, load.k_max, FLOOR)
    n = 20
    origin, dest = np.zeros(n, np.int64), np.full(n, 4)
    # a horizon of 1 s: every user counts as one vehicle on each link of its route
    herd = pl.plan_routes(graph, origin, dest, t, load=load,
                          tuning=Tuning(assign_slices=1, assign_horizon_s=1.0))
    spread = pl.plan_routes(graph, origin, dest, t, load=load,
                            tuning=Tuning(assign_slices=4, assign_horizon_s=1.0))
    on_short = [int(1 in herd.route(i)) for i in range(n)]
    assert sum(on_short) == n  # everyone on the route that is fastest when empty
    split = sum(int(1 in spread.route(i)) for i in range(n))
    assert 0 < split < n  # some take the long way
    # all-or-nothing: 20 on 200 m of one lane (speed 10 x (1 - 0.1 / 0.133)), then out
    out = 100 / (10 * (1 - (n / 100) / (10 / 7.5)))
    assert total_time(graph, t, load, herd) == pytest.approx(n * (200 / 2.5 + out))
    assert total_time(graph, t, load, spread) < 0.7 * total_time(graph, t, load, herd)
    # each slice's users were told the time they will meet given the slices before them
    assert spread.cost[-1] > spread.cost[0]


def test_one_slice_or_no_load_is_the_plain_plan(random_graph: Any) -> None:
    rng = np.random.default_rng(3)
    graph = random_graph(rng, 30, 90)
    length = rng.uniform(50, 300, graph.n_links)
    load = Load(length, np.full(graph.n_links, 12.0), rng.uniform(0, 0.05, graph.n_links),
                np.full(graph.n_links, 2 / 7.5), FLOOR)
    t = journey_time(length, load.v_free, load.density, load.k_max, FLOOR)
    blocked = rng.random(graph.n_links) < 0.05
    origin, dest = rng.integers(0, graph.n_links, 60), rng.integers(0, graph.n_links, 60)
    plain = pl.plan_routes(graph, origin, dest, t, blocked=blocked)
    for tuning in (Tuning(assign_slices=1), Tuning(assign_slices=5, assign_horizon_s=np.inf)):
        res = pl.plan_routes(graph, origin, dest, t, blocked=blocked, load=load, tuning=tuning)
        assert res.status.tolist() == plain.status.tolist()
        assert res.cost == pytest.approx(plain.cost)


def test_each_slice_is_fastest_on_the_times_it_was_planned_on(random_graph: Any) -> None:
    rng = np.random.default_rng(5)
    graph = random_graph(rng, 25, 80)
    length = rng.uniform(50, 300, graph.n_links)
    load = Load(length, np.full(graph.n_links, 12.0), np.zeros(graph.n_links),
                np.full(graph.n_links, 1 / 7.5), FLOOR)
    t = length / 12.0
    origin, dest = rng.integers(0, graph.n_links, 40), rng.integers(0, graph.n_links, 40)
    tuning = Tuning(assign_slices=4, assign_horizon_s=30.0)
    res = pl.plan_routes(graph, origin, dest, t, load=load, tuning=tuning)
    assert (res.status != pl.UNREACHABLE).sum() > 20  # enough trips to mean something
    extra = np.zeros(graph.n_links)
    for users in assign.slices(origin.size, 4):
        times = t + load.delay(extra)
        alone = pl.plan_routes(graph, origin[users], dest[users], times)
        assert res.cost[users] == pytest.approx(alone.cost)
        for k, i in enumerate(users.tolist()):
            if res.status[i] == pl.UNREACHABLE:
                assert not res.route(i).size
                continue
            assert graph.path_cost(res.route(i), times) == pytest.approx(alone.cost[k])
        extra += assign.vehicles_on(alone.ptr, alone.links, assign.presence(t, 30.0))


def test_delay_is_greenshields_and_vehicles_skip_the_first_link() -> None:
    _, load = two_routes()
    # 10 more vehicles on 200 m of one lane: density 0.05 of 0.1333, speed 10 x 0.625
    assert load.delay(np.array([0, 10, 0, 0, 0.0]))[1] == pytest.approx(200 / 6.25 - 20)
    assert load.delay(np.zeros(5)) == pytest.approx(np.zeros(5))
    present = assign.presence(np.array([10.0, 20, 40, 15, 5]), 20.0)
    assert present.tolist() == [0.5, 1.0, 1.0, 0.75, 0.25]
    on = assign.vehicles_on(np.array([0, 3, 6]), np.array([0, 1, 4, 0, 2, 3]), present)
    assert on.tolist() == [0.0, 1.0, 1.0, 0.75, 0.25]
    assert [s.tolist() for s in assign.slices(5, 3)] == [[0, 1], [2, 3], [4]]
    assert [s.tolist() for s in assign.slices(2, 4)] == [[0], [1]]
