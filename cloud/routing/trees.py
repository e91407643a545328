"""Exact fastest routes by shortest-path trees: batched scipy Dijkstra, one tree per distinct
destination (on the reversed graph) or per distinct origin, and the loops back to a user's link.

Trees are rooted on whichever side of the batch has fewer distinct links and computed in chunks
of one `scipy.sparse.csgraph.dijkstra` call each; routes are read off the predecessor rows for
all users at once.
"""

from __future__ import annotations

import numpy as np
from scipy.sparse.csgraph import dijkstra

from smdt.cloud.routing import csr as rc
from smdt.cloud.routing.graph import LinkGraph
from smdt.cloud.routing.tuning import Tuning


def paths(graph: LinkGraph, weights: np.ndarray, origin: np.ndarray, dest: np.ndarray, *,
          tuning: Tuning) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Exact shortest paths origin -> dest for each user: (cost, ptr, links); inf = no path."""
    n = origin.size
    cost = np.full(n, np.inf)
    parts: list[tuple[np.ndarray, np.ndarray, np.ndarray]] = []
    by_dest = np.unique(dest).size <= np.unique(origin).size
    roots, inv = np.unique(dest if by_dest else origin, return_inverse=True)
    matrix = graph.reverse(weights) if by_dest else graph.forward(weights)
    chunk = max(1, tuning.tree_cells // max(graph.n_links, 1))
    order = np.argsort(inv, kind="stable")
    bounds = np.searchsorted(inv[order], np.arange(0, roots.size + chunk, chunk))
    for c, lo in enumerate(range(0, roots.size, chunk)):
        users = order[bounds[c] : bounds[c + 1]]
        here = roots[lo : lo + chunk]
        dist, pred = dijkstra(matrix, directed=True, indices=here, return_predecessors=True)
        pred[np.arange(here.size), here] = here  # each root points at itself: walks stop there
        row = inv[users] - lo
        far = origin[users] if by_dest else dest[users]
        cost[users] = dist[row, far]
        ok = np.isfinite(cost[users])
        if by_dest:
            ptr, links = rc.walk(pred, origin[users][ok], dest[users][ok], row[ok],
                                 tuning=tuning)
        else:  # walk back from the destination, then reverse each route
            ptr, links = rc.walk(pred, dest[users][ok], origin[users][ok], row[ok],
                                 tuning=tuning)
            links = rc.reverse(ptr, links)
        parts.append((users[ok], ptr, links))
    return cost, *rc.merge(n, parts)


def loops(graph: LinkGraph, weights: np.ndarray, link: np.ndarray, *, tuning: Tuning
          ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Routes that leave `link` and come back to it (destination behind the user on its link)."""
    cost, ptr, links = np.full(link.size, np.inf), [0], []
    for i, a in enumerate(link.tolist()):
        lo, hi = graph.fwd_ptr[a], graph.fwd_ptr[a + 1]
        succ, w = graph.conn_to[lo:hi], weights[lo:hi]
        best_route: list[int] = []
        if succ.size:
            c, p, r = paths(graph, weights, succ, np.full(succ.size, a), tuning=tuning)
            total = w + c
            j = int(np.argmin(total))
            if np.isfinite(total[j]):
                cost[i] = total[j]
                best_route = [a, *r[p[j] : p[j + 1]].tolist()]
        links.extend(best_route)
        ptr.append(len(links))
    return cost, np.array(ptr), np.array(links, dtype=np.int64)
