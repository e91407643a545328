"""rmw_zenoh on Humble and Jazzy: Humble peers put `TypeHashNotSupported` where Jazzy puts the
RIHS01 hash (rmw_zenoh_cpp 0.1.x, humble branch: rmw_{publisher,subscription,service,client}
_data.cpp). The "Humble node" here is a plain zenoh session that does what Humble's rmw_zenoh
does: exact keys with that constant, liveliness tokens carrying it, the 33-byte attachment.
Publications, subscriptions and service calls work with `ros_distro: humble` and with `auto`,
which learns it from the peer's tokens; with `jazzy` a Humble server is not reached.
"""

from __future__ import annotations

import queue
import struct
import threading
import time
from collections.abc import Iterator
from typing import Any

import pytest
import zenoh

from smdt.config import AutowareZenoh
from smdt.drivers.autoware import messages as msgs
from smdt.drivers.autoware import types
from smdt.drivers.autoware.bridge import LATCHED_QOS, AutowareBridge, open_bridge
from smdt.drivers.autoware.errors import ServiceUnavailableError
from smdt.drivers.autoware.messages import MapPose
from smdt.drivers.autoware.operation_mode import OperationModeClient
from smdt.drivers.autoware.routing import RouteState, RoutingClient
from smdt.fakes.autoware.universe import FakeAutowareUniverse
from smdt.fakes.rigs.ports import listening_session

HUMBLE = "TypeHashNotSupported"
ZID = "0123456789abcdef0123456789abcdef"
GID = bytes(range(16, 32))
DIAG = "/diagnostics"
DIAG_TYPE = "diagnostic_msgs/msg/DiagnosticArray"


def att(seq: int, gid: bytes = GID) -> bytes:
    return struct.pack("<qqB16s", seq, time.time_ns(), 16, gid)


def token(kind: str, eid: int, name: str, dds_type: str, qos: str = "::,10:,:,:,,") -> str:
    """A Humble node's liveliness token, written out as rmw_zenoh's design.md spells it."""
    return (f"@ros2_lv/0/{ZID}/0/{eid}/{kind}/%/%/humble_node/{name.replace('/', '%')}/"
            f"{dds_type}/{HUMBLE}/{qos}")


class HumbleNode:
    """What a Humble ROS 2 node on rmw_zenoh puts on the wire, on its own listening session."""

    def __init__(self, *, announce: bool) -> None:
        # listens on loopback port 0; `locator` is what it bound
        self.session, self.locator = listening_session("peer")
        self.announce = announce
        self.entities: list[Any] = [self.session.liveliness().declare_token(
            f"@ros2_lv/0/{ZID}/0/0/NN/%/%/humble_node")]

    def key(self, name: str, typename: str) -> str:
        pkg, kind, base = typename.split("/")
        return f"0/{name.strip('/')}/{pkg}::{kind}::dds_::{base}_/{HUMBLE}"

    def _announce(self, kind: str, eid: int, name: str, typename: str) -> None:
        if self.announce:
            pkg, k, base = typename.split("/")
            self.entities.append(self.session.liveliness().declare_token(
                token(kind, eid, name, f"{pkg}::{k}::dds_::{base}_")))

    def subscribe(self, name: str, typename: str, got: queue.Queue) -> None:
        self._announce("MS", 1, name, typename)
        self.entities.append(self.session.declare_subscriber(
            self.key(name, typename), lambda s: got.put((str(s.key_expr), s.payload.to_bytes(),
                                                         s.attachment))))

    def publisher(self, name: str, typename: str) -> zenoh.Publisher:
        self._announce("MP", 2, name, typename)
        pub = self.session.declare_publisher(self.key(name, typename))
        self.entities.append(pub)
        return pub

    def serve_clear_route(self, seen: list[str]) -> None:
        key = self.key(msgs.CLEAR_ROUTE, msgs.CLEAR_ROUTE_SRV)
        self._announce("SS", 3, msgs.CLEAR_ROUTE, msgs.CLEAR_ROUTE_SRV)

        def on_query(query: zenoh.Query) -> None:
            seen.append(str(query.key_expr))
            seq, _, _, gid = struct.unpack("<qqB16s", query.attachment.to_bytes())
            reply = types.serialize(msgs.clear_route_response(msgs.response_status(True)),
                                    f"{msgs.CLEAR_ROUTE_SRV}_Response")
            query.reply(key, reply, attachment=att(seq, gid))

        self.entities.append(self.session.declare_queryable(key, on_query, complete=True))

    def call_clear_route(self, timeout: float = 5.0) -> Any:
        """A Humble client's query: the exact Humble key, ALL_COMPLETE, with its attachment."""
        self._announce("SC", 4, msgs.CLEAR_ROUTE, msgs.CLEAR_ROUTE_SRV)
        request = types.serialize(msgs.clear_route_request(), f"{msgs.CLEAR_ROUTE_SRV}_Request")
        for reply in self.session.get(self.key(msgs.CLEAR_ROUTE, msgs.CLEAR_ROUTE_SRV),
                                      payload=request, attachment=att(1),
                                      target=zenoh.QueryTarget.ALL_COMPLETE, timeout=timeout):
            if reply.ok is not None:
                return types.deserialize(reply.ok.payload.to_bytes(),
                                         f"{msgs.CLEAR_ROUTE_SRV}_Response", "reply")
        return None

    def close(self) -> None:
        for entity in reversed(self.entities):
            entity.undeclare()
        self.session.close()


