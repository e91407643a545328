"""Waypoint files: ver3 validation, sha256, atomic install, loading by the fake waypoint_loader."""

from __future__ import annotations

import math

import numpy as np
import pytest

from smdt.agents.cav.autoware.ai import AiWaypointSink, ZenohLoaderTrigger
from smdt.agents.cav.autoware.atomic_file import install_atomically
from smdt.agents.cav.autoware.sink import DeliveryError
from smdt.fakes.autoware.ai import FakeWaypointLoader
from smdt.waypoints import WaypointError, parse_waypoints, sha256_hex

HEADER = "x,y,z,yaw,velocity,change_flag,steering_flag,accel_flag,stop_flag,event_flag"


def ver3(n: int = 20, step: float = 1.0, x0: float = 0.0) -> bytes:
    rows = [HEADER] + [f"{x0 + i * step:.3f},5.000,0.000,0.0000,20.00,0,0,0,0,0"
                       for i in range(n)]
    return ("\n".join(rows) + "\n").encode()


def test_a_good_file_is_parsed_by_name():
    data = ver3()
    wp = parse_waypoints(data, "r1.csv", expected_sha256=sha256_hex(data))
    assert len(wp) == 20
    assert wp.xy.shape == (20, 2)
    assert wp.length_m == pytest.approx(19.0)
    assert wp.columns["velocity"][0] == 20.0


def test_columns_are_found_by_name_in_any_order_and_optional_ones_default_to_zero():
    text = "velocity,change_flag,yaw,z,y,x\n" + "\n".join(
        f"10,0,0.1,0,{i * 0.5},1" for i in range(5))
    wp = parse_waypoints(text.encode(), "r.csv")
    assert list(wp.columns["y"]) == [0.0, 0.5, 1.0, 1.5, 2.0]
    assert not wp.columns["stop_flag"].any()


@pytest.mark.parametrize(("data", "match"), [
    (ver3(), "sha256 mismatch"),
])
def test_wrong_sha256_is_refused(data, match):
    with pytest.raises(WaypointError, match=match):
        parse_waypoints(data, "r1.csv", expected_sha256="0" * 64)


@pytest.mark.parametrize(("mutate", "match"), [
    (lambda t: t.replace(HEADER, "1.0,2.0,3.0,4.0"), "no ver3 header"),
    (lambda t: t.replace("change_flag,", ""), "change_flag"),
    (lambda t: t.replace("x,y,z", "x,y,x"), r"required column\(s\) z"),
    (lambda t: t.replace("3.000,5.000", "3.000,nan", 1), "row 5 column 'y': not finite"),
    (lambda t: t.replace("3.000,5.000", "3.000,inf", 1), "not finite"),
    (lambda t: t.replace("3.000,5.000", "3.000,five", 1), "row 5 column 'y': not a number"),
    (lambda t: t.replace("3.000,5.000,0.000,0.0000,20.00,0,0,0,0,0",
                         "3.000,5.000,0.000,0.0000,20.00,0", 1), "row 5: 6 fields"),
    (lambda t: t.replace("20.00,0,0", "20.00,3,0", 1), "change_flag must be"),
    (lambda t: t.replace("20.00", "-1.00", 1), "velocity outside"),
    (lambda t: t.replace("10.000,5.000", "30.000,5.000"), "path not connected: 21.00 m"),
    (lambda t: t.split("\n")[0] + "\n", "at least 2 points"),
    (lambda _t: "", "empty file"),
])
def test_corrupted_files_are_refused_with_the_place(mutate, match):
    text = mutate(ver3().decode())
    with pytest.raises(WaypointError, match=match):
        parse_waypoints(text.encode(), "route.csv")


def test_binary_garbage_is_refused():
    with pytest.raises(WaypointError, match="not UTF-8"):
        parse_waypoints(b"\xff\xfe\x00garbage", "route.csv")


def test_install_is_atomic_and_leaves_no_temp_files(tmp_path):
    target = tmp_path / "wp" / "smdt_route.csv"
    install_atomically(b"old", target)
    install_atomically(b"new", target)
    assert target.read_bytes() == b"new"
    assert [p.name for p in target.parent.iterdir()] == ["smdt_route.csv"]


def test_a_failed_install_keeps_the_old_file(tmp_path, monkeypatch):
    target = tmp_path / "smdt_route.csv"
    install_atomically(b"old", target)

    def boom(_src, _dst):
        raise OSError(28, "No space left on device")

    monkeypatch.setattr("smdt.agents.cav.autoware.atomic_file.os.replace", boom)
    with pytest.raises(OSError, match="No space"):
        install_atomically(b"new", target)
    assert target.read_bytes() == b"old"
    assert [p.name for p in tmp_path.iterdir()] == ["smdt_route.csv"]


def test_ai_sink_installs_and_the_loader_loads_it(zenoh_pair, tmp_path):
    autoware, agent = zenoh_pair
    loader = FakeWaypointLoader(autoware, "vehicle")
    sink = AiWaypointSink(tmp_path, ZenohLoaderTrigger(agent, "vehicle"))
    data = ver3(30)
    out = sink.deliver("route-2", 3, data, parse_waypoints(data, "route-2"))
    assert out.detail == "route-2_v3.csv: 30 points (ver3)"
    assert (tmp_path / "route-2_v3.csv").read_bytes() == data
    assert loader.lanes[-1].format == "ver3"
    assert loader.lanes[-1].path == str(tmp_path / "smdt_route.csv")
    assert math.isfinite(out.load_ms)
    sink.tell_mode("standalone", "no radio link")
    assert loader.wait(lambda fake: bool(fake.modes), 2.0)
    assert loader.modes[-1] == {"mode": "standalone", "reason": "no radio link"}
    loader.close()


