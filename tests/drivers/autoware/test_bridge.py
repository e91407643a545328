"""The Autoware bridge on real zenoh sessions over loopback, in both zenoh mappings.

The "ROS side" is a plain zenoh session that writes what zenoh-bridge-ros2dds or rmw_zenoh put
on the wire (keys from facts/autoware.md, CDR from rosbags, rmw_zenoh's 33-byte attachment), so
the bridge is checked against the wire format, not against itself.
"""

from __future__ import annotations

import math
import random
import struct
import threading
import time
from collections.abc import Callable, Iterator
from typing import Any

import pytest
import zenoh

from smdt.bound_ports import port_of
from smdt.config import AutowareZenoh
from smdt.drivers.autoware import messages as msgs
from smdt.drivers.autoware import types
from smdt.drivers.autoware.backends import rmw_zenoh_wire as wire
from smdt.drivers.autoware.bridge import (
    LATCHED_QOS,
    AutowareBridge,
    open_bridge,
    rclpy_available,
    resolve_mapping,
)
from smdt.drivers.autoware.convert import convert_objects
from smdt.drivers.autoware.errors import (
    AttachmentError,
    BackendUnavailableError,
    BridgeClosedError,
    BridgeError,
    BridgeTimeoutError,
    CdrError,
    ServiceUnavailableError,
)
from smdt.fakes.rigs.ports import listening_session
from smdt.messages import Label, Object

MAPPINGS = ["ros2dds", "rmw_zenoh"]
TRACKED_KEY_ROS2DDS = "perception/object_recognition/tracking/objects"
GID = bytes(range(16))


def attachment(seq: int) -> bytes:
    return struct.pack("<qqB16s", seq, time.time_ns(), 16, GID)


class Collector:
    def __init__(self, want: int = 1) -> None:
        self.items: list[tuple[Any, float]] = []
        self.bad: list[BridgeError] = []
        self.want = want
        self.done = threading.Event()
        self._lock = threading.Lock()

    def __call__(self, msg: Any, stamp: float) -> None:
        with self._lock:
            self.items.append((msg, stamp))
            self._check()

    def on_bad(self, err: BridgeError) -> None:
        with self._lock:
            self.bad.append(err)
            self._check()

    def _check(self) -> None:
        if len(self.items) + len(self.bad) >= self.want:
            self.done.set()


@pytest.fixture
def ros() -> Iterator[tuple[zenoh.Session, int]]:
    session, locator = listening_session("peer")
    yield session, port_of(locator)
    session.close()


def bridge_to(port: int, mapping: str, on_bad: Any = None, **cfg: Any) -> AutowareBridge:
    return open_bridge(AutowareZenoh(mapping=mapping, connect=[f"tcp/127.0.0.1:{port}"], **cfg),
                       node_name="smdt_test", on_bad=on_bad)


@pytest.fixture
def raw_publisher(wait_until: Any) -> Callable[[zenoh.Session, str], zenoh.Publisher]:
    """`raw_publisher(session, key)`: a plain zenoh publisher, once the bridge subscribes."""

    def declare(session: zenoh.Session, key: str) -> zenoh.Publisher:
        pub = session.declare_publisher(key)
        assert wait_until(lambda: pub.matching_status.matching), f"nobody subscribed to {key}"
        return pub

    return declare


def put(pub: zenoh.Publisher, mapping: str, data: bytes, seq: int) -> None:
    if mapping == "rmw_zenoh":
        pub.put(data, attachment=attachment(seq))
    else:
        pub.put(data)


SCENE = [
    Object(track_id=1, label=Label.CAR, x=12.0, y=-3.0, yaw=0.4, vx=4.0 * math.cos(0.4),
           vy=4.0 * math.sin(0.4), length=4.4, width=1.8, height=1.5, existence=0.8),
    Object(track_id=2, label=Label.PEDESTRIAN, x=5.0, y=7.0, yaw=-1.2, vx=0.3, vy=-1.1,
           length=0.5, width=0.5, height=1.7),
]


