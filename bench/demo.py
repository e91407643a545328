"""`smdt bench demo [--repeat N] [--hogs K] [--transport tls|plain|both] [--json]`: does the
demo pass every time, and on a busy host? Runs `smdt demo --json` N times in a row, each a fresh
process tree, with K CPU-bound processes (`python -c 'while 1: pass'`) running beside it the
whole time; prints the pass count, which checks failed how often (with the first reason given),
and the worst T_dt and T_svc of the runs beside the paper's figures and the 0.164 v_max service
budget.

The demo runs with mutual TLS and access control (its default). `--transport both` runs each
repeat twice, TLS then plain (`smdt demo --insecure`), alternating so that both see the same
host, and prints the two side by side with what TLS costs (TLS minus plain) in T_dt and T_svc.

The hogs are started here and ended here (by their pid); they run at the demo's own priority.
"""

from __future__ import annotations

import argparse
import contextlib
import json
import os
import signal
import statistics
import subprocess
import sys
import tempfile
import time
from collections.abc import Iterator, Sequence
from contextlib import contextmanager
from pathlib import Path
from typing import Any

from smdt.bench.output import print_fields

PAPER_T_DT_MS, PAPER_T_SVC_MS = 155.15, 810.59
HOG = "while 1: pass"
RUN_TIMEOUT_S = 900.0


