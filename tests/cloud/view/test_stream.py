"""The live view's messages, built from a real engine on the field network: `net` and `frame`."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from smdt.cloud.metrics import CloudMetrics
from smdt.cloud.snapshot import build_snapshot
from smdt.cloud.twin import DigitalTwin
from smdt.cloud.view.source import ViewSource, rsus_of
from smdt.cloud.view.stream import BLOCKED_RATIO, frame_message, sse
from smdt.config import Deployment
from smdt.messages import CavState, Health, Label, Mode, Object, ObjectList, Place


@pytest.fixture
def engine(field_deployment: Deployment) -> DigitalTwin:
    return DigitalTwin.from_deployment(field_deployment)


@pytest.fixture
def source(engine: DigitalTwin, field_deployment: Deployment) -> ViewSource:
    metrics = CloudMetrics(engine.ingest, lambda: 100.0)
    return ViewSource(engine, field_deployment.site, rsus_of(field_deployment), metrics)


def frame(source: ViewSource, now: float, seq: int = 1) -> dict:
    snap = build_snapshot(source.engine, now, seq)
    msg = frame_message(source.layout, source.inputs(snap, now), now)
    return json.loads(sse(msg).partition(b"data: ")[2])  # what the page gets


def test_net_message_draws_every_link_of_the_loaded_net(source: ViewSource,
                                                        field_deployment: Deployment) -> None:
    net, engine = source.layout.message, source.engine
    links = net["links"]
    assert links["ids"] == [str(i) for i in engine.net.link_ids]
    x0, y0, x1, y1 = net["bounds"]
    for i, shape in enumerate(links["shapes"]):
        xy = np.asarray(shape).reshape(-1, 2)
        assert len(xy) >= 2
        np.testing.assert_allclose(xy, engine.net.link_shape(i), atol=0.006)
        assert (xy[:, 0] >= x0).all()
        assert (xy[:, 0] <= x1).all()
        assert (xy[:, 1] >= y0).all()
        assert (xy[:, 1] <= y1).all()
    np.testing.assert_allclose(links["t_free"], engine.net.link_length / engine.v_free,
                               atol=1e-3)
    assert [(r["id"], r["x"], r["y"], r["range_m"]) for r in net["rsus"]] == [
        (r.id, r.pose.x, r.pose.y, r.range_m) for r in field_deployment.rsus]
    assert net["labels"][Label.PEDESTRIAN] == "pedestrian"


def test_an_empty_dt_gives_an_empty_frame(source: ViewSource) -> None:
    source.engine.step(100.0)
    f = frame(source, 100.0)
    assert f["type"] == "frame"
    assert f["objects"] == {"id": [], "label": [], "x": [], "y": [], "yaw": [], "speed": []}
    assert f["events"] == []
    assert f["cavs"] == []
    assert f["pdr"] == []
    assert f["latency"] == {}
    assert not any(f["links"]["observed"])
    assert {r["status"] for r in f["rsus"]} == {"unknown"}
    assert all(r["age_s"] is None for r in f["rsus"])


def test_objects_come_as_columns_with_class_and_speed(source: ViewSource) -> None:
    engine = source.engine
    objs = [Object(track_id=1, label=Label.CAR, x=-1.6, y=-20.0, yaw=1.57, vx=0.0, vy=3.0,
                   length=4.5, width=1.8),
            Object(track_id=2, label=Label.PEDESTRIAN, x=10.0, y=2.0, vx=0.6, vy=0.8)]
    engine.ingest_objects(ObjectList(src="rsu-1", seq=0, stamp=99.9, objects=objs), 100.0)
    engine.step(100.0)
    f = frame(source, 100.0)
    o = f["objects"]
    assert len(o["id"]) == 2
    rows = sorted(zip(o["label"], o["x"], o["y"], o["speed"], strict=True))
    assert rows == [(int(Label.CAR), -1.6, -20.0, 3.0), (int(Label.PEDESTRIAN), 10.0, 2.0, 1.0)]
    assert sorted(o["id"]) == sorted(int(i) for i in engine.fusion.objects.dt_id)
    # the RSU that sent them is ok and heard now; its stream's PDR is listed
    rsu1 = next(r for r in f["rsus"] if r["id"] == "rsu-1")
    assert (rsu1["status"], rsu1["age_s"]) == ("ok", 0.0)
    assert {(s["topic"], s["source"], s["pdr"]) for s in f["pdr"]} == {
        ("rsu/objects", "rsu-1", 1.0)}


def test_links_carry_the_journey_time_ratio_and_blocked_links_stand_out(
        source: ViewSource) -> None:
    engine = source.engine
    link = int(engine.net.link("A2B"))
    engine.open_event("accident", "link", "A2B", 100.0, evidence=["rsu-3"])
    engine.step(100.0)
    f = frame(source, 102.5)
    i = f["links"]["i"]
    assert sorted(i) == list(range(engine.net.n_links))  # a small net lists every link
    ratio = dict(zip(i, f["links"]["ratio"], strict=True))
    assert ratio[link] == BLOCKED_RATIO
    free = [r for k, r in ratio.items() if not engine.blocked[k]]
    assert all(math.isclose(r, 1.0, abs_tol=1e-3) for r in free)
    (event,) = f["events"]
    assert (event["kind"], event["where"], event["element"]) == ("accident", "link", "A2B")
    assert event["evidence"] == ["rsu-3"]
    assert event["age_s"] == 2.5


def test_cavs_show_heading_radio_or_standalone_and_their_route(source: ViewSource) -> None:
    engine = source.engine
    engine.ingest_state(CavState(src="cav-1", seq=0, stamp=99.9, x=-1.6, y=-15.0, yaw=1.57,
                                 speed=4.0, active_link="wimax"), 100.0)
    engine.ingest_state(CavState(src="cav-2", seq=0, stamp=99.9, x=-1.6, y=-25.0, yaw=1.57,
                                 mode=Mode.STANDALONE, active_link="wimax"), 100.0)
    route = engine.request_route("cav-1", 100.0, x=-1.6, y=-15.0, yaw=1.57,
                                 destination=Place(edge="C2E", pos=10.0))
    engine.step(100.0)
    f = frame(source, 100.5)
    cav1, cav2 = f["cavs"]
    assert (cav1["id"], cav1["mode"], cav1["radio"], cav1["yaw"]) == (
        "cav-1", "autonomous", "wimax", 1.57)
    assert cav1["route"] == route.links.tolist()
    assert cav1["route_id"] == route.route_id
    assert cav1["age_s"] == 0.5
    assert (cav2["mode"], cav2["radio"], cav2["route"]) == ("standalone", "", [])


def test_rsu_health_and_table_vii(source: ViewSource) -> None:
    engine, metrics = source.engine, source.metrics
    assert metrics is not None
    engine.rsu_health["rsu-2"] = (Health(src="rsu-2", seq=0, stamp=90.0, status="degraded",
                                         t_rsu_ms=106.0), 90.0)
    for value in (0.010, 0.030, 0.020):
        metrics.observe("i2c", value)
    engine.step(100.0)
    f = frame(source, 100.0)
    rsu2 = next(r for r in f["rsus"] if r["id"] == "rsu-2")
    assert (rsu2["status"], rsu2["t_rsu_ms"]) == ("silent", 106.0)  # 10 s without a word
    assert f["latency"]["i2c"] == {"last_ms": 20.0, "max_ms": 30.0, "mean_ms": 20.0, "count": 3}


def test_simulation_frames_carry_ground_truth(source: ViewSource) -> None:
    snap = build_snapshot(source.engine, 1.0, 1)
    truth = np.array([[1.0, 2.0], [3.0, 4.0]])
    f = frame_message(source.layout, source.inputs(snap, 1.0, truth=truth), 1.0)
    assert f["truth"] == {"x": [1.0, 3.0], "y": [2.0, 4.0]}


def test_sse_framing() -> None:
    data = sse({"type": "frame", "seq": 3})
    head, _, body = data.partition(b"\n")
    assert head == b"event: frame"
    assert body.startswith(b"data: ")
    assert body.endswith(b"\n\n")
    assert json.loads(body[6:]) == {"type": "frame", "seq": 3}
