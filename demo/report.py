"""The demo's report: the cases table, Table VII from the run's own measurements beside the
paper's, T_dt and T_svc against the budget, as text, JSON and markdown, with a PNG per case."""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any

from smdt.config import service_budget_s
from smdt.demo.plot import plot_case
from smdt.demo.run import RunOptions

V_MAX_MPS = 20 / 3.6
# Table VII of the paper (ms): max, min, mean. Route loading's min is printed above its max.
PAPER = {
    "I2C comm.": (1.74, 1.10, 1.37),
    "RSU computing (detection)": (153.41, 70.01, 106.23),
    "V2C comm.": (42.13, 20.16, 32.30),
    "Cloud monitoring": (56.29, 42.72, 45.07),
    "Cloud planning": (201.07, 173.27, 183.68),
    "Localization (NDT)": (10.13, 2.56, 6.14),
    "Route loading": (500.97, 501.35, 501.18),
}
CLOUD_TERMS = {"I2C comm.": "i2c", "RSU computing (detection)": "rsu_compute",
               "V2C comm.": "v2c", "Cloud monitoring": "cloud_monitoring",
               "Cloud planning": "cloud_planning", "Localization (NDT)": "localization"}
PAPER_T_DT, PAPER_T_SVC = 155.15, 810.59
PAPER_PDR_MIN, PAPER_PDR = 0.95, 0.9953  # Tables V/VII: required, measured with raw points


def _stats(values: list[float]) -> dict[str, float | int | None]:
    if not values:
        return {"max_ms": None, "min_ms": None, "mean_ms": None, "n": 0}
    return {"max_ms": max(values), "min_ms": min(values), "mean_ms": sum(values) / len(values),
            "n": len(values)}


def _cloud_term(results: list[dict[str, Any]], term: str) -> dict[str, float | int | None]:
    rows = [r["latency"][term] for r in results if term in r["latency"]]
    rows = [row for row in rows if row.get("count")]
    if not rows:
        return _stats([])
    n = sum(row["count"] for row in rows)
    return {"max_ms": max(row["max"] for row in rows), "min_ms": min(row["min"] for row in rows),
            "mean_ms": sum(row["sum"] for row in rows) / n, "n": int(n)}


def _rounds(results: list[dict[str, Any]]) -> list[dict[str, Any]]:
    return [t for r in results for rounds in r["timings"].values() for t in rounds]


TRANSPORT_TLS = "mutual TLS + access control"
TRANSPORT_PLAIN = "plain TCP/HTTP (insecure)"


def summary(results: list[dict[str, Any]], *, wall_s: float, options: RunOptions
            ) -> dict[str, Any]:
    rounds = _rounds(results)
    applied = [t for t in rounds if t["outcome"] in ("applied", "same")]
    requests = [t for t in applied if t["reason"] in ("initial", "s_thre", "push")
                and t["route_id"]]
    latency = []
    for stage, paper in PAPER.items():
        row = (_cloud_term(results, CLOUD_TERMS[stage]) if stage in CLOUD_TERMS
               else _stats([t["load_ms"] for t in applied if t["load_ms"]]))
        latency.append({"stage": stage, **row,
                        "paper": dict(zip(("max_ms", "min_ms", "mean_ms"), paper, strict=True))})
    by = {row["stage"]: row for row in latency}
    t_dt = (by["RSU computing (detection)"]["max_ms"] or 0.0) + (by["I2C comm."]["max_ms"] or 0.0)
    svc = [t["t_svc_ms"] for t in requests]
    terms = {k: max((t[k] for t in requests), default=0.0)
             for k in ("local_ms", "exe_ms", "cloud_ms", "v2c_ms")}
    eq8 = terms["local_ms"] + terms["exe_ms"] + terms["cloud_ms"] + 2 * terms["v2c_ms"]
    cases = [{"case": r["case"], "title": r["title"],
              "event": f"{r['event']['kind']} at {r['event']['element']}" if r["event"] else None,
              "detected_by": r["detected_by"], "route_given": r["route_given"],
              "driven": r["driven_route"], "expected_route": r["expected"]["route"],
              "expected_source": r["expected"]["source"], "pass": r["pass"],
              "checks": r["checks"], "wall_s": r["wall_s"], "startup_s": r["startup_s"],
              "t_svc_ms": r["request"]["t_svc_ms"] if r["request"] else None,
              "cpu_s": r.get("cpu_s", {}), "pdr": r.get("pdr", {}), "why": r.get("why", {})}
             for r in results]
    pdr: dict[str, float] = {}
    for r in results:  # the worst of each source over the cases
        for source, value in r.get("pdr", {}).items():
            pdr[source] = min(value, pdr.get(source, value))
    return {
        "cases": cases, "latency": latency,
        "t_dt_max_ms": t_dt, "t_svc_max_ms": max(svc) if svc else None,
        "t_svc_eq8_ms": eq8, "t_svc_terms_max_ms": terms, "t_svc_rounds": len(svc),
        "budget_ms": service_budget_s(V_MAX_MPS) * 1e3,
        "paper": {"t_dt_max_ms": PAPER_T_DT, "t_svc_max_ms": PAPER_T_SVC},
        "pdr": pdr, "pdr_min": min(pdr.values()) if pdr else None,
        "paper_pdr": {"required": PAPER_PDR_MIN, "with_point_clouds": PAPER_PDR},
        "t_rsu_health_ms": _stats([v for r in results for v in r["t_rsu_max_ms"] if v]),
        "options": {"lidar_rpm": options.lidar_rpm, "rsu_rate_hz": options.rsu_rate_hz,
                    "v2c_delay_ms": options.v2c_delay_ms,
                    "transport": TRANSPORT_TLS if options.tls else TRANSPORT_PLAIN},
        "wall_s": round(wall_s, 1),
        "pass": bool(results) and all(r["pass"] for r in results),
    }


