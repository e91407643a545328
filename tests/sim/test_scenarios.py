"""Scenario tests of the SUMO evaluation: SUMO runs for real (each run in its own spawned
process), the cloud engine in the loop sees the world only through simulated sensors."""

from __future__ import annotations

import csv
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from smdt.cloud.routing.graph import LinkGraph
from smdt.roadnet.net import RoadNet
from smdt.roadnet.sumo import load_roadnet
from smdt.sim.config import SimConfig, parse_sim_config
from smdt.sim.demand import Trip, static_routes
from smdt.sim.events import WorldEvent, gathering
from smdt.sim.nets import grid_net
from smdt.sim.run import RunSpec, run_isolated


@pytest.fixture(scope="module")
def grid(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, RoadNet]:
    path = grid_net(tmp_path_factory.mktemp("grid") / "grid.net.xml")
    return path, load_roadnet(path)


def config(net: Path, **sensing: Any) -> SimConfig:
    return parse_sim_config({
        "network": {"net": str(net)},
        "demand": {"vehicles": 12, "duration_s": 120, "min_trip_m": 0, "end_s": 900},
        "cav_users": 6,
        "sensing": {"noise_m": 0.2, "dropout": 0.0, **sensing},
        "cloud": {"event_hold_s": 300, "thresholds": {"accident_persist_s": 5}},
    })


def trips(net: RoadNet, origin: str, dest: str, departs: list[tuple[float, bool]]
          ) -> tuple[Trip, ...]:
    o, d = net.link(origin), net.link(dest)
    (route,) = static_routes(net, LinkGraph.from_roadnet(net), [o], [d])
    assert route is not None
    return tuple(Trip(f"veh{i:02d}", t, o, d, cav, route) for i, (t, cav) in enumerate(departs))


def per_vehicle(out: Path) -> dict[str, dict[str, str]]:
    with (out / "vehicles.csv").open() as f:
        return {row["vid"]: row for row in csv.DictReader(f)}


def test_cav_users_avoid_an_accident_unconnected_vehicles_drive_into_it(
        grid: tuple[Path, RoadNet], tmp_path: Path) -> None:
    path, net = grid
    # A2B2 -> ... -> D2E2 runs straight along row 2; the accident blocks C2D2 (one lane)
    accident = WorldEvent("acc", "accident", net.link("C2D2"), start=5.0, end=400.0, pos=50.0)
    departs = [(30.0 + 10 * i, i % 2 == 0) for i in range(8)]
    spec = RunSpec(config(path, rsu_nodes=["D2"], rsu_range_m=60.0), "dt",
                   trips=trips(net, "A2B2", "D2E2", departs), events=(accident,))
    body = run_isolated(spec, tmp_path / "run")
    rows = per_vehicle(tmp_path / "run")
    (found,) = body["detection"]["per_event"]
    assert found["detected"]
    assert found["delay_s"] < 25
    assert found["evidence"] == ["rsu-D2"]
    cav = [r for r in rows.values() if r["group"] == "cav"]
    unconnected = [r for r in rows.values() if r["group"] == "unconnected"]
    static_m = net.route_length(spec.trips[0].route)
    assert all(r["encounters"] == "0" for r in cav)
    assert all(float(r["route_length_m"]) > static_m + 50 for r in cav)  # they detoured
    assert all(r["encounters"] == "1" for r in unconnected)
    assert body["groups"]["cav"]["mean_travel_time_s"] < body["groups"]["unconnected"][
        "mean_travel_time_s"]
    assert body["navigation"]["requests"] >= len(cav)


def test_a_gathering_seen_only_by_a_cav_is_avoided_by_later_cav_users(
        grid: tuple[Path, RoadNet], tmp_path: Path) -> None:
    path, net = grid
    cfg = config(path, rsu_nodes=["A0"], cav_range_m=50.0)  # the one RSU is far away
    crowd = gathering("crowd", net.node("C2"), 0.0, 600.0, spec=cfg.events.gathering,
                      rng=np.random.default_rng(7))
    # the first CAV scouts: its route, planned before anyone saw the crowd, crosses C2
    departs = [(1.0, True)] + [(20.0 + 10 * i, i % 2 == 1) for i in range(7)]
    spec = RunSpec(cfg, "dt", trips=trips(net, "A2B2", "D2E2", departs), events=(crowd,))
    body = run_isolated(spec, tmp_path / "run")
    rows = per_vehicle(tmp_path / "run")
    (found,) = body["detection"]["per_event"]
    assert found["detected"]
    assert found["evidence"] == ["veh00"]  # the scout's own sensors
    assert rows["veh00"]["encounters"] == "1"
    later = [r for v, r in rows.items() if r["group"] == "cav" and v != "veh00"]
    assert later
    assert all(r["encounters"] == "0" for r in later)
    assert all(r["encounters"] == "1" for r in rows.values() if r["group"] == "unconnected")


def test_an_accident_only_unconnected_vehicles_drive_into_is_seen_from_rsu_flows(
        grid: tuple[Path, RoadNet], tmp_path: Path) -> None:
    path, net = grid
    # RSUs at both ends of C2D2 (85.6 m) see 30 m of it each: the accident stands unseen in
    # the middle, and no CAV user drives: only the flow through the two zones tells, until
    # the queue behind the accident grows back into the first RSU's view
    accident = WorldEvent("acc", "accident", net.link("C2D2"), start=5.0, end=400.0, pos=43.0)
    departs = [(30.0 + 10 * i, False) for i in range(4)]
    found = {}
    for rules in (True, False):
        cfg = config(path, rsu_nodes=["C2", "D2"], rsu_range_m=30.0)
        cfg = parse_sim_config({**cfg.model_dump(mode="json"),
                                "cloud": {**cfg.cloud.model_dump(mode="json"),
                                          "field_rules": rules}})
        spec = RunSpec(cfg, "dt", trips=trips(net, "A2B2", "D2E2", departs), events=(accident,))
        body = run_isolated(spec, tmp_path / str(rules))
        (found[rules],) = body["detection"]["per_event"]
        assert body["detection"]["unexplained_events"] == 0
    assert found[True]["detected"]
    assert found[True]["rule"] == "flow_conservation"
    assert found[True]["evidence"] == ["rsu-C2", "rsu-D2"]
    # the paper's criteria alone see it only once the queue stands in an RSU's view, later
    assert not found[False]["detected"] or found[False]["delay_s"] > found[True]["delay_s"]
