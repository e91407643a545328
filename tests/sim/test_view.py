"""`smdt sim run --view`: a real SUMO run (own process) serves the live view of its engine, with
its CAV users, their routes and SUMO's ground truth in the frames."""

from __future__ import annotations

import json
import threading
from pathlib import Path
from typing import Any

import pytest
import requests

from smdt.bound_ports import read_ports
from smdt.roadnet.sumo import load_roadnet
from smdt.sim.config import parse_sim_config
from smdt.sim.nets import grid_net
from smdt.sim.run import RunSpec, run_isolated
from smdt.sim.view import ViewSpec

pytestmark = [pytest.mark.slow, pytest.mark.timeout(240)]
TOKEN = "sim-view-token-0123456789"


def test_a_simulation_run_serves_its_engine_with_ground_truth(tmp_path: Path,
                                                              wait_until) -> None:
    net_path = grid_net(tmp_path / "grid.net.xml")
    net = load_roadnet(net_path)
    cfg = parse_sim_config({
        "network": {"net": str(net_path)},
        "demand": {"vehicles": 12, "duration_s": 60, "min_trip_m": 0, "end_s": 900},
        "cav_users": 6,
        "sensing": {"noise_m": 0.2, "dropout": 0.0, "rsu_nodes": ["C2"], "rsu_range_m": 60.0},
    })
    # port 0: the run's process binds the view and reports the port in its ports.json
    folder = tmp_path / "view.run"
    view = ViewSpec(0, TOKEN, speed=20.0, runtime_dir=folder)
    done: dict[str, Any] = {}
    run = threading.Thread(target=lambda: done.update(
        body=run_isolated(RunSpec(cfg, "dt", view=view), tmp_path / "run")), daemon=True)
    run.start()
    # SUMO and the engine load in the run's process first
    assert wait_until(lambda: read_ports(folder) is not None or not run.is_alive(), 120)
    bound = read_ports(folder)
    assert bound is not None, "the run's view never reported its port"
    assert int(bound["view"]) != 0
    url = f"http://127.0.0.1:{bound['view']}/view/stream"
    reply = requests.get(url, params={"token": TOKEN}, stream=True, timeout=30)
    assert requests.get(url, params={"token": "x" * 20}, timeout=10).status_code == 401
    net_msg, frame = None, None
    name = ""
    with reply:
        for line in reply.iter_lines(decode_unicode=True):
            if line.startswith("event: "):
                name = line[7:]
            elif line.startswith("data: "):
                msg = json.loads(line[6:])
                if name == "net":
                    net_msg = msg
                elif msg["cavs"] and any(c["route"] for c in msg["cavs"]) and msg["truth"]["x"]:
                    frame = msg
                    break
    assert net_msg is not None
    assert net_msg["links"]["ids"] == [str(i) for i in net.link_ids]
    assert [r["id"] for r in net_msg["rsus"]] == ["rsu-C2"]
    assert frame is not None
    # every CAV user is a vehicle SUMO has: its pose is one of the ground-truth points
    truth = set(zip(frame["truth"]["x"], frame["truth"]["y"], strict=True))
    for cav in frame["cavs"]:
        assert (round(cav["x"], 2), round(cav["y"], 2)) in truth
        assert all(0 <= i < net.n_links for i in cav["route"])
    assert len(frame["truth"]["x"]) >= len(frame["cavs"])
    run.join(180)
    assert done["body"]["groups"]["cav"]["vehicles"] == 6
