"""`smdt bench sim`: one paper-scale SUMO run (600 s, 300 vehicles) with the DT engine in the
loop, beside the same run without it (every vehicle on its static route: SUMO alone), each in
its own process. Prints wall time, simulated time and the real-time factor (target >= 50x).

Wall times include loading the network and building the engine. The machine is shared: read
the figures as their order of magnitude, and rerun with --repeat for the best of a few.
"""

from __future__ import annotations

import argparse
import json
import tempfile
from pathlib import Path
from typing import Any

from smdt.sim.config import load_sim_config
from smdt.sim.run import RunSpec, run_isolated

PAPER = Path(__file__).resolve().parents[1] / "deploy" / "sim" / "paper.yaml"
TARGET = 50.0


def _best(spec: RunSpec, repeat: int) -> dict[str, Any]:
    runs = []
    for _ in range(repeat):
        with tempfile.TemporaryDirectory(prefix="smdt-bench-sim-") as out:
            runs.append(run_isolated(spec, Path(out)))
    return min(runs, key=lambda r: r["wall_s"])


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(prog="smdt bench sim", description=__doc__)
    parser.add_argument("--config", type=Path, default=PAPER)
    parser.add_argument("--seed", type=int)
    parser.add_argument("--sensing", choices=("rsu+cav", "full"))
    parser.add_argument("--repeat", type=int, default=1)
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args(argv)
    cfg = load_sim_config(args.config).with_run(seed=args.seed, sensing=args.sensing)
    dt = _best(RunSpec(cfg, mode="dt"), args.repeat)
    alone = _best(RunSpec(cfg, mode="static"), args.repeat)
    steps = dt["compute"]["steps"]
    engine_s = steps * (dt["compute"]["monitoring_ms"]["mean"]
                        + dt["compute"]["planning_ms"]["mean"]) / 1e3
    out = {
        "vehicles": dt["vehicles"], "cav_users": dt["cav_users"], "events": dt["events"],
        "sensing": dt["sensing"], "sim_s": dt["sim_s"], "wall_s": dt["wall_s"],
        "speedup": dt["speedup"], "setup_s": dt["setup_s"], "engine_step_s": engine_s,
        "monitoring_ms": dt["compute"]["monitoring_ms"]["mean"],
        "planning_ms": dt["compute"]["planning_ms"]["mean"],
        "baseline_sim_s": alone["sim_s"], "baseline_wall_s": alone["wall_s"],
        "baseline_speedup": alone["speedup"], "target_speedup": TARGET,
        "meets_target": dt["speedup"] >= TARGET,
    }
    if args.json:
        print(json.dumps(out, indent=1))
        return 0
    print(f"{dt['vehicles']} vehicles ({dt['cav_users']} CAV users), {dt['events']} events, "
          f"sensing {dt['sensing']}, seed {cfg.seed}")
    print(f"DT engine in the loop: {dt['sim_s']:.0f} s simulated in {dt['wall_s']:.2f} s wall "
          f"= {dt['speedup']:.0f}x real time (target {TARGET:.0f}x); engine steps "
          f"{engine_s:.2f} s ({out['monitoring_ms']:.2f} ms monitoring + "
          f"{out['planning_ms']:.3f} ms planning per step), setup {dt['setup_s']:.2f} s")
    print(f"baseline, SUMO alone:  {alone['sim_s']:.0f} s simulated in {alone['wall_s']:.2f} s "
          f"wall = {alone['speedup']:.0f}x real time")
    return 0
