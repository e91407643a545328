"""Autoware message definitions: RIHS01 hashes against the facts, service hashing, CDR round trips,
and arbitrary bytes either decode or raise CdrError."""

from __future__ import annotations

import contextlib

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from smdt.drivers.autoware import messages as msgs
from smdt.drivers.autoware import types
from smdt.drivers.autoware.errors import CdrError

# facts/autoware.md gives prefix…suffix of each hash.
FACT_HASHES = {
    "autoware_perception_msgs/msg/DetectedObjects": ("RIHS01_2facd6b1", "187b"),
    "autoware_perception_msgs/msg/TrackedObjects": ("RIHS01_3559bd4e", "417a"),
    "geometry_msgs/msg/PoseWithCovarianceStamped": ("RIHS01_26432f98", "3b6e"),
    "nav_msgs/msg/Odometry": ("RIHS01_3cc97dc7", "c6e0"),
}


@pytest.mark.parametrize(("typename", "ends"), FACT_HASHES.items())
def test_hashes_match_the_facts(typename: str, ends: tuple[str, str]) -> None:
    digest = types.type_hash(typename)
    assert len(digest) == len("RIHS01_") + 64
    assert digest.startswith(ends[0])
    assert digest.endswith(ends[1])


def test_service_hash_is_computed_the_way_rosidl_does() -> None:
    # rmw_zenoh's docs/design.md shows example_interfaces/srv/AddTwoInts in a service key.
    store = types.build_typestore(messages={}, services={
        "example_interfaces/srv/AddTwoInts": ("int64 a\nint64 b\n", "int64 sum\n"),
    })
    assert store.hash_rihs01("example_interfaces/srv/AddTwoInts") == (
        "RIHS01_e118de6bf5eeb66a2491b5bda11202e7b68f198d6f67922cf30364858239c81a")


def test_known_message_hash_from_rmw_zenoh_docs() -> None:
    assert types.type_hash("std_msgs/msg/String") == (
        "RIHS01_df668c740482bbd48fb39d76a70dfd4bd59db1288021743503259e948f6b1a18")


def test_service_types_are_registered_as_request_response_pairs() -> None:
    store = types.typestore()
    for srv in (msgs.SET_ROUTE_POINTS_SRV, msgs.CLEAR_ROUTE_SRV, msgs.CHANGE_OPERATION_MODE_SRV):
        assert f"{srv}_Request" in store.fielddefs
        assert f"{srv}_Response" in store.fielddefs
        assert types.type_hash(srv).startswith("RIHS01_")
    assert types.dds_type_name(msgs.SET_ROUTE_POINTS_SRV) == (
        "autoware_adapi_v1_msgs::srv::dds_::SetRoutePoints_")
    assert types.dds_type_name(msgs.TRACKED_OBJECTS) == (
        "autoware_perception_msgs::msg::dds_::TrackedObjects_")


def test_operation_mode_state_is_laid_out_as_the_real_message() -> None:
    """OperationModeState.msg (autoware_adapi_msgs): Time, a uint8 mode, then six bools, so
    19 bytes of little-endian CDR with the header; the mode byte right after the stamp."""
    raw = types.serialize(msgs.operation_mode_state(2, 7.5, control=True, autonomous=True),
                          msgs.OPERATION_MODE_STATE)
    assert raw == bytes([0, 1, 0, 0, 7, 0, 0, 0]) + (500_000_000).to_bytes(4, "little") + bytes(
        [2, 1, 0, 1, 1, 0, 0])
    response = types.deserialize(types.serialize(msgs.change_operation_mode_response(
        msgs.response_status(False, 1, "The mode change condition is not satisfied.")),
        f"{msgs.CHANGE_OPERATION_MODE_SRV}_Response"), f"{msgs.CHANGE_OPERATION_MODE_SRV}_Response",
        "test")
    assert (response.ERROR_NOT_AVAILABLE, response.ERROR_IN_TRANSITION) == (1, 2)
    assert response.status.code == 1


def test_unknown_types_are_rejected() -> None:
    with pytest.raises(ValueError, match="unknown ROS 2 message type"):
        types.check_type("autoware_perception_msgs/msg/Nope")
    with pytest.raises(ValueError, match="unknown ROS 2 service type"):
        types.check_type(msgs.TRACKED_OBJECTS, service=True)


def test_request_round_trip_keeps_every_field() -> None:
    request = msgs.route_points_request(
        msgs.MapPose(10.0, 20.0, 0.0, 1.0), [msgs.MapPose(1.0, 2.0), msgs.MapPose(3.0, 4.0)],
        1700000000.25, allow_goal_modification=True)
    raw = types.serialize(request, f"{msgs.SET_ROUTE_POINTS_SRV}_Request")
    assert raw[:4] == b"\x00\x01\x00\x00"  # little-endian CDR encapsulation header
    back = types.deserialize(raw, f"{msgs.SET_ROUTE_POINTS_SRV}_Request", "test")
    assert back.header.stamp.sec == 1700000000
    assert back.header.stamp.nanosec == 250_000_000
    assert back.option.allow_goal_modification is True
    assert back.goal.position.x == 10.0
    assert [w.position.y for w in back.waypoints] == [2.0, 4.0]
    assert types.serialize(msgs.clear_route_request(), f"{msgs.CLEAR_ROUTE_SRV}_Request") == (
        b"\x00\x01\x00\x00\x00")


def test_truncated_cdr_names_the_place_and_type() -> None:
    raw = types.serialize(msgs.route_state(2, 5.0), msgs.ROUTE_STATE)
    with pytest.raises(CdrError, match=r"^/api/routing/state: not a valid .*RouteState"):
        types.deserialize(raw[:-3], msgs.ROUTE_STATE, "/api/routing/state")
    with pytest.raises(CdrError, match="encapsulation"):
        types.deserialize(b"\x07\x07" + raw[2:], msgs.ROUTE_STATE, "x")


@settings(max_examples=300, deadline=None)
@given(st.binary(max_size=400), st.sampled_from(
    [msgs.TRACKED_OBJECTS, msgs.DETECTED_OBJECTS, msgs.ODOMETRY, msgs.ROUTE_STATE,
     f"{msgs.SET_ROUTE_POINTS_SRV}_Request"]))
def test_any_bytes_decode_or_raise_cdr_error(data: bytes, typename: str) -> None:
    with contextlib.suppress(CdrError):  # any other exception fails the test
        types.deserialize(b"\x00\x01\x00\x00" + data, typename, "fuzz")
