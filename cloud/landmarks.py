"""Exact goal-directed search for large networks: A* with landmark potentials (ALT), run by
scipy's Dijkstra on reduced weights.

A landmark L gives every link v a lower bound of its free-flow time to a destination b:
d(v, b) >= d(v, L) - d(b, L) and d(v, b) >= d(L, b) - d(L, v). With such a potential phi,
w'(u, v) = w(u, v) - phi(u) + phi(v) >= 0 whenever w >= free-flow weights (Greenshields never
beats free flow; blocked links only cost more), and the reduced distance to b is the true one
minus phi(a) - phi(b). One landmark per query makes w' independent of the destination, so one
reduced graph per landmark serves every user; scipy's `limit` then stops each search once it is
past b, which settles only the links near the fastest routes instead of the whole network.
Potentials are built inside the largest strongly connected component, where every landmark
distance is finite; queries outside it go to the plain trees.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import connected_components, dijkstra

from smdt.cloud.linkgraph import LinkGraph

N_LANDMARKS = 8
FIRST_SLACK = (0.0, 1.0)  # first limit: share of the lower bound + seconds; then x4


@dataclass(frozen=True, eq=False)
class Landmarks:
    phi: np.ndarray  # (2K, n_links): potential per option (d(v, L) or -d(L, v)), 0 outside
    in_scc: np.ndarray  # (n_links,) bool
    t_free: np.ndarray  # the free-flow times the potentials are valid above

    @staticmethod
    def build(graph: LinkGraph, t_free: np.ndarray, k: int = N_LANDMARKS,
              seed: int = 0) -> Landmarks:
        w = graph.weights(t_free)
        fwd, rev = graph.forward(w), graph.reverse(w)
        _, label = connected_components(fwd, directed=True, connection="strong")
        in_scc = label == np.bincount(label).argmax()
        members = np.flatnonzero(in_scc)
        rng = np.random.default_rng(seed)
        # farthest-point choice: each landmark far (in time) from the ones before
        start = int(rng.choice(members))
        far = dijkstra(fwd, indices=start) + dijkstra(rev, indices=start)
        chosen: list[int] = []
        to_l, from_l = [], []
        nearest = np.full(graph.n_links, np.inf)
        cand = np.where(in_scc, far, -np.inf)
        for _ in range(min(k, members.size)):
            lm = int(np.argmax(cand))
            chosen.append(lm)
            d_to, d_from = dijkstra(rev, indices=lm), dijkstra(fwd, indices=lm)
            to_l.append(d_to)
            from_l.append(d_from)
            nearest = np.minimum(nearest, d_to + d_from)
            cand = np.where(in_scc, nearest, -np.inf)
        phi = np.vstack([np.array(to_l), -np.array(from_l)])
        phi[:, ~in_scc] = 0.0
        return Landmarks(phi, in_scc, np.asarray(t_free, np.float64))

    def usable(self, t_link: np.ndarray) -> bool:
        return bool(np.all(t_link >= self.t_free * (1 - 1e-12)))

    def search(self, graph: LinkGraph, weights: np.ndarray, origin: np.ndarray,
               dest: np.ndarray, hint: np.ndarray | None = None
               ) -> tuple[np.ndarray, list[np.ndarray]]:
        """Exact fastest paths for (origin, dest) pairs inside the component: (cost, routes).

        `hint`: an expected cost per pair (e.g. of the user's old route); it only sets where
        the first search stops, so a good hint saves repeated searches, a bad one costs one."""
        hint = np.full(origin.size, np.nan) if hint is None else np.asarray(hint, np.float64)
        bounds = self.phi[:, origin] - self.phi[:, dest]
        option = np.argmax(bounds, axis=0)
        pi_a = np.maximum(bounds[option, np.arange(origin.size)], 0.0)
        cost = np.full(origin.size, np.inf)
        routes: list[np.ndarray] = [np.zeros(0, np.int64)] * origin.size
        inside = self.in_scc[graph.conn_from] & self.in_scc[graph.conn_to]
        for j in np.unique(option).tolist():
            phi = self.phi[j]
            reduced = weights - phi[graph.conn_from] + phi[graph.conn_to]
            reduced = np.where(inside, np.maximum(reduced, 0.0), np.inf)
            matrix = graph.forward(reduced)
            for i in np.flatnonzero(option == j).tolist():
                cost[i], routes[i] = self._one(matrix, int(origin[i]), int(dest[i]),
                                               float(pi_a[i]), float(hint[i]))
        return cost, routes

    @staticmethod
    def _one(matrix: csr_matrix, a: int, b: int, pi_a: float, hint: float
             ) -> tuple[float, np.ndarray]:
        limit = FIRST_SLACK[0] * pi_a + FIRST_SLACK[1]
        if np.isfinite(hint) and hint > pi_a:  # the hint's reduced cost, and a little more
            limit = max(limit, hint - pi_a + FIRST_SLACK[1])
        settled = -1
        while True:
            dist, pred = dijkstra(matrix, directed=True, indices=a, limit=limit,
                                  return_predecessors=True)
            if np.isfinite(dist[b]):
                path = [b]
                while path[-1] != a:
                    path.append(int(pred[path[-1]]))
                return float(dist[b] + pi_a), np.array(path[::-1], dtype=np.int64)
            if not np.isfinite(limit):
                return float("inf"), np.zeros(0, np.int64)
            # nothing new settled (only blocked links' penalties lie ahead), or past the
            # range of real routes: search it all at once
            now_settled = int(np.isfinite(dist).sum())
            limit = limit * 4 if limit < 1e6 and now_settled > settled else np.inf
            settled = now_settled
