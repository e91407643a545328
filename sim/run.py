"""One simulation run: SUMO world, demand, events, sensing and (mode "dt") the cloud engine in
the loop, then the metrics as results.json and a per-vehicle CSV.

Modes: "dt" routes CAV users with the DT navigation (the same `DigitalTwin` the cloud daemon
runs), "static" gives every vehicle its free-flow route, "rerouting" equips the CAV users with
SUMO's rerouting device instead. The rest of the vehicles always keep their static routes.
"""

from __future__ import annotations

import csv
import json
import multiprocessing
import tempfile
import time
from collections import deque
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from smdt.cloud.routing.graph import LinkGraph
from smdt.cloud.twin import DigitalTwin
from smdt.fakes.sumo.world import SumoWorld, read_tripinfo
from smdt.roadnet.net import RoadNet
from smdt.roadnet.sumo import load_roadnet
from smdt.sim.config import Mode, SimConfig
from smdt.sim.demand import Trip, make_demand, route_flow
from smdt.sim.events import WorldEvent, incidents, make_events
from smdt.sim.loop import DtLoop, engine_config, rsu_nodes
from smdt.sim.metrics import Encounters, VehicleRecord, groups, timing
from smdt.sim.view import SimView, ViewSpec


@dataclass(frozen=True)
class RunSpec:
    """What to run: a validated config (overrides applied), the mode, and optionally explicit
    trips and events instead of the seed's random ones (scenario tests)."""

    config: SimConfig
    mode: Mode = "dt"
    trips: tuple[Trip, ...] | None = None
    events: tuple[WorldEvent, ...] | None = None
    view: ViewSpec | None = None  # serve the live view of the engine, paced (sim/view.py)


def rerouting_args(config: SimConfig, trips: list[Trip]) -> list[str]:
    """SUMO options that give exactly the CAV users the rerouting device."""
    r = config.rerouting
    equipped = ",".join(t.vid for t in trips if t.cav)
    if not equipped:
        return []
    return ["--device.rerouting.explicit", equipped,
            "--device.rerouting.period", str(r.period_s),
            "--device.rerouting.adaptation-interval", str(r.adaptation_interval_s),
            "--device.rerouting.adaptation-steps", str(r.adaptation_steps),
            "--device.rerouting.pre-period", str(r.pre_period_s)]


@dataclass(frozen=True)
class Scene:
    """What one run drives: the network, the trips, the world events, the RSU nodes and (mode
    "dt") the engine."""

    net: RoadNet
    trips: list[Trip]
    events: list[WorldEvent]
    nodes: np.ndarray
    dt: DigitalTwin | None


def make_scene(spec: RunSpec) -> Scene:
    """The network, demand, events, RSU nodes and engine of a run, as the spec and seed say."""
    cfg = spec.config
    net = load_roadnet(cfg.network.net, jam_density=cfg.network.jam_density_per_lane)
    graph = LinkGraph.from_roadnet(net)
    trips = list(spec.trips) if spec.trips is not None else make_demand(
        net, graph, cfg.demand, cfg.seed, cfg.cav_users)
    flow = route_flow(net, graph)
    events = list(spec.events) if spec.events is not None else make_events(
        net, cfg.events, cfg.seed, flow)
    nodes = rsu_nodes(net, flow, cfg.sensing)
    dt = DigitalTwin(net, engine_config(net, cfg, nodes)) if spec.mode == "dt" else None
    return Scene(net, trips, events, nodes, dt)


def simulate(spec: RunSpec, work: Path) -> dict[str, Any]:
    """Run one simulation in this process; returns results (see `write_results`)."""
    wall0 = time.perf_counter()
    cfg = spec.config
    scene = make_scene(spec)
    extra = rerouting_args(cfg, scene.trips) if spec.mode == "rerouting" else []
    tripinfo = work / "tripinfo.xml"
    setup_s = time.perf_counter() - wall0
    encounters = Encounters(scene.net, scene.events)
    with SumoWorld(scene.net, step_s=cfg.sumo.step_s, seed=cfg.seed,
                   time_to_teleport_s=cfg.sumo.time_to_teleport_s, tripinfo=tripinfo,
                   extra_args=extra) as world:
        world.schedule(incidents(scene.events, cfg.events.gathering.walking_pace_mps))
        loop = None if scene.dt is None else DtLoop(scene.dt, world, cfg, scene.events,
                                                    scene.nodes)
        if loop is not None and spec.view is not None:
            loop.view = SimView(spec.view, loop.dt, loop.rsu_ids, loop.rsu_xy,
                                cfg.sensing.rsu_range_m)
        try:
            sim_s = drive(world, scene.trips, cfg, loop, encounters)
        finally:
            if loop is not None and loop.view is not None:
                loop.view.close()
    wall_s = time.perf_counter() - wall0
    records = vehicle_records(scene.trips, read_tripinfo(tripinfo), encounters.per_vehicle(),
                              sim_s)
    return {
        **run_summary(spec, scene, loop, records=records, teleports=world.teleports,
                      sim_s=sim_s),
        "sim_s": sim_s,
        "wall_s": wall_s,
        "setup_s": setup_s,
        "speedup": sim_s / wall_s if wall_s > 0 else float("inf"),
        "config": cfg.model_dump(mode="json"),
        "_records": records,
    }