def _ms(value: float | None) -> str:
    return "-" if value is None or not math.isfinite(value) else f"{value:.2f}"


def _cpu(cpu: dict[str, float | None], wall_s: float) -> str:
    known = {k: v for k, v in cpu.items() if v is not None}
    if not known or wall_s <= 0:
        return "CPU not measured"
    top = sorted(known.items(), key=lambda kv: -kv[1])[:4]
    return (f"{sum(known.values()):.0f} CPU s in {len(known)} processes "
            f"({sum(known.values()) / wall_s:.2f} cores; most: "
            + ", ".join(f"{k} {v:.0f}" for k, v in top) + ")")


def text_tables(report: dict[str, Any]) -> str:
    lines = [f"{'case':<5}{'event':<28}{'detected by':<16}{'route given':<13}"
             f"{'expected':<22}{'pass':<5}"]
    for c in report["cases"]:
        expected = f"{c['expected_route']} by {c['expected_source']}"
        lines.append(f"{c['case']:<5}{c['event'] or 'none':<28}"
                     f"{', '.join(c['detected_by']) or '-':<16}{c['route_given'] or '-':<13}"
                     f"{expected:<22}{'yes' if c['pass'] else 'NO':<5}")
    lines += ["", f"{'stage':<28}{'max':>9}{'min':>9}{'mean':>9}{'n':>7}"
              f"   {'paper max':>9}{'min':>8}{'mean':>8}  (ms)"]
    for row in report["latency"]:
        p = row["paper"]
        lines.append(f"{row['stage']:<28}{_ms(row['max_ms']):>9}{_ms(row['min_ms']):>9}"
                     f"{_ms(row['mean_ms']):>9}{row['n']:>7}   {p['max_ms']:>9.2f}"
                     f"{p['min_ms']:>8.2f}{p['mean_ms']:>8.2f}")
    budget = report["budget_ms"]
    lines += ["", f"T_dt max  = {_ms(report['t_dt_max_ms'])} ms "
              f"(paper {report['paper']['t_dt_max_ms']})",
              f"T_svc max = {_ms(report['t_svc_max_ms'])} ms measured end to end over "
              f"{report['t_svc_rounds']} route rounds, {_ms(report['t_svc_eq8_ms'])} ms by eq. (8) "
              f"from the terms' maxima (paper {report['paper']['t_svc_max_ms']}); budget "
              f"0.164 v_max = {budget:.1f} ms: "
              f"{'within' if (report['t_svc_max_ms'] or math.inf) <= budget else 'OVER'}",
              f"RSU detector alone (Health, max T_RSU per second): max "
              f"{_ms(report['t_rsu_health_ms']['max_ms'])}, mean "
              f"{_ms(report['t_rsu_health_ms']['mean_ms'])} ms",
              f"T_dt {'<' if report['t_dt_max_ms'] < (report['t_svc_max_ms'] or 0) else '>='} "
              f"T_svc; V2C delay injected: {report['options']['v2c_delay_ms'] or 'none'} ms; "
              f"transport: {report['options'].get('transport', '?')}",
              "PDR per source over each run (worst case): " + (", ".join(
                  f"{k} {v * 100:.2f} %" for k, v in sorted(report["pdr"].items())) or "-")
              + f" (paper: > {report['paper_pdr']['required'] * 100:.0f} % required, "
              f"{report['paper_pdr']['with_point_clouds'] * 100:.2f} % with raw point clouds)",
              *[f"case {c['case']}: {c['wall_s']:.1f} s wall ({c['startup_s']:.1f} s start-up), "
                f"{_cpu(c['cpu_s'], c['wall_s'])}" for c in report["cases"]],
              f"wall time {report['wall_s']:.1f} s; "
              f"{'PASS' if report['pass'] else 'FAIL'}",
              *failures(report)]
    return "\n".join(lines)


def failures(report: dict[str, Any], lines_per_check: int = 8) -> list[str]:
    """Every failed check of every case: why, then the log lines that show it."""
    out = []
    for c in report["cases"]:
        for check, why in c.get("why", {}).items():
            out.append(f"case {c['case']} FAILED {check}: {why['why']}")
            out += [f"    {line}" for line in why["log"][-lines_per_check:]]
    return out


def write_report(out: Path, results: list[dict[str, Any]], report: dict[str, Any]) -> None:
    out.mkdir(parents=True, exist_ok=True)
    pictures = []
    for r in results:
        if "world" not in r:  # the case did not run to its end: nothing to draw
            continue
        png = out / f"case-{r['case']}.png"
        plot_case(r, png)
        pictures.append(f"![Case #{r['case']}]({png.name})")
    (out / "summary.json").write_text(json.dumps(report, indent=2), encoding="utf-8")
    checks = [f"- Case #{c['case']}: " + "; ".join(f"{k}: {'yes' if v else 'NO'}"
                                                   for k, v in c["checks"].items())
              for c in report["cases"]]
    md = ["# SMDT field demo (paper Section IV)", "",
          "Real `smdt cloud`, three `smdt rsu` and two `smdt cav` processes on loopback; fake "
          "radios, fake RS80 LiDARs, fake Autoware and CAN driven by a SUMO world.", "",
          "```", text_tables(report), "```", "", "## Checks", "", *checks, "",
          "## Cases", "", *pictures, ""]
    (out / "report.md").write_text("\n".join(md), encoding="utf-8")
