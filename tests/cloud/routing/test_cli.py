"""`smdt route` on real SUMO networks: the field, and one with a banned turn and '-' edge ids."""

from __future__ import annotations

import json
import subprocess
from pathlib import Path

import pytest

from smdt.cloud.routing.cli import main
from smdt.sumo_home import sumo_binary


@pytest.fixture(scope="module")
def field(deploy_dir: Path) -> str:
    return str(deploy_dir / "field.net.xml")


@pytest.fixture(scope="module")
def banned_turn_net(tmp_path_factory: pytest.TempPathFactory) -> str:
    d = tmp_path_factory.mktemp("net")
    (d / "n.nod.xml").write_text("""<nodes>
  <node id="n0" x="0" y="0"/><node id="n1" x="100" y="0"/><node id="n2" x="200" y="0"/>
  <node id="n3" x="100" y="100"/><node id="n4" x="200" y="100"/><node id="n5" x="300" y="0"/>
</nodes>""")
    (d / "e.edg.xml").write_text("""<edges>
  <edge id="-E1" from="n0" to="n1"/><edge id="E2" from="n1" to="n2"/>
  <edge id="E3" from="n1" to="n3"/><edge id="E4" from="n3" to="n4"/>
  <edge id="E5" from="n4" to="n2"/><edge id="E7" from="n2" to="n5"/>
</edges>""")
    # straight on at n1 is forbidden: a node graph would drive n0-n1-n2-n5 anyway
    (d / "c.con.xml").write_text('<connections><delete from="-E1" to="E2"/></connections>')
    out = d / "banned.net.xml"
    subprocess.run([sumo_binary("netconvert"), "--node-files", str(d / "n.nod.xml"),
                    "--edge-files", str(d / "e.edg.xml"), "--connection-files",
                    str(d / "c.con.xml"), "--no-turnarounds", "true", "-o", str(out)],
                   check=True, capture_output=True)
    return str(out)


def test_field_route_json(field: str, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["--net", field, "--from", "O2A", "--to", "C2E", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert list(out) == ["edges", "nodes", "length_m", "time_s"]
    assert out["edges"] == ["O2A", "A2B", "B2C", "C2E"]
    assert out["nodes"] == ["O", "A", "B", "C", "E"]
    assert out["time_s"] > out["length_m"] / 5.6  # 20 km/h and slower turns
    assert main(["--net", field, "--from=O2A", "--to=C2E", "--block-edge", "A2B", "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["edges"] == ["O2A", "A2D", "D2C", "C2E"]
    assert main(["--net", field, "--from", "O2A", "--to", "C2E", "--block-node", "B"]) == 0
    assert "A2D D2C" in capsys.readouterr().out


@pytest.mark.parametrize("argv", [
    ["--from", "NOPE", "--to", "C2E"], ["--from", "O2A", "--to", "C2E", "--block-node", "B,D"],
    ["--from", "O2A", "--to", "C2E", "--block-edge", "Z9"],
])
def test_field_route_errors_exit_2(field: str, argv: list[str],
                                  capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["--net", field, *argv]) == 2
    err = capsys.readouterr().err
    assert "NOPE" in err or "no route" in err or "Z9" in err


def test_turn_restrictions_and_dash_ids(banned_turn_net: str,
                                        capsys: pytest.CaptureFixture[str]) -> None:
    for argv in (["--from=-E1", "--to", "E7"], ["--from", "-E1", "--to", "E7"]):
        assert main(["--net", banned_turn_net, *argv, "--json"]) == 0
        out = json.loads(capsys.readouterr().out)
        assert out["edges"] == ["-E1", "E3", "E4", "E5", "E7"]
        assert out["nodes"] == ["n0", "n1", "n3", "n4", "n2", "n5"]
    assert main(["--net", banned_turn_net, "--from=-E1", "--to=E7", "--block-edge=E4"]) == 2
    assert "no route" in capsys.readouterr().err