def test_the_fake_loader_refuses_what_the_real_one_refuses(zenoh_pair, tmp_path):
    autoware, agent = zenoh_pair
    loader = FakeWaypointLoader(autoware)
    sink = AiWaypointSink(tmp_path, ZenohLoaderTrigger(agent), load_timeout_s=2.0)
    sink.deliver("route-1", 1, ver3(10))
    blank = ver3(10).replace(b"\n", b"\n\n", 1)  # the real loader: "lane data is something wrong"
    with pytest.raises(DeliveryError, match="refuses the file: line 2 has 0 fields"):
        sink.deliver("route-2", 1, blank)
    assert sink.current.read_bytes() == ver3(10)
    assert len(loader.lanes) == 1
    loader.close()


def test_loader_refusal_keeps_the_previous_route(zenoh_pair, tmp_path):
    autoware, agent = zenoh_pair
    loader = FakeWaypointLoader(autoware)
    sink = AiWaypointSink(tmp_path, ZenohLoaderTrigger(agent), load_timeout_s=1.0)
    sink.deliver("route-1", 1, ver3(10))
    loader.close()  # nobody answers any more
    with pytest.raises(DeliveryError, match="no loader answered"):
        sink.deliver("route-2", 1, ver3(10, x0=100.0))
    assert sink.current.read_bytes() == ver3(10)
    assert not (tmp_path / "route-2_v1.csv").exists()


@pytest.mark.parametrize(("mutate", "match"), [
    (lambda t: "\n".join([*t.split("\n")[:2], "", *t.split("\n")[2:]]), "row 3: blank line"),
    (lambda t: t + "\n", "blank line"),
    (lambda t: t.replace("\n", "\r\n"), "carriage return"),
    (lambda t: "\n" + t, "row 1: first line has no fields"),
    (lambda t: t.replace("x,y,z", "x,,y,z", 1), "empty column name"),
    (lambda t: t.replace("3.000,5.000", "3.000,,5.000", 1), "row 5: 11 fields"),
    (lambda t: t.replace(",0,0,0,0,0\n", ",0,7,0,0,0\n", 1), "steering_flag must be"),
    (lambda t: t.replace(",0,0,0,0,0\n", ",0,0,1.5,0,0\n", 1), "column 'accel_flag': flags"),
])
def test_files_the_real_loader_would_misread_are_refused(mutate, match):
    with pytest.raises(WaypointError, match=match):
        parse_waypoints(mutate(ver3().decode()).encode(), "route.csv")


def test_fields_split_as_the_loader_splits_them():
    text = " x , y ,z,yaw,velocity,change_flag\n1, 2,3,0,10,0\n2 ,2,3,0,10,0\n"
    wp = parse_waypoints(text.encode())
    assert list(wp.columns["x"]) == [1.0, 2.0]
    assert wp.columns["z"][0] == 3.0


def _elevated_net(tmp_path):
    """A two-edge net whose nodes carry elevation (netconvert keeps z in the lane shapes)."""
    from smdt.roadnet.sumo import load_roadnet
    from smdt.sumo_home import run_sumo_program

    (tmp_path / "n.nod.xml").write_text(
        '<nodes><node id="a" x="0" y="0" z="0"/><node id="b" x="100" y="0" z="10"/>'
        '<node id="c" x="100" y="100" z="10"/></nodes>')
    (tmp_path / "n.edg.xml").write_text(
        '<edges><edge id="ab" from="a" to="b" numLanes="1" speed="10"/>'
        '<edge id="bc" from="b" to="c" numLanes="1" speed="10"/></edges>')
    run_sumo_program("netconvert", ["-n", "n.nod.xml", "-e", "n.edg.xml", "-o", "n.net.xml",
                                    "--no-turnarounds"], cwd=tmp_path)
    return load_roadnet(str(tmp_path / "n.net.xml"))


def test_written_files_carry_elevation_turn_intent_and_no_lane_change(tmp_path):
    from smdt.waypoints import STR_LEFT, build_waypoints

    net = _elevated_net(tmp_path)
    links = np.array([net.link("ab"), net.link("bc")])
    wp = build_waypoints(net, links, start_offset=0.0, end_offset=float(net.link_length[1]),
                         spacing_m=1.0, v_max_kmh=30.0)
    back = parse_waypoints(wp.csv(), "elevated.csv")
    z, x = back.columns["z"], back.columns["x"]
    assert z.max() == pytest.approx(10.0, abs=0.05)
    half = np.flatnonzero(np.isclose(x, 50.0, atol=0.6))[0]  # half way up the ramp a -> b
    assert z[half] == pytest.approx(5.0, abs=0.3)
    steer = back.columns["steering_flag"].astype(int)
    assert set(steer.tolist()) == {0, STR_LEFT}  # left turn at b, nothing elsewhere
    assert not back.columns["change_flag"].any()
    assert b"\n\n" not in wp.csv()
    assert wp.csv().endswith(b"\n")
