"""What the DT can see: the links and junctions inside the range of a sensor that reports.

Each link's driving lane is sampled every `step_m` metres; a link counts as observed by a set of
circles (RSU poses with range_m, reporting CAVs with their sensing range) when at least
`min_share` of its samples lie inside one of them. A junction counts as observed when its
centre lies inside a circle. A sensor counts while it reported within observed_ttl_s.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.spatial import cKDTree

from smdt.cloud.twin_config import EngineConfig
from smdt.roadnet.net import RoadNet


def _samples(net: RoadNet, step_m: float) -> tuple[np.ndarray, np.ndarray]:
    """Points every <= step_m along each link's driving lane, with the link of each point."""
    rows = net.link_lane.astype(np.int64)
    start, stop = net.lane_ptr[rows], net.lane_ptr[rows + 1]
    n_pts = stop - start
    link_of_pt = np.repeat(np.arange(net.n_links), n_pts)
    idx = np.repeat(start - np.cumsum(n_pts) + n_pts, n_pts) + np.arange(n_pts.sum())
    pts = net.lane_xy[idx]
    seg = link_of_pt[:-1] == link_of_pt[1:]
    a, b, seg_link = pts[:-1][seg], pts[1:][seg], link_of_pt[:-1][seg]
    n_sub = np.maximum(1, np.ceil(np.hypot(*(b - a).T) / step_m)).astype(np.int64)
    rep = np.repeat(np.arange(a.shape[0]), n_sub)
    t = (np.arange(rep.size) - np.repeat(np.cumsum(n_sub) - n_sub, n_sub)) / n_sub[rep]
    inner = a[rep] + t[:, None] * (b - a)[rep]
    last = np.flatnonzero(np.r_[link_of_pt[1:] != link_of_pt[:-1], True])
    return np.vstack([inner, pts[last]]), np.concatenate([seg_link[rep], link_of_pt[last]])


class Coverage:
    """Spatial index over link samples; answers "which links do these circles observe"."""

    def __init__(self, net: RoadNet, step_m: float = 5.0, min_share: float = 0.5) -> None:
        self.n_links = net.n_links
        self.min_share = min_share
        self._pts, self._link = _samples(net, step_m)
        self._per_link = np.bincount(self._link, minlength=self.n_links)
        self._tree = cKDTree(self._pts)

    def observed(self, centers: np.ndarray, radii: np.ndarray | float) -> np.ndarray:
        """(n_links,) bool: links with at least min_share of their samples inside a circle."""
        centers = np.asarray(centers, dtype=np.float64).reshape(-1, 2)
        if centers.shape[0] == 0:
            return np.zeros(self.n_links, dtype=bool)
        radii = np.broadcast_to(np.asarray(radii, dtype=np.float64), (centers.shape[0],))
        hits = self._tree.query_ball_point(centers, r=radii)
        inside = np.unique(np.concatenate([np.asarray(h, dtype=np.int64) for h in hits]))
        share = np.bincount(self._link[inside], minlength=self.n_links) / np.maximum(
            self._per_link, 1)
        return share >= self.min_share


@dataclass(frozen=True)
class Observed:
    """One step's view: (n_links,) and (n_nodes,) bool."""

    links: np.ndarray
    nodes: np.ndarray


class Observation:
    """The network's link samples and its one node index, and the deployment's RSUs."""

    def __init__(self, net: RoadNet, config: EngineConfig) -> None:
        self.config = config
        self.coverage = Coverage(net)
        self.node_tree = cKDTree(net.node_xy)
        self.rsu_links = {r.id: self.coverage.observed([(r.x, r.y)], r.range_m)
                          for r in config.rsus}

    def observed(self, now: float, rsu_seen: dict[str, float],
                 cav_seen: dict[str, tuple[float, float, float]]) -> Observed:
        """Links and junctions inside the range of an RSU or near a CAV (at its last
        position) that reported within observed_ttl_s."""
        th = self.config.thresholds
        rsus = [r for r in self.config.rsus
                if now - rsu_seen.get(r.id, -np.inf) <= th.observed_ttl_s]
        cavs = [(x, y, self.config.cav_sensing.get(c, th.cav_sensing_range_m))
                for c, (x, y, t) in cav_seen.items() if now - t <= th.observed_ttl_s]
        links = np.zeros(self.coverage.n_links, dtype=bool)
        for r in rsus:
            links |= self.rsu_links[r.id]
        if cavs:
            arr = np.array(cavs, dtype=np.float64)
            links |= self.coverage.observed(arr[:, :2], arr[:, 2])
        nodes = np.zeros(self.node_tree.n, dtype=bool)
        circles = [(r.x, r.y, r.range_m) for r in rsus] + cavs
        if circles:
            arr = np.array(circles, dtype=np.float64)
            hits = self.node_tree.query_ball_point(arr[:, :2], r=arr[:, 2])
            nodes[np.concatenate([np.asarray(h, dtype=np.int64) for h in hits])] = True
        return Observed(links, nodes)
