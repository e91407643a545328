"""`smdt demo` itself, as CI runs it: both proof-of-concept cases on real processes (the
cloud, three RSUs, two CAVs, radios, LiDARs and the SUMO world), JSON summary and report."""

from __future__ import annotations

import json
import sys
from pathlib import Path

import pytest

from smdt.bench.demo import hogs, run_demo, run_group

pytestmark = pytest.mark.slow


def test_both_cases_pass_through_smdt_demo(tmp_path: Path) -> None:
    out = tmp_path / "report"
    # its own process group: a run cut short ends every daemon it started, not only itself
    proc = run_group([sys.executable, "-m", "smdt.cli", "demo", "--json", "--out", str(out)],
                     timeout=280)
    assert proc.returncode == 0, proc.stderr[-4000:]
    report = json.loads(proc.stdout)
    # the field's transport: mutual TLS + access control with the run's own CA (the default)
    assert report["options"]["transport"] == "mutual TLS + access control"
    cases = {c["case"]: c for c in report["cases"]}
    assert cases[1]["pass"], report["cases"]
    assert cases[2]["pass"], report["cases"]
    assert cases[1]["route_given"] == "route-2"
    assert "cav-2" in cases[1]["detected_by"]
    assert cases[2]["route_given"] == "route-1"
    assert "rsu-3" in cases[2]["detected_by"]
    assert report["budget_ms"] == pytest.approx(911.1, abs=0.5)
    # T_svc beside its budget is a figure of the report, not a pass mark: it measures the host
    # as much as the system (a busy 2-core machine runs twelve processes here)
    assert report["t_svc_max_ms"] > 0
    assert report["t_dt_max_ms"] > 0
    stages = {row["stage"]: row for row in report["latency"]}
    assert all(stages[s]["n"] > 0 for s in ("I2C comm.", "V2C comm.", "Route loading"))
    assert (out / "report.md").is_file()
    assert (out / "case-1.png").is_file()
    assert (out / "case-2.png").stat().st_size > 10_000
    assert "case 1" in proc.stderr
    assert "arrives at the destination" in proc.stderr


@pytest.mark.timeout(600)
def test_case_1_passes_beside_two_cpu_hogs(tmp_path: Path) -> None:
    """The same demo with two CPU-bound processes beside it the whole time (issue 14): every
    check is read from what the parts recorded, not from a timing window, so it still passes;
    a failure prints which check failed and why."""
    with hogs(2):
        report = run_demo(tmp_path / "report", ["--case", "1"])
    assert "error" not in report, report.get("error")
    (case,) = report["cases"]
    assert case["pass"], (case["checks"], case.get("why"))
    assert report["exit"] == 0
    assert case["route_given"] == "route-2"
    assert case["pdr"]  # every source's delivery ratio is reported
