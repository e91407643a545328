"""Pure parts of the SUMO evaluation: demand, events, sensing, encounters, statistics, config."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from scipy import stats

from smdt.cloud.routing.graph import LinkGraph
from smdt.errors import ConfigError
from smdt.fakes.sumo.world import Vehicles
from smdt.roadnet.net import RoadNet
from smdt.roadnet.sumo import load_roadnet
from smdt.sim.config import DemandSpec, EventSpec, SensingSpec, parse_sim_config
from smdt.sim.demand import make_demand, route_flow
from smdt.sim.events import WorldEvent, make_events
from smdt.sim.metrics import Encounters, mean_ci
from smdt.sim.sensing import Sensors, Truth, busiest_nodes

CITY = Path(__file__).resolve().parents[2] / "deploy" / "sim" / "city.net.xml"


@pytest.fixture(scope="module")
def city() -> tuple[RoadNet, LinkGraph]:
    net = load_roadnet(CITY)
    return net, LinkGraph.from_roadnet(net)


def test_demand_is_seeded_and_cav_users_are_nested(city: tuple[RoadNet, LinkGraph]) -> None:
    net, graph = city
    spec = DemandSpec(vehicles=120, duration_s=600, min_trip_m=300)
    a = make_demand(net, graph, spec, seed=5, cav_users=10)
    b = make_demand(net, graph, spec, seed=5, cav_users=40)
    c = make_demand(net, graph, spec, seed=6, cav_users=10)
    assert [(t.origin, t.dest, t.depart) for t in a] == [(t.origin, t.dest, t.depart) for t in b]
    assert [t.origin for t in a] != [t.origin for t in c]
    assert {t.vid for t in a if t.cav} < {t.vid for t in b if t.cav}
    assert sum(t.cav for t in b) == 40
    departs = [t.depart for t in a]
    assert departs == sorted(departs)
    assert departs[0] >= 0
    assert departs[-1] < 600
    for t in a:
        assert (t.route[0], t.route[-1]) == (t.origin, t.dest)
        assert net.route_length(t.route) >= 300  # raises if a step is not a connection


def test_events_are_nested_in_their_count_and_at_distinct_places(
        city: tuple[RoadNet, LinkGraph]) -> None:
    net, graph = city
    spec = EventSpec(count=10, start_s=(30, 450), duration_s=(120, 300))
    flow = route_flow(net, graph)
    ten = make_events(net, spec, 2, flow)
    four = make_events(net, spec, 2, flow, count=4)
    assert [(e.kind, e.index, e.start, e.end) for e in ten[:4]] == [
        (e.kind, e.index, e.start, e.end) for e in four]
    assert len({(e.where, e.index) for e in ten}) == 10
    for e in ten:
        assert 30 <= e.start <= 450
        assert 120 <= e.end - e.start <= 300
        if e.kind == "accident":
            length = net.link_length[e.index]
            assert length >= 40
            assert 0.3 * length <= e.pos <= 0.7 * length
            assert 0 <= e.lane < net.link_lanes[e.index]
        else:
            xy, vel = e.pedestrians(e.start + 7, net.node_xy, spec.gathering)
            assert xy.shape == (12, 2)
            assert np.hypot(*(xy - net.node_xy[e.index]).T).max() <= spec.gathering.radius_m
            assert np.hypot(*vel.T).max() == pytest.approx(spec.gathering.drift_mps)
            assert e.pedestrians(e.end, net.node_xy, spec.gathering)[0].shape == (0, 2)


def test_rsus_stand_at_the_busiest_share_of_junctions(city: tuple[RoadNet, LinkGraph]) -> None:
    net, graph = city
    flow = route_flow(net, graph)
    nodes = busiest_nodes(net, flow, 0.2)
    assert nodes.size == 18
    assert flow.node[nodes].min() >= np.sort(flow.node)[-18]


def test_sensors_see_in_range_miss_some_and_add_noise() -> None:
    rng = np.random.default_rng(0)
    xy = rng.uniform(-100, 100, (4000, 2))
    truth = Truth(xy, np.zeros_like(xy), np.zeros(4000), np.ones(4000, dtype=np.int64))
    exact = Sensors(SensingSpec(noise_m=0.0, dropout=0.0), seed=1)
    det = exact.detect(truth, np.array([[0.0, 0.0], [50.0, 0.0]]), 30.0, own=np.array([-1, 0]))
    for i, centre in enumerate(([0.0, 0.0], [50.0, 0.0])):
        inside = set(np.flatnonzero(np.hypot(*(xy - centre).T) <= 30.0).tolist()) - {0}
        assert set(det.obj[det.of(i)].tolist()) == inside
    noisy = Sensors(SensingSpec(noise_m=0.5, dropout=0.2), seed=1)
    det = noisy.detect(truth, np.array([[0.0, 0.0]]), 100.0)
    in_range = int((np.hypot(*xy.T) <= 100.0).sum())
    assert det.obj.size == pytest.approx(0.8 * in_range, rel=0.06)
    err = det.xy - xy[det.obj]
    assert err.std() == pytest.approx(0.5, rel=0.1)


def _vehicles(ids: list[str], links: list[int], nodes: list[int]) -> Vehicles:
    n = len(ids)
    road = [f":J_{k}" if nd >= 0 else f"e{ln}"
            for k, (ln, nd) in enumerate(zip(links, nodes, strict=True))]
    z = np.zeros(n)
    return Vehicles(ids, road, z, np.zeros((n, 2)), z, z, np.zeros(n, np.int64),
                    np.array(links, np.int64), np.array(nodes, np.int64))


def test_encounters_count_entering_an_event_link_and_passing_an_event_node(
        city: tuple[RoadNet, LinkGraph]) -> None:
    net, _ = city
    a = int(np.flatnonzero(net.link_lanes == 1)[0])
    b = int(net.successors(a)[0])
    node = int(net.link_to[a])
    acc = WorldEvent("acc", "accident", b, start=10, end=20)
    crowd = WorldEvent("crowd", "pedestrian_gathering", node, start=10, end=20)
    enc = Encounters(net, [acc, crowd])
    enc.update(5, _vehicles(["early", "late", "inside"], [a, a, a], [-1, -1, -1]))
    enc.update(6, _vehicles(["early", "late", "inside"], [b, a, -1], [-1, -1, node]))  # before
    enc.update(12, _vehicles(["early", "late", "inside"], [b, b, -1], [-1, -1, node]))
    assert enc.per_vehicle() == {"late": 2, "inside": 1}  # "early" passed before it began
    enc.update(25, _vehicles(["after"], [b], [-1]))
    assert "after" not in enc.per_vehicle()


def test_mean_ci_is_student_t() -> None:
    x = [3.0, 5.0, 4.0, 9.0, 1.0]
    m, half = mean_ci(x)
    lo, hi = stats.t.interval(0.95, len(x) - 1, loc=np.mean(x), scale=stats.sem(x))
    assert m == pytest.approx(4.4)
    assert half == pytest.approx((hi - lo) / 2)
    assert mean_ci([2.0]) == (2.0, 0.0)
    assert np.isnan(mean_ci([])[0])


def test_config_errors_name_their_path(tmp_path: Path) -> None:
    base = {"network": {"net": str(CITY)}}
    with pytest.raises(ConfigError) as err:
        parse_sim_config({**base, "cav_users": 400, "events": {"start_s": [400, 30]},
                          "sweep": {"modes": ["dt", "magic"]}, "extra": 1})
    paths = {p for p, _ in err.value.problems}
    assert {"events.start_s", "sweep.modes[1]", "extra"} <= paths
    with pytest.raises(ConfigError) as err:
        parse_sim_config({**base, "cav_users": 400})
    assert [p for p, _ in err.value.problems] == ["cav_users"]
    cfg = parse_sim_config(base).with_run(cav_users=10, events=0, seed=9, sensing="full")
    assert (cfg.cav_users, cfg.events.count, cfg.seed, cfg.sensing.mode) == (10, 0, 9, "full")
