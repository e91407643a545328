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

from smdt.cloud.landmarks import Landmarks
from smdt.cloud.linkgraph import LinkGraph

ROWS = 2  # landmark rows per user for the pruning bound: the two best for its pair
SLACK = (0.05, 10.0)  # first upper bound: lb x (1 + a) + b seconds (landmark bounds)
SLACK_EXACT = (0.0, 20.0)  # (exact bounds)
GROW = 4.0  # when no route fits under U, its slack above the lower bound grows this much
ROUNDS = 3  # users still open after this many rounds are left to the caller (plain trees)
BLOCK_CELLS = 1_500_000  # links in the blocks of one dijkstra call (memory bound)
TABLE_CELLS = 4_000_000  # users x cells in one call's lookup table
DESCENT_USERS = 4096
MAX_BACKTRACKS = 64  # per user, then the pruned search takes over
TIGHT_S = 1e-7  # slack of a tight link (float noise of the potentials)
PROOF = (1e-12, 1e-9)  # a descent route within this of lb(o, d) counts as fastest
TOL = 1e-9
PY_WALK_USERS = 64


def ranges(start: np.ndarray, count: np.ndarray) -> np.ndarray:
    """Concatenation of arange(start[i], start[i] + count[i])."""
    ends = np.cumsum(count)
    return np.arange(int(ends[-1]) if ends.size else 0) - np.repeat(ends - count - start, count)


def _csr(rows: list[np.ndarray], n: int) -> tuple[np.ndarray, np.ndarray]:
    """Routes from per-step arrays (one entry per user, -1 = no step): CSR by user."""
    if not rows:
        return np.zeros(n + 1, dtype=np.int64), np.zeros(0, np.int64)
    table = np.column_stack(rows)
    mask = table >= 0
    return np.concatenate(([0], np.cumsum(mask.sum(axis=1)))), table[mask].astype(np.int64)


def _walk(pred: np.ndarray, start: np.ndarray, stop: np.ndarray
          ) -> tuple[np.ndarray, np.ndarray]:
    """Paths stop -> start read backwards off one predecessor array (pred[stop] = stop):
    CSR, in driving order."""
    if start.size <= PY_WALK_USERS:  # few paths: a walk in Python beats numpy's call costs
        out: list[int] = []
        ptr = [0]
        for a, b in zip(start.tolist(), stop.tolist(), strict=True):
            path = [a]
            while a != b:
                a = int(pred[a])
                path.append(a)
            out.extend(reversed(path))
            ptr.append(len(out))
        return np.array(ptr, dtype=np.int64), np.array(out, dtype=np.int64)
    steps = [start]
    cur = start
    while not np.array_equal(cur, stop):
        cur = pred[cur]
        steps.append(cur)
    table = np.column_stack(steps[::-1])
    # reversed, each row begins with its stop repeated: keep from the last of those on
    last = table.shape[1] - 1 - np.argmax(table[:, ::-1] == stop[:, None], axis=1)
    mask = np.arange(table.shape[1]) >= last[:, None]
    return np.concatenate(([0], np.cumsum(mask.sum(axis=1)))), table[mask].astype(np.int64)