@pytest.mark.parametrize("mapping", MAPPINGS)
def test_perception_cdr_into_object_lists(ros: tuple[zenoh.Session, int], mapping: str,
                                          raw_publisher: Any, rmw_key: Any) -> None:
    session, port = ros
    with bridge_to(port, mapping) as bridge:
        got = {kind: Collector() for kind in (msgs.TRACKED_OBJECTS, msgs.DETECTED_OBJECTS)}
        for topic, kind in ((msgs.TRACKED_OBJECTS_TOPIC, msgs.TRACKED_OBJECTS),
                            (msgs.DETECTED_OBJECTS_TOPIC, msgs.DETECTED_OBJECTS)):
            bridge.subscribe(topic, kind, got[kind])
            key = topic.strip("/") if mapping == "ros2dds" else rmw_key(topic, kind)
            build = msgs.tracked_objects if kind == msgs.TRACKED_OBJECTS else msgs.detected_objects
            data = types.serialize(build(SCENE, 1700000000.5), kind)
            put(raw_publisher(session, key), mapping, data, 1)
        for kind, collector in got.items():
            assert collector.done.wait(5), f"no {kind}"
            msg, stamp = collector.items[0]
            assert stamp == pytest.approx(time.time(), abs=5)
            converted = convert_objects(msg)
            assert converted.stamp == 1700000000.5
            assert not converted.dropped
            for obj, want in zip(converted.objects, SCENE, strict=True):
                assert obj.label is want.label
                assert (obj.x, obj.y, obj.yaw, obj.vx, obj.vy) == pytest.approx(
                    (want.x, want.y, want.yaw, want.vx, want.vy))
                assert (obj.length, obj.width, obj.height) == (want.length, want.width,
                                                               want.height)
        assert bridge.counters()["received"] == 2


def test_rmw_zenoh_samples_carry_the_33_byte_attachment(ros: tuple[zenoh.Session, int],
                                                        rmw_key: Any) -> None:
    session, port = ros
    samples: list[zenoh.Sample] = []
    arrived = threading.Condition()

    def on_sample(sample: zenoh.Sample) -> None:
        with arrived:
            samples.append(sample)
            arrived.notify_all()

    def publish_and_wait(bridge: AutowareBridge, value: float, timeout: float) -> bool:
        with arrived:
            before = len(samples)
        bridge.publish(msgs.VELOCITY_TOPIC, msgs.VELOCITY_REPORT,
                       msgs.velocity_report(value, 10.0))
        with arrived:
            return arrived.wait_for(lambda: len(samples) > before, timeout)

    sub = session.declare_subscriber("0/**", on_sample)
    with bridge_to(port, "rmw_zenoh") as bridge:
        published = 0
        while True:  # until the bridge's session has learnt of the subscriber
            published += 1
            if publish_and_wait(bridge, float(published), 0.1):
                break
            assert published < 100, "the subscriber never saw a sample"
        for _ in range(5):
            published += 1
            assert publish_and_wait(bridge, float(published), 5)
        tokens = [str(r.ok.key_expr) for r in session.liveliness().get("@ros2_lv/0/**",
                                                                        timeout=2) if r.ok]
    sub.undeclare()
    publisher_token = next(t for t in tokens if "/MP/" in t)
    assert publisher_token.endswith("%vehicle%status%velocity_status/"
                                    "autoware_vehicle_msgs::msg::dds_::VelocityReport_/"
                                    f"{types.type_hash(msgs.VELOCITY_REPORT)}/::,10:,:,:,,")
    seqs = []
    for sample in samples:
        assert str(sample.key_expr) == rmw_key(msgs.VELOCITY_TOPIC, msgs.VELOCITY_REPORT)
        raw = sample.attachment.to_bytes()
        assert len(raw) == 33
        seq, stamp_ns, gid_len, gid = struct.unpack("<qqB16s", raw)
        assert gid_len == 16
        assert gid == wire.gid_of(publisher_token)
        assert abs(stamp_ns / 1e9 - time.time()) < 5
        decoded = types.deserialize(sample.payload.to_bytes(), msgs.VELOCITY_REPORT, "t")
        assert decoded.longitudinal_velocity == float(seq)  # sequence numbers start at 1
        seqs.append(seq)
    assert seqs[-6:] == list(range(published - 5, published + 1))


