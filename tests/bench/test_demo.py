"""`smdt bench demo`'s own parts: the CPU hogs live exactly as long as the block, a demo run that
prints no summary is a failed run saying why, and the pass count and worst figures add up."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

from smdt.bench.demo import aggregate, hogs, run_demo, run_group


def _cpu_s(pid: int) -> float:
    fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")


def test_hogs_burn_cpu_until_the_block_ends(wait_until) -> None:
    with hogs(2) as procs:
        assert len(procs) == 2
        for proc in procs:  # each is busy: it gains CPU time while it lives
            assert proc.args == [sys.executable, "-c", "while 1: pass"]
            assert wait_until(lambda p=proc: _cpu_s(p.pid) >= 0.05, timeout=60)
            assert proc.poll() is None
    assert all(proc.poll() is not None for proc in procs)


def test_a_demo_that_prints_no_summary_is_a_failed_run(tmp_path: Path) -> None:
    run = run_demo(tmp_path / "out", ["--case", "7"])  # argparse refuses: exit 2, no JSON
    assert run["pass"] is False
    assert run["exit"] == 2
    assert "no JSON on stdout" in run["error"]
    assert "invalid choice" in run["error"]


def test_pass_counts_failed_checks_and_worst_figures() -> None:
    ok = {"pass": True, "exit": 0, "t_dt_max_ms": 120.0, "t_svc_max_ms": 700.0,
          "pdr_min": 1.0, "budget_ms": 911.1, "wall_s": 150.0,
          "cases": [{"case": 1, "checks": {"cav-1 given route-2": True}}]}
    bad = {"pass": False, "exit": 1, "t_dt_max_ms": 300.0, "t_svc_max_ms": 1200.0,
           "pdr_min": 0.97, "budget_ms": 911.1, "wall_s": 170.0,
           "cases": [{"case": 1, "checks": {"cav-1 given route-2": False},
                      "why": {"cav-1 given route-2": {"why": "the cloud gave route-1",
                                                      "log": []}}}]}
    none = {"pass": False, "exit": None, "error": "no end within 900 s", "wall_s": 900.0}
    out = aggregate([ok, bad, ok, none])
    assert (out["runs"], out["passed"]) == (4, 2)
    assert out["failed_checks"] == {
        "case 1: cav-1 given route-2": {"n": 1, "first": "the cloud gave route-1"},
        "the demo printed a summary": {"n": 1, "first": "no end within 900 s"}}
    assert (out["t_dt_worst_ms"], out["t_svc_worst_ms"]) == (300.0, 1200.0)
    assert out["t_svc_over_budget_runs"] == 1
    assert out["pdr_worst"] == 0.97
    assert out["baseline"]["budget_ms"] == 911.1


def test_a_run_cut_short_leaves_none_of_its_processes(wait_until) -> None:
    # a parent that starts a child and both outlive the timeout: as a demo and its daemons
    code = ("import subprocess, sys, time; "
            "child = subprocess.Popen([sys.executable, '-c', 'import time; time.sleep(600)']); "
            "print(child.pid, flush=True); time.sleep(600)")
    with pytest.raises(subprocess.TimeoutExpired):
        run_group([sys.executable, "-c", code], timeout=3.0)
    leftovers = subprocess.run(["pgrep", "-f", "time.sleep\\(600\\)"], capture_output=True,
                               text=True, check=False).stdout.split()
    assert leftovers == []


def test_a_finished_run_gives_its_output_and_exit_code() -> None:
    done = run_group([sys.executable, "-c", "import sys; print('out'); sys.exit(3)"], 60.0)
    assert (done.returncode, done.stdout.strip()) == (3, "out")


def test_tls_and_plain_side_by_side_with_what_tls_costs() -> None:
    from smdt.bench.demo import side_by_side, tls_cost

    def run(t_dt: float, t_svc: float) -> dict:
        return {"pass": True, "exit": 0, "t_dt_max_ms": t_dt, "t_svc_max_ms": t_svc,
                "pdr_min": 1.0, "budget_ms": 911.1, "wall_s": 150.0, "cases": []}

    tls = aggregate([run(130.0, 700.0), run(150.0, 760.0)])
    plain = aggregate([run(120.0, 650.0), run(125.0, 690.0)])
    cost = tls_cost(tls, plain)
    assert cost["t_svc_worst_ms"] == 70.0
    assert cost["t_dt_worst_ms"] == 25.0
    assert cost["t_svc_median_ms"] == 60.0  # 730 - 670
    table = side_by_side({"hogs": 0, "tls": tls, "plain": plain, "tls_cost": cost})
    row = next(line for line in table.splitlines() if line.startswith("t_svc_worst_ms"))
    assert row.split()[1:] == ["760.00", "690.00", "70.00"]
    assert "budget 911.1 ms" in table
