"""Wire schema: round trips, specific errors naming the field, and fuzzed bytes."""

from __future__ import annotations

import math

import msgspec
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from smdt import messages as m
from smdt.errors import MessageError

ids = st.from_regex(r"\A[A-Za-z0-9_\-][A-Za-z0-9_.\-]{0,63}\Z", fullmatch=True)
route_ids = st.just("") | ids  # a route id becomes a file name on the CAV
net_ids = st.from_regex(r"\A-?[A-Za-z0-9_#:.]{1,40}\Z", fullmatch=True)
coords = st.floats(-1e7, 1e7, allow_nan=False)
stamps = st.floats(0, 1e10, allow_nan=False)
seqs = st.integers(0, 2**63 - 1)


def header() -> dict[str, st.SearchStrategy]:
    return {"src": ids, "seq": seqs, "stamp": stamps}


objects = st.builds(
    m.Object,
    track_id=st.integers(0, 2**40),
    label=st.sampled_from(m.Label),
    x=coords,
    y=coords,
    z=st.floats(-1e4, 1e4),
    yaw=st.floats(-math.pi, math.pi),
    vx=st.floats(-100, 100),
    vy=st.floats(-100, 100),
    length=st.floats(0, 50),
    width=st.floats(0, 50),
    height=st.floats(0, 50),
    existence=st.floats(0, 1),
)
places = st.one_of(
    st.builds(m.Place, edge=net_ids, pos=st.floats(0, 1e4)),
    st.builds(m.Place, x=coords, y=coords),
)
MESSAGES = {
    m.ObjectList: st.builds(
        m.ObjectList, **header(), sensed_at=stamps, objects=st.lists(objects, max_size=20)
    ),
    m.CavState: st.builds(
        m.CavState, **header(), x=coords, y=coords, yaw=st.floats(-3.2, 3.2),
        speed=st.floats(0, 100), destination=st.none() | places,
        mode=st.sampled_from(m.Mode), active_link=st.text(max_size=32),
        route_id=route_ids, route_version=st.integers(0, 1000),
    ),
    m.RouteRequest: st.builds(
        m.RouteRequest, **header(), x=coords, y=coords, destination=places,
        reason=st.sampled_from(["s_thre", "initial", "resync"]),
    ),
    m.RouteReply: st.builds(
        m.RouteReply, **header(), cav_id=ids,
        status=st.sampled_from(["ok", "degraded", "unreachable"]),
        links=st.lists(net_ids, max_size=30), nodes=st.lists(net_ids, max_size=31),
        length_m=st.floats(0, 1e6), eta_s=st.floats(0, 1e6),
        sha256=st.sampled_from(["", "0" * 64, "ab" * 32]),
    ),
    m.Event: st.builds(
        m.Event, **header(), event_id=st.text(min_size=1, max_size=64),
        kind=st.sampled_from(["pedestrian_gathering", "accident"]),
        where=st.sampled_from(["node", "link"]), element=net_ids, x=coords, y=coords,
        opened_at=stamps, evidence=st.lists(ids, max_size=5),
    ),
    m.Health: st.builds(
        m.Health, **header(),
        rates=st.dictionaries(st.text(max_size=64), st.floats(0, 1e9), max_size=8),
        counters=st.dictionaries(st.text(max_size=64), st.integers(0, 2**40), max_size=8),
        t_rsu_ms=st.floats(0, 1e4),
    ),
}


@pytest.mark.parametrize("msg_type", list(MESSAGES), ids=lambda t: t.__name__)
@settings(max_examples=60, suppress_health_check=[HealthCheck.too_slow])
@given(data=st.data())
def test_round_trip(msg_type: type[m.Struct], data: st.DataObject) -> None:
    msg = data.draw(MESSAGES[msg_type])
    assert m.decode(m.encode(msg), msg_type) == msg
    assert m.decode_json(m.encode_json(msg), msg_type) == msg


@pytest.mark.parametrize("msg_type", m.MESSAGE_TYPES, ids=lambda t: t.__name__)
@settings(max_examples=300)
@given(blob=st.binary(max_size=300))
def test_any_bytes_decode_or_raise_message_error(msg_type: type[m.Struct], blob: bytes) -> None:
    try:
        msg = m.decode(blob, msg_type)
    except MessageError:
        return
    assert isinstance(msg, msg_type)
    assert m.decode(m.encode(msg), msg_type) == msg


