"""The DT engine in-process on the field network: events from objects, Algorithm 1, S_thre."""

from __future__ import annotations

import hashlib

import numpy as np
import pytest

from smdt.cloud.service import CloudService
from smdt.cloud.twin import DigitalTwin, PlaceError
from smdt.config import Deployment
from smdt.messages import CavState, Label, Object, ObjectList, Place, RouteRequest
from smdt.waypoints import HEADER, WaypointError, parse_waypoints, steering_flag

DEST = Place(edge="C2E", pos=30)
ROUTE_1 = ["O2A", "A2B", "B2C", "C2E"]
ROUTE_2 = ["O2A", "A2D", "D2C", "C2E"]


@pytest.fixture
def dt(field_deployment: Deployment) -> DigitalTwin:
    return DigitalTwin.from_deployment(field_deployment)


def names(dt: DigitalTwin, links: np.ndarray) -> list[str]:
    return [str(dt.net.link_ids[i]) for i in links]


def test_pedestrian_gathering_at_b_reroutes_and_clears(dt: DigitalTwin) -> None:
    r = dt.request_route("cav-1", 0.0, x=-1.6, y=-15, yaw=np.pi / 2, destination=DEST)
    assert names(dt, r.links) == ROUTE_1
    crowd = [Object(track_id=i, label=Label.PEDESTRIAN, x=-2.0 + i, y=70.0 + i) for i in range(4)]
    opened_at = replanned = None
    for k in range(40):  # field: event_open_s 1 s
        now = 1.0 + 0.1 * k
        dt.ingest_objects(ObjectList(src="cav-2", seq=k, stamp=now, objects=crowd), now, "cav")
        res = dt.step(now)
        if res.opened:
            opened_at = now
            assert res.opened[0].kind == "pedestrian_gathering"
            assert res.opened[0].element == "B"
            assert res.opened[0].evidence == ["cav-2"]
        if res.replanned:
            replanned = res.replanned[0]
            break
    assert opened_at == pytest.approx(2.0)  # the condition held for event_open_s
    assert replanned is not None
    assert names(dt, replanned.links) == ROUTE_2
    assert replanned.version == 2
    # the crowd leaves; the event clears after event_clear_s (10 s)
    cleared = None
    for k in range(120):
        now = 5.0 + 0.1 * k
        res = dt.step(now)
        if res.cleared:
            cleared = now
            break
    assert cleared is not None
    assert cleared - 5.0 == pytest.approx(10.0, abs=0.11)


def test_s_thre_keeps_the_next_link_of_a_user_close_to_the_junction(dt: DigitalTwin) -> None:
    o2a = dt.net.link("O2A")
    length = float(dt.net.link_length[o2a])
    far = dt.request_route("far", 0.0, x=0, y=0, destination=DEST, link=o2a, offset=5.0)
    near = dt.request_route("near", 0.0, x=0, y=0, destination=DEST, link=o2a,
                            offset=length - 2.0)  # 2 m left < S_thre 5.06 m at 20 km/h
    assert names(dt, far.links) == names(dt, near.links) == ROUTE_1
    dt.open_event("accident", "link", "A2B", 1.0, ["operator"])
    res = dt.step(1.0)
    assert res.replanned_users == ["far"]
    assert names(dt, res.replanned[0].links) == ROUTE_2
    assert res.replanned[0].avoided == [dt.events.active()[0].event_id]
    assert dt.nav.store.users["near"].current.version == 1  # committed to A2B


def test_new_trip_from_a_cav_state_and_bad_places(dt: DigitalTwin) -> None:
    state = CavState(src="cav-2", seq=0, stamp=0.0, x=-1.6, y=-20, yaw=np.pi / 2, speed=3.0,
                     destination=DEST)
    assert dt.ingest_state(state, 0.0)
    assert not dt.ingest_state(state, 0.1)  # duplicate seq is dropped
    res = dt.step(0.1)
    assert res.replanned_users == ["cav-2"]
    assert names(dt, res.replanned[0].links) == ROUTE_1
    assert len(dt.fusion.objects) == 1
    assert dt.fusion.objects.own.tolist() == [dt.source_index("cav-2")]
    with pytest.raises(PlaceError, match=r"destination\.edge"):
        dt.request_route("cav-1", 0.0, x=-1.6, y=-15, destination=Place(edge="X"))
    with pytest.raises(PlaceError, match="x"):
        dt.request_route("cav-1", 0.0, x=500, y=500, destination=DEST)


def test_waypoint_file_follows_the_lanes(dt: DigitalTwin) -> None:
    r = dt.request_route("cav-1", 0.0, x=-1.6, y=-15, yaw=np.pi / 2, destination=DEST)
    csv = r.csv()
    assert csv.startswith(HEADER.encode() + b"\n")
    assert b"\n\n" not in csv
    assert hashlib.sha256(csv).hexdigest() == r.sha256()
    wp = parse_waypoints(csv)
    rows = wp.rows
    steps = np.hypot(*np.diff(rows[:, :2], axis=0).T)
    assert steps.max() <= 1.0 + 1e-3  # cloud.waypoint_spacing_m
    assert np.ptp(rows[:, :2], axis=0).min() > 50  # goes round the square's corner
    assert rows[0, 3] == pytest.approx(np.pi / 2, abs=0.01)  # northwards on O2A
    assert rows[:, 4].max() == pytest.approx(20.0)  # km/h, speed limit = v_max
    # turn intent in steering_flag: straight at A, left (STR_LEFT 1) at B, right (STR_RIGHT 2)
    # at C, 0 between junctions; no lane change on the route, so change_flag is 0 throughout
    flags = wp.columns["steering_flag"].astype(int)
    changes = [int(f) for i, f in enumerate(flags) if i == 0 or f != flags[i - 1]]
    assert changes == [0, 3, 0, 1, 0, 2, 0]
    assert not rows[:, 5].any()
    assert rows[-1, 1] > 100  # ends on C2E
    assert steering_flag("t", lefthand=True) == 2  # a turnaround turns towards the kerb-free side
    assert steering_flag("T", lefthand=False) == 1
    with pytest.raises(WaypointError, match="header"):
        parse_waypoints(b"1,2,3\n")
    with pytest.raises(WaypointError, match="row 3"):
        parse_waypoints(b"x,y,z,yaw,velocity,change_flag\n1,2,3,4,5,0\n1,2\n")


