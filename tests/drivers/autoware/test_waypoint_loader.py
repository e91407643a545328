"""The real waypoint_loader's reading of a file (waypoint_loader_core.cpp), step by step: the
formats, the refusals (empty lane) and the inputs on which the node throws."""

from __future__ import annotations

import math

import pytest

from smdt.drivers.autoware.waypoint_loader import LoaderRefusedError, read_lane, stod, stoi
from smdt.waypoints import HEADER, parse_waypoints

VER3 = HEADER + "\n" + "\n".join(f"{i}.0,5.0,1.5,0.25,36,0,{i % 3},0,0,0" for i in range(4)) + "\n"


@pytest.mark.parametrize(("text", "fmt", "first"), [
    # ver1/ver2 are told by the first line's field count (3 / 4); that line is skipped
    ("0,0,0\n1.0,2.0,0.0,36\n2.0,2.0,0.0,36\n", "ver1",
     {"x": 1.0, "velocity_mps": 10.0, "yaw": 0.0}),
    ("0,0,0,0\n1.0,2.0,0.0,0.5,36\n2.0,2.0,0.0,0.5,36\n", "ver2", {"yaw": 0.5}),
    (VER3, "ver3", {"x": 0.0, "z": 1.5, "yaw": 0.25, "velocity_mps": 10.0, "change_flag": 0}),
    ("velocity, y ,x,z,yaw,change_flag\n36,1,2,3,0,2\n36,1,3,3,0,2\n", "ver3",
     {"x": 2.0, "y": 1.0, "change_flag": 2, "steering_state": 0}),
])
def test_the_three_formats(text, fmt, first):
    got, points = read_lane(text)
    assert got == fmt
    assert first.items() <= vars(points[0]).items()


def test_ver1_yaw_points_at_the_next_point_and_the_last_copies_it():
    _, points = read_lane("0,0,0\n0,0,0,10\n0,1,0,10\n0,2,0,10\n")
    assert [p.yaw for p in points] == pytest.approx([math.pi / 2] * 3)


def test_ver3_flags_go_into_the_waypoint_state():
    _, points = read_lane(VER3)
    assert [p.steering_state for p in points] == [0, 1, 2, 0]


@pytest.mark.parametrize(("text", "match", "crash"), [
    ("1,2,3,4,5\n1,2,3,4,5,6\n", "unknown file format", False),  # 5 fields on line 1
    ("0,0,0\n1,2,0,10\n\n2,2,0,10\n", "line 3 has 0 fields, not 4 .a blank line", False),
    (VER3 + "\n", "blank line", False),
    (VER3.replace("3.0,5.0", "3.0,5.0,7", 1), "line 5 has 11 fields", False),
    ("\n" + VER3, "empty first line", True),
    ("", "empty first line", True),
    (VER3.replace("2.0,5.0", "two,5.0", 1), "stod cannot read 'two'", True),
    (VER3.replace("2.0,5.0", "2.0,,", 1).replace(",0,0,0\n3.0", ",0,0\n3.0", 1),
     "empty field", True),
    ("0,0,0\n1,2,0,10\n", "one point", True),
    (VER3.replace(",0,2,0,0,0", ",0,2,0,0,99999999999", 1), "stoi: '99999999999' is out of range",
     True),
])
def test_refusals_and_crashes_are_the_real_nodes(text, match, crash):
    with pytest.raises(LoaderRefusedError, match=match) as err:
        read_lane(text)
    assert err.value.crash is crash


def test_std_number_parsing_reads_the_leading_number():
    assert stod("1.5abc") == 1.5
    assert stod("-2e1") == -20.0
    assert stod(".5") == 0.5
    assert stoi("1.9") == 1
    assert stoi("-3") == -3
    with pytest.raises(LoaderRefusedError, match="out of range"):
        stod("1e999")
    with pytest.raises(LoaderRefusedError, match="invalid_argument"):
        stoi("x")


def test_every_file_smdt_accepts_the_real_loader_reads_to_the_same_points():
    wp = parse_waypoints(VER3.encode())
    fmt, points = read_lane(VER3)
    assert fmt == "ver3"
    assert len(points) == len(wp)
    assert [p.x for p in points] == wp.columns["x"].tolist()
    assert [p.velocity_mps * 3.6 for p in points] == pytest.approx(wp.columns["velocity"])
