"""The engine's parameters, taken from a deployment YAML (or given directly by a simulation)."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path

from smdt.cloud.events.rules import RuleTuning
from smdt.config import A_COMFY, Deployment, Thresholds


@dataclass(frozen=True)
class RsuSite:
    """Where an RSU stands and how far it sees (what the cloud counts as observed)."""

    id: str
    x: float
    y: float
    range_m: float


@dataclass(frozen=True)
class EngineConfig:
    thresholds: Thresholds = field(default_factory=Thresholds)
    waypoint_spacing_m: float = 1.0
    a_comfy: float = A_COMFY
    speed_limit_mps: float | None = None  # caps every link's v_free
    rsus: tuple[RsuSite, ...] = ()
    cav_sensing: Mapping[str, float] = field(default_factory=dict)  # CAV id -> sensing range m
    cav_v_max: Mapping[str, float] = field(default_factory=dict)  # CAV id -> v_max m/s
    match_max_dist_m: float = 5.0  # objects farther from every lane are off the network
    event_hold_s: float = 0.0  # keep an event this long while its place is unobserved
    rules: RuleTuning | None = field(default_factory=RuleTuning)  # None: the paper's only
    src: str = "cloud"  # sender id of what the cloud publishes
    state_dir: Path | None = None  # the route store's journal lives here (None: memory only)
    max_stamp_ahead_s: float | None = None  # drop stamps this far ahead of now; None: no check
    replan_slices: int = 1  # a re-plan's users in slices, each on the load of those before
    queue_fade_s: float | None = None  # a link's delay fades so by the time a user is there

    @staticmethod
    def from_deployment(dep: Deployment, state_dir: Path | None = None) -> EngineConfig:
        limit = dep.network.speed_limit_kmh
        return EngineConfig(
            thresholds=dep.cloud.thresholds,
            waypoint_spacing_m=dep.cloud.waypoint_spacing_m,
            a_comfy=dep.cloud.a_comfy_mps2,
            speed_limit_mps=limit / 3.6 if limit is not None else None,
            rsus=tuple(RsuSite(r.id, r.pose.x, r.pose.y, r.range_m) for r in dep.rsus),
            cav_sensing={c.id: c.sensing_range_m for c in dep.cavs},
            cav_v_max={c.id: c.v_max_mps for c in dep.cavs},
            state_dir=state_dir or dep.cloud.state_dir,
            max_stamp_ahead_s=dep.cloud.max_stamp_ahead_s,
            replan_slices=dep.cloud.replan_slices,
            queue_fade_s=dep.cloud.queue_fade_s,
            rules=RuleTuning.from_thresholds(dep.cloud.thresholds),
        )