def test_rmw_zenoh_drops_samples_without_a_valid_attachment(
        ros: tuple[zenoh.Session, int], raw_publisher: Any, rmw_key: Any) -> None:
    session, port = ros
    got = Collector(want=4)
    with bridge_to(port, "rmw_zenoh", on_bad=got.on_bad) as bridge:
        bridge.subscribe(msgs.VELOCITY_TOPIC, msgs.VELOCITY_REPORT, got)
        pub = raw_publisher(session, rmw_key(msgs.VELOCITY_TOPIC, msgs.VELOCITY_REPORT))
        data = types.serialize(msgs.velocity_report(2.0, 1.0), msgs.VELOCITY_REPORT)
        pub.put(data)  # no attachment
        pub.put(data, attachment=attachment(1)[:20])  # short
        pub.put(data, attachment=struct.pack("<qqB16s", 2, 0, 15, GID))  # wrong GID length
        pub.put(data, attachment=attachment(3))  # good
        assert got.done.wait(5)
        assert len(got.items) == 1
        assert [type(e) for e in got.bad] == [AttachmentError] * 3
        assert "missing" in str(got.bad[0])
        assert bridge.counters()["bad_attachment"] == 3


def test_rmw_zenoh_takes_other_type_hashes_that_decode(ros: tuple[zenoh.Session, int],
                                                        raw_publisher: Any, rmw_key: Any) -> None:
    session, port = ros
    got = Collector()
    with bridge_to(port, "rmw_zenoh") as bridge:
        bridge.subscribe(msgs.ROUTE_STATE_TOPIC, msgs.ROUTE_STATE, got)
        key = rmw_key(msgs.ROUTE_STATE_TOPIC, msgs.ROUTE_STATE, "RIHS01_" + "ab" * 32)
        raw_publisher(session, key).put(types.serialize(msgs.route_state(2, 3.0),
                                                        msgs.ROUTE_STATE),
                                        attachment=attachment(1))
        assert got.done.wait(5)
        assert got.items[0][0].state == 2
        assert bridge.counters()["hash_mismatch"] == 1


def fuzz_payloads(valid: bytes, n: int, seed: int) -> list[bytes]:
    rng = random.Random(seed)
    out = []
    for i in range(n):
        if i % 3 == 0:
            out.append(bytes(rng.randrange(256) for _ in range(rng.randrange(0, 64))))
        elif i % 3 == 1:
            out.append(valid[: rng.randrange(0, len(valid))])
        else:
            flipped = bytearray(valid)
            for _ in range(4):
                flipped[rng.randrange(4, len(flipped))] ^= 1 << rng.randrange(8)
            out.append(bytes(flipped))
    return out


@pytest.mark.parametrize("mapping", MAPPINGS)
def test_fuzzed_cdr_is_counted_not_raised(ros: tuple[zenoh.Session, int], mapping: str,
                                          raw_publisher: Any, rmw_key: Any) -> None:
    session, port = ros
    valid = types.serialize(msgs.tracked_objects(SCENE, 5.0), msgs.TRACKED_OBJECTS)
    payloads = fuzz_payloads(valid, 90, seed=7)
    got = Collector(want=len(payloads) + 1)
    with bridge_to(port, mapping, on_bad=got.on_bad) as bridge:
        bridge.subscribe(msgs.TRACKED_OBJECTS_TOPIC, msgs.TRACKED_OBJECTS, got)
        key = (TRACKED_KEY_ROS2DDS if mapping == "ros2dds"
               else rmw_key(msgs.TRACKED_OBJECTS_TOPIC, msgs.TRACKED_OBJECTS))
        pub = raw_publisher(session, key)
        for seq, data in enumerate([*payloads, valid], start=1):
            put(pub, mapping, data, seq)
        assert got.done.wait(10), f"{len(got.items)} + {len(got.bad)} of {len(payloads) + 1}"
        counts = bridge.counters()
    assert all(isinstance(e, CdrError) for e in got.bad)
    assert counts["malformed"] == len(got.bad) >= 60
    assert counts["received"] == len(got.items) >= 1
    assert convert_objects(got.items[-1][0]).objects[0].label is Label.CAR  # still decoding


