"""Spreading one batch of routes over the network (incremental assignment), so that a detour
many users are re-planned onto at once does not become the next jam.

All-or-nothing planning sends every user of a re-plan down the route that is fastest on
today's journey times, though each of them adds to those times. Here the batch is planned in
slices: each slice on the journey times plus the delay the users of the slices before it add
to the links they were given, by the same Greenshields law the traffic state turns densities
into journey times with (monitoring.traffic.journey_time). A re-plan's users pass any one link
within about `Tuning.assign_horizon_s` of each other, so a user assigned to a link counts as
the share of that window it spends there (journey time / horizon, at most one vehicle) more
on it. This is the classic incremental loading of static traffic assignment (Sheffi, Urban
Transportation Networks, 1985, sec. 5.2).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from smdt.cloud.monitoring.traffic import journey_time
from smdt.cloud.routing import csr as rc
from smdt.cloud.routing.graph import LinkGraph


@dataclass(frozen=True)
class Load:
    """What more vehicles on a link do to its journey time: the traffic state's Greenshields
    law with its current densities (all (n_links,), veh/m and m/s)."""

    length: np.ndarray
    v_free: np.ndarray
    density: np.ndarray
    k_max: np.ndarray
    floor_speed: float

    def delay(self, vehicles: np.ndarray) -> np.ndarray:
        """(n_links,) s that `vehicles` more on each link add to its journey time."""
        more = np.divide(vehicles, self.length, out=np.zeros(self.length.size),
                         where=self.length > 0)
        base = journey_time(self.length, self.v_free, self.density, self.k_max,
                            self.floor_speed)
        return journey_time(self.length, self.v_free, self.density + more, self.k_max,
                            self.floor_speed) - base


def slices(n: int, count: int) -> list[np.ndarray]:
    """The users 0..n-1 in `count` slices as equal as can be, in order (none empty)."""
    return [s for s in np.array_split(np.arange(n), max(1, min(count, n))) if s.size]


def presence(t_link: np.ndarray, horizon_s: float) -> np.ndarray:
    """(n_links,) vehicles one user assigned to a link counts as on it: the share of the
    horizon it spends there, at most one."""
    return np.minimum(np.asarray(t_link, np.float64) / horizon_s, 1.0)


def vehicles_on(ptr: np.ndarray, links: np.ndarray, present: np.ndarray,
                skip_first: bool = True) -> np.ndarray:
    """(n_links,) vehicles the routes add to each link: `present` (per link) per route using
    it. A route's first link is where its user is already counted (skip_first)."""
    keep = np.ones(links.size, dtype=bool)
    if skip_first and links.size:
        starts = ptr[:-1][np.diff(ptr) > 0]
        keep[starts] = False
    return np.bincount(links[keep], minlength=present.size) * present


def loaded_costs(graph: LinkGraph, t_link: np.ndarray, load: Load,
                 routes: tuple[np.ndarray, np.ndarray], present: np.ndarray) -> np.ndarray:
    """Each route (CSR ptr, links) its time with every route of the batch on the network
    (the static model's travel time of an assignment): journey times plus their delay."""
    ptr, links = routes
    t = t_link + load.delay(vehicles_on(ptr, links, present))
    return rc.route_weights(graph, graph.weights(t), ptr, links)
