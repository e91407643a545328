"""`smdt sim run` (one SUMO evaluation run), `smdt sim sweep` (the paper's Fig. 10) and
`smdt sim validate` (a simulation YAML)."""

from __future__ import annotations

import argparse
import secrets
import sys
from pathlib import Path
from typing import Any

from smdt.errors import ConfigError
from smdt.sim.config import load_sim_config, users_for_share
from smdt.sim.view import ViewSpec

BASELINE_KEYS = ("groups", "sim_s", "wall_s", "teleports", "unfinished", "navigation")


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="smdt sim", description=__doc__)
    sub = parser.add_subparsers(dest="command", required=True)
    run = sub.add_parser("run", help="one run: DT navigation (or a baseline) in SUMO")
    run.add_argument("--config", required=True, type=Path, help="simulation YAML")
    run.add_argument("--net", type=Path, help="another .net.xml instead of the config's")
    share = run.add_mutually_exclusive_group()
    share.add_argument("--cav-share", type=float, help="share of vehicles that are CAV users")
    share.add_argument("--cav-users", type=int, help="number of CAV users")
    run.add_argument("--events", type=int, help="number of random events")
    run.add_argument("--seed", type=int)
    run.add_argument("--sensing", choices=("rsu+cav", "full"))
    run.add_argument("--field-rules", choices=("on", "off"),
                     help="the engine's field detection rules (cloud/events/rules.py); off: "
                          "only the paper's criteria (default: the config's cloud.field_rules)")
    run.add_argument("--baseline", choices=("rerouting", "static"),
                     help="run this baseline instead of the DT navigation")
    run.add_argument("--with-baselines", action="store_true",
                     help="also run both baselines in the same setup (own processes)")
    run.add_argument("--out", required=True, type=Path)
    run.add_argument("--view", action="store_true",
                     help="serve the live view of the run's engine (SUMO's ground truth faded "
                          "beneath) and pace the run to --view-speed; prints the URL")
    run.add_argument("--view-port", type=int, default=8090, help="the view's port (8090)")
    run.add_argument("--view-speed", type=float, default=1.0,
                     help="simulated seconds per wall second while the view is on")
    sw = sub.add_parser("sweep", help="Fig. 10's two sweeps over seeds, in parallel processes")
    sw.add_argument("--config", required=True, type=Path)
    sw.add_argument("--out", required=True, type=Path)
    sw.add_argument("--seeds", type=int, help="seeds per point (default: the config's)")
    sw.add_argument("--jobs", type=int, default=1, help="worker processes")
    sw.add_argument("--scheduler", metavar="ADDRESS",
                    help="run on this Dask distributed cluster (e.g. tcp://10.0.0.5:8786) "
                         "instead of local processes; --out must be on a shared file system")
    sw.add_argument("--report-only", action="store_true",
                    help="only rebuild the CSV, markdown and plots from finished runs")
    check = sub.add_parser("validate", help="check a simulation YAML: ok, or every problem")
    check.add_argument("file", type=Path)
    return parser


def _print_groups(title: str, body: dict[str, Any]) -> None:
    print(title)
    for name, g in body["groups"].items():
        print(f"  {name:<12} {g['vehicles']:4d} vehicles  travel time "
              f"{g['mean_travel_time_s']:7.1f} ± {g['travel_time_ci95_s']:5.1f} s  "
              f"encounters/vehicle {g['encounters_per_vehicle']:.3f}")


def _run(args: argparse.Namespace) -> int:
    base = load_sim_config(args.config)
    from smdt.sim.run import RunSpec, run_isolated, run_to  # noqa: PLC0415  (after the
    # config is known good: a bad one fails fast, before SUMO and the engine load)

    users = args.cav_users
    if args.cav_share is not None:
        users = users_for_share(args.cav_share, base.demand.vehicles)
    rules = None if args.field_rules is None else args.field_rules == "on"
    cfg = base.with_run(net=args.net, cav_users=users, events=args.events, seed=args.seed,
                        sensing=args.sensing, field_rules=rules)
    mode = args.baseline or "dt"
    baselines: dict[str, Any] = {}
    if args.with_baselines:
        for other in ("static", "rerouting"):
            if other != mode:
                body = run_isolated(RunSpec(cfg, mode=other), args.out / "baselines" / other)
                baselines[other] = {k: body[k] for k in BASELINE_KEYS}
    view = None
    if args.view:
        if mode != "dt":
            raise ConfigError("--view", [("", "the view shows the DT engine: not with --baseline")])
        if not 0 < args.view_speed <= 1e6 or not 0 < args.view_port < 65536:
            raise ConfigError("--view", [("", "--view-speed in (0, 1e6], --view-port 1..65535")])
        view = ViewSpec(args.view_port, secrets.token_urlsafe(24), speed=args.view_speed)
        # the operator asked for this URL: its token is a fresh one for this run only
        print(f"live view: {view.url}", file=sys.stderr, flush=True)
    body = run_to(RunSpec(cfg, mode=mode, view=view), args.out, extra={"baselines": baselines})
    _print_groups(f"{mode} ({body['sensing']}), seed {cfg.seed}, {cfg.cav_users} CAV users, "
                  f"{body['events']} events", body)
    for name, b in baselines.items():
        _print_groups(f"baseline {name}", b)
    if mode == "dt":
        c = body["compute"]
        print(f"cloud per step: monitoring {c['monitoring_ms']['mean']:.2f} ms "
              f"(max {c['monitoring_ms']['max']:.1f}), planning {c['planning_ms']['mean']:.3f} "
              f"ms (max {c['planning_ms']['max']:.1f})")
        d = body["detection"]
        print(f"events detected {d['detected']}/{d['world_events']}, mean delay "
              f"{d['mean_delay_s']:.1f} s, engine events no world event explains "
              f"{d['unexplained_events']}, open at the end {d['active_at_end']}")
    print(f"sim_s/wall_s: {body['sim_s']:.0f} s / {body['wall_s']:.2f} s = "
          f"{body['speedup']:.0f}x real time")
    print(f"wrote {args.out / 'results.json'} and {args.out / 'vehicles.csv'}")
    return 0


def _sweep(args: argparse.Namespace) -> int:
    from smdt.sim.report import write_report  # noqa: PLC0415  (matplotlib on demand)
    from smdt.sim.sweep import sweep  # noqa: PLC0415

    cfg = load_sim_config(args.config)
    failures: list[str] = []
    if not args.report_only:
        ran, failures = sweep(cfg, args.out, seeds=args.seeds, jobs=args.jobs,
                               scheduler=args.scheduler)
        if not ran and _report_is_current(args.out):
            print(f"{args.out / 'summary.md'} is up to date")
            return 1 if failures else 0
    for path in write_report(cfg, args.out):
        print(f"wrote {path}")
    return 1 if failures else 0


def _report_is_current(out: Path) -> bool:
    summary = out / "summary.md"
    results = [p.stat().st_mtime for p in (out / "runs").glob("*/results.json")]
    return summary.is_file() and summary.stat().st_mtime >= max(results, default=0.0)


def main(argv: list[str]) -> int:
    args = _parser().parse_args(argv)
    if args.command == "validate":
        try:
            load_sim_config(args.file)
        except ConfigError as err:
            print(err)  # one "FILE: PATH: MESSAGE" line per problem
            return 1
        print("ok")
        return 0
    return _run(args) if args.command == "run" else _sweep(args)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
