"""`smdt demo`: the field proof-of-concept of the paper's Section IV on this machine.

The cloud, three RSU daemons and two CAV daemons run as separate processes on loopback (zenoh
and HTTP), with fake radios, a SUMO world that drives the RSUs' fake RS80 LiDARs and the CAVs'
fake Autoware and CAN, for Case #1 (a pedestrian gathering seen by CAV #2: CAV #1 must be given
Route #2) and Case #2 (a parked car seen by RSU #3: CAV #1 must be given Route #1), each on
fresh processes. Every field link is mutual TLS with the generated access control (the run
makes its own CA; `--insecure` runs plain TCP/HTTP, with a warning). Prints the cases table
and the paper's Table VII from its own measurements, writes a report (markdown, one PNG per
case) and exits 0 only if every case run (both by default) passes.
"""

from __future__ import annotations

import argparse
import json
import secrets
import shutil
import sys
import tempfile
import time
from dataclasses import replace
from pathlib import Path
from typing import Any

from smdt.demo.cases import CASES
from smdt.demo.report import summary, text_tables, write_report
from smdt.demo.run import RunOptions, run_case
from smdt.errors import ConfigError


def _delay(text: str | None) -> tuple[float, float] | None:
    if not text:
        return None
    lo, _, hi = text.partition(",")
    try:
        pair = (float(lo), float(hi or lo))
    except ValueError:
        pair = (-1.0, -1.0)
    if not 0 <= pair[0] <= pair[1]:
        raise ConfigError("--v2c-delay-ms", [("", f"LO,HI in ms with 0 <= LO <= HI, not {text!r}")])
    return pair


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="smdt demo", description=__doc__.splitlines()[0])
    p.add_argument("--case", type=int, choices=sorted(CASES), action="append",
                   help="run only this case (repeatable; default: both)")
    p.add_argument("--out", type=Path, help="report folder (default: ./demo-report)")
    p.add_argument("--keep", action="store_true", help="keep the run folders (logs, configs)")
    p.add_argument("--json", action="store_true", help="print the summary as JSON on stdout")
    p.add_argument("--v2c-delay-ms", metavar="LO,HI", default="20,42",
                   help="one-way delay the radios add (uniform, ms; WiMAX-like by default; "
                        "'0' for none)")
    p.add_argument("--lidar-rpm", type=int, choices=(600, 1200), default=600,
                   help="RS80 spin (DIFOP rpm); 600 = 10 Hz frames")
    p.add_argument("--view", action="store_true",
                   help="serve the cloud's live view on one port through both cases and print "
                        "its URL (the page reconnects to each case's cloud)")
    p.add_argument("--view-port", type=int, default=0, metavar="PORT",
                   help="the live view's port (default 0: the first case's cloud binds one and "
                        "reports it, the later cases' clouds bind that one)")
    p.add_argument("--rsu-rate-hz", type=float, default=5.0,
                   help="frames an RSU detects per second (the others are skipped, counted)")
    p.add_argument("--insecure", action="store_true",
                   help="plain TCP/HTTP without access control (a lab comparison only; by "
                        "default every field link is mutual TLS + access control, with a CA "
                        "made in the run)")
    return p


def main(argv: list[str]) -> int:
    args = _parser().parse_args(argv)
    delay = _delay(args.v2c_delay_ms)
    if not 0 <= args.view_port <= 65535:
        raise ConfigError("--view-port", [("", f"0..65535, not {args.view_port}")])
    if args.insecure:
        print("WARNING: smdt demo --insecure: zenoh and HTTP run WITHOUT TLS or access control",
              file=sys.stderr, flush=True)
    view_port = args.view_port if args.view else None
    view_token = secrets.token_urlsafe(24) if args.view else ""
    options = RunOptions(lidar_rpm=args.lidar_rpm, rsu_rate_hz=args.rsu_rate_hz,
                         v2c_delay_ms=None if delay == (0.0, 0.0) else delay,
                         view_port=view_port, view_token=view_token,
                         tls=not args.insecure)
    out = (args.out or Path("demo-report")).resolve()
    out.mkdir(parents=True, exist_ok=True)
    runs = Path(tempfile.mkdtemp(prefix="smdt-demo-run-")) if not args.keep else out / "runs"

    def progress(line: str) -> None:
        print(line, file=sys.stderr, flush=True)

    # --view: the URL (its token is a fresh one for this run only) is printed by each case once
    # its cloud serves it; the page keeps one port and reconnects from case to case
    t0 = time.monotonic()
    results: list[dict[str, Any]] = []
    try:
        for number in sorted(set(args.case or CASES)):
            progress(f"== case {number}: {CASES[number].title}")
            results.append(run_case(CASES[number], runs / f"case-{number}", options, progress))
            if options.view_port == 0 and results[-1].get("view_port"):
                # the page keeps its URL: the later cases' clouds bind what this one got
                options = replace(options, view_port=int(results[-1]["view_port"]))
            verdict = "PASS" if results[-1]["pass"] else "FAIL"
            progress(f"== case {number}: {verdict} in {results[-1]['wall_s']:.1f} s")
    finally:
        if not args.keep:
            shutil.rmtree(runs, ignore_errors=True)
    wall = time.monotonic() - t0
    report = summary(results, wall_s=wall, options=options)
    try:
        write_report(out, results, report)
    except Exception as err:  # the summary is still printed: it says what the run measured
        report["report_error"] = f"{type(err).__name__}: {err}"
        report["pass"] = False
        progress(f"the report could not be written to {out}: {err}")
    if args.json:
        print(json.dumps(report, indent=2))
    else:
        print(text_tables(report))
        print(f"report: {out / 'report.md'}")
    return 0 if report["pass"] else 1
