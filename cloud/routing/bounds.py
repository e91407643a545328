"""Free-flow lower bounds of the time between two links, for the goal-directed planner: exact
(all pairs) on small networks, from landmarks (ALT) on large ones, and per cell of links.

A landmark L bounds the free-flow time between links: d(x, y) >= d(x, L) - d(y, L) and
d(x, y) >= d(L, y) - d(L, x). Journey times never beat free flow (Greenshields) and blocked links
only cost more, so a free-flow bound holds on the current weights too. Up to
`Tuning.exact_max_links` links the whole free-flow distance table is kept instead (uint16,
rounded down), which bounds best. Links are grouped in cells (graph Voronoi regions around
random centres; one link per cell with the exact table) with the range of each landmark row
over the cell, so the links a user's search may need are found per cell. Bounds are built
inside the largest strongly connected component, where every distance is finite; pairs outside
it go to plain trees.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import connected_components, dijkstra

from smdt.cloud.routing.graph import LinkGraph
from smdt.cloud.routing.tuning import Tuning

NO_ROUTE = np.iinfo(np.uint16).max


def _cells(fwd: csr_matrix, in_scc: np.ndarray, size: int, rng: np.random.Generator
           ) -> np.ndarray:
    """Cell of each link: the nearest of random centres (graph Voronoi); -1 outside the SCC."""
    members = np.flatnonzero(in_scc)
    if size <= 1:
        label = np.full(fwd.shape[0], -1, dtype=np.int64)
        label[members] = np.arange(members.size)
        return label
    centres = np.sort(rng.choice(members, size=max(1, members.size // size), replace=False))
    _, _, source = dijkstra(fwd, indices=centres, min_only=True, return_predecessors=True)
    label = np.full(fwd.shape[0], -1, dtype=np.int64)
    label[in_scc] = np.searchsorted(centres, source[in_scc])
    return label


def _padded(ptr: np.ndarray, values: np.ndarray, width: int) -> np.ndarray:
    """CSR rows padded with -1 to `width`, as int32."""
    deg = np.diff(ptr)
    out = np.full((deg.size, width), -1, dtype=np.int32)
    row = np.repeat(np.arange(deg.size), deg)
    out[row, np.arange(values.size) - ptr[row]] = values
    return out


@dataclass(frozen=True, eq=False)
class Exact:
    """All-pairs free-flow times, rounded down to steps of max/65534 s (so still lower bounds)
    in uint16, by row (from) and by column (to); NO_ROUTE where there is none."""

    by_from: np.ndarray  # (n, n) uint16: [a, b] = time a -> b
    by_to: np.ndarray  # (n, n) uint16: [b, a] = time a -> b
    step: float

    @staticmethod
    def build(times: np.ndarray) -> Exact:
        finite = np.isfinite(times)
        step = max(float(times[finite].max()) / (NO_ROUTE - 1), 1e-9) if finite.any() else 1.0
        q = np.where(finite, np.floor(np.where(finite, times, 0.0) / step), NO_ROUTE)
        q = q.astype(np.uint16)
        return Exact(q, np.ascontiguousarray(q.T), step)

    def between(self, a: np.ndarray, b: np.ndarray) -> np.ndarray:
        q = self.by_from[a, b]
        return np.where(q == NO_ROUTE, np.inf, q * self.step)

    def via(self, origin: np.ndarray, dest: np.ndarray, upper: np.ndarray) -> np.ndarray:
        """(n, n_links) bool: lb(o, x) + lb(x, d) <= upper for each user's (o, d, upper)."""
        a, b = self.by_from[origin], self.by_to[dest]
        limit = np.minimum(np.floor(upper / self.step), 2 * NO_ROUTE)[:, None]
        inside = np.add(a, b, dtype=np.int32) <= limit
        if (limit >= NO_ROUTE).any():  # a sum with NO_ROUTE in it could pass such a limit
            inside &= (a != NO_ROUTE) & (b != NO_ROUTE)
        return inside


