"""Exact fastest routes for a batch of pairs inside the strongly connected core, with lower
bounds (cloud.landmarks): a descent along tight links first, then Dijkstra on pruned subgraphs.

Descent: a link y after x is tight when w(x, y) + lb(y, d) = lb(x, d); a path of tight links
costs exactly lb(o, d), which bounds every route, so it is a fastest one. On grids, where bounds
are exact and ties everywhere, this finds most routes at the cost of walking them.
Pruning: a link x can lie on a route of cost <= U only if lb(o, x) + lb(x, d) <= U. Dijkstra
on the links that pass finds a route of cost c; c <= U proves it fastest in the whole network
(every faster route lies inside). Otherwise U grows (to c when a route was found, which then
must succeed) and the user is searched again. The pruned subgraphs of many users are disjoint
blocks of one CSR, and one multi-source Dijkstra (`min_only`) settles each block from its own
origin, so a call costs what its blocks hold, not the size of the network.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import dijkstra

from smdt.cloud import descent
from smdt.cloud import routecsr as rc
from smdt.cloud.landmarks import Landmarks
from smdt.cloud.linkgraph import LinkGraph

SLACK = (0.05, 10.0)  # first upper bound: lb x (1 + a) + b seconds (landmark bounds)
SLACK_EXACT = (0.0, 20.0)  # (exact bounds)
GROW = 4.0  # when no route fits under U, its slack above the lower bound grows this much
TREE_LINKS = 20_000  # see search()
ROUNDS = 3  # users still open after this many rounds are left to the caller (plain trees)
BLOCK_CELLS = 1_500_000  # links in the blocks of one dijkstra call (memory bound)
TABLE_CELLS = 4_000_000  # users x cells in one call's lookup table
TOL = 1e-9


def search(lm: Landmarks, graph: LinkGraph, weights: np.ndarray, origin: np.ndarray,
           dest: np.ndarray, *, blocked: np.ndarray, floor: np.ndarray,
           hint: np.ndarray | None) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Fastest routes for pairs inside the SCC: (cost, ptr, links, done); users not done are
    left to a search of the whole network. The pruned searches leave out blocked links (but a
    user's own destination): a route around them is fastest whenever there is one, and users
    without one in the rounds are left to the caller. `floor`: cost every route pays beyond
    the bounds (a blocked destination's penalty).
    `hint`: an expected cost (the old route's); it only sets the first upper bound."""
    n = origin.size
    lb = lm.lower_bound(origin, dest) + floor
    cost = np.full(n, np.inf)
    parts = []
    todo = np.flatnonzero(np.isfinite(lb))  # no free-flow route: none at all (unreachable)
    if lm.exact is None:  # landmark bounds: routes proven by tight walks first
        ok, ptr, links = descent.prove(lm, graph, weights, origin[todo], dest[todo])
        ptr, links = rc.select(ptr, links, ok)
        cost[todo[ok]] = rc.route_weights(graph, weights, ptr, links)
        parts.append((todo[ok], ptr, links))
        todo = todo[~ok]
    # the first upper bound: with exact bounds, pruned subgraphs are small and a generous
    # bound saves rounds; with landmarks every second of slack widens them, so a hint (the
    # old route, often as fast as the new one on a grid's many tied routes) is taken as is
    a, b = SLACK_EXACT if lm.exact is not None else SLACK
    guess = lb * (1 + a) + b
    if hint is not None:
        hint = np.where(np.isfinite(hint), np.asarray(hint, np.float64) + floor, -np.inf)
        with_hint = hint * (1 + a) + b if lm.exact is not None else hint
        guess = np.where(hint >= lb, with_hint, guess)
    upper = np.maximum(guess, lb) * (1 + TOL) + TOL
    left = [np.zeros(0, dtype=np.int64)]
    for _ in range(ROUNDS):
        if not todo.size:
            break
        c, ptr, links = _pruned(lm, graph, weights, blocked, origin[todo], dest[todo],
                                upper[todo], floor[todo])
        ok = c <= upper[todo]
        cost[todo[ok]] = c[ok]
        parts.append((todo[ok], *rc.select(ptr, links, ok)))
        found = np.isfinite(c)
        # no route around the events under U: with the exact table (small networks) a plain
        # tree is cheaper than more rounds; with landmarks, U grows. Few users on a small
        # network: trees for all of them cost less than a round's fixed costs
        if lm.exact is not None:
            left.append(todo[~ok & ~found])
            todo, c = todo[~ok & found], c[~ok & found]
            if todo.size * graph.n_links <= TREE_LINKS:
                left.append(todo)
                todo, c = todo[:0], c[:0]
        else:
            todo, c = todo[~ok], c[~ok]
        grown = lb[todo] + np.maximum((upper[todo] - lb[todo]) * GROW,
                                      lb[todo] * SLACK[0] + SLACK[1])
        upper[todo] = np.where(np.isfinite(c), c * (1 + TOL) + TOL, grown)
    todo = np.concatenate([todo, *left])
    done = np.ones(n, dtype=bool)
    done[todo] = False
    return cost, *rc.merge(n, parts), done


