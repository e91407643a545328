"""Seeded random OD demand for the SUMO evaluation, with each trip's static free-flow route.

The demand of a seed does not depend on the CAV share or the event count: which vehicles are
CAV users is the first `cav_users` of one seeded permutation, so 10 users are a subset of 20
and every point of a sweep compares the same trips.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from smdt.cloud.routing import OK, LinkGraph, plan_routes
from smdt.errors import SmdtError
from smdt.roadnet.net import RoadNet
from smdt.sim.config import DemandSpec

DEMAND_STREAM = 1  # numpy SeedSequence spawn keys: one independent stream per purpose
CAV_STREAM = 2
FLOW_STREAM = 5


class DemandError(SmdtError, ValueError):
    """The network cannot hold the asked-for demand (too small, or not connected)."""


@dataclass(frozen=True)
class Trip:
    """One vehicle: when it enters, from which link to which, and its static route."""

    vid: str
    depart: float  # s
    origin: int  # link index; departs at the link's start
    dest: int  # link index; arrives at the link's end
    cav: bool
    route: tuple[int, ...]  # free-flow fastest route, origin ... dest


def free_flow_times(net: RoadNet) -> np.ndarray:
    """(n_links,) s to drive each link at its speed limit."""
    return np.asarray(net.link_length / np.maximum(net.link_v_free, 0.1), dtype=np.float64)


def static_routes(net: RoadNet, graph: LinkGraph, origin: Sequence[int], dest: Sequence[int]
                  ) -> list[tuple[int, ...] | None]:
    """Free-flow fastest route of each pair (None where there is none)."""
    res = plan_routes(graph, np.asarray(origin), np.asarray(dest), free_flow_times(net))
    return [tuple(res.route(i).tolist()) if res.status[i] == OK else None
            for i in range(len(res))]


def make_demand(net: RoadNet, graph: LinkGraph, spec: DemandSpec, seed: int, cav_users: int
                ) -> list[Trip]:
    """`spec.vehicles` trips ordered by departure; raises DemandError if they cannot be drawn."""
    rng = np.random.default_rng([seed, DEMAND_STREAM])
    n = spec.vehicles
    pairs: list[tuple[int, int, tuple[int, ...]]] = []
    for _ in range(50):
        if len(pairs) >= n:
            break
        a = rng.integers(0, net.n_links, size=2 * n + 16)
        b = rng.integers(0, net.n_links, size=a.size)
        keep = a != b
        a, b = a[keep], b[keep]
        for o, d, route in zip(a.tolist(), b.tolist(), static_routes(net, graph, a, b),
                               strict=True):
            if route is not None and net.route_length(route) >= spec.min_trip_m:
                pairs.append((o, d, route))
    if len(pairs) < n:
        raise DemandError(f"{net.file}: found only {len(pairs)} of {n} OD pairs with a route of "
                          f"at least {spec.min_trip_m} m")
    depart = np.sort(rng.uniform(0.0, spec.duration_s, size=n))
    cav = np.zeros(n, dtype=bool)
    cav[np.random.default_rng([seed, CAV_STREAM]).permutation(n)[:cav_users]] = True
    width = len(str(n - 1))
    return [Trip(f"veh{i:0{width}d}", round(float(depart[i]), 1), o, d, bool(cav[i]), r)
            for i, (o, d, r) in enumerate(pairs[:n])]


@dataclass(frozen=True)
class Flow:
    """How often free-flow routes of uniform random OD pairs use each link and pass each
    junction: where traffic is, independent of any run's seed."""

    link: np.ndarray  # (n_links,) routes using the link
    node: np.ndarray  # (n_nodes,) routes passing through the junction


def route_flow(net: RoadNet, graph: LinkGraph, samples: int = 2000, seed: int = 0) -> Flow:
    rng = np.random.default_rng([seed, FLOW_STREAM])
    a = rng.integers(0, net.n_links, samples)
    b = rng.integers(0, net.n_links, samples)
    link, node = np.zeros(net.n_links), np.zeros(net.n_nodes)
    for route in static_routes(net, graph, a, b):
        if route is not None:
            links = np.asarray(route)
            np.add.at(link, links, 1.0)
            np.add.at(node, net.link_to[links[:-1]], 1.0)
    return Flow(link, node)
