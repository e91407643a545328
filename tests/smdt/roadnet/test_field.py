"""The paper's field as a SUMO network: rebuilt from its sources, its two PoC routes."""

from __future__ import annotations

import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest
import sumolib

from smdt.roadnet.net import RoadNet
from smdt.sumo_home import sumo_binary

ROUTE_1 = ["O2A", "A2B", "B2C", "C2E"]
ROUTE_2 = ["O2A", "A2D", "D2C", "C2E"]
ORIGIN_BEFORE_END = 15.0  # the PoC origin: 15 m before O2A's stop line at A
DEST_BEFORE_END = 4.0  # the destination: 4 m before C2E's end


def _poc_length(net: RoadNet, edges: list[str]) -> float:
    links = [net.link(e) for e in edges]
    start = float(net.link_length[links[0]]) - ORIGIN_BEFORE_END
    end = float(net.link_length[links[-1]]) - DEST_BEFORE_END
    return net.route_length(links, start, end)


def _summary(path: Path) -> tuple[dict[str, float], set[tuple[object, ...]]]:
    net = sumolib.net.readNet(str(path))
    lengths = {e.getID(): e.getLength() for e in net.getEdges()}
    conns = {
        (
            c.getFrom().getID(),
            c.getTo().getID(),
            c.getFromLane().getIndex(),
            c.getToLane().getIndex(),
            c.getDirection(),
        )
        for e in net.getEdges()
        for per_edge in e.getOutgoing().values()
        for c in per_edge
    }
    return lengths, conns


def test_committed_net_is_built_from_the_sources(tmp_path: Path, deploy_dir: Path) -> None:
    out = tmp_path / "field.net.xml"
    subprocess.run(
        [sys.executable, str(deploy_dir / "build_field_net.py"), str(out)], check=True, timeout=120
    )
    built_lengths, built_conns = _summary(out)
    committed_lengths, committed_conns = _summary(deploy_dir / "field.net.xml")
    assert built_lengths.keys() == committed_lengths.keys()
    for edge, length in committed_lengths.items():
        assert built_lengths[edge] == pytest.approx(length, abs=0.01), edge
    assert built_conns == committed_conns


def test_field_layout(field_net: RoadNet, deploy_dir: Path) -> None:
    assert field_net.lefthand
    assert sorted(field_net.node_ids) == ["A", "B", "C", "D", "E", "O"]
    pairs = ["OA", "AB", "BC", "AD", "DC", "CE"]
    assert sorted(field_net.link_ids) == sorted(
        f"{a}2{b}" for a, b in pairs for a, b in ((a, b), (b, a))
    )
    assert field_net.node_xy[field_net.node("A")].tolist() == [0.0, 0.0]
    assert field_net.link_v_free == pytest.approx(20 / 3.6, abs=0.01)
    assert (field_net.link_lanes == 1).all()
    root = ET.parse(deploy_dir / "field.net.xml").getroot()
    assert {j.get("type") for j in root.iter("junction")} <= {"priority", "dead_end", "internal"}
    assert not list(root.iter("tlLogic"))


@pytest.mark.parametrize(
    ("edges", "paper_length", "turns"),
    [(ROUTE_1, 206.0, ["s", "l", "r"]), (ROUTE_2, 210.0, ["l", "r", "s"])],
)
def test_poc_routes(
    field_net: RoadNet, edges: list[str], paper_length: float, turns: list[str]
) -> None:
    links = [field_net.link(e) for e in edges]
    conns = field_net.connection(links[:-1], links[1:])
    assert (conns >= 0).all()
    assert field_net.conn_dir[conns].tolist() == turns
    assert _poc_length(field_net, edges) == pytest.approx(paper_length, abs=2.0)


def test_route_1_is_the_free_flow_fastest(field_net: RoadNet, deploy_dir: Path) -> None:
    def free_flow_time(edges: list[str]) -> float:
        links = [field_net.link(e) for e in edges]
        conns = field_net.connection(links[:-1], links[1:])
        drive = field_net.link_length[links] / field_net.link_v_free[links]
        return float(drive.sum() + field_net.conn_via_time[conns].sum())

    assert free_flow_time(ROUTE_1) < free_flow_time(ROUTE_2)
    net = sumolib.net.readNet(str(deploy_dir / "field.net.xml"), withInternal=True)
    path, _ = net.getFastestPath(net.getEdge("O2A"), net.getEdge("C2E"))
    assert [e.getID() for e in path] == ROUTE_1


def test_sumo_drives_both_routes_with_the_same_lengths(field_net: RoadNet, deploy_dir: Path,
                                                       tmp_path: Path) -> None:
    depart = float(field_net.link_length[field_net.link("O2A")]) - ORIGIN_BEFORE_END
    arrive = float(field_net.link_length[field_net.link("C2E")]) - DEST_BEFORE_END
    vehicles = "".join(
        f'<vehicle id="r{i}" depart="{100 * i}" departPos="{depart:.2f}" departSpeed="0" '
        f'arrivalPos="{arrive:.2f}"><route edges="{" ".join(edges)}"/></vehicle>'
        for i, edges in enumerate((ROUTE_1, ROUTE_2), start=1)
    )
    (tmp_path / "poc.rou.xml").write_text(f"<routes>{vehicles}</routes>")
    subprocess.run(
        [
            sumo_binary("sumo"),
            "-n",
            str(deploy_dir / "field.net.xml"),
            "-r",
            str(tmp_path / "poc.rou.xml"),
            "--tripinfo-output",
            str(tmp_path / "trips.xml"),
            "--no-step-log",
            "--end",
            "400",
        ],
        check=True,
        capture_output=True,
        timeout=60,
    )
    trips = {t.get("id"): t for t in ET.parse(tmp_path / "trips.xml").getroot().iter("tripinfo")}
    assert set(trips) == {"r1", "r2"}
    for vid, edges in (("r1", ROUTE_1), ("r2", ROUTE_2)):
        assert float(trips[vid].get("routeLength")) == pytest.approx(
            _poc_length(field_net, edges), abs=0.05
        )
