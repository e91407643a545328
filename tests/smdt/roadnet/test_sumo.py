"""Loading SUMO networks into RoadNet arrays: a real city net checked against sumolib."""

from __future__ import annotations

import gzip
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest
import sumolib

from smdt.errors import RoadNetError
from smdt.roadnet.net import RoadNet
from smdt.roadnet.sumo import load_roadnet
from smdt.sumo_home import sumo_binary, sumo_tools_dir

BS3D = sumo_tools_dir() / "game" / "bs3d" / "bs.net.xml"


@pytest.fixture(scope="module")
def city_sumolib(city_file: Path) -> sumolib.net.Net:
    return sumolib.net.readNet(str(city_file), withInternal=True)


def _car_lanes(edge: sumolib.net.edge.Edge) -> list[sumolib.net.lane.Lane]:
    return [lane for lane in edge.getLanes() if lane.allows("passenger")]


def _check_csr(ptr: np.ndarray, owner: np.ndarray, n: int) -> None:
    assert ptr.shape == (n + 1,)
    assert ptr[0] == 0
    assert ptr[-1] == owner.size
    assert (np.diff(ptr) >= 0).all()
    for i in range(n):
        assert (owner[ptr[i] : ptr[i + 1]] == i).all()


@pytest.fixture(scope="module")
def bs3d() -> RoadNet:
    return load_roadnet(BS3D)


@pytest.mark.parametrize("which", ["field_net", "city", "bs3d"])
def test_arrays_are_consistent(request: pytest.FixtureRequest, which: str) -> None:
    net: RoadNet = request.getfixturevalue(which)
    n, m, c = net.n_nodes, net.n_links, net.n_conns
    assert net.node_xy.shape == (n, 2)
    for name in ("conn_from", "conn_to", "conn_dir", "conn_via_length", "conn_via_time"):
        assert getattr(net, name).shape == (c,), name
    for name in ("link_from", "link_to", "link_length", "link_lanes", "link_v_free", "link_k_max"):
        assert getattr(net, name).shape == (m,), name
    assert net.link_from.max() < n
    assert net.link_to.max() < n
    _check_csr(net.out_ptr, net.link_from[net.out_links], n)
    assert sorted(net.out_links.tolist()) == list(range(m))
    _check_csr(net.succ_ptr, net.conn_from, m)
    keys = net.conn_from.astype(np.int64) * m + net.conn_to
    assert (np.diff(keys) > 0).all()  # sorted, one connection per pair of links
    # a connection joins a link's end node to the next link's start node
    assert (net.link_to[net.conn_from] == net.link_from[net.conn_to]).all()
    assert (net.lane_link[net.link_lane] == np.arange(m)).all()
    assert ((net.lane_link >= 0) != (net.lane_conn >= 0)).all()
    has_via = net.conn_lane >= 0
    assert (net.lane_conn[net.conn_lane[has_via]] == np.flatnonzero(has_via)).all()
    assert net.lane_ptr[-1] == len(net.lane_xy)
    assert (np.diff(net.lane_ptr) >= 2).all()
    assert net.link_k_max == pytest.approx(net.link_lanes / 7.5)
    assert set(net.conn_dir.tolist()) <= set("slrLRtT")
    with pytest.raises(ValueError, match="read-only"):
        net.link_length[0] = 1.0


def test_city_links_agree_with_sumolib(city: RoadNet, city_sumolib: sumolib.net.Net) -> None:
    edges = [e for e in city_sumolib.getEdges(withInternal=False) if _car_lanes(e)]
    assert len(edges) > 500
    assert sorted(city.link_ids.tolist()) == sorted(e.getID() for e in edges)
    for edge in edges:
        i = city.link(edge.getID())
        lanes = _car_lanes(edge)
        assert city.link_length[i] == pytest.approx(edge.getLength(), abs=1e-9)
        assert city.node_ids[city.link_from[i]] == edge.getFromNode().getID()
        assert city.node_ids[city.link_to[i]] == edge.getToNode().getID()
        assert city.link_lanes[i] == len(lanes)
        assert city.link_v_free[i] == max(lane.getSpeed() for lane in lanes)
        assert city.lane_ids[city.link_lane[i]] == lanes[0].getID()
        assert city.link_shape(i) == pytest.approx(np.array(lanes[0].getShape()))


def test_city_connections_agree_with_sumolib(city: RoadNet, city_sumolib: sumolib.net.Net) -> None:
    expected: dict[tuple[str, str], list[sumolib.net.connection.Connection]] = {}
    for edge in city_sumolib.getEdges(withInternal=False):
        for lane in _car_lanes(edge):
            for conn in lane.getOutgoing():
                if conn.getToLane().allows("passenger") and conn.allows("passenger"):
                    pair = (edge.getID(), conn.getTo().getID())
                    expected.setdefault(pair, []).append(conn)
    got = {
        (city.link_ids[f], city.link_ids[t]): c
        for c, (f, t) in enumerate(zip(city.conn_from, city.conn_to, strict=True))
    }
    assert got.keys() == expected.keys()
    for pair, c in got.items():
        _, via_length = city_sumolib.getInternalPath(expected[pair])
        assert city.conn_via_length[c] == pytest.approx(via_length, abs=1e-9), pair
        assert city.conn_dir[c] in {conn.getDirection() for conn in expected[pair]}