def bridge_to(node: HumbleNode, distro: str) -> AutowareBridge:
    return open_bridge(AutowareZenoh(mapping="rmw_zenoh", ros_distro=distro,
                                     connect=[node.locator]), node_name="smdt")


CASES = [("humble", False), ("auto", True)]  # configured (no tokens needed), or learned


@pytest.fixture(params=CASES, ids=["configured", "learned"])
def humble(request: pytest.FixtureRequest) -> Iterator[tuple[HumbleNode, str]]:
    distro, announce = request.param
    node = HumbleNode(announce=announce)
    yield node, distro
    node.close()


def diagnostics(text: str) -> Any:
    status = types.new("diagnostic_msgs/msg/DiagnosticStatus", level=0, name="smdt",
                       message=text, hardware_id="cav-1", values=[])
    return types.new(DIAG_TYPE, header=msgs.header(1.0, ""), status=[status])


def test_publications_reach_a_humble_subscription(humble: tuple[HumbleNode, str],
                                                  wait_until: Any) -> None:
    node, distro = humble
    got: queue.Queue = queue.Queue()
    node.subscribe(DIAG, DIAG_TYPE, got)
    with bridge_to(node, distro) as bridge:
        if distro == "auto":  # the subscription's token is what tells the bridge
            assert wait_until(lambda: bridge.learned_distro() == "humble", 10)

        sample: list[tuple[str, bytes, Any]] = []

        def delivered() -> bool:
            bridge.publish(DIAG, DIAG_TYPE, diagnostics("hello humble"))
            try:
                sample.append(got.get(timeout=0.2))
            except queue.Empty:
                return False
            return True

        assert wait_until(delivered, 10)  # once the subscription is known to the publisher
    key, payload, attachment = sample[0]
    assert key == node.key(DIAG, DIAG_TYPE)
    assert types.deserialize(payload, DIAG_TYPE, key).status[0].message == "hello humble"
    assert len(attachment.to_bytes()) == 33


def test_jazzy_keyed_publications_miss_a_humble_subscription(wait_until: Any) -> None:
    """Published with the RIHS01 key, samples reach a Jazzy subscription on the same session
    and never the Humble one."""
    node = HumbleNode(announce=True)
    got: queue.Queue = queue.Queue()
    jazzy: queue.Queue = queue.Queue()
    try:
        node.subscribe(DIAG, DIAG_TYPE, got)
        jazzy_key = node.key(DIAG, DIAG_TYPE).replace(HUMBLE, types.type_hash(DIAG_TYPE))
        node.entities.append(node.session.declare_subscriber(jazzy_key, jazzy.put))
        with bridge_to(node, "jazzy") as bridge:
            def reached_jazzy() -> bool:
                bridge.publish(DIAG, DIAG_TYPE, diagnostics("jazzy only"))
                return not jazzy.empty()

            assert wait_until(reached_jazzy, 10)
            bridge.publish(DIAG, DIAG_TYPE, diagnostics("jazzy only"))
            assert wait_until(lambda: jazzy.qsize() >= 2, 10)
        assert got.empty()
    finally:
        node.close()


def test_humble_publications_reach_a_subscription(humble: tuple[HumbleNode, str],
                                                  wait_until: Any) -> None:
    node, distro = humble
    pub = node.publisher(msgs.ROUTE_STATE_TOPIC, msgs.ROUTE_STATE)
    got: queue.Queue = queue.Queue()
    with bridge_to(node, distro) as bridge:
        bridge.subscribe(msgs.ROUTE_STATE_TOPIC, msgs.ROUTE_STATE, lambda m, _t: got.put(m))
        assert wait_until(lambda: pub.matching_status.matching, 10)
        pub.put(types.serialize(msgs.route_state(RouteState.SET, 5.0), msgs.ROUTE_STATE),
                attachment=att(1))
        assert got.get(timeout=10).state == RouteState.SET
        assert bridge.counters().get("hash_mismatch", 0) == 0  # Humble's constant is expected