def _pruned(lm: Landmarks, graph: LinkGraph, weights: np.ndarray, blocked: np.ndarray,
            origin: np.ndarray, dest: np.ndarray, upper: np.ndarray, floor: np.ndarray
            ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Shortest paths inside each user's pruned subgraph, in calls of bounded size."""
    n = origin.size
    cost = np.full(n, np.inf)
    parts = []
    if lm.exact is not None:  # dense masks over users x connections
        per_call = max(1, TABLE_CELLS // max(graph.n_conns, 1))
        for lo in range(0, n, per_call):
            at = slice(lo, lo + per_call)
            c, ptr, links = _dense(lm, graph, weights, blocked, origin[at], dest[at],
                                   upper[at] - floor[at])
            cost[at] = c
            parts.append((np.arange(lo, lo + c.size), ptr, links))
        return cost, *rc.merge(n, parts)
    per_call = max(1, TABLE_CELLS // ((lm.n_cells + 1) * lm.phi.shape[0]))
    lo = 0
    while lo < n:
        hi = min(n, lo + per_call)
        user, cell, rows = _cells_under(lm, origin[lo:hi], dest[lo:hi],
                                        upper[lo:hi] - floor[lo:hi])
        total = np.cumsum(np.diff(lm.cell_ptr)[cell])
        if hi - lo > 1 and total.size and total[-1] > BLOCK_CELLS:  # too big: fewer users
            last = int(user[np.searchsorted(total, BLOCK_CELLS)])
            hi = lo + max(1, last)
            keep = user < hi - lo
            user, cell, rows = user[keep], cell[keep], rows[:, keep]
        c, ptr, links = _solve(lm, graph, weights, blocked, origin[lo:hi], dest[lo:hi],
                               upper[lo:hi] - floor[lo:hi], user, cell, rows)
        cost[lo:hi] = c
        parts.append((np.arange(lo, hi), ptr, links))
        lo = hi
    return cost, *rc.merge(n, parts)


def _dense(lm: Landmarks, graph: LinkGraph, weights: np.ndarray, blocked: np.ndarray,
           origin: np.ndarray, dest: np.ndarray, upper: np.ndarray
           ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The pruned search with the exact table: a (users x links) mask, one dijkstra call."""
    assert lm.exact is not None
    n, n_links = origin.size, graph.n_links
    at = np.arange(n)
    keep = lm.exact.via(origin, dest, upper * (1 + TOL) + TOL)
    keep[:, blocked] = False  # around the events; a user's own ends stay
    keep[at, origin] = keep[at, dest] = True
    kept = np.flatnonzero(keep.ravel())
    position = np.full(n * n_links, -1, dtype=np.int64)
    position[kept] = np.arange(kept.size)
    owner, link = np.divmod(kept, n_links)
    return _search_blocks(graph, weights, owner * n_links, link,
                          lambda base, x: position[base + x],
                          position[at * n_links + origin], position[at * n_links + dest])


def _search_blocks(graph: LinkGraph, weights: np.ndarray, owner: np.ndarray, link: np.ndarray,
                   lookup: Callable[[np.ndarray, np.ndarray], np.ndarray], a: np.ndarray,
                   b: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Dijkstra from a to b for each user on the union of their kept links: `owner` is a key
    of the user of each kept link, `lookup(key, x)` the position of link x among that user's
    kept links (-1: not kept); a, b the positions of the users' ends."""
    n = a.size
    cost = np.full(n, np.inf)
    has = np.flatnonzero((a >= 0) & (b >= 0))
    if not has.size:
        return cost, np.zeros(n + 1, dtype=np.int64), np.zeros(0, np.int64)
    first = graph.fwd_ptr[link]
    deg = graph.fwd_ptr[link + 1] - first
    conn = rc.ranges(first, deg)
    local = lookup(np.repeat(owner, deg), graph.conn_to[conn])
    ok = local >= 0
    indptr = np.concatenate(([0], np.cumsum(ok)))[np.concatenate(([0], np.cumsum(deg)))]
    matrix = csr_matrix((weights[conn[ok]], local[ok].astype(np.int32),
                         indptr.astype(np.int32)), shape=(link.size, link.size))
    dist, pred, _ = dijkstra(matrix, directed=True, indices=a[has], min_only=True,
                             return_predecessors=True)
    cost[has] = dist[b[has]]
    found = np.flatnonzero(np.isfinite(cost))
    pred[a[has]] = a[has]  # sources point at themselves: walks stop there
    ptr, local_links = rc.walk(pred, b[found], a[found])
    local_links = rc.reverse(ptr, local_links)
    lengths = np.zeros(n, dtype=np.int64)
    lengths[found] = np.diff(ptr)
    return cost, np.concatenate(([0], np.cumsum(lengths))), link[local_links]


def _cells_under(lm: Landmarks, origin: np.ndarray, dest: np.ndarray, upper: np.ndarray
                 ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Cells that may hold a link of a route of cost <= upper: (user, cell, row pair) by user,
    where the row pair (2, pairs) names the landmark rows that bound that cell best."""
    limit = upper[:, None] * (1 + TOL) + TOL
    g = lm.at(origin)[:, :, None] - lm.cell_hi[:, None, :]  # (R, n, C)
    h = lm.cell_lo[:, None, :] - lm.at(dest)[:, :, None]
    best_g, best_h = g.argmax(axis=0), h.argmax(axis=0)
    user, cell = np.nonzero(np.maximum(g.max(axis=0), 0.0) + np.maximum(h.max(axis=0), 0.0)
                            <= limit)
    return user, cell, np.vstack([best_g[user, cell], best_h[user, cell]])


def _solve(lm: Landmarks, graph: LinkGraph, weights: np.ndarray, blocked: np.ndarray,
           origin: np.ndarray, dest: np.ndarray, upper: np.ndarray, user: np.ndarray,
           cell: np.ndarray, rows: np.ndarray
           ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """One dijkstra call on the disjoint union of the users' pruned subgraphs."""
    owner, link, lookup = _kept(lm, blocked, origin, dest, upper, user, cell, rows)
    at = np.arange(origin.size)
    return _search_blocks(graph, weights, owner, link, lookup, lookup(at, origin),
                          lookup(at, dest))


def _kept(lm: Landmarks, blocked: np.ndarray, origin: np.ndarray, dest: np.ndarray,
          upper: np.ndarray, user: np.ndarray, cell: np.ndarray, rows: np.ndarray
          ) -> tuple[np.ndarray, np.ndarray, Callable[[np.ndarray, np.ndarray], np.ndarray]]:
    """The links of each user's pruned subgraph: (owner, link) by owner, and a lookup of the
    position of (user, link) in them (-1 where not kept). Blocked links are left out, but a
    user's own origin and destination."""
    n, n_links = origin.size, blocked.size
    size = np.diff(lm.cell_ptr)[cell]
    offset = np.concatenate(([0], np.cumsum(size)))
    table = np.full((n, lm.n_cells + 1), -1, dtype=np.int64)
    table[user, cell] = offset[:-1]
    link = lm.cell_members[rc.ranges(lm.cell_ptr[cell], size)]
    owner = np.repeat(user, size)
    alive = ~blocked[link] | (link == dest[owner]) | (link == origin[owner])
    # each link against the landmark rows that bound its cell best
    phi = lm.phi.ravel()
    rg, rh = np.repeat(rows[0], size) * n_links, np.repeat(rows[1], size) * n_links
    g = phi[rg + origin[owner]] - phi[rg + link]
    h = phi[rh + link] - phi[rh + dest[owner]]
    alive &= np.maximum(g, 0.0) + np.maximum(h, 0.0) <= upper[owner] * (1 + TOL) + TOL
    index = np.cumsum(alive) - 1
    index[~alive] = -1
    flat_table = table.ravel()

    def lookup(u: np.ndarray, x: np.ndarray) -> np.ndarray:
        base = flat_table[u * (lm.n_cells + 1) + lm.cell_of[x]]
        return np.where(base >= 0, index[np.maximum(base + lm.rank[x], 0)], -1)

    return owner[alive], link[alive], lookup
