"""The cloud node's ingest path in-process: every message type, good, bad and mismatched."""

from __future__ import annotations

from collections.abc import Iterator

import pytest

from smdt.cloud.node import Arrival, CloudNode
from smdt.cloud.service import CloudService
from smdt.config import Deployment, TransportConfig, ZenohConfig
from smdt.errors import MessageError
from smdt.messages import CavState, Health, ObjectList


@pytest.fixture
def node(field_deployment: Deployment) -> Iterator[CloudNode]:
    # a zenoh peer of its own (no endpoints, no scouting) instead of the field's router port
    peer = TransportConfig(cloud=ZenohConfig(mode="peer"))
    dep = field_deployment.model_copy(update={"transport": peer})
    node = CloudNode(CloudService(dep, clock=lambda: 10.0))
    yield node
    node.close()


@pytest.mark.parametrize(("role", "topic", "msg"), [
    ("rsu", "objects", ObjectList(src="rsu-1", seq=0, stamp=9.9, sensed_at=9.8)),
    ("cav", "objects", ObjectList(src="cav-1", seq=0, stamp=9.9)),
    ("cav", "state", CavState(src="cav-1", seq=0, stamp=9.9, x=-1.6, y=-15.0,
                              localization_ms=6.0)),
    ("rsu", "health", Health(src="rsu-1", seq=0, stamp=9.9, t_rsu_ms=106.0)),
])
def test_each_stream_counts_good_bad_and_duplicate(node: CloudNode, role: str, topic: str,
                                                   msg: object) -> None:
    stats = node.service.engine.ingest
    device = msg.src  # type: ignore[attr-defined]
    node._apply(Arrival(role, topic, device, 10.0, msg))
    node._apply(Arrival(role, topic, device, 10.0, msg))  # resent
    err = MessageError(type(msg).__name__, "stamp", "Expected `float`")
    node._apply(Arrival(role, topic, device, 10.0, error=err))
    s = stats.stream(f"{role}/{topic}", device)
    assert (s.messages, s.duplicates, s.bad) == (1, 1, 1)
    node.service.engine.step(10.0)  # the engine steps on after bad input
    from prometheus_client import generate_latest

    text = generate_latest(node.service.metrics.registry).decode()
    assert f'smdt_ingest_bad_messages_total{{source="{device}",topic="{role}/{topic}"}} 1.0' in text
    if role == "rsu" and topic == "objects":
        assert 'smdt_latency_seconds_count{term="i2c"} 1.0' in text
        assert 'smdt_latency_seconds_count{term="rsu_compute"} 1.0' in text
    if topic == "state":
        assert 'smdt_latency_seconds_count{term="localization"} 1.0' in text
    if topic == "health":
        assert 'smdt_rsu_reported_compute_seconds{rsu="rsu-1"} 0.106' in text


def _foreign(node: CloudNode, reason: str) -> float:
    value = node.service.metrics.registry.get_sample_value("smdt_ingest_foreign_total",
                                                            {"reason": reason})
    return value or 0.0


def test_a_message_whose_src_is_not_its_key_is_dropped_and_counted(node: CloudNode) -> None:
    on_message, _ = node._on("rsu", "objects")
    on_message("smdt/tokyotech/rsu/rsu-2/objects", ObjectList(src="rsu-1", seq=0, stamp=1.0))
    assert node.inbox.empty()
    assert _foreign(node, "src_not_key") == 1
    assert node.service.engine.ingest.streams == {}


@pytest.mark.parametrize(("role", "topic", "key", "msg"), [
    ("rsu", "objects", "smdt/tokyotech/rsu/rsu-9/objects", ObjectList(src="rsu-9", seq=0,
                                                                        stamp=9.9)),
    ("cav", "state", "smdt/tokyotech/cav/ghost/state", CavState(src="ghost", seq=0, stamp=9.9,
                                                                 x=0.0, y=0.0)),
    # an RSU's id on a CAV key is no CAV of the deployment
    ("cav", "objects", "smdt/tokyotech/cav/rsu-1/objects", ObjectList(src="rsu-1", seq=0,
                                                                        stamp=9.9)),
])
def test_a_device_the_deployment_does_not_list_never_reaches_the_engine(
        node: CloudNode, role: str, topic: str, key: str, msg: object) -> None:
    on_message, on_bad = node._on(role, topic)
    on_message(key, msg)
    on_bad(key, b"junk", MessageError("ObjectList", "", "not msgpack"))
    assert node.inbox.empty()
    assert _foreign(node, "unknown_device") == 2
    assert node.service.engine.ingest.streams == {}


def test_an_invented_id_flood_leaves_one_bounded_counter(node: CloudNode) -> None:
    from prometheus_client import generate_latest

    on_message, on_bad = node._on("cav", "state")
    before = len(generate_latest(node.service.metrics.registry))
    for i in range(2000):
        on_message(f"smdt/tokyotech/cav/ghost-{i}/state",
                   CavState(src=f"ghost-{i}", seq=0, stamp=9.9, x=0.0, y=0.0))
        on_bad(f"smdt/tokyotech/cav/ghost-{i}/objects", b"", MessageError("X", "", "bad"))
    assert node.inbox.empty()
    assert _foreign(node, "unknown_device") == 4000
    text = generate_latest(node.service.metrics.registry)
    assert b"ghost" not in text
    assert len(text) - before < 500  # the counter's own lines, nothing per id
    node.step(0.0)
    assert node.service.engine.nav.store.users == {}


def test_a_stamp_far_ahead_of_the_cloud_clock_is_dropped(node: CloudNode) -> None:
    ahead = node.dep.cloud.max_stamp_ahead_s
    msg = ObjectList(src="rsu-1", seq=0, stamp=10.0 + ahead + 1.0)
    node._apply(Arrival("rsu", "objects", "rsu-1", 10.0, msg))
    s = node.service.engine.ingest.stream("rsu/objects", "rsu-1")
    assert (s.messages, s.future) == (0, 1)
    node._apply(Arrival("rsu", "objects", "rsu-1", 10.0,
                        ObjectList(src="rsu-1", seq=0, stamp=9.9)))
    assert s.messages == 1
