"""Evaluation metrics: event encounters per vehicle, and group means with 95 % confidence
intervals (Student t) of travel time, route length and encounters.

An encounter is a vehicle entering an event's link, or passing through (or being inside) an
event's junction, while the event is active; each (vehicle, event) pair counts once.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass

import numpy as np
from scipy.special import stdtrit

from smdt.fakes.sumo.world import Vehicles
from smdt.roadnet.net import RoadNet
from smdt.sim.events import WorldEvent


class Encounters:
    """Tracks which vehicles met which active events, from each step's vehicle view."""

    def __init__(self, net: RoadNet, events: Sequence[WorldEvent]) -> None:
        self.net, self.events = net, list(events)
        self.pairs: dict[tuple[str, str], float] = {}  # (vehicle, event) -> when first met
        self._road: dict[str, str] = {}
        self._link: dict[str, int] = {}  # last normal link of each vehicle

    def update(self, t: float, veh: Vehicles) -> None:
        active = [e for e in self.events if e.active(t)]
        on_link = {e.index: e.eid for e in active if e.where == "link"}
        at_node = {e.index: e.eid for e in active if e.where == "node"}
        for i, vid in enumerate(veh.ids):
            road = veh.road[i]
            if self._road.get(vid) == road and not (at_node and veh.node[i] >= 0):
                continue
            self._road[vid] = road
            link, node, prev = int(veh.link[i]), int(veh.node[i]), self._link.get(vid)
            passed: list[int] = []
            if node >= 0:
                passed.append(node)
            elif link >= 0 and link != prev:
                if link in on_link:
                    self.pairs.setdefault((vid, on_link[link]), t)
                if prev is not None:
                    passed += [int(self.net.link_to[prev]), int(self.net.link_from[link])]
            for n in passed:
                if n in at_node:
                    self.pairs.setdefault((vid, at_node[n]), t)
            if link >= 0:
                self._link[vid] = link

    def per_vehicle(self) -> dict[str, int]:
        out: dict[str, int] = {}
        for vid, _ in self.pairs:
            out[vid] = out.get(vid, 0) + 1
        return out


def mean_ci(values: Iterable[float], level: float = 0.95) -> tuple[float, float]:
    """(mean, half-width of the `level` confidence interval); NaN mean for no values, 0
    half-width for one value."""
    x = np.asarray(list(values), dtype=np.float64)
    if x.size == 0:
        return math.nan, math.nan
    if x.size == 1:
        return float(x[0]), 0.0
    half = stdtrit(x.size - 1, 0.5 + level / 2) * x.std(ddof=1) / math.sqrt(x.size)
    return float(x.mean()), float(half)


@dataclass(frozen=True)
class VehicleRecord:
    vid: str
    group: str  # "cav" or "unconnected"
    depart: float
    travel_time_s: float
    route_length_m: float
    encounters: int
    finished: bool
    reroutes: int

    CSV_FIELDS = ("vid", "group", "depart", "travel_time_s", "route_length_m", "encounters",
                  "finished", "reroutes")

    def row(self) -> list[object]:
        return [getattr(self, f) for f in self.CSV_FIELDS]


def group_stats(records: Sequence[VehicleRecord]) -> dict[str, float | int]:
    """The summary of one group of vehicles (the keys results.json promises, and more)."""
    tt, tt_ci = mean_ci(r.travel_time_s for r in records)
    enc, enc_ci = mean_ci(r.encounters for r in records)
    length, _ = mean_ci(r.route_length_m for r in records if r.finished)
    return {
        "vehicles": len(records),
        "finished": sum(r.finished for r in records),
        "mean_travel_time_s": tt,
        "travel_time_ci95_s": tt_ci,
        "mean_route_length_m": length,
        "encounters_per_vehicle": enc,
        "encounters_ci95": enc_ci,
        "share_encountering": (sum(r.encounters > 0 for r in records) / len(records)
                               if records else math.nan),
    }


def groups(records: Sequence[VehicleRecord]) -> dict[str, dict[str, float | int]]:
    return {
        "cav": group_stats([r for r in records if r.group == "cav"]),
        "unconnected": group_stats([r for r in records if r.group == "unconnected"]),
        "all": group_stats(records),
    }


def timing(values_ms: Sequence[float]) -> dict[str, float]:
    x = np.asarray(values_ms, dtype=np.float64)
    if x.size == 0:
        return {"mean": math.nan, "p95": math.nan, "max": math.nan}
    return {"mean": float(x.mean()), "p95": float(np.percentile(x, 95)), "max": float(x.max())}
