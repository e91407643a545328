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


def test_a_message_whose_src_is_not_its_key_is_rejected(node: CloudNode) -> None:
    on_message, _ = node._on("rsu", "objects")
    on_message("smdt/tokyotech/rsu/rsu-2/objects", ObjectList(src="rsu-1", seq=0, stamp=1.0))
    (arrival,) = node.inbox.drain()
    assert arrival.error is not None
    assert arrival.error.field == "src"
    node._apply(arrival)
    assert node.service.engine.ingest.stream("rsu/objects", "rsu-2").bad == 1