def test_ros2dds_namespace_prefixes_keys(ros: tuple[zenoh.Session, int],
                                         raw_publisher: Any) -> None:
    session, port = ros
    got = Collector()
    with bridge_to(port, "ros2dds", namespace="/robot1") as bridge:
        bridge.subscribe(msgs.ROUTE_STATE_TOPIC, msgs.ROUTE_STATE, got, qos=LATCHED_QOS)
        raw_publisher(session, "robot1/api/routing/state").put(
            types.serialize(msgs.route_state(1, 2.0), msgs.ROUTE_STATE))
        assert got.done.wait(5)


def test_rmw_zenoh_liveliness_tokens(ros: tuple[zenoh.Session, int], wait_until: Any) -> None:
    session, port = ros
    with bridge_to(port, "rmw_zenoh") as bridge:
        bridge.subscribe(msgs.ROUTE_STATE_TOPIC, msgs.ROUTE_STATE, Collector(), qos=LATCHED_QOS)
        bridge.serve(msgs.CLEAR_ROUTE, msgs.CLEAR_ROUTE_SRV,
                     lambda _r: msgs.clear_route_response(msgs.response_status(True)))
        assert wait_until(lambda: len(list(session.liveliness().get("@ros2_lv/0/**",
                                                                    timeout=1))) >= 3)
        tokens = sorted(str(r.ok.key_expr)
                        for r in session.liveliness().get("@ros2_lv/0/**", timeout=1) if r.ok)
    zid = tokens[0].split("/")[2]
    node, sub, srv = (next(t for t in tokens if f"/{k}/" in t) for k in ("NN", "MS", "SS"))
    assert node == f"@ros2_lv/0/{zid}/0/0/NN/%/%/smdt_test"
    assert sub.startswith(f"@ros2_lv/0/{zid}/0/")
    assert sub.endswith("/MS/%/%/smdt_test/%api%routing%state/"
                        "autoware_adapi_v1_msgs::msg::dds_::RouteState_/"
                        f"{types.type_hash(msgs.ROUTE_STATE)}/:1:,1:,:,:,,")
    assert srv.endswith("/SS/%/%/smdt_test/%api%routing%clear_route/"
                        "autoware_adapi_v1_msgs::srv::dds_::ClearRoute_/"
                        f"{types.type_hash(msgs.CLEAR_ROUTE_SRV)}/::,10:,:,:,,")


@pytest.mark.parametrize("mapping", MAPPINGS)
def test_service_call_against_a_raw_server(ros: tuple[zenoh.Session, int], mapping: str,
                                           rmw_key: Any) -> None:
    session, port = ros
    request_type = f"{msgs.SET_ROUTE_POINTS_SRV}_Request"
    seen: list[tuple[Any, bytes | None]] = []
    if mapping == "ros2dds":
        key = "api/routing/set_route_points"
    else:
        key = rmw_key(msgs.SET_ROUTE_POINTS, msgs.SET_ROUTE_POINTS_SRV)

    def on_query(query: zenoh.Query) -> None:
        att = query.attachment.to_bytes() if query.attachment is not None else None
        seen.append((types.deserialize(query.payload.to_bytes(), request_type, key), att))
        reply = types.serialize(msgs.route_points_response(msgs.response_status(
            False, 4, "New route is not safe. Reroute failed.")),
            f"{msgs.SET_ROUTE_POINTS_SRV}_Response")
        if att is None:
            query.reply(key, reply)
        else:  # rmw_zenoh's server echoes the request's sequence number and client GID
            seq, _, _, gid = struct.unpack("<qqB16s", att)
            query.reply(key, reply, attachment=struct.pack("<qqB16s", seq, time.time_ns(), 16,
                                                           gid))

    queryable = session.declare_queryable(key, on_query, complete=True)
    with bridge_to(port, mapping) as bridge:
        request = msgs.route_points_request(msgs.MapPose(50.0, 0.0), [msgs.MapPose(25.0, 1.0)],
                                            9.0)
        first = bridge.call(msgs.SET_ROUTE_POINTS, msgs.SET_ROUTE_POINTS_SRV, request)
        second = bridge.call(msgs.SET_ROUTE_POINTS, msgs.SET_ROUTE_POINTS_SRV, request)
    queryable.undeclare()
    assert (first.status.success, first.status.code) == (False, 4)
    assert second.status.message.startswith("New route is not safe")
    assert seen[0][0].goal.position.x == 50.0
    if mapping == "ros2dds":
        assert seen[0][1] is None
    else:
        atts = [struct.unpack("<qqB16s", att) for _, att in seen]
        assert [a[0] for a in atts] == [1, 2]
        assert atts[0][3] == atts[1][3]


