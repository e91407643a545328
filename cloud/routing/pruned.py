"""Exact fastest routes for a batch of pairs inside the strongly connected core, with lower
bounds (routing.bounds): a descent along tight links first, then Dijkstra on pruned subgraphs.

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
from dataclasses import dataclass

import numpy as np
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import dijkstra

from smdt.cloud.routing import csr as rc
from smdt.cloud.routing import descent
from smdt.cloud.routing.bounds import Landmarks
from smdt.cloud.routing.graph import LinkGraph
from smdt.cloud.routing.tuning import Tuning


@dataclass(frozen=True)
class Network:
    """What every pruned search of one plan shares."""

    lm: Landmarks
    graph: LinkGraph
    weights: np.ndarray  # (n_conns,) penalised
    blocked: np.ndarray  # (n_links,) bool
    tuning: Tuning


@dataclass(frozen=True)
class Trips:
    """Users of one pruned call: their ends and the budget (upper bound less the floor)."""

    origin: np.ndarray
    dest: np.ndarray
    budget: np.ndarray

    def __getitem__(self, at: slice | np.ndarray) -> Trips:
        return Trips(self.origin[at], self.dest[at], self.budget[at])

    @property
    def size(self) -> int:
        return self.origin.size


Lookup = Callable[[np.ndarray, np.ndarray], np.ndarray]


def search(lm: Landmarks, graph: LinkGraph, weights: np.ndarray, origin: np.ndarray,
           dest: np.ndarray, *, blocked: np.ndarray, floor: np.ndarray,
           hint: np.ndarray | None, tuning: Tuning = Tuning()
           ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Fastest routes for pairs inside the SCC: (cost, ptr, links, done); users not done are
    left to a search of the whole network. The pruned searches leave out blocked links (but a
    user's own ends): a route around them is fastest whenever there is one, and users without
    one in the rounds are left to the caller. `floor`: cost every route pays beyond the bounds
    (a blocked destination's penalty). `hint`: an expected cost (the old route's); it only
    sets the first upper bound."""
    n = origin.size
    net = Network(lm, graph, weights, blocked, tuning)
    lb = lm.lower_bound(origin, dest) + floor
    cost = np.full(n, np.inf)
    parts = []
    todo = np.flatnonzero(np.isfinite(lb))  # no free-flow route: none at all (unreachable)
    if lm.exact is None:  # landmark bounds: routes proven by tight walks first
        ok, ptr, links = descent.prove(lm, graph, weights, origin[todo], dest[todo],
                                         tuning=tuning)
        ptr, links = rc.select(ptr, links, ok)
        cost[todo[ok]] = rc.route_weights(graph, weights, ptr, links)
        parts.append((todo[ok], ptr, links))
        todo = todo[~ok]
    upper = _first_bound(lm, lb, floor, hint, tuning)
    left = [np.zeros(0, dtype=np.int64)]
    for _ in range(tuning.rounds):
        if not todo.size:
            break
        c, ptr, links = _pruned(net, Trips(origin[todo], dest[todo],
                                           upper[todo] - floor[todo]))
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
            if todo.size * graph.n_links <= tuning.tree_links:
                left.append(todo)
                todo, c = todo[:0], c[:0]
        else:
            todo, c = todo[~ok], c[~ok]
        grown = lb[todo] + np.maximum((upper[todo] - lb[todo]) * tuning.grow,
                                      lb[todo] * tuning.slack[0] + tuning.slack[1])
        upper[todo] = np.where(np.isfinite(c), c * (1 + tuning.tol) + tuning.tol, grown)
    done = np.ones(n, dtype=bool)
    done[np.concatenate([todo, *left])] = False
    return cost, *rc.merge(n, parts), done


