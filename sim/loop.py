"""The DT in the loop: each step, what the sensors see goes to the cloud engine, the engine
steps (fuse, match, link state, events, Algorithm 1), and its re-plans go to the CAV users.

Sensing "rsu+cav": RSUs at intersections (explicit, or the busiest share) and every CAV user's
onboard sensors report what is in range; "full": one omniscient source reports every vehicle
and pedestrian exactly, and observes every link (the ablation).
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING, Any

import numpy as np

from smdt.cloud.events.rules import RuleTuning
from smdt.cloud.twin import DigitalTwin
from smdt.cloud.twin_config import EngineConfig, RsuSite
from smdt.fakes.sumo.world import SumoWorld, Vehicles
from smdt.messages import Event, Label
from smdt.roadnet.net import RoadNet
from smdt.sim.config import SensingSpec, SimConfig
from smdt.sim.demand import Flow
from smdt.sim.events import ACCIDENT_PREFIX, WorldEvent
from smdt.sim.fleet import Fleet, wrap
from smdt.sim.sensing import Sensors, Truth, busiest_nodes

if TYPE_CHECKING:
    from smdt.sim.view import SimView

TRUTH_SOURCE = "truth"
MATCH_AFTER_S = 60.0  # an engine event up to this long after a world event ended is its echo


def rsu_nodes(net: RoadNet, flow: Flow, sensing: SensingSpec) -> np.ndarray:
    if sensing.rsu_nodes is not None:
        return np.array(sorted(net.node(n) for n in sensing.rsu_nodes), dtype=np.int64)
    return busiest_nodes(net, flow, sensing.rsu_share)


def rsu_id(net: RoadNet, node: int) -> str:
    return f"rsu-{net.node_ids[node]}"


def engine_config(net: RoadNet, cfg: SimConfig, nodes: np.ndarray) -> EngineConfig:
    """The engine's parameters for a run: the config's thresholds, and as RSUs either the
    simulated ones or (full sensing) one source that observes the whole network."""
    th = cfg.cloud.thresholds.model_copy(update={"cav_sensing_range_m": cfg.sensing.cav_range_m})
    if cfg.sensing.mode == "full":
        centre = net.lane_xy.mean(axis=0)
        reach = float(np.hypot(*(net.lane_xy - centre).T).max()) + 10.0
        rsus = (RsuSite(TRUTH_SOURCE, float(centre[0]), float(centre[1]), reach),)
    else:
        rsus = tuple(RsuSite(rsu_id(net, n), float(net.node_xy[n, 0]), float(net.node_xy[n, 1]),
                             cfg.sensing.rsu_range_m) for n in nodes.tolist())
    return EngineConfig(thresholds=th, a_comfy=cfg.cloud.a_comfy_mps2, rsus=rsus,
                        event_hold_s=cfg.cloud.event_hold_s,
                        replan_slices=cfg.cloud.replan_slices,
                        queue_fade_s=cfg.cloud.queue_fade_s,
                        rules=RuleTuning.from_thresholds(th) if cfg.cloud.field_rules else None)


class DtLoop:
    """Feeds one engine from one SUMO world and applies its re-plans."""

    def __init__(self, dt: DigitalTwin, world: SumoWorld, cfg: SimConfig,
                 events: list[WorldEvent], nodes: np.ndarray) -> None:
        self.dt, self.world, self.net = dt, world, dt.net
        self.cfg, self.events = cfg, events
        self.fleet = Fleet(dt, world, cfg.cloud.a_comfy_mps2)
        self.sensors = Sensors(cfg.sensing, cfg.seed)
        self.rsu_ids = [rsu_id(self.net, n) for n in nodes.tolist()]
        self.rsu_xy = self.net.node_xy[nodes].reshape(-1, 2)
        self.monitoring_ms: list[float] = []
        self.planning_ms: list[float] = []
        self.opened: list[Event] = []
        self.cleared: dict[str, float] = {}
        self.view: SimView | None = None  # `smdt sim run --view`
        self.in_view: dict[str, float] = {}  # world event -> when a sensor first had it in range

    def truth(self, t: float, veh: Vehicles) -> Truth:
        """Every vehicle (rows as in `veh`) and every pedestrian of an active gathering."""
        vel = veh.speed[:, None] * np.column_stack([np.cos(veh.yaw), np.sin(veh.yaw)])
        xy, v = [veh.xy], [vel]
        spec = self.cfg.events.gathering
        for ev in self.events:
            if ev.kind == "pedestrian_gathering" and ev.active(t):
                p_xy, p_vel = ev.pedestrians(t, self.net.node_xy, spec)
                xy.append(p_xy)
                v.append(p_vel)
        all_xy, all_vel = np.vstack(xy), np.vstack(v)
        label = np.full(all_xy.shape[0], int(Label.PEDESTRIAN), dtype=np.int64)
        label[: len(veh)] = int(Label.CAR)
        yaw = wrap(np.arctan2(all_vel[:, 1], all_vel[:, 0]))
        yaw[: len(veh)] = wrap(veh.yaw)  # a standing car keeps its heading
        return Truth(all_xy, all_vel, yaw, label)

    def step(self, t: float, veh: Vehicles) -> None:
        for vid in self.world.arrived:
            self.fleet.leave(vid)
        truth = self.truth(t, veh)
        self._note_in_view(t, veh)
        users = np.array([i for i, v in enumerate(veh.ids) if v in self.fleet.routes],
                         dtype=np.int64)
        if self.cfg.sensing.mode == "full":
            self.dt.add_reports(TRUTH_SOURCE, t, truth.xy, label=truth.label, yaw=truth.yaw,
                                velocity=truth.vel)
            self.fleet.uplink(t, veh, users, truth, None)
        else:
            det = self.sensors.detect(truth, self.rsu_xy, self.cfg.sensing.rsu_range_m)
            for i, rsu in enumerate(self.rsu_ids):
                s = det.of(i)
                obj = det.obj[s]
                self.dt.add_reports(rsu, t, det.xy[s], label=truth.label[obj],
                                    yaw=truth.yaw[obj], velocity=truth.vel[obj])
            onboard = self.sensors.detect(truth, veh.xy[users], self.cfg.sensing.cav_range_m,
                                          own=users)
            self.fleet.uplink(t, veh, users, truth, onboard)
        res = self.dt.step(t)
        self.monitoring_ms.append(res.monitoring_ms)
        self.planning_ms.append(res.planning_ms)
        self.opened += res.opened
        self.cleared.update({e.event_id: t for e in res.cleared})
        if self.view is not None:
            self.view.step(t, veh, users, truth.xy)
        if res.replanned:
            row_of = {vid: i for i, vid in enumerate(veh.ids)}
            self.fleet.apply(res.replanned, t, veh, row_of)

    def _note_in_view(self, t: float, veh: Vehicles) -> None:
        """The first time each active world event's place (the accident's standing car, the
        gathering's junction) lies within range of an RSU or a CAV user: no detection from
        direct sight can come sooner (the lower bound beside each delay)."""
        todo = [ev for ev in self.events if ev.active(t) and ev.eid not in self.in_view]
        if not todo:
            return
        row = {vid: i for i, vid in enumerate(veh.ids)}
        users = [i for i, vid in enumerate(veh.ids) if vid in self.fleet.routes]
        sensing = self.cfg.sensing
        for ev in todo:
            if ev.kind == "accident":
                i = row.get(ACCIDENT_PREFIX + ev.eid)
                if i is None:
                    continue
                place = veh.xy[i]
            else:
                place = self.net.node_xy[ev.index]
            rsu = self.rsu_xy.size and np.hypot(*(self.rsu_xy - place).T).min() <= (
                sensing.rsu_range_m)
            cav = users and np.hypot(*(veh.xy[users] - place).T).min() <= sensing.cav_range_m
            if sensing.mode == "full" or rsu or cav:
                self.in_view[ev.eid] = t

    # ---- what the engine detected ---------------------------------------------------------
    def _near(self, ev: WorldEvent) -> tuple[set[int], set[int]]:
        """(nodes, links) where an engine event counts as seeing world event `ev`: its place,
        and where its queue spills back (the links into it and the links into those)."""
        net = self.net
        into = net.link_to == (ev.index if ev.where == "node" else net.link_from[ev.index])
        upstream = np.isin(net.link_to, net.link_from[into])
        if ev.where == "node":
            return {ev.index}, set(np.flatnonzero(into | upstream).tolist())
        return {int(net.link_to[ev.index]), int(net.link_from[ev.index])}, set(
            np.flatnonzero(into).tolist()) | {ev.index}

    def detection(self, sim_s: float) -> dict[str, Any]:
        """Per world event: when the engine first opened an event there; and the engine's
        events that no world event explains (e.g. a queue taken for an accident)."""
        explained: set[str] = set()
        rows = []
        for ev in self.events:
            nodes, links = self._near(ev)
            hits = [e for e in self.opened
                    if ev.start <= e.opened_at <= ev.end + MATCH_AFTER_S
                    and ((e.where == "node" and self.net.node(e.element) in nodes)
                         or (e.where == "link" and self.net.link(e.element) in links))]
            explained |= {e.event_id for e in hits}
            own = [e for e in hits if e.kind == ev.kind and e.opened_at < ev.end]
            first = min(own, key=lambda e: e.opened_at, default=None)
            evidence = sorted({s for e in own for s in e.evidence})
            rows.append({"eid": ev.eid, "detected": first is not None,
                         "delay_s": first.opened_at - ev.start if first else math.nan,
                         "rule": first.rule if first else "",
                         "in_view_after_s": self.in_view.get(ev.eid, math.nan) - ev.start,
                         "evidence": evidence[:8]})
        delays = [r["delay_s"] for r in rows if r["detected"]]
        return {
            "world_events": len(self.events),
            "detected": len(delays),
            "mean_delay_s": float(np.mean(delays)) if delays else math.nan,
            "max_delay_s": float(np.max(delays)) if delays else math.nan,
            "engine_events": len(self.opened),
            "unexplained_events": sum(e.event_id not in explained for e in self.opened),
            "per_event": rows,
            "engine": [{"id": e.event_id, "kind": e.kind, "where": e.where, "element": e.element,
                        "opened_at": e.opened_at, "cleared_at": self.cleared.get(e.event_id),
                        "rule": e.rule, "confidence": round(e.confidence, 3),
                        "explained": e.event_id in explained,
                        "evidence": list(e.evidence[:8])} for e in self.opened],
            "active_at_end": sum(e.event_id not in self.cleared for e in self.opened
                                 if e.opened_at <= sim_s),
        }