@pytest.mark.parametrize("mapping", MAPPINGS)
def test_calls_without_or_with_a_slow_server(ros: tuple[zenoh.Session, int],
                                             mapping: str, wait_until: Any) -> None:
    _, port = ros
    clear = msgs.clear_route_request()
    with bridge_to(port, mapping) as server, bridge_to(port, mapping) as client:
        started = time.monotonic()
        with pytest.raises(ServiceUnavailableError, match="no service server"):
            client.call(msgs.CLEAR_ROUTE, msgs.CLEAR_ROUTE_SRV, clear, timeout=2.0)
        assert time.monotonic() - started < 2.0
        fast = threading.Event()
        fast.set()

        def slow_unless_fast(_request: Any) -> Any:
            fast.wait(5)
            return msgs.clear_route_response(msgs.response_status(True))

        server.serve(msgs.CLEAR_ROUTE, msgs.CLEAR_ROUTE_SRV, slow_unless_fast)

        def answered() -> bool:
            try:
                return client.call(msgs.CLEAR_ROUTE, msgs.CLEAR_ROUTE_SRV, clear,
                                   timeout=1.0).status.success
            except ServiceUnavailableError:
                return False

        assert wait_until(answered)
        fast.clear()
        with pytest.raises(BridgeTimeoutError, match=r"no reply within 0\.3 s"):
            client.call(msgs.CLEAR_ROUTE, msgs.CLEAR_ROUTE_SRV, clear, timeout=0.3)
        fast.set()
        assert client.counters()["call_timeouts"] == 1


def test_rmw_zenoh_server_ignores_requests_without_attachment(
        ros: tuple[zenoh.Session, int], wait_until: Any, rmw_key: Any) -> None:
    session, port = ros
    got = Collector()
    with bridge_to(port, "rmw_zenoh", on_bad=got.on_bad) as bridge:
        bridge.serve(msgs.CLEAR_ROUTE, msgs.CLEAR_ROUTE_SRV,
                     lambda _r: msgs.clear_route_response(msgs.response_status(True)))
        key = rmw_key(msgs.CLEAR_ROUTE, msgs.CLEAR_ROUTE_SRV)
        request = types.serialize(msgs.clear_route_request(), f"{msgs.CLEAR_ROUTE_SRV}_Request")
        assert wait_until(lambda: [r for r in session.get(key, payload=request, timeout=1,
                                                          attachment=attachment(1)) if r.ok])
        bare = [r for r in session.get(key, payload=request, timeout=0.5) if r.ok]
        assert bare == []
        assert got.done.wait(2)
        assert isinstance(got.bad[0], AttachmentError)


def test_names_and_lifecycle(ros: tuple[zenoh.Session, int]) -> None:
    _, port = ros
    bridge = bridge_to(port, "ros2dds")
    with pytest.raises(ValueError, match="not a valid ROS 2"):
        bridge.subscribe("/perception/*", msgs.TRACKED_OBJECTS, Collector())
    with pytest.raises(ValueError, match="unknown ROS 2 message type"):
        bridge.publish("/x", "std_msgs/msg/Nope", None)
    bridge.publish("/x", msgs.ROUTE_STATE, msgs.route_state(1, 0.0))
    with pytest.raises(ValueError, match="published as"):
        bridge.publish("/x", msgs.VELOCITY_REPORT, msgs.velocity_report(0.0, 0.0))
    bridge.close()
    bridge.close()
    with pytest.raises(BridgeClosedError):
        bridge.publish("/x", msgs.ROUTE_STATE, msgs.route_state(1, 0.0))


@pytest.mark.skipif(rclpy_available(), reason="rclpy is importable here")
def test_rclpy_mapping_needs_rclpy() -> None:
    assert resolve_mapping("auto") == "ros2dds"
    with pytest.raises(BackendUnavailableError, match="rclpy"):
        open_bridge(AutowareZenoh(mapping="rclpy"))
    with pytest.raises(ValueError, match="unknown Autoware mapping"):
        resolve_mapping("dds")