json_values = st.recursive(
    st.none() | st.booleans() | st.floats() | st.integers(-(2**63), 2**64 - 1)
    | st.text(max_size=10),
    lambda kids: st.lists(kids, max_size=4)
    | st.dictionaries(st.text(max_size=8), kids, max_size=4),
    max_leaves=20,
)


@pytest.mark.parametrize("msg_type", m.MESSAGE_TYPES, ids=lambda t: t.__name__)
@settings(max_examples=100)
@given(value=st.dictionaries(
    st.sampled_from(["v", "src", "seq", "stamp", "x", "y", "objects", "destination", "kind"]),
    json_values,
))
def test_well_formed_msgpack_of_wrong_shape_raises_message_error(
    msg_type: type[m.Struct], value: dict
) -> None:
    """Structurally valid msgpack with arbitrary contents: decoded and valid, or MessageError."""
    blob = msgspec.msgpack.encode(value)
    try:
        msg = m.decode(blob, msg_type)
    except MessageError as err:
        failed_type = err.msg_type
    else:
        assert m.decode(m.encode(msg), msg_type) == msg
        return
    assert failed_type == msg_type.__name__


def _object_list(**obj: object) -> bytes:
    base = {"track_id": 1, "x": 1.0, "y": 2.0}
    base.update(obj)
    return msgspec.msgpack.encode({"src": "rsu-1", "seq": 1, "stamp": 1.0, "objects": [base]})


@pytest.mark.parametrize(
    ("blob", "field"),
    [
        (_object_list(x=float("nan")), "objects[0].x"),
        (_object_list(y=float("inf")), "objects[0].y"),
        (_object_list(vx=250.0), "objects[0].vx"),
        (_object_list(length=-1.0), "objects[0].length"),
        (_object_list(existence=1.5), "objects[0].existence"),
        (_object_list(label=42), "objects[0].label"),
        (msgspec.msgpack.encode({"src": "rsu/1", "seq": 1, "stamp": 1.0}), "src"),
        (msgspec.msgpack.encode({"src": "a" * 65, "seq": 1, "stamp": 1.0}), "src"),
        (msgspec.msgpack.encode({"src": "a", "seq": -1, "stamp": 1.0}), "seq"),
        (msgspec.msgpack.encode({"src": "a", "seq": 1, "stamp": 1.0, "v": 9}), "v"),
        (msgspec.msgpack.encode({"seq": 1, "stamp": 1.0}), ""),
    ],
)
def test_bad_field_is_named(blob: bytes, field: str) -> None:
    with pytest.raises(MessageError) as info:
        m.decode(blob, m.ObjectList)
    assert info.value.field == field
    assert info.value.msg_type == "ObjectList"
    if field:
        assert field in str(info.value)


def test_missing_field_is_named() -> None:
    with pytest.raises(MessageError, match="src"):
        m.decode(msgspec.msgpack.encode({"seq": 1, "stamp": 1.0}), m.ObjectList)


def test_too_many_objects_rejected() -> None:
    objs = [{"track_id": i, "x": 0.0, "y": 0.0} for i in range(m.MAX_OBJECTS + 1)]
    blob = msgspec.msgpack.encode({"src": "r", "seq": 1, "stamp": 1.0, "objects": objs})
    with pytest.raises(MessageError) as info:
        m.decode(blob, m.ObjectList)
    assert info.value.field == "objects"


def test_place_needs_edge_or_xy() -> None:
    body = b'{"src":"cav-1","seq":1,"stamp":1,"x":0,"y":0,"destination":{"x":3}}'
    with pytest.raises(MessageError) as info:
        m.decode_json(body, m.RouteRequest)
    assert info.value.field == "destination"
    ok = b'{"src":"cav-1","seq":1,"stamp":1,"x":0,"y":0,"destination":{"edge":"-E1"}}'
    assert m.decode_json(ok, m.RouteRequest).destination.edge == "-E1"


def test_malformed_bytes() -> None:
    for blob in (b"", b"\xc1", b"\x92\x01"):
        with pytest.raises(MessageError):
            m.decode(blob, m.CavState)