def _first_bound(lm: Landmarks, lb: np.ndarray, floor: np.ndarray, hint: np.ndarray | None,
                 tuning: Tuning) -> np.ndarray:
    """The first upper bound. With the exact table pruned subgraphs are small and some slack
    saves rounds; with landmarks every second of slack widens them, so a hint (the old route,
    often as fast as the new one on a grid's many tied routes) is taken as it is."""
    a, b = tuning.slack_exact if lm.exact is not None else tuning.slack
    guess = lb * (1 + a) + b
    if hint is not None:
        hint = np.where(np.isfinite(hint), np.asarray(hint, np.float64) + floor, -np.inf)
        with_hint = hint * (1 + a) + b if lm.exact is not None else hint
        guess = np.where(hint >= lb, with_hint, guess)
    return np.maximum(guess, lb) * (1 + tuning.tol) + tuning.tol


def _pruned(net: Network, trips: Trips) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Shortest paths inside each user's pruned subgraph, in calls of bounded size."""
    lm, n, tuning = net.lm, trips.size, net.tuning
    cost = np.full(n, np.inf)
    parts = []
    if lm.exact is not None:  # dense masks over users x links
        per_call = max(1, tuning.table_cells // max(net.graph.n_links, 1))
        for lo in range(0, n, per_call):
            part = trips[lo : lo + per_call]
            c, ptr, links = _search_blocks(net, part, _dense(net, part))
            cost[lo : lo + part.size] = c
            parts.append((np.arange(lo, lo + part.size), ptr, links))
        return cost, *rc.merge(n, parts)
    per_call = max(1, tuning.table_cells // ((lm.n_cells + 1) * lm.phi.shape[0]))
    lo = 0
    while lo < n:
        hi = min(n, lo + per_call)
        user, cell, rows = _cells_under(lm, trips[lo:hi], tuning.tol)
        total = np.cumsum(np.diff(lm.cell_ptr)[cell])
        if hi - lo > 1 and total.size and total[-1] > tuning.block_cells:  # too big: fewer users
            last = int(user[np.searchsorted(total, tuning.block_cells)])
            hi = lo + max(1, last)
            keep = user < hi - lo
            user, cell, rows = user[keep], cell[keep], rows[:, keep]
        part = trips[lo:hi]
        c, ptr, links = _search_blocks(net, part, _kept(net, part, (user, cell, rows)))
        cost[lo:hi] = c
        parts.append((np.arange(lo, hi), ptr, links))
        lo = hi
    return cost, *rc.merge(n, parts)


def _dense(net: Network, trips: Trips) -> tuple[np.ndarray, np.ndarray, Lookup]:
    """The links of each user's pruned subgraph with the exact table, from a (users x links)
    mask: (owner key, link) by owner, and the lookup of a link's position among its user's."""
    assert net.lm.exact is not None
    n, n_links = trips.size, net.graph.n_links
    at = np.arange(n)
    tol = net.tuning.tol
    keep = net.lm.exact.via(trips.origin, trips.dest, trips.budget * (1 + tol) + tol)
    keep[:, net.blocked] = False  # around the events; a user's own ends stay
    keep[at, trips.origin] = keep[at, trips.dest] = True
    kept = np.flatnonzero(keep.ravel())
    position = np.full(n * n_links, -1, dtype=np.int64)
    position[kept] = np.arange(kept.size)
    owner, link = np.divmod(kept, n_links)
    return owner, link, lambda u, x: position[u * n_links + x]


def _search_blocks(net: Network, trips: Trips, kept: tuple[np.ndarray, np.ndarray, Lookup]
                   ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Dijkstra from origin to destination for each user on the union of their kept links
    (one scipy call): (cost, ptr, links); inf where no route inside."""
    graph, (owner, link, lookup) = net.graph, kept
    n, at = trips.size, np.arange(trips.size)
    a, b = lookup(at, trips.origin), lookup(at, trips.dest)
    cost = np.full(n, np.inf)
    has = np.flatnonzero((a >= 0) & (b >= 0))
    if not has.size:
        return cost, *rc.empty(n)
    first = graph.fwd_ptr[link]
    deg = graph.fwd_ptr[link + 1] - first
    conn = rc.ranges(first, deg)
    local = lookup(np.repeat(owner, deg), graph.conn_to[conn])
    ok = local >= 0
    indptr = np.concatenate(([0], np.cumsum(ok)))[np.concatenate(([0], np.cumsum(deg)))]
    matrix = csr_matrix((net.weights[conn[ok]], local[ok].astype(np.int32),
                         indptr.astype(np.int32)), shape=(link.size, link.size))
    dist, pred, _ = dijkstra(matrix, directed=True, indices=a[has], min_only=True,
                             return_predecessors=True)
    cost[has] = dist[b[has]]
    found = np.flatnonzero(np.isfinite(cost))
    pred[a[has]] = a[has]  # sources point at themselves: walks stop there
    ptr, local_links = rc.walk(pred, b[found], a[found], tuning=net.tuning)
    lengths = np.zeros(n, dtype=np.int64)
    lengths[found] = np.diff(ptr)
    return cost, np.concatenate(([0], np.cumsum(lengths))), link[rc.reverse(ptr, local_links)]


def _cells_under(lm: Landmarks, trips: Trips, tol: float
                 ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Cells that may hold a link of a route within budget: (user, cell, row pair) by user,
    where the row pair (2, pairs) names the landmark rows that bound that cell best."""
    limit = trips.budget[:, None] * (1 + tol) + tol
    g = lm.at(trips.origin)[:, :, None] - lm.cell_hi[:, None, :]  # (R, n, C)
    h = lm.cell_lo[:, None, :] - lm.at(trips.dest)[:, :, None]
    best_g, best_h = g.argmax(axis=0), h.argmax(axis=0)
    user, cell = np.nonzero(np.maximum(g.max(axis=0), 0.0) + np.maximum(h.max(axis=0), 0.0)
                            <= limit)
    return user, cell, np.vstack([best_g[user, cell], best_h[user, cell]])


def _kept(net: Network, trips: Trips, cells: tuple[np.ndarray, np.ndarray, np.ndarray]
          ) -> tuple[np.ndarray, np.ndarray, Lookup]:
    """The links of each user's pruned subgraph from its candidate cells, each link checked
    against the landmark rows that bound its cell best: (owner, link) by owner, and the
    lookup of a link's position among its user's kept links (-1: not kept)."""
    lm, (user, cell, rows) = net.lm, cells
    n, n_links = trips.size, net.graph.n_links
    size = np.diff(lm.cell_ptr)[cell]
    offset = np.concatenate(([0], np.cumsum(size)))
    table = np.full((n, lm.n_cells + 1), -1, dtype=np.int64)
    table[user, cell] = offset[:-1]
    link = lm.cell_members[rc.ranges(lm.cell_ptr[cell], size)]
    owner = np.repeat(user, size)
    o, d = trips.origin[owner], trips.dest[owner]
    alive = ~net.blocked[link] | (link == d) | (link == o)
    phi = lm.phi.ravel()
    rg, rh = np.repeat(rows[0], size) * n_links, np.repeat(rows[1], size) * n_links
    g, h = phi[rg + o] - phi[rg + link], phi[rh + link] - phi[rh + d]
    tol = net.tuning.tol
    alive &= np.maximum(g, 0.0) + np.maximum(h, 0.0) <= trips.budget[owner] * (1 + tol) + tol
    index = np.cumsum(alive) - 1
    index[~alive] = -1
    flat_table = table.ravel()

    def lookup(u: np.ndarray, x: np.ndarray) -> np.ndarray:
        base = flat_table[u * (lm.n_cells + 1) + lm.cell_of[x]]
        return np.where(base >= 0, index[np.maximum(base + lm.rank[x], 0)], -1)

    return owner[alive], link[alive], lookup
