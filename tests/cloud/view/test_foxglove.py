"""The DT in Foxglove: SceneUpdates built from the view's frames, and the cloud node's live
foxglove-sdk server read by a client speaking the Foxglove WebSocket protocol (subprotocol
foxglove.sdk.v1: serverInfo, advertise, subscribe, binary Message Data 0x01 = opcode, uint32
subscription id, uint64 log time, payload; foxglove/ws-protocol docs/spec.md), the protobuf
payload decoded with the schema the server advertised."""

from __future__ import annotations

import base64
import json
import struct
from collections.abc import Iterator
from typing import Any

import foxglove  # noqa: F401  (the cloud and test extras install both: missing ones fail)
import pytest
from google.protobuf import descriptor_pb2, descriptor_pool, message_factory
from pydantic import ValidationError
from websockets.sync.client import connect

from smdt.cloud.node import CloudNode
from smdt.cloud.service import CloudService
from smdt.cloud.view.foxglove import SCENE_TOPIC, TABLE_TOPIC, scene_update
from smdt.config import Deployment, FoxgloveConfig, TransportConfig, ZenohConfig
from smdt.messages import CavState, Label, Object, ObjectList, Place

pytestmark = pytest.mark.timeout(60)
OBJECTS = [Object(track_id=1, label=Label.CAR, x=-1.6, y=-20.0, yaw=1.57, vy=3.0),
           Object(track_id=2, label=Label.PEDESTRIAN, x=10.0, y=2.0)]


def _message_type(name: str, file_descriptor_set: bytes) -> Any:
    """The protobuf class of `name` from a serialized FileDescriptorSet (as Foxglove ships it)."""
    files = descriptor_pb2.FileDescriptorSet.FromString(file_descriptor_set)
    pool = descriptor_pool.DescriptorPool()
    for f in files.file:
        pool.Add(f)
    return message_factory.GetMessageClass(pool.FindMessageTypeByName(name))


def _decoder(channel: dict[str, Any]) -> Any:
    assert channel["encoding"] == "protobuf"
    assert channel["schemaEncoding"] == "protobuf"
    return _message_type(channel["schemaName"], base64.b64decode(channel["schema"]))


def _feed(service: CloudService) -> None:
    engine, now = service.engine, service.clock()
    engine.ingest_objects(ObjectList(src="rsu-1", seq=0, stamp=now, objects=OBJECTS), now)
    engine.ingest_state(CavState(src="cav-1", seq=0, stamp=now, x=-1.6, y=-25.0, yaw=1.57,
                                 active_link="wimax", destination=Place(edge="C2E")), now)
    engine.open_event("accident", "link", "A2B", now, evidence=["rsu-3"])


def test_scene_update_has_an_entity_per_object_link_cav_route_and_event(
        field_deployment: Deployment) -> None:
    from smdt.cloud.view.stream import frame_message

    service = CloudService(field_deployment)
    _feed(service)
    service.engine.step(service.clock())
    snap = service.snapshot()
    frame = frame_message(service.view_source.layout, service.view_source.inputs(
        snap, snap.stamp), snap.stamp)
    sdk_update = scene_update(service.view_source.layout.message, frame)
    schema = sdk_update.get_schema()
    update = _message_type(schema.name, schema.data).FromString(sdk_update.encode())
    ids = [e.id for e in update.entities]
    dt_ids = {f"object/{o.dt_id}" for o in snap.objects}
    assert len(dt_ids) == 3  # two seen objects and the CAV's own
    assert dt_ids <= set(ids)
    assert {i for i in ids if i.startswith("link/")} == {
        f"link/{lid}" for lid in service.engine.net.link_ids}
    assert "cav/cav-1" in ids
    assert "route/cav-1" in ids
    (event,) = snap.events
    assert f"event/{event.event_id}" in ids
    assert len(update.deletions) == 1  # everything of the last update goes first
    by_id = {e.id: e for e in update.entities}
    for o in snap.objects:  # each cube stands where the DT has the object
        cube = by_id[f"object/{o.dt_id}"]
        assert cube.frame_id == "map"
        assert cube.cubes[0].pose.position.x == pytest.approx(o.x, abs=0.01)
        assert cube.cubes[0].pose.position.y == pytest.approx(o.y, abs=0.01)


