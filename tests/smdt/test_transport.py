"""Transport: keys, typed pub/sub over loopback zenoh, 1,000 messages neither lost nor reordered."""

from __future__ import annotations

import json
import socket
import threading
import time

import pytest

from smdt import keys
from smdt.config import ZenohConfig
from smdt.errors import TransportError
from smdt.messages import CavState, Object, ObjectList, encode
from smdt.transport import Publisher, open_session, subscribe


def test_keys() -> None:
    assert keys.rsu_objects("tokyotech", "rsu-3") == "smdt/tokyotech/rsu/rsu-3/objects"
    assert keys.cav_route("s", "cav-1") == "smdt/s/cav/cav-1/route"
    assert keys.all_objects("s") == "smdt/s/*/*/objects"
    assert keys.parse_device_key("smdt/s/cav/cav-1/state") == ("s", "cav", "cav-1", "state")
    assert keys.parse_device_key("smdt/s/dt/events") is None
    with pytest.raises(ValueError, match="key expression"):
        keys.cav_state("s", "cav/1")
    with pytest.raises(ValueError, match="key expression"):
        keys.rsu_objects("s", "*")


def test_rig_keys_stay_out_of_the_field_namespace() -> None:
    assert keys.rig("s", "cav", "cav-1", "ecu", "mode") == "fake/s/cav/cav-1/ecu/mode"
    with pytest.raises(ValueError, match="key part"):
        keys.rig("s", "world/**")


def test_thousand_messages_in_order(zenoh_pair, wait_until) -> None:
    a, b = zenoh_pair
    done = threading.Event()
    seqs: list[int] = []

    def on_message(_key: str, msg: ObjectList) -> None:
        seqs.append(msg.seq)
        if len(seqs) == 1000:
            done.set()

    sub = subscribe(b, keys.all_objects("test"), ObjectList, on_message)
    pub: Publisher[ObjectList] = Publisher(a, keys.rsu_objects("test", "rsu-1"))
    assert wait_until(pub.has_subscribers), "subscriber never matched"
    for seq in range(1000):
        objs = [Object(track_id=i, x=float(i), y=float(seq)) for i in range(20)]
        pub.put(ObjectList(src="rsu-1", seq=seq, stamp=time.time(), objects=objs))
    assert done.wait(10), f"only {len(seqs)} of 1000 arrived"
    assert seqs == list(range(1000))
    sub.undeclare()


def test_bad_payloads_are_reported_not_raised(zenoh_pair, wait_until) -> None:
    a, b = zenoh_pair
    good: list[CavState] = []
    bad: list[tuple[str, str]] = []
    arrived = threading.Event()

    def on_good(_key: str, msg: CavState) -> None:
        good.append(msg)
        arrived.set()

    sub = subscribe(b, keys.all_of("t", "cav", "state"), CavState, on_good,
                    lambda key, _data, err: bad.append((key, err.field)))
    pub: Publisher[CavState] = Publisher(a, keys.cav_state("t", "cav-1"))
    assert wait_until(pub.has_subscribers)
    pub.put_bytes(b"\x00garbage")
    pub.put_bytes(encode(ObjectList(src="cav-1", seq=1, stamp=1.0)))  # wrong type on this key
    pub.put(CavState(src="cav-1", seq=2, stamp=1.0, x=1.0, y=2.0))
    assert arrived.wait(5)
    assert wait_until(lambda: len(bad) == 2)
    assert [m.seq for m in good] == [2]
    assert bad[0][0] == "smdt/t/cav/cav-1/state"
    assert bad[1][1] == ""  # an ObjectList lacks the CavState's required fields
    sub.undeclare()


def test_consumer_exception_does_not_stop_delivery(zenoh_pair, wait_until) -> None:
    a, b = zenoh_pair
    seen: list[int] = []
    second = threading.Event()

    def flaky(_key: str, msg: CavState) -> None:
        seen.append(msg.seq)
        if msg.seq == 0:
            raise RuntimeError("consumer bug")
        second.set()

    sub = subscribe(b, "smdt/t/cav/*/state", CavState, flaky)
    pub: Publisher[CavState] = Publisher(a, keys.cav_state("t", "c"))
    assert wait_until(pub.has_subscribers)
    for seq in range(2):
        pub.put(CavState(src="c", seq=seq, stamp=1.0, x=0.0, y=0.0))
    assert second.wait(5)
    assert seen == [0, 1]
    sub.undeclare()


def test_unusable_endpoint_is_a_clear_error() -> None:
    with socket.socket() as blocker:
        blocker.bind(("127.0.0.1", 0))  # held by another socket: zenoh cannot listen there
        blocker.listen()
        port = blocker.getsockname()[1]
        with pytest.raises(TransportError, match=f"127.0.0.1:{port}"):
            open_session(ZenohConfig(mode="peer", listen=[f"tcp/127.0.0.1:{port}"]))


def test_only_a_port_0_session_opens_its_admin_space() -> None:
    from smdt.transport import asks_kernel_port, listen_locators, zenoh_config

    assert asks_kernel_port("tcp/127.0.0.1:0")
    assert asks_kernel_port("tcp/[::1]:0#iface=lo")
    assert not asks_kernel_port("tcp/127.0.0.1:7447")
    assert not asks_kernel_port("tcp/127.0.0.1:10")
    named = zenoh_config(ZenohConfig(mode="peer", listen=["tcp/127.0.0.1:7447"]))
    assert json.loads(named.get_json("adminspace/enabled")) is False
    any_port = zenoh_config(ZenohConfig(mode="peer", listen=["tcp/127.0.0.1:0"]))
    assert json.loads(any_port.get_json("adminspace/permissions")) == {"read": True,
                                                                       "write": False}
    session = open_session(ZenohConfig(mode="peer", listen=["tcp/127.0.0.1:0"]))
    try:
        (locator,) = listen_locators(session, "peer")
        assert locator.startswith("tcp/127.0.0.1:")
        assert not locator.endswith(":0")
    finally:
        session.close()