def test_observed_links_follow_rsu_ranges_and_reporting_cavs(dt: DigitalTwin) -> None:
    now = 1.0
    dt.step(now)
    assert not dt.traffic.observed.any()  # nobody reports: nothing is observed
    dt.ingest_objects(ObjectList(src="rsu-1", seq=0, stamp=now), now)
    dt.step(now)
    seen = {str(dt.net.link_ids[i]) for i in np.flatnonzero(dt.traffic.observed)}
    assert {"O2A", "A2O"} <= seen  # rsu-1 stands at A with a 40 m range
    assert "B2C" not in seen
    # a CAV near C reporting its objects observes the links around it
    dt.ingest_state(CavState(src="cav-2", seq=0, stamp=now, x=-76.0, y=80.0), now)
    dt.ingest_objects(ObjectList(src="cav-2", seq=0, stamp=now), now, "cav")
    dt.step(now)
    seen = {str(dt.net.link_ids[i]) for i in np.flatnonzero(dt.traffic.observed)}
    assert {"C2E", "E2C"} <= seen
    # RSU silent for longer than observed_ttl_s: its links fall back to the decayed estimate
    dt.step(now + 6.0)
    assert not dt.traffic.observed[dt.net.link("O2A")]


def test_simulation_feeding_in_batches(dt: DigitalTwin) -> None:
    net = dt.net
    o2a, c2e = net.link("O2A"), net.link("C2E")
    routes = dt.request_routes(["s1", "s2"], 0.0, links=np.array([o2a, o2a]),
                               offsets=np.array([1.0, 5.0]), dest_links=np.array([c2e, c2e]),
                               dest_offsets=np.array([30.0, 30.0]), v_max_mps=5.0)
    assert [names(dt, r.links) for r in routes] == [ROUTE_1, ROUTE_1]
    # stopped cars on A2B seen by a simulated RSU, as arrays, then SUMO-known positions
    for k in range(40):
        now = 0.1 * (k + 1)
        dt.add_reports("sim-rsu", now, np.array([[-1.6, 30.0], [-1.6, 40.0]]))
        dt.update_user("s1", now, x=0, y=0, link=o2a, offset=2.0, speed=5.0)
        res = dt.step(now)
        if res.replanned:
            break
    assert sorted(res.replanned_users) == ["s1", "s2"]
    assert res.opened[0].element == "A2B"
    assert all(names(dt, r.links) == ROUTE_2 for r in res.replanned)
    assert res.planning_ms >= 0
    assert res.monitoring_ms > 0


def test_refused_reroute_keeps_the_driven_route(dt: DigitalTwin,
                                                field_deployment: Deployment) -> None:
    """REROUTE_FAILED: the CAV tells the cloud; the cloud records the route the CAV drives."""
    service = CloudService(field_deployment, engine=dt, clock=lambda: 3.0)
    first = dt.request_route("cav-1", 0.0, x=-1.6, y=-15, yaw=np.pi / 2, destination=DEST)
    dt.ingest_state(CavState(src="cav-1", seq=1, stamp=0.5, x=-1.6, y=-30, yaw=np.pi / 2,
                             speed=5.0, route_id=first.route_id, route_version=first.version),
                    0.5)
    pushed = dt.open_event("accident", "link", "A2B", 1.0, evidence=["rsu-1"])
    assert pushed is not None
    res = dt.step(1.0)
    assert [names(dt, r.links) for r in res.replanned] == [ROUTE_2]
    req = RouteRequest(src="cav-1", seq=2, stamp=3.0, x=-1.6, y=-20, yaw=np.pi / 2, speed=5.0,
                       destination=DEST, current_route_id=first.route_id,
                       reason="reroute_failed")
    reply = service.request_route("cav-1", req)
    assert reply.links == ROUTE_1  # what the vehicle drives, flagged: it crosses the accident
    assert reply.status == "degraded"
    assert reply.version == 3
    assert dt.nav.store.users["cav-1"].current.version == 3
    # no new event: Algorithm 1 does not push the refused route again
    assert dt.step(3.1).replanned == []


def test_replan_slices_and_queue_fade_reach_the_planner(field_deployment: Deployment) -> None:
    cloud = field_deployment.cloud.model_copy(update={"replan_slices": 3, "queue_fade_s": 45.0})
    dt = DigitalTwin.from_deployment(field_deployment.model_copy(update={"cloud": cloud}))
    assert (dt.nav.tuning.assign_slices, dt.nav.tuning.queue_fade_s) == (3, 45.0)
    plain = DigitalTwin.from_deployment(field_deployment)
    assert (plain.nav.tuning.assign_slices, plain.nav.tuning.queue_fade_s) == (1, np.inf)
    # the gathering case still re-plans with both on
    test_pedestrian_gathering_at_b_reroutes_and_clears(dt)
