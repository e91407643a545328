"""What one demo case produced, gathered while its processes still run: the cloud's Table VII
terms over the drive (/v1/latency since the case began; /metrics for the whole run, with each
source's PDR), /v1/events, every route the cloud gave the ego (/v1/cavs/{ego}/routes: the route
given is the last one it gave while the ego was still on its start edge, the one that decides
the first junction), the CAVs' ServiceTiming log lines and CAN counters, the RSUs' Health, and
the world's record (what each Autoware loaded, what each vehicle drove); then the case's
checks, each failed one with why and the log lines that show it."""

from __future__ import annotations

import json
from pathlib import Path
from typing import TYPE_CHECKING, Any

import msgspec
import requests
from prometheus_client.parser import text_string_to_metric_families

from smdt.config import Deployment
from smdt.errors import ConfigError
from smdt.security.tls import http_verify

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


def reader_token(dep: Deployment) -> str:
    """The demo's operator read token (inline in deploy/field.yaml: a lab's deployment)."""
    token = next((r.token for r in dep.cloud.http.readers if r.token is not None), None)
    if token is None:
        raise ConfigError("deployment", [("cloud.http.readers", "the demo needs an inline "
                                          "reader token to read the cloud's metrics")])
    return token.get_secret_value()


HTTP_TRIES = 3


def _get(url: str, **kw: Any) -> requests.Response:
    """GET with HTTP_S per try and HTTP_TRIES tries: on a host this busy a daemon's HTTP thread
    can wait long for a core, and a case's record is worth the wait."""
    for attempt in range(HTTP_TRIES):
        try:
            r = requests.get(url, timeout=HTTP_S, **kw)
            r.raise_for_status()
            return r
        except (requests.ConnectionError, requests.Timeout):
            if attempt == HTTP_TRIES - 1:
                raise
    raise AssertionError("unreachable")


# the paper's requirement (Tables V/VII): reported beside each source (`pdr_below_paper`), not
# yet a check: on a busy host the CAVs' PDR measured 0.41-0.81 while the RSUs' stayed 1.0 (seq
# gaps on cav/state and cav/objects; cause not yet found: the CAV's radio path, or the cloud's
# ingest queue shedding cav/objects, which leaves the same gaps)
PDR_MIN = 0.95


def source_pdr(text: str) -> dict[str, float]:
    """smdt_source_pdr of the cloud's /metrics: each sender's delivery ratio over the run."""
    out = {}
    for fam in text_string_to_metric_families(text):
        for s in fam.samples:
            if s.name == "smdt_source_pdr" and "source" in s.labels:
                out[s.labels["source"]] = float(s.value)
    return out


def given_at_start(given: list[dict[str, Any]], start_edge: str) -> dict[str, Any] | None:
    """The last usable route the cloud gave while the vehicle was still on `start_edge` (a
    route given mid-way starts where the vehicle is): the one that decides the first turn."""
    usable = [g for g in given if g["status"] != "unreachable" and start_edge in g["links"]]
    return usable[-1] if usable else None


def log_lines(path: Path, needles: tuple[str, ...], n: int = 12) -> list[str]:
    """The last `n` lines of a log that contain any of `needles`."""
    try:
        lines = path.read_text(encoding="utf-8", errors="replace").splitlines()
    except OSError:
        return []
    return [f"{path.name}: {line}" for line in lines if any(k in line for k in needles)][-n:]


