"""The CAV side of the DT navigation in SUMO: the S_thre rule for applying re-plans (with a real
engine, and a recording stand-in for the SUMO world)."""

from __future__ import annotations

import numpy as np
import pytest

from smdt.cloud.routing.graph import LinkGraph
from smdt.cloud.twin import DigitalTwin
from smdt.cloud.twin_config import EngineConfig
from smdt.config import s_thre
from smdt.fakes.sumo.world import Vehicles
from smdt.roadnet.net import RoadNet
from smdt.roadnet.sumo import load_roadnet
from smdt.sim.demand import Trip, static_routes
from smdt.sim.fleet import Fleet
from smdt.sim.nets import grid_net


class RecordingWorld:
    """Takes every route the fleet sets, as SUMO would."""

    def __init__(self) -> None:
        self.routes: list[tuple[str, list[int]]] = []

    def set_route(self, vid: str, links: list[int]) -> bool:
        self.routes.append((vid, list(links)))
        return True


@pytest.fixture(scope="module")
def net(tmp_path_factory: pytest.TempPathFactory) -> RoadNet:
    return load_roadnet(grid_net(tmp_path_factory.mktemp("grid") / "grid.net.xml"))


def _on(net: RoadNet, vid: str, link: int, left_m: float, route_index: int) -> Vehicles:
    pos = float(net.link_length[link]) - left_m
    xy = net.link_shape(link)[-1:].astype(float)
    one = np.array
    return Vehicles([vid], [str(net.link_ids[link])], one([pos]), xy, one([13.0]), one([0.0]),
                    one([route_index]), one([link]), one([-1]))


def _replan_near_junction(net: RoadNet, left_m: float) -> tuple[Fleet, RecordingWorld, list[int]]:
    """A CAV on B2C2 (straight on to D2E2) when an accident opens on C2D2; the engine believes
    it is 60 m before C2, SUMO has it `left_m` before C2."""
    dt = DigitalTwin(net, EngineConfig())
    world = RecordingWorld()
    fleet = Fleet(dt, world, a_comfy=3.048)  # type: ignore[arg-type]
    o, d = net.link("A2B2"), net.link("D2E2")
    (route,) = static_routes(net, LinkGraph.from_roadnet(net), [o], [d])
    assert route is not None
    assert fleet.enter(Trip("cav", 0.0, o, d, True, route), 0.0) == list(route)
    here = net.link("B2C2")
    dt.update_user("cav", 10.0, x=0.0, y=0.0, link=here,
                   offset=float(net.link_length[here]) - 60.0)
    dt.open_event("accident", "link", "C2D2", 10.0)
    res = dt.step(10.0)
    assert [r.user_id for r in res.replanned] == ["cav"]
    fleet.apply(res.replanned, 10.0, _on(net, "cav", here, left_m, 1), {"cav": 0})
    return fleet, world, list(route)


def test_a_replan_takes_effect_before_s_thre(net: RoadNet) -> None:
    fleet, world, old = _replan_near_junction(net, left_m=60.0)
    ((vid, links),) = world.routes
    assert vid == "cav"
    assert links[0] == net.link("B2C2")
    assert links[1] != net.link("C2D2")  # turns off before the accident
    assert net.link("C2D2") not in links
    assert fleet.routes["cav"] == [old[0], *links]  # SUMO keeps the driven link
    assert fleet.counts["late"] == 0


def test_a_replan_inside_s_thre_keeps_the_next_link_and_asks_again(net: RoadNet) -> None:
    lock = s_thre(13.89)
    fleet, world, old = _replan_near_junction(net, left_m=lock / 2)
    assert fleet.counts["late"] == 1
    assert fleet.counts["requests"] == 2  # entering, and again from the committed link
    # from C2D2 the best way on is the way it had: SUMO's route stays as it was
    assert world.routes == []
    assert fleet.routes["cav"] == old
