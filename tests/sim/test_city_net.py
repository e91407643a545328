"""The simulated city of deploy/sim/paper.yaml: netgenerate rebuilds the committed network
exactly, and it is what Table VI asks for (about 90 non-signalised junctions)."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import sumolib

from smdt import validate
from smdt.sim import cli
from smdt.sim.config import load_sim_config

SIM = Path(__file__).resolve().parents[2] / "deploy" / "sim"


def _body(path: Path) -> str:
    """The network file after netgenerate's header comment (it names the date and the path)."""
    text = path.read_text()
    return text[text.index("-->") + 3 :]


def test_regenerating_gives_the_committed_network(tmp_path: Path) -> None:
    out = tmp_path / "city.net.xml"
    subprocess.run([sys.executable, str(SIM / "build_city_net.py"), str(out)], check=True,
                   timeout=120, capture_output=True)
    assert _body(out) == _body(SIM / "city.net.xml")


def test_paper_config_uses_a_90_node_unsignalised_city() -> None:
    cfg = load_sim_config(SIM / "paper.yaml")
    assert cfg.network.net == SIM / "city.net.xml"
    net = sumolib.net.readNet(str(cfg.network.net))
    assert len(net.getNodes()) == 90
    assert {n.getType() for n in net.getNodes()} == {"priority"}
    assert not net.getTrafficLights()
    assert (cfg.demand.vehicles, cfg.demand.duration_s, cfg.sumo.step_s) == (300, 600, 1.0)
    assert (min(cfg.sweep.cav_users), max(cfg.sweep.cav_users)) == (10, 100)
    assert (min(cfg.sweep.events), max(cfg.sweep.events)) == (0, 10)


def test_congested_config_is_the_paper_with_three_times_the_demand() -> None:
    paper, congested = (load_sim_config(SIM / f"{name}.yaml") for name in ("paper", "congested"))
    assert congested.network == paper.network
    assert congested.demand.vehicles == 3 * paper.demand.vehicles
    assert congested.demand.duration_s == paper.demand.duration_s
    assert congested.events == paper.events
    assert congested.sensing == paper.sensing
    share = congested.cav_users / congested.demand.vehicles
    assert share == paper.cav_users / paper.demand.vehicles
    assert congested.sweep.events == paper.sweep.events


def test_validate_tells_a_simulation_config_from_a_deployment(capsys) -> None:
    assert validate.main([str(SIM / "congested.yaml")]) == 1
    assert "smdt sim validate" in capsys.readouterr().out
    assert cli.main(["validate", str(SIM / "congested.yaml")]) == 0
    assert capsys.readouterr().out.strip() == "ok"
