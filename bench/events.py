"""`smdt bench events`: event detection with the field rules (cloud/events/rules.py) beside
the paper's criteria alone, on the same seeds, trips, events and sensing (deploy/sim/paper.yaml
by default, E = 10): events detected, mean delay after they begin, engine events that no world
event explains per run, events still open at the end, and CAV users' encounters and travel
time. Each run is a `smdt sim run` in its own process; `--jobs` run side by side.

Beside them: how many events were ever within range of an RSU or a CAV user, and after how
long on average: what direct sight allows at best, whatever the rules.

Targets (issue 16): >= 90 % detected, mean delay <= 20 s, unexplained <= 0.24 per run.
"""

from __future__ import annotations

import argparse
import json
import math
import tempfile
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path
from typing import Any

import numpy as np

from smdt.sim.config import load_sim_config
from smdt.sim.run import RunSpec, run_isolated

PAPER = Path(__file__).resolve().parents[1] / "deploy" / "sim" / "paper.yaml"
TARGETS = {"detected_share": 0.90, "mean_delay_s": 20.0, "unexplained_per_run": 0.24}


def summary(bodies: list[dict[str, Any]]) -> dict[str, Any]:
    """Detection over runs: every world event counts once, every run's engine events too."""
    det = [b["detection"] for b in bodies]
    delays = [p["delay_s"] for d in det for p in d["per_event"] if p["detected"]]
    events = sum(d["world_events"] for d in det)
    rules: dict[str, int] = {}
    for d in det:
        for p in d["per_event"]:
            if p["detected"]:
                name = p.get("rule") or "paper"
                rules[name] = rules.get(name, 0) + 1
    seen = [p["in_view_after_s"] for d in det for p in d["per_event"]
            if not math.isnan(p.get("in_view_after_s", math.nan))]
    cav = [b["groups"]["cav"] for b in bodies]
    return {
        "runs": len(bodies),
        "world_events": events,
        "detected": len(delays),
        "detected_share": len(delays) / events if events else math.nan,
        "mean_delay_s": float(np.mean(delays)) if delays else math.nan,
        "in_view": len(seen),
        "mean_in_view_s": float(np.mean(seen)) if seen else math.nan,
        "unexplained_per_run": sum(d["unexplained_events"] for d in det) / max(len(det), 1),
        "open_at_end_per_run": sum(d["active_at_end"] for d in det) / max(len(det), 1),
        "cav_encounters_per_vehicle": float(np.mean([g["encounters_per_vehicle"] for g in cav])),
        "cav_travel_time_s": float(np.mean([g["mean_travel_time_s"] for g in cav])),
        "first_detected_by": dict(sorted(rules.items())),
    }


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(prog="smdt bench events", description=__doc__)
    parser.add_argument("--config", type=Path, default=PAPER)
    parser.add_argument("--events", type=int, default=10)
    parser.add_argument("--seeds", type=int, default=5, help="seeds seed .. seed + N - 1")
    parser.add_argument("--seed", type=int, help="first seed (default: the config's)")
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--out", type=Path, help="keep each run's results here (else a temp dir)")
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args(argv)
    base = load_sim_config(args.config)
    first = base.seed if args.seed is None else args.seed
    seeds = list(range(first, first + args.seeds))
    specs = [(rules, seed, RunSpec(base.with_run(events=args.events, seed=seed,
                                                 field_rules=rules)))
             for seed in seeds for rules in (True, False)]
    with tempfile.TemporaryDirectory(prefix="smdt-bench-events-") as tmp, \
            ThreadPoolExecutor(max(args.jobs, 1)) as pool:
        out_dir = args.out or Path(tmp)
        futures = [(rules, pool.submit(run_isolated, spec, out_dir / (
            f"s{seed}-{'rules' if rules else 'paper'}"))) for rules, seed, spec in specs]
        bodies = [(rules, f.result()) for rules, f in futures]
    out = {"config": str(args.config), "events": args.events, "seeds": seeds,
           "field_rules": summary([b for r, b in bodies if r]),
           "baseline_paper_criteria": summary([b for r, b in bodies if not r]),
           "targets": TARGETS}
    if args.json:
        print(json.dumps(out, indent=1))
        return 0
    print(f"{args.config.name}, E = {args.events}, seeds {seeds[0]}..{seeds[-1]} "
          f"({len(seeds)} runs each)")
    rows = [("events detected", "detected_share", "{:.1%}"),
            ("mean delay s", "mean_delay_s", "{:.1f}"),
            ("in a sensor's range", "in_view", "{:d}"),
            ("mean s until in range", "mean_in_view_s", "{:.1f}"),
            ("unexplained / run", "unexplained_per_run", "{:.2f}"),
            ("open at end / run", "open_at_end_per_run", "{:.2f}"),
            ("CAV encounters / veh", "cav_encounters_per_vehicle", "{:.3f}"),
            ("CAV travel time s", "cav_travel_time_s", "{:.1f}")]
    new, old = out["field_rules"], out["baseline_paper_criteria"]
    print(f"{'':<22}{'field rules':>14}{'paper only':>14}{'target':>10}")
    for label, key, fmt in rows:
        target = TARGETS.get(key)
        print(f"{label:<22}{fmt.format(new[key]):>14}{fmt.format(old[key]):>14}"
              f"{fmt.format(target) if target is not None else '':>10}")
    print(f"{'detected':<22}{new['detected']:>10}/{new['world_events']:<3}"
          f"{old['detected']:>10}/{old['world_events']:<3}")
    print(f"first detected by (field rules): {new['first_detected_by']}")
    return 0