def test_a_foxglove_server_beyond_loopback_needs_tls() -> None:
    with pytest.raises(ValidationError, match="no client authentication"):
        FoxgloveConfig(enabled=True, host="0.0.0.0")
    with pytest.raises(ValidationError, match="go together"):
        FoxgloveConfig(enabled=True, tls_cert="cert.pem")


@pytest.fixture
def node(field_deployment: Deployment) -> Iterator[CloudNode]:
    cloud = field_deployment.cloud
    dep = field_deployment.model_copy(update={
        "transport": TransportConfig(cloud=ZenohConfig(mode="peer")),
        "cloud": cloud.model_copy(update={
            # port 0 for both: the node binds them and says what it got
            "http": cloud.http.model_copy(update={"port": 0}),
            "foxglove": FoxgloveConfig(enabled=True, port=0)})})
    node = CloudNode(CloudService(dep))
    node.open()
    yield node
    node.close()




def test_live_server_streams_the_dt_to_a_foxglove_client(node: CloudNode) -> None:
    port = node.foxglove.port  # as bound
    assert port != 0
    with connect(f"ws://127.0.0.1:{port}", subprotocols=["foxglove.sdk.v1"],
                 open_timeout=10) as ws:
        assert ws.subprotocol == "foxglove.sdk.v1"
        channels: dict[str, dict[str, Any]] = {}
        info = None
        while len(channels) < 2:
            msg = json.loads(ws.recv(timeout=10))
            if msg["op"] == "serverInfo":
                info = msg
            elif msg["op"] == "advertise":
                channels.update({c["topic"]: c for c in msg["channels"]})
        assert info is not None
        assert info["name"] == f"smdt {node.dep.site}"
        assert set(channels) == {SCENE_TOPIC, TABLE_TOPIC}
        scene_type = _decoder(channels[SCENE_TOPIC])
        ws.send(json.dumps({"op": "subscribe", "subscriptions": [
            {"id": 7, "channelId": channels[SCENE_TOPIC]["id"]},
            {"id": 8, "channelId": channels[TABLE_TOPIC]["id"]}]}))
        _feed(node.service)
        got: dict[int, bytes] = {}
        for _ in range(50):  # one DT step per try, until both channels delivered
            node.step(0.0)
            try:
                while len(got) < 2:
                    data = ws.recv(timeout=0.5)
                    if isinstance(data, bytes) and data[0] == 0x01:
                        sub, _log_time = struct.unpack_from("<IQ", data, 1)
                        got[sub] = data[13:]
            except TimeoutError:
                continue
            break
        assert set(got) == {7, 8}
    update = scene_type.FromString(got[7])
    snap = node.service.snapshot()
    ids = {e.id for e in update.entities}
    assert {f"object/{o.dt_id}" for o in snap.objects} <= ids
    assert len([i for i in ids if i.startswith("object/")]) == len(snap.objects)
    assert {f"link/{lid}" for lid in node.service.engine.net.link_ids} <= ids
    assert "route/cav-1" in ids
    assert any(i.startswith("event/") for i in ids)
    walker = next(e for e in update.entities if e.id.startswith("object/")
                  and e.cubes[0].pose.position.x == pytest.approx(10.0))
    assert walker.cubes[0].pose.position.y == pytest.approx(2.0)
    table = json.loads(got[8])
    assert "cloud_monitoring" in table["latency_ms"] or table["latency_ms"] == {}
    assert {(s["topic"], s["source"]) for s in table["pdr"]} >= {("rsu/objects", "rsu-1")}


def test_the_cloud_daemon_reports_the_foxglove_port_it_bound(start_cloud) -> None:
    cloud = start_cloud(cloud={"foxglove": {"enabled": True, "port": 0}})
    port = int(cloud["ports"]["foxglove"])  # its ports.json, written before READY
    assert port != 0
    with connect(f"ws://127.0.0.1:{port}", subprotocols=["foxglove.sdk.v1"],
                 open_timeout=10) as ws:
        assert ws.subprotocol == "foxglove.sdk.v1"
        assert json.loads(ws.recv(timeout=10))["op"] == "serverInfo"
