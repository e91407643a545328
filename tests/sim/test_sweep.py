"""`smdt sim run` and `smdt sim sweep` as real processes on a tiny setup: the files they promise,
resuming a finished sweep, and clear errors for a bad config."""

from __future__ import annotations

import csv
import json
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from smdt.sim.nets import grid_net

PNG = b"\x89PNG\r\n\x1a\n"


def smdt(*args: str | Path) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", "smdt.cli", *map(str, args)],
                          capture_output=True, text=True, timeout=240, check=False)


@pytest.fixture(scope="module")
def tiny(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A 4 x 4 grid, 16 vehicles over 60 s, one event; the sweep is two runs."""
    base = tmp_path_factory.mktemp("tiny")
    grid_net(base / "grid.net.xml", number=4)
    doc = {
        "name": "tiny", "seed": 3, "network": {"net": "grid.net.xml"},
        "demand": {"vehicles": 16, "duration_s": 60, "min_trip_m": 100, "end_s": 500},
        "cav_users": 4,
        "events": {"count": 1, "start_s": [5, 20], "duration_s": [60, 90]},
        "sweep": {"cav_users": [4], "events_at": 1, "events": [1], "users_at": 4, "seeds": 1,
                  "modes": ["dt", "static"], "full_sensing": {"cav_users": [], "events": []}},
    }
    path = base / "tiny.yaml"
    path.write_text(yaml.safe_dump(doc))
    return path


def test_run_writes_results_and_vehicles_with_baselines(tiny: Path, tmp_path: Path) -> None:
    done = smdt("sim", "run", "--config", tiny, "--cav-share", "0.25", "--events", "1",
                "--seed", "4", "--with-baselines", "--out", tmp_path / "run")
    assert done.returncode == 0, done.stderr
    assert "x real time" in done.stdout
    body = json.loads((tmp_path / "run" / "results.json").read_text())
    for group in ("cav", "unconnected", "all"):
        g = body["groups"][group]
        assert {"vehicles", "mean_travel_time_s", "encounters_per_vehicle"} <= set(g)
    assert body["groups"]["cav"]["vehicles"] == 4
    assert body["groups"]["all"]["vehicles"] == 16
    assert set(body["baselines"]) == {"static", "rerouting"}
    assert body["baselines"]["rerouting"]["groups"]["cav"]["vehicles"] == 4
    assert body["sim_s"] > 60
    assert body["wall_s"] > 0
    assert body["config"]["seed"] == 4
    with (tmp_path / "run" / "vehicles.csv").open() as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == 16
    assert sum(r["group"] == "cav" for r in rows) == 4


def test_sweep_of_two_tiny_runs_writes_tables_and_plots_and_resumes(tiny: Path,
                                                                  tmp_path: Path) -> None:
    out = tmp_path / "sweep"
    done = smdt("sim", "sweep", "--config", tiny, "--out", out, "--jobs", "2")
    assert done.returncode == 0, done.stderr
    assert "2 runs, 0 already done" in done.stderr
    assert "2/2 runs" in done.stderr  # the progress bar
    runs = sorted(p.name for p in (out / "runs").iterdir())
    assert runs == ["dt-rsucav-u004-e01-s003", "static-u004-e01-s003"]
    for name in runs:
        body = json.loads((out / "runs" / name / "results.json").read_text())
        assert body["run_key"] == name
        assert body["config"]["seed"] == 3
    with (out / "sweep.csv").open() as f:
        assert len(list(csv.DictReader(f))) == 6  # 2 runs x 3 groups
    summary = (out / "summary.md").read_text()
    assert "(a) travel time" in summary
    assert "DT navigation: CAV users" in summary
    for panel in "abcd":
        assert (out / f"fig10{panel}.png").read_bytes()[:8] == PNG
    assert (out / "fig10.png").stat().st_size > 10_000
    # another name and the grid's modes in another order: the same runs, already done
    doc = yaml.safe_load(tiny.read_text())
    doc["name"], doc["sweep"]["modes"] = "renamed", ["static", "dt"]
    renamed = tiny.with_name("renamed.yaml")
    renamed.write_text(yaml.safe_dump(doc))
    again = smdt("sim", "sweep", "--config", renamed, "--out", out, "--jobs", "2")
    assert again.returncode == 0, again.stderr
    assert "2 runs, 2 already done" in again.stderr
    assert "up to date" in again.stdout


def test_bad_config_names_the_field(tiny: Path, tmp_path: Path) -> None:
    doc = yaml.safe_load(tiny.read_text())
    doc["events"]["duration_s"] = [90, 60]
    doc["sensing"] = {"rsu_range": 40}
    doc["network"]["net"] = str(tiny.parent / "grid.net.xml")
    bad = tmp_path / "bad.yaml"
    bad.write_text(yaml.safe_dump(doc))
    done = smdt("sim", "run", "--config", bad, "--out", tmp_path / "x")
    assert done.returncode == 2
    assert "events.duration_s" in done.stderr
    assert "sensing.rsu_range" in done.stderr
    assert "Traceback" not in done.stderr


def test_sweep_on_a_dask_cluster_writes_the_same_runs_and_resumes_locally(
        tiny: Path, tmp_path: Path) -> None:
    from distributed import LocalCluster

    out = tmp_path / "sweep"
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                      dashboard_address=None) as cluster:
        done = smdt("sim", "sweep", "--config", tiny, "--out", out, "--scheduler",
                    cluster.scheduler_address)
    assert done.returncode == 0, done.stderr
    assert "2 runs, 0 already done" in done.stderr
    assert "2/2 runs" in done.stderr  # the same progress bar
    for name in ("dt-rsucav-u004-e01-s003", "static-u004-e01-s003"):
        body = json.loads((out / "runs" / name / "results.json").read_text())
        assert body["run_key"] == name
    assert (out / "summary.md").is_file()
    again = smdt("sim", "sweep", "--config", tiny, "--out", out, "--jobs", "1")
    assert again.returncode == 0, again.stderr
    assert "2 runs, 2 already done" in again.stderr  # the cluster's runs count as done
