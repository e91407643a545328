"""The sweep's report: every run's group metrics as sweep.csv, means over seeds with 95 %
confidence intervals as summary.csv and summary.md (tables for Fig. 10 a-d, paired
comparisons on the same vehicles, the sensing ablation, detection and compute time).
"""

from __future__ import annotations

import csv
import json
import math
from collections import defaultdict
from collections.abc import Iterable
from pathlib import Path
from typing import Any

from smdt.sim.config import SimConfig
from smdt.sim.metrics import mean_ci

# (label, mode, sensing as in results.json, group)
SERIES = (
    ("DT navigation: CAV users", "dt", "rsu+cav", "cav"),
    ("DT navigation: unconnected", "dt", "rsu+cav", "unconnected"),
    ("DT navigation: all", "dt", "rsu+cav", "all"),
    ("DT, full sensing: CAV users", "dt", "full", "cav"),
    ("rerouting device: equipped", "rerouting", "none", "cav"),
    ("rerouting device: all", "rerouting", "none", "all"),
    ("static: the CAV users' trips", "static", "none", "cav"),
    ("static: all", "static", "none", "all"),
)
METRICS = {"travel": "mean_travel_time_s", "encounters": "encounters_per_vehicle"}
PANELS = {  # Fig. 10 panel -> (sweep, metric)
    "a": ("users", "travel"), "b": ("events", "travel"),
    "c": ("users", "encounters"), "d": ("events", "encounters"),
}
PAIRS = (  # (name, (mode, sensing) of a, of b): a - b on the same seed
    ("DT − static", ("dt", "rsu+cav"), ("static", "none")),
    ("DT − rerouting", ("dt", "rsu+cav"), ("rerouting", "none")),
    ("rsu+cav − full", ("dt", "rsu+cav"), ("dt", "full")),
)
RUN_FIELDS = ("run_key", "mode", "sensing", "cav_users", "events", "seed")
GROUP_FIELDS = ("vehicles", "finished", "mean_travel_time_s", "travel_time_ci95_s",
                "mean_route_length_m", "encounters_per_vehicle", "share_encountering")


def load_runs(out: Path) -> list[dict[str, Any]]:
    runs = []
    for path in sorted((out / "runs").glob("*/results.json")):
        try:
            runs.append(json.loads(path.read_text()))
        except (OSError, ValueError):
            continue
    return runs


def sweeps_of(cfg: SimConfig, run: dict[str, Any]) -> list[tuple[str, int]]:
    """(sweep, x) pairs a run belongs to: ("users", n) and/or ("events", e)."""
    sw, out = cfg.sweep, []
    if run["events"] == sw.events_at and run["cav_users"] in sw.cav_users:
        out.append(("users", run["cav_users"]))
    if run["cav_users"] == sw.users_at and run["events"] in sw.events:
        out.append(("events", run["events"]))
    return out


def write_sweep_csv(runs: list[dict[str, Any]], path: Path) -> None:
    with path.open("w", newline="") as f:
        w = csv.writer(f)
        w.writerow([*RUN_FIELDS, "group", *GROUP_FIELDS, "wall_s", "sim_s"])
        for r in runs:
            for group, g in r["groups"].items():
                w.writerow([r.get(k, "") for k in RUN_FIELDS] + [group]
                           + [_fmt(g[k]) for k in GROUP_FIELDS] + [_fmt(r["wall_s"]),
                                                                  r["sim_s"]])


def _fmt(x: Any) -> Any:
    return round(x, 4) if isinstance(x, float) and math.isfinite(x) else x


def series_values(cfg: SimConfig, runs: list[dict[str, Any]]
                  ) -> dict[tuple[str, str, str, int], list[float]]:
    """(sweep, metric, series label, x) -> the per-seed values."""
    values: dict[tuple[str, str, str, int], list[float]] = defaultdict(list)
    for r in runs:
        for label, mode, sensing, group in SERIES:
            if r["mode"] != mode or r["sensing"] != sensing:
                continue
            for sweep, x in sweeps_of(cfg, r):
                for metric, key in METRICS.items():
                    values[(sweep, metric, label, x)].append(float(r["groups"][group][key]))
    return values


