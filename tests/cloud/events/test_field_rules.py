"""The rules' memory on a real SUMO grid (netgenerate): RSU zones of a link, and the flow
through them from step-by-step vehicles as the DT has them (stale copies included)."""

from __future__ import annotations

import numpy as np
import pytest

from smdt.cloud.events.field_rules import FieldRules, Vehicles, rsu_zones
from smdt.cloud.events.rules import FLOW, RuleTuning
from smdt.cloud.twin_config import RsuSite
from smdt.roadnet.net import RoadNet
from smdt.roadnet.sumo import load_roadnet
from smdt.sim.nets import grid_net


@pytest.fixture(scope="module")
def grid(tmp_path_factory: pytest.TempPathFactory) -> RoadNet:
    return load_roadnet(grid_net(tmp_path_factory.mktemp("grid") / "grid.net.xml"))


def rsus(net: RoadNet, *nodes: str, range_m: float = 30.0) -> tuple[RsuSite, ...]:
    return tuple(RsuSite(f"rsu-{n}", *map(float, net.node_xy[net.node(n)]), range_m)
                 for n in nodes)


def test_zones_of_a_link_between_two_rsus(grid: RoadNet) -> None:
    z = rsu_zones(grid, rsus(grid, "C2", "D2"))
    li = grid.link("C2D2")
    assert 0 < z.start_m[li] < z.end_m[li] < grid.link_length[li]
    assert z.start_rsus[li] == ("rsu-C2",)
    assert z.end_rsus[li] == ("rsu-D2",)
    assert z.gap(grid.link_length.astype(float))[li]
    other = grid.link("A0B0")  # nowhere near either RSU
    assert (z.start_m[other], z.end_m[other]) == (0.0, grid.link_length[other])


def cars(rows: list[tuple[int, int, float, float, bool]]) -> Vehicles:
    """rows: (object id, link, offset, speed, fresh)."""
    n = len(rows)
    return Vehicles(np.array([r[0] for r in rows], np.int64),
                    np.array([r[1] for r in rows], np.int64),
                    np.array([r[2] for r in rows]), np.zeros(n, np.int64),
                    np.array([r[3] for r in rows]), np.zeros(n, bool),
                    np.array([r[4] for r in rows], bool), [""] * n)


def run(rules: FieldRules, li: int, steps: dict[float, list[tuple[int, int, float, float, bool]]],
        until: float) -> dict[float, list[str]]:
    found = {}
    for k in range(int(until) + 1):
        t = float(k)
        out = rules.step(t, cars(steps.get(t, [])), lambda _: ("rsu-C2",),
                         lambda _: None)
        found[t] = [f.rule for f in out if f.index == li]
    return found


def test_a_car_that_goes_in_and_never_comes_out_is_overdue(grid: RoadNet) -> None:
    li = grid.link("C2D2")
    rules = FieldRules(grid, np.asarray(grid.link_v_free), rsus(grid, "C2", "D2"), RuleTuning())
    start = float(rules.zones.start_m[li])
    # one car at 10 m/s through the start zone, and (as the DT keeps them for object_ttl_s)
    # its stale copies left behind, which must not count as cars
    steps = {float(t): [(t + 1, li, start - 30 + 10 * t, 10.0, True),
                        (t, li, start - 40 + 10 * t, 10.0, False)] for t in range(3)}
    found = run(rules, li, steps, 60)
    allow = float(rules.allow_s[li])
    fired = [t for t, r in found.items() if FLOW in r]
    assert fired
    assert fired[0] <= 2 + allow + 3  # last seen at 2 s, lost after coasting
    assert fired[0] > allow


def test_a_car_that_comes_out_in_time_is_no_finding_and_stale_copies_no_cars(
        grid: RoadNet) -> None:
    li = grid.link("C2D2")
    rules = FieldRules(grid, np.asarray(grid.link_v_free), rsus(grid, "C2", "D2"), RuleTuning())
    start, end = float(rules.zones.start_m[li]), float(rules.zones.end_m[li])
    steps = {float(t): [(1, li, start - 30 + 10 * t, 10.0, True),
                        (10 + t, li, start - 40 + 10 * t, 10.0, False)] for t in range(3)}
    steps[8.0] = [(2, li, end + 1.0, 10.0, True)]  # found past the gap: it came through
    found = run(rules, li, steps, 60)
    assert not any(FLOW in r for r in found.values())
