"""What one demo case produced, gathered while its processes still run: the cloud's Table VII
terms over the drive (/v1/latency since the case began; /metrics for the whole run),
/v1/events, the CAVs' ServiceTiming log lines and CAN counters, the RSUs' Health, and the
world's record (which gives the route the ego was given: what its Autoware held once its route
round at A was over, map-matched); then the case's checks."""

from __future__ import annotations

import json
from pathlib import Path
from typing import TYPE_CHECKING, Any

import msgspec
import requests
from prometheus_client.parser import text_string_to_metric_families

if TYPE_CHECKING:
    from smdt.demo.run import CaseRun

REQUEST_REASONS = ("initial", "s_thre")
LOAD_SEEN_S = 0.5  # the world looks at Autoware's loaded path every 0.1 s
HTTP_S = 30.0  # a busy 2-core machine can keep the cloud's HTTP thread waiting for seconds


def latency_terms(text: str) -> dict[str, dict[str, float]]:
    """Table VII terms of the cloud's /metrics, in ms: max, min, sum and count per term."""
    out: dict[str, dict[str, float]] = {}
    for fam in text_string_to_metric_families(text):
        for s in fam.samples:
            term = s.labels.get("term")
            if term is None:
                continue
            row = out.setdefault(term, {})
            if s.name == "smdt_latency_seconds_sum":
                row["sum"] = s.value * 1e3
            elif s.name == "smdt_latency_seconds_count":
                row["count"] = s.value
            elif s.name == "smdt_latency_max_seconds":
                row["max"] = s.value * 1e3
            elif s.name == "smdt_latency_min_seconds":
                row["min"] = s.value * 1e3
    return out


def window_terms(window: dict[str, dict[str, float]]) -> dict[str, dict[str, float]]:
    """The cloud's /v1/latency answer in the shape of `latency_terms` (ms)."""
    return {term: {"max": row["max_ms"], "min": row["min_ms"],
                   "sum": row["mean_ms"] * row["count"], "count": row["count"]}
            for term, row in window.items()}


def metric_value(text: str, name: str) -> float | None:
    for fam in text_string_to_metric_families(text):
        for s in fam.samples:
            if s.name == name:
                return float(s.value)
    return None


def timings(log: Path) -> list[dict[str, Any]]:
    """Every ServiceTiming a CAV daemon logged (one per route round that applied a route)."""
    out = []
    for line in log.read_text(encoding="utf-8", errors="replace").splitlines():
        if '"timing"' not in line:
            continue
        try:
            out.append(json.loads(line)["timing"])
        except (ValueError, KeyError):
            continue
    return out


def route_name(dep_routes: list[Any], edges: list[str]) -> str | None:
    """The deployment route whose tail is `edges` (a route given mid-way starts where the
    vehicle is), or None."""
    for r in dep_routes:
        if edges and list(r.edges[-len(edges):]) == edges:
            return str(r.id)
    return None


def loaded_after(loads: list[dict[str, Any]], asked: dict[str, Any] | None) -> list[str]:
    """The edges of what the vehicle's Autoware held once the route round `asked` was over:
    the file it applied, or (outcome "same") the one it already had."""
    if asked is None:
        return []
    over = asked["triggered_at"] + asked["total_ms"] / 1e3 + LOAD_SEEN_S
    held = [load for load in loads if load["wall"] <= over]
    return list(held[-1]["edges"]) if held else []


def collect(run: CaseRun) -> dict[str, Any]:
    spec, dep = run.spec, run.dep
    base = f"http://127.0.0.1:{run.ports.http}"
    ego = dep.cav(spec.ego)
    auth = {"Authorization": f"Bearer {ego.token.get_secret_value()}"}
    metrics = requests.get(f"{base}/metrics", timeout=HTTP_S).text
    events = requests.get(f"{base}/v1/events", headers=auth, timeout=HTTP_S).json()
    # Table VII over the drive itself (from "begin"), not over the processes' start-up
    window = requests.get(f"{base}/v1/latency", params={"since": run.begun_at}, headers=auth,
                          timeout=HTTP_S).json()
    seen = [*events.get("active", []), *events.get("cleared", [])]
    event = next((e for e in seen if e["kind"] == spec.expected_kind
                  and e["element"] == spec.expected_element), None)
    rounds = {c.id: timings(run.run / "logs" / f"{c.id}.log") for c in dep.cavs}
    can_frames = {}
    for c in dep.cavs:
        port = run.ports.metrics[c.id]  # as the CAV reported it (configured as 0)
        text = requests.get(f"http://127.0.0.1:{port}/metrics", timeout=HTTP_S).text
        can_frames[c.id] = metric_value(text, "smdt_cav_can_frames")
    asked = next((t for t in rounds[spec.ego] if t["reason"] in REQUEST_REASONS
                  and t["junction"] == "A" and t["outcome"] in ("applied", "same")), None)
    world = json.loads((run.run / "world.json").read_text(encoding="utf-8"))
    given_edges = loaded_after(world["loads"].get(spec.ego, []), asked)
    driven = world["driven"].get(spec.ego, [])
    given = route_name(dep.routes, given_edges)
    driven_route = route_name(dep.routes, driven)
    lead_stop = world["stops"].get(spec.lead) if spec.lead else None
    checks = {
        "event opened": event is not None,
        f"{spec.expected_source} in evidence": event is not None
        and spec.expected_source in event["evidence"],
        f"{spec.ego} given {spec.expected_route}": given == spec.expected_route,
        f"{spec.ego} drove {spec.expected_route}": driven_route == spec.expected_route,
        f"{spec.ego} arrived": spec.ego in world["arrived"],
    }
    if spec.lead:
        checks[f"{spec.lead} stopped before the pedestrians"] = (
            lead_stop is not None and lead_stop["gap_m"] > 0)
    return {
        "case": spec.number, "title": spec.title,
        "event": event, "events": seen,
        "detected_by": event["evidence"] if event else [],
        "route_given": given, "route_given_edges": given_edges,
        "driven_route": driven_route, "driven_edges": driven,
        "expected": {"kind": spec.expected_kind, "element": spec.expected_element,
                     "source": spec.expected_source, "route": spec.expected_route},
        "checks": checks, "pass": all(checks.values()),
        "latency": window_terms(window),
        "latency_lifetime": latency_terms(metrics),
        "timings": rounds, "request": asked,
        "t_rsu_ms": [h.t_rsu_ms for h in run.health if h.t_rsu_ms > 0],
        "t_rsu_max_ms": [h.rates.get("t_rsu_max_ms", 0.0) for h in run.health],
        "can_frames": can_frames,
        "zenoh_events": [msgspec.to_builtins(e) for e in run.events],
        "world": world, "stages": run.stages, "net": str(dep.network.net),
        "rsus": [{"id": r.id, "x": r.pose.x, "y": r.pose.y, "range_m": r.range_m}
                 for r in dep.rsus],
    }
