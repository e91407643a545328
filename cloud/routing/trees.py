"""Batched fastest routes on the link graph with scipy's Dijkstra (the kernel of Algorithm 1).

One shortest-path tree per distinct destination (on the reversed graph) or per distinct origin,
whichever side of the batch has fewer distinct links, computed in chunks by one
`scipy.sparse.csgraph.dijkstra` call each; routes are read off the predecessor arrays for all
users at once. Blocked links are +inf for a route that can avoid them; a user whose destination
cannot be reached around them gets the route that crosses the fewest of them (status DEGRADED);
one that cannot be reached at all is UNREACHABLE. A route that starts or ends on a blocked
link is DEGRADED too.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.sparse.csgraph import dijkstra

from smdt.cloud.routing import csr as rc
from smdt.cloud.routing import pruned
from smdt.cloud.routing.bounds import Landmarks
from smdt.cloud.routing.graph import LinkGraph

OK, DEGRADED, UNREACHABLE = 0, 1, 2
STATUS = ("ok", "degraded", "unreachable")
BLOCK_PENALTY_S = 1e7  # per blocked link in the fallback: fewest events first, then time
TREE_CELLS = 4_000_000  # dist + predecessor cells per dijkstra call (memory bound)


@dataclass(frozen=True)
class PlanResult:
    """Per user: status, cost (s, end of origin link to end of destination link, on the real
    journey times even where blocked) and the route as CSR (`links[ptr[i]:ptr[i+1]]`)."""

    status: np.ndarray
    cost: np.ndarray
    ptr: np.ndarray
    links: np.ndarray

    def route(self, i: int) -> np.ndarray:
        return self.links[self.ptr[i] : self.ptr[i + 1]]

    def __len__(self) -> int:
        return self.status.size


PY_WALK_USERS = 64  # below this many users, walking in Python beats numpy's per-step cost


def _walk(pred: np.ndarray, row: np.ndarray, start: np.ndarray, stop: np.ndarray
          ) -> tuple[np.ndarray, np.ndarray]:
    """Follow predecessor rows from start until stop for every user; CSR of visited links."""
    if start.size <= PY_WALK_USERS:
        out, ptr = [], [0]
        for r, a, b in zip(row.tolist(), start.tolist(), stop.tolist(), strict=True):
            p, cur = pred[r], a
            out.append(cur)
            while cur != b and cur >= 0:
                cur = int(p[cur])
                if cur >= 0:
                    out.append(cur)
            ptr.append(len(out))
        return np.array(ptr, dtype=np.int64), np.array(out, dtype=np.int64)
    steps = [start]
    cur = start.copy()
    active = cur != stop
    while active.any():
        nxt = np.full_like(cur, -1)
        nxt[active] = pred[row[active], cur[active]]
        active &= nxt >= 0
        cur = np.where(active, nxt, cur)
        steps.append(np.where(active, nxt, -1))
        active &= cur != stop
    table = np.column_stack(steps)
    mask = table >= 0
    ptr = np.concatenate(([0], np.cumsum(mask.sum(axis=1))))
    return ptr, table[mask]


def _trees(graph: LinkGraph, weights: np.ndarray, origin: np.ndarray, dest: np.ndarray
           ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Exact shortest paths origin -> dest for each user: (cost, ptr, links); inf = no path."""
    n = origin.size
    cost = np.full(n, np.inf)
    parts: list[tuple[np.ndarray, np.ndarray, np.ndarray]] = []
    by_dest = np.unique(dest).size <= np.unique(origin).size
    roots, inv = np.unique(dest if by_dest else origin, return_inverse=True)
    matrix = graph.reverse(weights) if by_dest else graph.forward(weights)
    chunk = max(1, TREE_CELLS // max(graph.n_links, 1))
    order = np.argsort(inv, kind="stable")
    bounds = np.searchsorted(inv[order], np.arange(0, roots.size + chunk, chunk))
    for c, lo in enumerate(range(0, roots.size, chunk)):
        users = order[bounds[c] : bounds[c + 1]]
        dist, pred = dijkstra(matrix, directed=True, indices=roots[lo : lo + chunk],
                              return_predecessors=True)
        row = inv[users] - lo
        far = origin[users] if by_dest else dest[users]
        cost[users] = dist[row, far]
        ok = np.isfinite(cost[users])
        if by_dest:
            ptr, links = _walk(pred, row[ok], origin[users][ok], dest[users][ok])
        else:  # walk back from the destination, then reverse each route
            ptr, links = _walk(pred, row[ok], dest[users][ok], origin[users][ok])
            links = rc.reverse(ptr, links)
        parts.append((users[ok], ptr, links))
    return cost, *rc.merge(n, parts)


def _loops(graph: LinkGraph, weights: np.ndarray, link: np.ndarray
           ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Routes that leave `link` and come back to it (destination behind the user on its link)."""
    cost, ptr, links = np.full(link.size, np.inf), [0], []
    for i, a in enumerate(link.tolist()):
        lo, hi = graph.fwd_ptr[a], graph.fwd_ptr[a + 1]
        succ, w = graph.conn_to[lo:hi], weights[lo:hi]
        best_route: list[int] = []
        if succ.size:
            c, p, r = _trees(graph, weights, succ, np.full(succ.size, a))
            total = w + c
            j = int(np.argmin(total))
            if np.isfinite(total[j]):
                cost[i] = total[j]
                best_route = [a, *r[p[j] : p[j + 1]].tolist()]
        links.extend(best_route)
        ptr.append(len(links))
    return cost, np.array(ptr), np.array(links, dtype=np.int64)


def _goal_directed(graph: LinkGraph, weights: np.ndarray, origin: np.ndarray,
                   dest: np.ndarray, *, blocked: np.ndarray, landmarks: Landmarks,
                   hint: np.ndarray | None) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Bounded searches for pairs inside the strongly connected core; trees for the others
    and for those the bounded rounds leave open."""
    inside = np.flatnonzero(landmarks.in_scc[origin] & landmarks.in_scc[dest])
    cost = np.full(origin.size, np.inf)
    parts = []
    rest = np.ones(origin.size, dtype=bool)
    if inside.size:
        o, d = origin[inside], dest[inside]
        floor = np.where(blocked[d] & (o != d), BLOCK_PENALTY_S, 0.0)
        c, p, r, done = pruned.search(landmarks, graph, weights, o, d, blocked=blocked,
                                      floor=floor, hint=None if hint is None else hint[inside])
        keep = np.repeat(done, np.diff(p))
        cost[inside[done]] = c[done]
        parts.append((inside[done], np.concatenate(([0], np.cumsum(np.diff(p)[done]))),
                      r[keep]))
        rest[inside[done]] = False
    if rest.any():
        c, p, r = _trees(graph, weights, origin[rest], dest[rest])
        cost[rest] = c
        parts.append((np.flatnonzero(rest), p, r))
    return cost, *rc.merge(origin.size, parts)


def _search(graph: LinkGraph, weights: np.ndarray, origin: np.ndarray, dest: np.ndarray, *,
            loop: np.ndarray, blocked: np.ndarray, landmarks: Landmarks | None = None,
            hint: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    # a few trees on a small network cost less than the bounded search's fixed steps
    few = min(np.unique(origin).size, np.unique(dest).size) * graph.n_links <= pruned.TREE_LINKS
    if landmarks is not None and not loop.any() and not few:
        return _goal_directed(graph, weights, origin, dest, blocked=blocked,
                              landmarks=landmarks, hint=hint)
    if not loop.any():
        return _trees(graph, weights, origin, dest)
    cost = np.full(origin.size, np.inf)
    parts = []
    for mask, fn in ((~loop, lambda: _trees(graph, weights, origin[~loop], dest[~loop])),
                     (loop, lambda: _loops(graph, weights, origin[loop]))):
        c, p, r = fn()
        cost[mask] = c
        parts.append((np.flatnonzero(mask), p, r))
    return cost, *rc.merge(origin.size, parts)


def plan_routes(
    graph: LinkGraph,
    origin: np.ndarray,
    dest: np.ndarray,
    t_link: np.ndarray,
    *,
    blocked: np.ndarray | None = None,
    loop: np.ndarray | None = None,
    landmarks: Landmarks | None = None,
    hint: np.ndarray | None = None,
) -> PlanResult:
    """Fastest route for each (origin link, destination link) pair on journey times `t_link`.

    `blocked` (n_links,) bool: links with +inf journey time. `loop[i]`: user i must leave its
    link and come back (its destination lies behind it on the same link). With `landmarks`
    (large networks) each pair is searched goal-directed instead of by trees; `hint` (an
    expected cost per pair, e.g. of the old route) only speeds that search up."""
    origin, dest = np.asarray(origin, np.int64), np.asarray(dest, np.int64)
    t_link = np.asarray(t_link, np.float64)
    blocked = np.zeros(graph.n_links, bool) if blocked is None else np.asarray(blocked, bool)
    loop = np.zeros(origin.size, bool) if loop is None else np.asarray(loop, bool)
    # one search: a blocked link costs BLOCK_PENALTY_S more than any real route, so a route
    # around the events wins whenever one exists, and otherwise the one crossing fewest of them
    penalised = np.where(blocked, t_link + BLOCK_PENALTY_S, t_link)
    if landmarks is not None and not landmarks.usable(penalised):
        landmarks = None  # journey times below free flow: the potentials would not be exact
    cost, ptr, links = _search(graph, graph.weights(penalised), origin, dest, loop=loop,
                               blocked=blocked, landmarks=landmarks, hint=hint)
    status = np.where(np.isfinite(cost), OK, UNREACHABLE).astype(np.int8)
    seg = np.repeat(np.arange(origin.size), np.diff(ptr))
    crosses = np.bincount(seg, weights=blocked[links], minlength=origin.size) > 0
    status[(status == OK) & crosses] = DEGRADED
    real = rc.route_weights(graph, graph.weights(t_link), ptr, links)
    return PlanResult(status, np.where(status == UNREACHABLE, np.inf, real), ptr, links)