@contextmanager
def hogs(count: int) -> Iterator[list[subprocess.Popen[bytes]]]:
    """`count` busy-looping Python processes for the duration of the block."""
    procs = [subprocess.Popen([sys.executable, "-c", HOG], stdin=subprocess.DEVNULL,
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
             for _ in range(count)]
    try:
        yield procs
    finally:
        for proc in procs:
            proc.kill()
        for proc in procs:
            proc.wait()


def run_group(cmd: Sequence[str], timeout: float) -> subprocess.CompletedProcess[str]:
    """`cmd` in a process group of its own; on timeout the whole group is ended (SIGTERM, then
    SIGKILL), so a demo cut short leaves none of its daemons behind to load the host, then
    TimeoutExpired is raised as subprocess.run would."""
    proc = subprocess.Popen(list(cmd), stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            start_new_session=True)
    try:
        out, err = proc.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        for sig, grace in ((signal.SIGTERM, 15.0), (signal.SIGKILL, 5.0)):
            try:
                os.killpg(proc.pid, sig)
            except ProcessLookupError:
                break
            try:
                proc.communicate(timeout=grace)
                break
            except subprocess.TimeoutExpired:
                continue
        raise
    finally:
        with contextlib.suppress(ProcessLookupError):  # members may outlive their leader
            os.killpg(proc.pid, signal.SIGKILL)
    return subprocess.CompletedProcess(proc.args, proc.returncode, out, err)


def run_demo(out: Path, extra: Sequence[str] = ()) -> dict[str, Any]:
    """One `smdt demo --json` run: its summary (or why there is none) and its exit code."""
    t0 = time.monotonic()
    try:
        proc = run_group([sys.executable, "-m", "smdt.cli", "demo", "--json", "--out", str(out),
                          *extra], RUN_TIMEOUT_S)
    except subprocess.TimeoutExpired:
        return {"pass": False, "exit": None, "error": f"no end within {RUN_TIMEOUT_S:.0f} s",
                "wall_s": time.monotonic() - t0}
    try:
        report = json.loads(proc.stdout)
    except ValueError:
        return {"pass": False, "exit": proc.returncode, "error": "no JSON on stdout: "
                + proc.stderr.strip()[-600:], "wall_s": time.monotonic() - t0}
    report["exit"] = proc.returncode
    return report


def aggregate(runs: list[dict[str, Any]]) -> dict[str, Any]:
    """Pass count, failed checks (how often, the first reason), worst T_dt / T_svc / PDR."""
    failed: dict[str, dict[str, Any]] = {}
    for run in runs:
        if "error" in run:
            row = failed.setdefault("the demo printed a summary", {"n": 0, "first": run["error"]})
            row["n"] += 1
        for case in run.get("cases", []):
            for check, ok in case.get("checks", {}).items():
                if ok:
                    continue
                why = case.get("why", {}).get(check, {}).get("why", "")
                row = failed.setdefault(f"case {case['case']}: {check}", {"n": 0, "first": why})
                row["n"] += 1
    t_dt = [r["t_dt_max_ms"] for r in runs if r.get("t_dt_max_ms")]
    t_svc = [r["t_svc_max_ms"] for r in runs if r.get("t_svc_max_ms")]
    pdr = [r["pdr_min"] for r in runs if r.get("pdr_min") is not None]
    budget = next((r["budget_ms"] for r in runs if "budget_ms" in r), None)
    return {
        "runs": len(runs),
        "passed": sum(1 for r in runs if r.get("pass") and r.get("exit") == 0),
        "failed_checks": failed,
        "t_dt_worst_ms": max(t_dt) if t_dt else None,
        "t_svc_worst_ms": max(t_svc) if t_svc else None,
        "t_svc_median_ms": float(statistics.median(t_svc)) if t_svc else None,
        "t_dt_median_ms": float(statistics.median(t_dt)) if t_dt else None,
        "t_svc_over_budget_runs": sum(1 for v in t_svc if budget is not None and v > budget),
        "pdr_worst": min(pdr) if pdr else None,
        "wall_s_per_run": [round(r.get("wall_s", 0.0), 1) for r in runs],
        "baseline": {"paper_t_dt_max_ms": PAPER_T_DT_MS, "paper_t_svc_max_ms": PAPER_T_SVC_MS,
                     "budget_ms": budget},
    }


TRANSPORTS = {"tls": [], "plain": ["--insecure"]}
COMPARED = ("passed", "runs", "t_dt_worst_ms", "t_dt_median_ms", "t_svc_worst_ms",
            "t_svc_median_ms", "t_svc_over_budget_runs", "pdr_worst")


def tls_cost(tls: dict[str, Any], plain: dict[str, Any]) -> dict[str, float | None]:
    """TLS minus plain for each figure both transports measured."""
    out: dict[str, float | None] = {}
    for key in ("t_dt_worst_ms", "t_dt_median_ms", "t_svc_worst_ms", "t_svc_median_ms"):
        a, b = tls.get(key), plain.get(key)
        out[key] = round(a - b, 2) if a is not None and b is not None else None
    return out


def side_by_side(out: dict[str, Any]) -> str:
    """The TLS and plain aggregates as one table, with the cost column."""
    lines = [f"{'':<24}{'mutual TLS + ACL':>18}{'plain (insecure)':>18}{'TLS - plain':>13}"]
    for key in COMPARED:
        cost = out["tls_cost"].get(key)
        lines.append(f"{key:<24}{_cell(out['tls'].get(key)):>18}"
                     f"{_cell(out['plain'].get(key)):>18}{_cell(cost):>13}")
    base = out["tls"]["baseline"]
    lines.append(f"baseline: paper T_dt max {base['paper_t_dt_max_ms']} ms, T_svc max "
                 f"{base['paper_t_svc_max_ms']} ms; budget {base['budget_ms'] or 0:.1f} ms; "
                 f"{out['hogs']} hogs")
    for name in ("tls", "plain"):
        for check, row in out[name]["failed_checks"].items():
            lines.append(f"{name}: {check} failed {row['n']}x: {row['first']}")
    return "\n".join(lines)


def _cell(value: Any) -> str:
    if value is None:
        return "-"
    return f"{value:.2f}" if isinstance(value, float) else str(value)


def main(argv: Sequence[str]) -> int:
    parser = argparse.ArgumentParser(prog="smdt bench demo", description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=10, help="demo runs in a row (default 10)")
    parser.add_argument("--hogs", type=int, default=0,
                        help="CPU-bound processes running beside every run (default 0)")
    parser.add_argument("--case", type=int, action="append", help="only this case (repeatable)")
    parser.add_argument("--transport", choices=("tls", "plain", "both"), default="tls",
                        help="mutual TLS + access control (the demo's default), plain "
                             "(`smdt demo --insecure`), or both alternating, side by side")
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args(argv)
    if args.repeat < 1 or args.hogs < 0:
        parser.error("--repeat must be at least 1 and --hogs at least 0")
    extra = [a for n in (args.case or []) for a in ("--case", str(n))]
    names = ["tls", "plain"] if args.transport == "both" else [args.transport]
    runs: dict[str, list[dict[str, Any]]] = {name: [] for name in names}
    with tempfile.TemporaryDirectory(prefix="smdt-bench-demo-") as tmp, hogs(args.hogs):
        for i in range(args.repeat):
            for name in names:  # alternating: both transports see the same host
                run = run_demo(Path(tmp) / f"run-{i}-{name}", extra + TRANSPORTS[name])
                runs[name].append(run)
                verdict = "pass" if run.get("pass") and run.get("exit") == 0 else "FAIL"
                print(f"run {i + 1}/{args.repeat} {name} ({args.hogs} hogs): {verdict}, T_dt "
                      f"{run.get('t_dt_max_ms')} ms, T_svc {run.get('t_svc_max_ms')} ms",
                      file=sys.stderr, flush=True)
    if args.transport == "both":
        out: dict[str, Any] = {"hogs": args.hogs, "tls": aggregate(runs["tls"]),
                               "plain": aggregate(runs["plain"])}
        out["tls_cost"] = tls_cost(out["tls"], out["plain"])
        ok = all(out[n]["passed"] == out[n]["runs"] for n in names)
        print(json.dumps(out) if args.json else side_by_side(out))
        return 0 if ok else 1
    out = {"hogs": args.hogs, "transport": args.transport, **aggregate(runs[args.transport])}
    if args.json:
        print(json.dumps(out))
    else:
        print_fields(out, as_json=False, width=24)
    return 0 if out["passed"] == out["runs"] else 1