def drive(world: SumoWorld, trips: list[Trip], cfg: SimConfig, loop: DtLoop | None,
          encounters: Encounters) -> float:
    """Step the world, entering each trip on time (a CAV user on the route the engine gives,
    in mode "dt"), until every trip arrived or the demand's end; returns the simulated time."""
    step, end_s = cfg.sumo.step_s, cfg.demand.end_s
    pending = deque(sorted(trips, key=lambda tr: tr.depart))
    vids = {tr.vid for tr in trips}
    done = 0
    t = world.time
    while True:
        while pending and pending[0].depart < t + step:
            trip = pending.popleft()
            cav_route = loop is not None and trip.cav
            links = loop.fleet.enter(trip, t) if cav_route else list(trip.route)
            world.add(trip.vid, links, trip.depart)
        t = world.step()
        veh = world.vehicles()
        encounters.update(t, veh)
        done += sum(v in vids for v in world.arrived)
        if loop is not None:
            loop.step(t, veh)
        if (done >= len(trips) and not pending) or t >= end_s:
            return t


def run_summary(spec: RunSpec, scene: Scene, loop: DtLoop | None, *,
                records: list[VehicleRecord], teleports: int, sim_s: float) -> dict[str, Any]:
    """The results of a run but its timings and config, in results.json's order."""
    cfg, net = spec.config, scene.net
    return {
        "mode": spec.mode,
        "sensing": cfg.sensing.mode if spec.mode == "dt" else "none",
        "seed": cfg.seed,
        "vehicles": len(scene.trips),
        "cav_users": sum(tr.cav for tr in scene.trips),
        "events": len(scene.events),
        "groups": groups(records),
        "baselines": {},
        "navigation": dict(loop.fleet.counts) if loop else {},
        "compute": {"monitoring_ms": timing(loop.monitoring_ms if loop else []),
                    "planning_ms": timing(loop.planning_ms if loop else []),
                    "steps": len(loop.monitoring_ms) if loop else 0},
        "detection": loop.detection(sim_s) if loop else {},
        "world_events": [event_row(net, ev) for ev in scene.events],
        "rsu_nodes": [str(net.node_ids[n]) for n in scene.nodes],
        "teleports": teleports,
        "unfinished": sum(not r.finished for r in records),
    }


def event_row(net: RoadNet, ev: WorldEvent) -> dict[str, Any]:
    ids = net.node_ids if ev.where == "node" else net.link_ids
    return {"eid": ev.eid, "kind": ev.kind, "where": ev.where, "element": str(ids[ev.index]),
            "start": ev.start, "end": ev.end}


def vehicle_records(trips: list[Trip], info: dict[str, dict[str, float]],
                    enc: dict[str, int], sim_s: float) -> list[VehicleRecord]:
    """One record per trip; a trip SUMO never inserted counts its wait as travel time."""
    out = []
    for tr in trips:
        row = info.get(tr.vid)
        finished = row is not None and row["arrival"] >= 0
        tt = row["duration"] if row is not None else max(sim_s - tr.depart, 0.0)
        out.append(VehicleRecord(tr.vid, "cav" if tr.cav else "unconnected", tr.depart,
                                 round(tt, 2), round(row["routeLength"], 1) if row else 0.0,
                                 enc.get(tr.vid, 0), finished,
                                 int(row["rerouteNo"]) if row else 0))
    return out


def write_results(results: dict[str, Any], out: Path) -> Path:
    """results.json (everything but the per-vehicle rows) and vehicles.csv."""
    out.mkdir(parents=True, exist_ok=True)
    records: list[VehicleRecord] = results.get("_records", [])
    with (out / "vehicles.csv").open("w", newline="") as f:
        w = csv.writer(f)
        w.writerow(VehicleRecord.CSV_FIELDS)
        w.writerows(r.row() for r in records)
    body = {k: v for k, v in results.items() if not k.startswith("_")}
    path = out / "results.json"
    tmp = path.with_suffix(".json.tmp")
    tmp.write_text(json.dumps(body, indent=1, default=_json_default) + "\n")
    tmp.replace(path)  # a results.json on disk is always complete: sweeps resume on it
    return path


def _json_default(value: object) -> object:
    if isinstance(value, np.generic):
        return value.item()
    raise TypeError(f"cannot write {type(value).__name__} to JSON")


def run_to(spec: RunSpec, out: Path, extra: dict[str, Any] | None = None) -> dict[str, Any]:
    """Run in this process and write the run's files under `out` (`extra` entries added to
    results.json); returns results.json's body."""
    with tempfile.TemporaryDirectory(prefix="smdt-sim-") as work:
        results = simulate(spec, Path(work))
    results.update(extra or {})
    write_results(results, out)
    return {k: v for k, v in results.items() if not k.startswith("_")}


def run_isolated(spec: RunSpec, out: Path, extra: dict[str, Any] | None = None
                 ) -> dict[str, Any]:
    """`run_to` in a fresh spawned process: libsumo's global state never leaks between runs."""
    ctx = multiprocessing.get_context("spawn")
    with ctx.Pool(1, maxtasksperchild=1) as pool:
        return pool.apply(run_to, (spec, out, extra))