@dataclass(frozen=True, eq=False)
class Landmarks:
    phi: np.ndarray  # (R, n_links): d(x, L) and -d(L, x) per landmark L; 0 outside the SCC
    in_scc: np.ndarray  # (n_links,) bool: links the bounds cover (all, with the exact table)
    t_free: np.ndarray  # the free-flow times the bounds are valid above
    exact: Exact | None
    cell_of: np.ndarray  # (n_links,) cell of each link; n_cells outside the SCC
    rank: np.ndarray  # (n_links,) position of a link inside its cell
    cell_ptr: np.ndarray  # (n_cells + 1,) CSR of the cells' members
    cell_members: np.ndarray
    cell_lo: np.ndarray  # (R, n_cells) min of each row over each cell
    cell_hi: np.ndarray  # (R, n_cells) max
    # walks: (2 n_links, max degree) connection index of each out-edge, forward for rows
    # below n_links, backward (the connections into the link) above; -1 where none
    walk_conn: np.ndarray | None = None
    walk_next: np.ndarray | None = None  # the link each of those edges leads to (+ n_links
    # above: a backward walk's links are shifted by n_links)

    @staticmethod
    def build(graph: LinkGraph, t_free: np.ndarray, *, tuning: Tuning = Tuning(),
              seed: int = 0) -> Landmarks:
        w = graph.weights(t_free)
        fwd, rev = graph.forward(w), graph.reverse(w)
        rng = np.random.default_rng(seed)
        if graph.n_links <= tuning.exact_max_links:  # the whole table; every link its own cell
            exact = Exact.build(dijkstra(fwd))
            everywhere = np.ones(graph.n_links, dtype=bool)
            return Landmarks._with_cells(np.zeros((0, graph.n_links)), everywhere, t_free,
                                         exact, np.arange(graph.n_links))
        _, label = connected_components(fwd, directed=True, connection="strong")
        in_scc = label == np.bincount(label).argmax()
        members = np.flatnonzero(in_scc)
        # farthest-point choice: each landmark far (in time) from the ones before
        start = int(rng.choice(members))
        far = dijkstra(fwd, indices=start) + dijkstra(rev, indices=start)
        to_l, from_l = [], []
        nearest = np.full(graph.n_links, np.inf)
        cand = np.where(in_scc, far, -np.inf)
        for _ in range(min(tuning.n_landmarks, members.size)):
            lm = int(np.argmax(cand))
            d_to, d_from = dijkstra(rev, indices=lm), dijkstra(fwd, indices=lm)
            to_l.append(d_to)
            from_l.append(d_from)
            nearest = np.minimum(nearest, d_to + d_from)
            cand = np.where(in_scc, nearest, -np.inf)
        phi = np.vstack([*to_l, *(-d for d in from_l)])
        phi[:, ~in_scc] = 0.0
        size = max(2, round(np.sqrt(members.size) / tuning.cell_divisor))
        lm = Landmarks._with_cells(phi, in_scc, t_free, None, _cells(fwd, in_scc, size, rng))
        width = max(int(np.diff(graph.fwd_ptr).max(initial=1)),
                    int(np.diff(graph.rev_ptr).max(initial=1)))
        conn = np.vstack([_padded(graph.fwd_ptr, np.arange(graph.n_conns), width),
                          _padded(graph.rev_ptr, graph.rev_order, width)])
        nxt = np.where(conn >= 0, np.concatenate([graph.conn_to, graph.conn_from])[
            conn + np.where(np.arange(conn.shape[0]) < graph.n_links, 0,
                            graph.n_conns)[:, None]], -1)
        nxt[graph.n_links :][nxt[graph.n_links :] >= 0] += graph.n_links
        return replace(lm, walk_conn=conn, walk_next=nxt.astype(np.int32))

    @staticmethod
    def _with_cells(phi: np.ndarray, covered: np.ndarray, t_free: np.ndarray,
                    exact: np.ndarray | None, cell_of: np.ndarray) -> Landmarks:
        members = np.flatnonzero(covered)
        n_cells = int(cell_of.max()) + 1
        order = members[np.argsort(cell_of[members], kind="stable")]
        cell_ptr = np.searchsorted(cell_of[order], np.arange(n_cells + 1))
        rank = np.zeros(covered.size, dtype=np.int64)
        rank[order] = np.arange(order.size) - np.repeat(cell_ptr[:-1], np.diff(cell_ptr))
        cell_of = np.where(covered, cell_of, n_cells)
        by_cell = np.take(phi, order, axis=1)
        lo = hi = np.zeros((0, n_cells))
        if phi.size:
            lo = np.minimum.reduceat(by_cell, cell_ptr[:-1], axis=1)
            hi = np.maximum.reduceat(by_cell, cell_ptr[:-1], axis=1)
        return Landmarks(phi, covered, np.asarray(t_free, np.float64), exact, cell_of, rank,
                         cell_ptr, order, lo, hi)

    @property
    def n_cells(self) -> int:
        return self.cell_ptr.size - 1

    def usable(self, t_link: np.ndarray, tuning: Tuning) -> bool:
        """Whether the bounds hold on these journey times (none below free flow)."""
        return bool(np.all(t_link >= self.t_free * (1 - tuning.free_flow_tol)))

    def at(self, links: np.ndarray) -> np.ndarray:
        """(R, *links.shape): the landmark potentials of links (a C-ordered gather, so that
        the max over R runs over whole rows)."""
        return np.take(self.phi, links, axis=1)

    def lower_bound(self, a: np.ndarray, b: np.ndarray) -> np.ndarray:
        """Free-flow lower bound of the time from links a to links b (same shapes, in SCC)."""
        if self.exact is not None:
            return self.exact.between(a, b)
        return np.maximum((self.at(a) - self.at(b)).max(axis=0), 0.0)

    def landmark_bound(self, a: np.ndarray, b: np.ndarray) -> np.ndarray:
        """The landmark bound alone, in float64 (exact enough to prove a route fastest)."""
        return np.maximum((self.at(a) - self.at(b)).max(axis=0), 0.0)