def test_calls_reach_a_humble_server(humble: tuple[HumbleNode, str]) -> None:
    node, distro = humble
    seen: list[str] = []
    node.serve_clear_route(seen)
    with bridge_to(node, distro) as bridge:
        response = bridge.call(msgs.CLEAR_ROUTE, msgs.CLEAR_ROUTE_SRV, msgs.clear_route_request(),
                               timeout=5)
    assert response.status.success
    assert seen == [node.key(msgs.CLEAR_ROUTE, msgs.CLEAR_ROUTE_SRV)]


def test_humble_clients_reach_a_server(humble: tuple[HumbleNode, str], wait_until: Any) -> None:
    node, distro = humble
    served = threading.Event()

    def handler(_request: Any) -> Any:
        served.set()
        return msgs.clear_route_response(msgs.response_status(True, 0, "cleared"))

    with bridge_to(node, distro) as bridge:
        bridge.serve(msgs.CLEAR_ROUTE, msgs.CLEAR_ROUTE_SRV, handler)
        response = None

        def answered() -> bool:
            nonlocal response
            response = node.call_clear_route(timeout=0.5)
            return response is not None

        assert wait_until(answered, 10)
    assert response.status.message == "cleared"
    assert served.is_set()


def test_a_jazzy_keyed_call_does_not_reach_humble() -> None:
    """Why the distro matters: the RIHS01 key matches no Humble queryable."""
    node = HumbleNode(announce=True)
    try:
        node.serve_clear_route([])
        with bridge_to(node, "jazzy") as bridge, pytest.raises(ServiceUnavailableError):
            bridge.call(msgs.CLEAR_ROUTE, msgs.CLEAR_ROUTE_SRV, msgs.clear_route_request(),
                        timeout=2)
    finally:
        node.close()


def test_learned_tokens_follow_the_peer(wait_until: Any) -> None:
    node = HumbleNode(announce=True)
    try:
        node.subscribe(DIAG, DIAG_TYPE, queue.Queue())
        with bridge_to(node, "auto") as bridge:
            assert wait_until(lambda: bridge.learned_distro() == "humble", 10)
            bridge.subscribe(msgs.ROUTE_STATE_TOPIC, msgs.ROUTE_STATE, lambda _m, _t: None,
                             qos=LATCHED_QOS)

            def ours() -> list[str]:
                return [str(r.ok.key_expr) for r in node.session.liveliness().get(
                    "@ros2_lv/0/*/*/*/MS/**", timeout=1)
                    if r.ok is not None and "%api%routing%state" in str(r.ok.key_expr)]

            assert wait_until(lambda: len(ours()) == 1, 10)
            assert f"/{HUMBLE}/" in ours()[0]
    finally:
        node.close()


def test_autoware_universe_on_humble_end_to_end(wait_until: Any) -> None:
    """A Humble Autoware (the fake, its bridge keyed for Humble) and a CAV on `auto`: routes
    are set and engaged over Humble's keys."""
    session, locator = listening_session("peer")  # loopback port 0, as bound
    aw = open_bridge(AutowareZenoh(mapping="rmw_zenoh", ros_distro="humble"), session=session,
                     node_name="mission_planner")
    fake = FakeAutowareUniverse(aw)
    cav = open_bridge(AutowareZenoh(mapping="rmw_zenoh", ros_distro="auto",
                                    connect=[locator]), node_name="smdt_cav")
    routing, modes = RoutingClient(cav), OperationModeClient(cav)
    try:
        fake.publish_vehicle(MapPose(0.0, 0.0), 0.0)
        assert routing.wait_for(lambda s: s is RouteState.UNSET, 10) is RouteState.UNSET
        result = routing.apply_route(MapPose(200.0, 0.0), [MapPose(100.0, 0.0)])
        assert (result.success, result.operation) == (True, "set"), result
        assert modes.engage(10).success
        assert modes.wait_for(lambda s: s.autonomous, 10).autonomous
        assert cav.learned_distro() == "humble"
    finally:
        modes.close()
        routing.close()
        cav.close()
        fake.close()
        aw.close()
        session.close()