def write_summary_csv(values: dict[tuple[str, str, str, int], list[float]], path: Path) -> None:
    with path.open("w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["sweep", "metric", "series", "x", "mean", "ci95", "seeds"])
        for (sweep, metric, label, x), v in sorted(values.items()):
            m, ci = mean_ci(v)
            w.writerow([sweep, metric, label, x, _fmt(m), _fmt(ci), len(v)])


def _cell(v: list[float] | None, digits: int) -> str:
    if not v:
        return ""
    m, ci = mean_ci(v)
    return f"{m:.{digits}f} ± {ci:.{digits}f}"


def _table(head: list[str], rows: Iterable[list[str]]) -> list[str]:
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    return lines + ["| " + " | ".join(r) + " |" for r in rows]


def paired(cfg: SimConfig, runs: list[dict[str, Any]], metric: str, a: tuple[str, str],
           b: tuple[str, str]) -> dict[tuple[str, int], list[float]]:
    """Per (sweep, x): per-seed difference of the CAV group's `metric` between runs a and b
    ((mode, sensing) each) of the same seed: the same vehicles, trips and events."""
    by: dict[tuple[str, str, int, int, int], dict[str, Any]] = {
        (r["mode"], r["sensing"], r["cav_users"], r["events"], r["seed"]): r for r in runs}
    out: dict[tuple[str, int], list[float]] = defaultdict(list)
    for (mode, sensing, u, e, seed), r in by.items():
        other = by.get((*b, u, e, seed))
        if (mode, sensing) != a or other is None or u == 0:
            continue
        for sweep, x in sweeps_of(cfg, r):
            out[(sweep, x)].append(r["groups"]["cav"][METRICS[metric]]
                                   - other["groups"]["cav"][METRICS[metric]])
    return out


def markdown(cfg: SimConfig, runs: list[dict[str, Any]]) -> str:
    values = series_values(cfg, runs)
    seeds = sorted({r["seed"] for r in runs})
    sw = cfg.sweep
    lines = [f"# SUMO evaluation: {cfg.name}", "",
             f"{len(runs)} runs, seeds {seeds}; {cfg.demand.vehicles} vehicles over "
             f"{cfg.demand.duration_s:.0f} s on `{cfg.network.net.name}`. Each cell: mean over "
             "seeds ± 95 % CI (Student t over seeds).", ""]
    titles = {"a": f"(a) travel time (s) vs CAV users, E = {sw.events_at}",
              "b": f"(b) travel time (s) vs events, {sw.users_at} CAV users",
              "c": f"(c) event encounters per vehicle vs CAV users, E = {sw.events_at}",
              "d": f"(d) event encounters per vehicle vs events, {sw.users_at} CAV users"}
    for panel, (sweep, metric) in PANELS.items():
        xs = sorted({k[3] for k in values if k[0] == sweep})
        labels = [s[0] for s in SERIES if any((sweep, metric, s[0], x) in values for x in xs)]
        digits = 1 if metric == "travel" else 3
        rows = [[str(x)] + [_cell(values.get((sweep, metric, lab, x)), digits) for lab in labels]
                for x in xs]
        lines += [f"## {titles[panel]}", "", *_table(["x", *labels], rows), ""]
    lines += ["## Paired: the CAV users' own trips under each navigation", "",
              "Difference of the CAV group's mean between two runs of the same seed (same "
              "vehicles, trips and events); negative = DT better.", ""]
    pairs = PAIRS
    for metric, digits in (("travel", 1), ("encounters", 3)):
        diffs = {name: paired(cfg, runs, metric, a, b) for name, a, b in pairs}
        keys = sorted({k for d in diffs.values() for k in d})
        rows = [[sweep, str(x)] + [_cell(diffs[n].get((sweep, x)), digits) for n, _, _ in pairs]
                for sweep, x in keys]
        lines += [f"### {metric}", "", *_table(["sweep", "x", *[p[0] for p in pairs]], rows), ""]
    lines += ["## Detection, compute and speed (DT runs)", ""]
    rows = []
    for sensing in ("rsu+cav", "full"):
        dt = [r for r in runs if r["mode"] == "dt" and r["sensing"] == sensing]
        if not dt:
            continue
        det = [r["detection"] for r in dt if r["detection"].get("world_events")]
        found = sum(d["detected"] for d in det)
        total = sum(d["world_events"] for d in det)
        delays = [p["delay_s"] for d in det for p in d["per_event"] if p["detected"]]
        rows.append([sensing, str(len(dt)), f"{found}/{total}",
                     _cell(delays, 1), _cell([d["unexplained_events"] for d in det], 2),
                     _cell([r["compute"]["monitoring_ms"]["mean"] for r in dt], 2),
                     f"{max(r['compute']['monitoring_ms']['max'] for r in dt):.1f}",
                     _cell([r["compute"]["planning_ms"]["mean"] for r in dt], 3),
                     f"{max(r['compute']['planning_ms']['max'] for r in dt):.1f}",
                     _cell([r["wall_s"] for r in dt], 2), _cell([r["speedup"] for r in dt], 0)])
    lines += _table(["sensing", "runs", "events detected", "delay s", "unexplained/run",
                     "monitoring ms", "max", "planning ms", "max", "wall s", "sim/wall"], rows)
    return "\n".join(lines) + "\n"


def write_report(cfg: SimConfig, out: Path) -> list[Path]:
    """sweep.csv, summary.csv, summary.md and the PNG plots, from every finished run."""
    from smdt.sim.plots import plot_paired, plot_panels  # noqa: PLC0415  (matplotlib)

    runs = load_runs(out)
    write_sweep_csv(runs, out / "sweep.csv")
    values = series_values(cfg, runs)
    write_summary_csv(values, out / "summary.csv")
    (out / "summary.md").write_text(markdown(cfg, runs))
    return [out / "sweep.csv", out / "summary.csv", out / "summary.md",
            *plot_panels(cfg, values, out), plot_paired(cfg, runs, out)]
