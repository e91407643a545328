"""Seeded traffic events of the simulated world: pedestrian gatherings at junctions, accidents
on links (paper Section V-A), with the gathering's pedestrians as positions over time.

Event k of a seed depends only on (seed, k) and the places of events 0..k-1, so the first E
events are the same whatever the event count of the run: sweeps over E compare nested sets.
What an event does to traffic (a stopped vehicle, a slowed junction) goes to the SUMO world
as plain `Incident`s.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Literal

import numpy as np

from smdt.fakes.sumo.world import Incident
from smdt.roadnet.net import RoadNet
from smdt.sim.config import EventSpec, GatheringSpec
from smdt.sim.demand import Flow

EVENT_STREAM = 3
ACCIDENT_PREFIX = "accident-"
Kind = Literal["pedestrian_gathering", "accident"]


@dataclass(frozen=True, eq=False)
class WorldEvent:
    """One event of the world (ground truth), active in [start, end)."""

    eid: str
    kind: Kind
    index: int  # node index (gathering) or link index (accident)
    start: float
    end: float
    lane: int = 0  # accident: SUMO lane index blocked
    pos: float = 0.0  # accident: metres from the link's start
    ped_base: np.ndarray = field(default_factory=lambda: np.zeros((0, 2)), repr=False)
    ped_phase: np.ndarray = field(default_factory=lambda: np.zeros(0), repr=False)

    @property
    def where(self) -> Literal["node", "link"]:
        return "node" if self.kind == "pedestrian_gathering" else "link"

    def active(self, t: float) -> bool:
        return self.start <= t < self.end

    def pedestrians(self, t: float, node_xy: np.ndarray, spec: GatheringSpec
                    ) -> tuple[np.ndarray, np.ndarray]:
        """(xy, velocity) of the gathering's pedestrians at time t: each circles slowly (radius
        1 m at drift_mps) around its own spot in the crowd."""
        if not self.active(t) or self.ped_base.size == 0:
            return np.zeros((0, 2)), np.zeros((0, 2))
        omega = spec.drift_mps  # rad/s on a 1 m circle
        angle = omega * (t - self.start) + self.ped_phase
        circle = np.column_stack([np.cos(angle), np.sin(angle)])
        xy = node_xy[self.index] + self.ped_base + circle
        vel = omega * np.column_stack([-circle[:, 1], circle[:, 0]])
        return xy, vel


def gathering_nodes(net: RoadNet, min_legs: int) -> np.ndarray:
    """Junctions joined to at least `min_legs` other junctions (a crossroads, not a bend)."""
    pairs = np.unique(np.column_stack([np.r_[net.link_from, net.link_to],
                                       np.r_[net.link_to, net.link_from]]), axis=0)
    pairs = pairs[pairs[:, 0] != pairs[:, 1]]
    legs = np.bincount(pairs[:, 0], minlength=net.n_nodes)
    return np.flatnonzero(legs >= min_legs)


def accident_links(net: RoadNet, min_link_m: float) -> np.ndarray:
    return np.flatnonzero(net.link_length >= min_link_m)


def make_events(net: RoadNet, spec: EventSpec, seed: int, flow: Flow,
                count: int | None = None) -> list[WorldEvent]:
    """The first `count` (default spec.count) events of a seed, each at a different place."""
    nodes = gathering_nodes(net, spec.gathering.min_legs)
    links = accident_links(net, spec.accident.min_link_m)
    used: set[tuple[str, int]] = set()
    events = []
    for k in range(spec.count if count is None else count):
        rng = np.random.default_rng([seed, EVENT_STREAM, k])
        accident = rng.random() < spec.accident_share
        if (accident and links.size == 0) or (not accident and nodes.size == 0):
            accident = not accident
        pool = links if accident else nodes
        free = np.array([i for i in pool.tolist()
                         if ("link" if accident else "node", i) not in used], dtype=np.int64)
        if not free.size:
            continue
        weight = (flow.link if accident else flow.node)[free].astype(np.float64)
        if spec.placement == "uniform" or weight.sum() <= 0:
            weight = np.ones(free.size)
        index = int(rng.choice(free, p=weight / weight.sum()))
        used.add(("link" if accident else "node", index))
        start = float(np.round(rng.uniform(*spec.start_s)))
        end = start + float(np.round(rng.uniform(*spec.duration_s)))
        if accident:
            lane = int(rng.integers(0, max(int(net.link_lanes[index]), 1)))
            pos = float(rng.uniform(*spec.accident.position) * net.link_length[index])
            events.append(WorldEvent(f"ev{k:02d}-accident", "accident", index, start, end,
                                     lane=lane, pos=round(pos, 1)))
        else:
            events.append(gathering(f"ev{k:02d}-gathering", index, start, end,
                                    spec=spec.gathering, rng=rng))
    return events


def gathering(eid: str, node: int, start: float, end: float, *, spec: GatheringSpec,
              rng: np.random.Generator) -> WorldEvent:
    """A pedestrian gathering at a node: pedestrians uniform in a disc of radius_m - 1 around
    its centre (each circles 1 m around its spot)."""
    n = spec.pedestrians
    r = max(spec.radius_m - 1.0, 0.0) * np.sqrt(rng.random(n))
    a = rng.uniform(0, 2 * np.pi, n)
    base = np.column_stack([r * np.cos(a), r * np.sin(a)])
    return WorldEvent(eid, "pedestrian_gathering", node, start, end, ped_base=base,
                      ped_phase=rng.uniform(0, 2 * np.pi, n))


def incidents(events: list[WorldEvent], walking_pace_mps: float) -> list[Incident]:
    """What the events do to SUMO's traffic: an accident's car standing on its lane (vehicle
    id "accident-" + eid), a gathering's junction limited to walking pace."""
    out = []
    for ev in events:
        if ev.kind == "accident":
            out.append(Incident(ACCIDENT_PREFIX + ev.eid, "stopped_car", ev.index, ev.start,
                                ev.end, lane=ev.lane, pos=ev.pos))
        else:
            out.append(Incident(ev.eid, "slow_junction", ev.index, ev.start, ev.end,
                                speed=walking_pace_mps))
    return out