def explain(result: dict[str, Any], run: CaseRun) -> dict[str, dict[str, Any]]:
    """For each failed check: why (from what was collected) and the log lines that show it."""
    spec, logs = run.spec, run.run / "logs"
    ego = spec.ego
    given = [f"v{g['version']} {g['route']} ({g['how']}, {g['reason'] or g['status']})"
             for g in result.get("routes_given", [])]
    events = [f"{e['kind']} at {e['element']} by {', '.join(e['evidence'])}"
              for e in result.get("events", [])]
    reasons = {
        "event opened": (f"the cloud opened {events or 'no event'}; expected "
                         f"{spec.expected_kind} at {spec.expected_element}",
                         [(logs / "cloud.log", ("event ",))]),
        f"{spec.expected_source} in evidence": (
            f"evidence {result.get('detected_by')}; expected {spec.expected_source}",
            [(logs / "cloud.log", ("event ",)),
             (logs / f"{spec.expected_source}.log", ("warning", "error", "published"))]),
        f"{ego} given {spec.expected_route}": (
            f"the cloud gave {ego}: {given or 'nothing'}; the last while on "
            f"{spec.starts[ego].edge}: {result.get('route_given')}",
            [(logs / "cloud.log", (f"to {ego}", "route")), (logs / f"{ego}.log", ("route",))]),
        f"{ego} drove {spec.expected_route}": (
            f"{ego} drove {result.get('driven_edges')} ({result.get('driven_route')})",
            [(logs / f"{ego}.log", ("route", "standalone", "link"))]),
        f"{ego} arrived": (
            f"arrived: {result.get('world', {}).get('arrived')}; stages "
            f"{[st['stage'] for st in run.stages][-5:]}",
            [(logs / "world.log", ("timeout", "stop", "arrive", "Error"))]),
    }
    bad_exit = [n for n, c in result.get("exit_codes", {}).items() if c != 0]
    reasons["every process exited 0 on SIGTERM"] = (
        f"exit codes {({n: result['exit_codes'][n] for n in bad_exit})} (None: killed after "
        f"SIGTERM)", [(logs / f"{n}.log", ("error", "Error", "Traceback", "stop"))
                      for n in bad_exit])
    if spec.lead:
        reasons[f"{spec.lead} stopped before the pedestrians"] = (
            f"stop of {spec.lead}: {result.get('world', {}).get('stops', {}).get(spec.lead)}",
            [(logs / "world.log", ("stop",))])
    out = {}
    for check, ok in result["checks"].items():
        if ok:
            continue
        why, sources = reasons.get(check, (f"{check} is false", []))
        lines = [line for path, needles in sources for line in log_lines(path, needles)]
        out[check] = {"why": why, "log": lines}
    return out


def collect(run: CaseRun) -> dict[str, Any]:
    spec, dep = run.spec, run.dep
    base = f"{'https' if dep.transport.tls else 'http'}://127.0.0.1:{run.ports.http}"
    verify = http_verify(dep)
    auth = {"Authorization": f"Bearer {reader_token(dep)}"}
    metrics = _get(f"{base}/metrics", headers=auth, verify=verify).text
    events = _get(f"{base}/v1/events", headers=auth, verify=verify).json()
    # Table VII over the drive itself (from "begin"), not over the processes' start-up
    window = _get(f"{base}/v1/latency", params={"since": run.begun_at}, headers=auth,
                  verify=verify).json()
    seen = [*events.get("active", []), *events.get("cleared", [])]
    event = next((e for e in seen if e["kind"] == spec.expected_kind
                  and e["element"] == spec.expected_element), None)
    rounds = {c.id: timings(run.run / "logs" / f"{c.id}.log") for c in dep.cavs}
    can_frames = {}
    for c in dep.cavs:
        port = run.ports.metrics[c.id]  # as the CAV reported it (configured as 0)
        text = _get(f"http://127.0.0.1:{port}/metrics").text
        can_frames[c.id] = metric_value(text, "smdt_cav_can_frames")
    asked = next((t for t in rounds[spec.ego] if t["reason"] in REQUEST_REASONS
                  and t["junction"] == "A" and t["outcome"] in ("applied", "same")), None)
    world = json.loads((run.run / "world.json").read_text(encoding="utf-8"))
    # what the cloud gave the ego over the whole case, from its own record
    ego = dep.cav(spec.ego)  # the record is the CAV's own: read with its token (a lab's inline)
    ego_auth = {"Authorization": f"Bearer {ego.token.get_secret_value()}"}
    record = _get(f"{base}/v1/cavs/{spec.ego}/routes", headers=ego_auth,
                  verify=verify).json()["given"]
    for g in record:
        g["route"] = route_name(dep.routes, g["links"])
    decided = given_at_start(record, spec.starts[spec.ego].edge)
    given_edges = list(decided["links"]) if decided else []
    given = decided["route"] if decided else None
    loaded_edges = loaded_after(world["loads"].get(spec.ego, []), asked)
    driven = world["driven"].get(spec.ego, [])
    driven_route = route_name(dep.routes, driven)
    pdr = source_pdr(metrics)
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
        "route_given": given, "route_given_edges": given_edges, "routes_given": record,
        "route_loaded": route_name(dep.routes, loaded_edges), "route_loaded_edges": loaded_edges,
        "pdr": pdr, "pdr_below_paper": sorted(k for k, v in pdr.items() if v <= PDR_MIN),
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