def test_lookups(city: RoadNet) -> None:
    minus = [e for e in city.link_ids if e.startswith("-")]
    assert minus, "the city net should have edge ids that begin with '-'"
    for edge in minus[:20]:
        assert city.link_ids[city.link(edge)] == edge
    junction = str(city.node_ids[7])
    assert city.node(junction) == 7
    with pytest.raises(RoadNetError, match="no drivable edge 'nope'"):
        city.link("nope")
    with pytest.raises(RoadNetError, match="no junction"):
        city.node("nope")
    i = city.link(minus[0])
    assert set(city.successors(i).tolist()) == {
        int(t) for f, t in zip(city.conn_from, city.conn_to, strict=True) if f == i
    }
    assert city.connection(i, 10**6).item() == -1


def test_options(tmp_path: Path, deploy_dir: Path, city_file: Path) -> None:
    field = deploy_dir / "field.net.xml"
    everything = load_roadnet(city_file, vclass=None)
    assert everything.n_links == len(sumolib.net.readNet(str(city_file)).getEdges())
    assert load_roadnet(field, jam_density=0.2).link_k_max == pytest.approx(0.2)
    slow = load_roadnet(field, v_free=3.0)
    assert (slow.link_v_free == 3.0).all()
    one = load_roadnet(field, v_free={"A2B": 2.0})
    assert one.link_v_free[one.link("A2B")] == 2.0
    assert one.link_v_free[one.link("B2A")] == pytest.approx(5.56)
    with pytest.raises(RoadNetError, match="lacks"):
        load_roadnet(field, v_free={"Z2Z": 2.0})
    with pytest.raises(RoadNetError, match="positive"):
        load_roadnet(field, v_free=0.0)
    with pytest.raises(RoadNetError, match="jam density"):
        load_roadnet(field, jam_density=0.0)
    packed = tmp_path / "field.net.xml.gz"
    with field.open("rb") as src, gzip.open(packed, "wb") as dst:
        shutil.copyfileobj(src, dst)
    again = load_roadnet(packed)
    assert again.link_ids.tolist() == load_roadnet(field).link_ids.tolist()
    assert again.lefthand


def test_a_single_road_without_connections(tmp_path: Path) -> None:
    (tmp_path / "one.nod.xml").write_text(
        '<nodes><node id="a" x="0" y="0"/><node id="b" x="80" y="0"/></nodes>'
    )
    (tmp_path / "one.edg.xml").write_text(
        '<edges><edge id="-a2b" from="a" to="b" numLanes="2" speed="10"/></edges>'
    )
    net_file = tmp_path / "one.net.xml"
    subprocess.run(
        [sumo_binary("netconvert"), "-n", "one.nod.xml", "-e", "one.edg.xml", "-o", net_file.name],
        cwd=tmp_path,
        check=True,
        capture_output=True,
        timeout=60,
    )
    net = load_roadnet(net_file)
    assert (net.n_nodes, net.n_links, net.n_conns) == (2, 1, 0)
    i = net.link("-a2b")
    assert net.link_lanes[i] == 2
    assert net.link_k_max[i] == pytest.approx(2 / 7.5)
    assert not net.lefthand
    assert net.successors(i).size == 0
    assert net.connection(i, i).item() == -1
    assert net.route_length([i], 10.0, 30.0) == pytest.approx(20.0)
    with pytest.raises(RoadNetError, match="no connection from '-a2b' to '-a2b'"):
        net.route_length([i, i])
    with pytest.raises(RoadNetError, match="at least one link"):
        net.route_length([])


def _net_xml(body: str) -> str:
    return f'<?xml version="1.0"?>\n<net version="1.20">\n{body}\n</net>\n'


@pytest.mark.parametrize(
    ("content", "reason"),
    [
        (None, "no such file"),
        ("this is not xml <<<", "not a readable SUMO network"),
        ('<?xml version="1.0"?><routes/>', "root element is <routes>"),
        (_net_xml(""), "no edge that passenger vehicles may drive"),
        (
            _net_xml(
                '<edge id="walk" from="a" to="b"><lane id="walk_0" index="0" allow="pedestrian" '
                'speed="1.0" length="10.0" shape="0,0 10,0"/></edge>'
                '<junction id="a" type="dead_end" x="0" y="0" incLanes="" intLanes=""/>'
                '<junction id="b" type="dead_end" x="10" y="0" incLanes="walk_0" intLanes=""/>'
            ),
            "no edge that passenger vehicles may drive",
        ),
        (_net_xml('<edge id="x" from="a" to="b"><lane id="x_0"/></edge>'), "not a readable"),
    ],
    ids=["missing", "garbage", "not-a-net", "empty", "sidewalk-only", "broken-lane"],
)
def test_bad_files_name_the_file(tmp_path: Path, content: str | None, reason: str) -> None:
    path = tmp_path / "bad.net.xml"
    if content is not None:
        path.write_text(content)
    with pytest.raises(RoadNetError, match=reason) as info:
        load_roadnet(path)
    assert info.value.file == str(path)
    assert str(path) in str(info.value)
