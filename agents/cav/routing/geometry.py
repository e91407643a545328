"""Where the CAV is on its route: arc length along the polyline, distance to the next junction.

A `RouteGeometry` is the route's polyline (the waypoint file's x, y) with the arc length at
which each link ends, i.e. where the intersection area of the junction after it begins. Link
ends come from the road network (the last point of each link's driving lane, projected onto the
polyline), so the same code serves cloud routes and the deployment's default route. Pure numpy.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from smdt.roadnet.net import RoadNet

BACK_M = 5.0  # how far behind the last position a new one may project (GNSS/NDT jitter)
AHEAD_M = 60.0  # how far ahead (one loop period at any sane speed)


@dataclass(frozen=True)
class Progress:
    s: float  # m along the route
    lateral_m: float  # distance from the polyline
    link_index: int  # index in `links` of the link at s
    junction: str | None  # id of the next junction, None after the last one
    to_junction_m: float  # m to its intersection area (inf when none)


def _project(xy: np.ndarray, s: np.ndarray, p: np.ndarray,
             lo: float = -np.inf, hi: float = np.inf) -> tuple[float, float]:
    """(arc length, distance) of the closest point of the polyline to `p`, within [lo, hi]."""
    a, b = xy[:-1], xy[1:]
    d = b - a
    seg2 = np.einsum("ij,ij->i", d, d)
    t = np.clip(np.einsum("ij,ij->i", p - a, d) / np.where(seg2 > 0, seg2, 1.0), 0.0, 1.0)
    closest = a + t[:, None] * d
    dist = np.hypot(*(closest - p).T)
    at = s[:-1] + t * np.sqrt(seg2)
    dist = np.where((at >= lo) & (at <= hi), dist, np.inf)
    k = int(np.argmin(dist))
    if not np.isfinite(dist[k]):
        return float(np.clip(at[k], lo, hi)), np.inf
    return float(at[k]), float(dist[k])


@dataclass(frozen=True, eq=False)
class RouteGeometry:
    route_id: str
    version: int
    links: tuple[str, ...]
    junctions: tuple[str, ...]  # junction after links[k], k < len(links) - 1
    xy: np.ndarray  # (N, 2)
    s: np.ndarray  # (N,) cumulative arc length
    junction_s: np.ndarray  # (len(links) - 1,) arc length of each link's end

    @property
    def length_m(self) -> float:
        return float(self.s[-1])

    def locate(self, x: float, y: float, s_hint: float | None = None) -> Progress:
        """Project a pose; with `s_hint` (the last s) only a window around it is searched."""
        p = np.array([x, y], dtype=float)
        lo, hi = (-np.inf, np.inf) if s_hint is None else (s_hint - BACK_M, s_hint + AHEAD_M)
        s_now, lateral = _project(self.xy, self.s, p, lo, hi)
        return self.progress(s_now, lateral)

    def progress(self, s_now: float, lateral_m: float = 0.0) -> Progress:
        k = int(np.searchsorted(self.junction_s, s_now, side="right"))
        if k < len(self.junction_s):
            return Progress(s_now, lateral_m, k, self.junctions[k],
                            float(self.junction_s[k] - s_now))
        return Progress(s_now, lateral_m, len(self.links) - 1, None, np.inf)


def _cumulative(xy: np.ndarray) -> np.ndarray:
    return np.concatenate(([0.0], np.cumsum(np.hypot(*np.diff(xy, axis=0).T))))


def build_geometry(net: RoadNet, route_id: str, version: int, links: Sequence[str],
                   xy: np.ndarray) -> RouteGeometry:
    """Geometry of a route given as edge ids along the polyline `xy` (N >= 2 points)."""
    xy = np.asarray(xy, dtype=float)
    s = _cumulative(xy)
    idx = [net.link(edge) for edge in links]
    ends = [net.link_shape(i)[-1] for i in idx[:-1]]
    junction_s = np.empty(len(ends))
    lo = -np.inf
    for k, end in enumerate(ends):  # in order: a route may pass a place twice
        junction_s[k], _ = _project(xy, s, np.asarray(end), lo, np.inf)
        lo = junction_s[k]
    junctions = tuple(str(net.node_ids[net.link_to[i]]) for i in idx[:-1])
    return RouteGeometry(route_id, version, tuple(links), junctions, xy, s, junction_s)