def descent(lm: Landmarks, graph: LinkGraph, weights: np.ndarray, origin: np.ndarray,
            dest: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Routes of tight links (proven fastest) where a walk gets through: (ok, ptr, links).
    Forward from the origin first; users it leaves get a backward walk from the destination
    (the bound that misleads one walk is often exact for the other)."""
    n = origin.size
    ok = np.zeros(n, dtype=bool)
    parts = []
    rev_to = graph.conn_from[graph.rev_order]
    rev_w = weights[graph.rev_order]
    for lo in range(0, n, DESCENT_USERS):
        o, d = origin[lo : lo + DESCENT_USERS], dest[lo : lo + DESCENT_USERS]
        users = np.arange(lo, lo + o.size)
        good, ptr, links = _descend(graph.fwd_ptr, graph.conn_to, weights, o, d,
                                    lambda y, i, d=d: lm.landmark_bound(y, d[i]))
        ok[users[good]] = True
        parts.append((users[good], ptr, links))
        left = np.flatnonzero(~good)
        o2, d2 = o[left], d[left]
        good, ptr, links = _descend(graph.rev_ptr, rev_to, rev_w, d2, o2,
                                    lambda y, i, o2=o2: lm.landmark_bound(o2[i], y))
        ok[users[left[good]]] = True
        parts.append((users[left[good]], ptr, _reverse(ptr, links)))
    return ok, *merge(n, parts)


def _reverse(ptr: np.ndarray, links: np.ndarray) -> np.ndarray:
    """Each CSR segment in reverse order."""
    seg = np.repeat(np.arange(ptr.size - 1), np.diff(ptr))
    return links[ptr[seg + 1] - 1 - (np.arange(links.size) - ptr[seg])]


def _descend(ptr: np.ndarray, nbr: np.ndarray, ew: np.ndarray, start: np.ndarray,
             goal: np.ndarray, bound: Callable[[np.ndarray, np.ndarray], np.ndarray]
             ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Depth-first walks over exactly tight edges (w = bound(x) - bound(y)) from start to goal,
    all users at once; `bound(y, i)`: bound of links y for users i. A link from which no tight
    path reaches the goal is dead for that user (tightness does not depend on the way there):
    the walk steps back from it and never enters it again. Returns (ok, ptr, links) with the
    routes in walking order, for the users whose walk cost what the bound promised."""
    n, n_links = start.size, ptr.size - 1
    out_deg = np.diff(ptr)
    width = int(out_deg.max()) if out_deg.size else 0
    k = np.arange(width)
    stack = np.zeros((n, 64), dtype=np.int64)
    hstack = np.zeros((n, 64))
    stack[:, 0], hstack[:, 0] = start, bound(start, np.arange(n))
    depth = np.zeros(n, dtype=np.int64)
    backs = np.zeros(n, dtype=np.int64)
    active = start != goal
    dead = np.zeros((n, (n_links + 7) // 8), dtype=np.uint8)  # bitmap of dead links per user
    for step in range(n_links + 2 * MAX_BACKTRACKS):
        idx = np.flatnonzero(active)
        if not idx.size:
            break
        x, hx = stack[idx, depth[idx]], hstack[idx, depth[idx]]
        first = ptr[x]
        valid = k < out_deg[x][:, None]
        edge = np.where(valid, first[:, None] + k, 0)
        y = nbr[edge]
        hy = bound(y.ravel(), np.repeat(idx, width)).reshape(y.shape)
        w = ew[edge]
        tight = valid & (w > 2 * TIGHT_S) & (np.abs(hx[:, None] - w - hy) <= TIGHT_S)
        tight &= (dead[idx[:, None], y >> 3] >> (y & 7).astype(np.uint8)) & 1 == 0
        moves = tight.any(axis=1)
        # alternate the first and the last choice: a staircase through a grid's rectangle of
        # tied routes stays off its edges, where one blocked link ends every tight path
        pick = (np.argmax(tight, axis=1) if step % 2 == 0
                else width - 1 - np.argmax(tight[:, ::-1], axis=1))
        go, rows = idx[moves], np.flatnonzero(moves)
        if go.size and int(depth[go].max()) + 1 >= stack.shape[1]:
            stack = np.hstack([stack, np.zeros_like(stack)])
            hstack = np.hstack([hstack, np.zeros_like(hstack)])
        depth[go] += 1
        stack[go, depth[go]] = y[rows, pick[rows]]
        hstack[go, depth[go]] = hy[rows, pick[rows]]
        active[go] = stack[go, depth[go]] != goal[go]
        stuck = idx[~moves]
        if stuck.size:  # step back; a stuck start, or too many steps back, ends the walk
            at = stack[stuck, depth[stuck]]
            dead[stuck, at >> 3] |= (1 << (at & 7)).astype(np.uint8)
            backs[stuck] += 1
            depth[stuck] -= 1
            active[stuck] = (depth[stuck] >= 0) & (backs[stuck] <= MAX_BACKTRACKS)
            depth[stuck] = np.maximum(depth[stuck], 0)
    reached = stack[np.arange(n), depth] == goal
    lengths = np.where(reached, depth + 1, 0)
    out_ptr = np.concatenate(([0], np.cumsum(lengths)))
    links = stack[np.repeat(np.arange(n), lengths), ranges(np.zeros(n, np.int64), lengths)]
    cost = _segment_sums(ptr, nbr, ew, out_ptr, links)
    good = reached & (cost <= hstack[:, 0] * (1 + PROOF[0]) + PROOF[1])
    keep = np.repeat(good, lengths)
    return good, np.concatenate(([0], np.cumsum(lengths[good]))), links[keep]


def _segment_sums(ptr: np.ndarray, nbr: np.ndarray, ew: np.ndarray, out_ptr: np.ndarray,
                  links: np.ndarray) -> np.ndarray:
    """Weight of each walked CSR route on the (ptr, nbr, ew) graph it was walked on."""
    n = out_ptr.size - 1
    seg = np.repeat(np.arange(n), np.diff(out_ptr))
    step = np.flatnonzero(seg[1:] == seg[:-1]) if links.size > 1 else np.zeros(0, np.int64)
    a, b = links[step], links[step + 1]
    total = np.zeros(n)
    if step.size:  # the edge a -> b: nbr is sorted inside each row of a LinkGraph's CSR
        lo, hi = ptr[a], ptr[a + 1]
        width = int((hi - lo).max())
        cand = np.minimum(lo[:, None] + np.arange(width), nbr.size - 1)
        hit = (nbr[cand] == b[:, None]) & (np.arange(width) < (hi - lo)[:, None])
        w = np.where(hit.any(axis=1), ew[cand[np.arange(step.size), hit.argmax(axis=1)]],
                     np.inf)
        total = np.bincount(seg[step + 1], weights=w, minlength=n)
    return total


def route_weights(graph: LinkGraph, weights: np.ndarray, ptr: np.ndarray, links: np.ndarray
                  ) -> np.ndarray:
    """Sum of connection weights along each CSR route (inf where a step is no connection)."""
    n = ptr.size - 1
    seg = np.repeat(np.arange(n), np.diff(ptr))
    step = np.flatnonzero(seg[1:] == seg[:-1]) if links.size > 1 else np.zeros(0, np.int64)
    conn = graph.conn_index(links[step], links[step + 1])
    w = np.where(conn >= 0, weights[np.maximum(conn, 0)], np.inf)
    return np.bincount(seg[step + 1], weights=w, minlength=n) if n else np.zeros(0)


def merge(n: int, parts: list[tuple[np.ndarray, np.ndarray, np.ndarray]]
          ) -> tuple[np.ndarray, np.ndarray]:
    """Per-part CSR routes (users, ptr, links) into one CSR ordered by user."""
    lengths = np.zeros(n, dtype=np.int64)
    for users, ptr, _ in parts:
        lengths[users] = np.diff(ptr)
    out_ptr = np.concatenate(([0], np.cumsum(lengths)))
    out = np.empty(int(out_ptr[-1]), dtype=np.int64)
    for users, ptr, links in parts:
        out[ranges(out_ptr[users], np.diff(ptr))] = links
    return out_ptr, out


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
    if lm.exact is None:  # landmark bounds: try the tight descent first
        free = todo[floor[todo] == 0]
        ok, ptr, links = descent(lm, graph, weights, origin[free], dest[free])
        cost[free[ok]] = route_weights(graph, weights, ptr, links)[ok]
        parts.append((free[ok], np.concatenate(([0], np.cumsum(np.diff(ptr)[ok]))),
                      links[np.repeat(ok, np.diff(ptr))]))
        todo = np.setdiff1d(todo, free[ok])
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
    for round_ in range(ROUNDS):
        if not todo.size:
            break
        c, ptr, links = _pruned(lm, graph, weights, blocked, origin[todo], dest[todo],
                                upper[todo], floor[todo])
        ok = c <= upper[todo]
        cost[todo[ok]] = c[ok]
        parts.append((todo[ok], np.concatenate(([0], np.cumsum(np.diff(ptr)[ok]))),
                      links[np.repeat(ok, np.diff(ptr))]))
        # no route around the events under U: with the exact table the next round searches
        # all of the user's reachable network, blocked links included (a plain tree, batched)
        grown = lb[todo] + np.maximum((upper[todo] - lb[todo]) * GROW,
                                      lb[todo] * SLACK[0] + SLACK[1])
        if lm.exact is not None and round_ == ROUNDS - 2:
            grown[:] = np.inf
        upper[todo] = np.where(np.isfinite(c), c * (1 + TOL) + TOL, grown)
        todo = todo[~ok]
    done = np.ones(n, dtype=bool)
    done[todo] = False
    return cost, *merge(n, parts), done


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
        return cost, *merge(n, parts)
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
    return cost, *merge(n, parts)


def _dense(lm: Landmarks, graph: LinkGraph, weights: np.ndarray, blocked: np.ndarray,
           origin: np.ndarray, dest: np.ndarray, upper: np.ndarray
           ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The pruned search with the exact table: a (users x links) mask, one dijkstra call."""
    assert lm.exact is not None
    n, n_links = origin.size, graph.n_links
    at = np.arange(n)
    keep = lm.exact.via(origin, dest, upper * (1 + TOL) + TOL)
    around = np.isfinite(upper)  # around the events (a user's own ends stay); an infinite
    keep[np.ix_(around, blocked)] = False  # bound is the search of last resort, across them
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
    conn = ranges(first, deg)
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
    ptr, local_links = _walk(pred, b[found], a[found])
    lengths = np.zeros(n, dtype=np.int64)
    lengths[found] = np.diff(ptr)
    return cost, np.concatenate(([0], np.cumsum(lengths))), link[local_links]


def _cells_under(lm: Landmarks, origin: np.ndarray, dest: np.ndarray, upper: np.ndarray
                 ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Cells that may hold a link of a route of cost <= upper: (user, cell, row pair) by user,
    where the row pair (2, pairs) names the landmark rows that bound that cell best."""
    limit = upper[:, None] * (1 + TOL) + TOL
    g = lm.phi[:, origin][:, :, None] - lm.cell_hi[:, None, :]  # (R, n, C)
    h = lm.cell_lo[:, None, :] - lm.phi[:, dest][:, :, None]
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
    link = lm.cell_members[ranges(lm.cell_ptr[cell], size)]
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
