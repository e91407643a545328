"""Fastest routes proven by a lower bound: walks along tight links, for many users at once.

With a lower bound lb of the time between links (routing.bounds), a link y after x is tight
when w(x, y) = lb(x, t) - lb(y, t) for the walk's target t; a path of tight links costs exactly
lb(start, t), which bounds every route, so it is a fastest one. On grids, where bounds are often
exact and ties everywhere, such a walk finds a route at the cost of its length, where Dijkstra
would settle the whole rectangle of tied routes. Landmark bounds on a link graph miss the
detours that turn restrictions force near the two ends (the way into the destination link,
the way out of the origin link), so the bound is sharpened with small exact balls around both
ends: every route leaves the origin's ball by an exit link and enters the destination's ball by
an entry link, and the walk goes between the pair of those that bounds the trip best.
"""

from __future__ import annotations

import numpy as np
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import dijkstra

from smdt.cloud.routing import csr as rc
from smdt.cloud.routing.bounds import Landmarks
from smdt.cloud.routing.graph import LinkGraph
from smdt.cloud.routing.tuning import Tuning


def _apart(pending: np.ndarray, clash: dict[int, set[int]]) -> np.ndarray:
    """A greedy set of pending balls with no known clash between any two (a few, rarely)."""
    chosen: list[int] = []
    taken: set[int] = set()
    for b in pending.tolist():
        if b not in taken:
            chosen.append(b)
            taken |= clash.get(b, set())
    return np.array(chosen, dtype=np.int64)


class Balls:
    """Exact times from (or to) each of some links up to `tuning.ball_s`, on one direction's
    graph: one multi-source Dijkstra, with sources whose balls touch done again on their own."""

    def __init__(self, matrix: csr_matrix, ptr: np.ndarray, nbr: np.ndarray, w: np.ndarray,
                 sources: np.ndarray, *, tuning: Tuning = Tuning()) -> None:
        self.n_links, self.tuning = ptr.size - 1, tuning
        self.sources, self.of = np.unique(sources, return_inverse=True)
        parts = []
        pending = np.arange(self.sources.size)
        batch = pending
        clash: dict[int, set[int]] = {}
        while pending.size:
            dist, pred, src = dijkstra(matrix, indices=self.sources[batch], limit=tuning.ball_s,
                                       min_only=True, return_predecessors=True)
            link = np.flatnonzero(np.isfinite(dist))
            owner = np.searchsorted(self.sources, src[link])
            # a ball that reaches into another one may have lost links to it: again, apart
            first = ptr[link]
            deg = ptr[link + 1] - first
            there = src[nbr[rc.ranges(first, deg)]]
            touch = (there >= 0) & (there != np.repeat(src[link], deg))
            mine = owner[np.repeat(np.arange(link.size), deg)[touch]]
            for a, b in zip(mine.tolist(), np.searchsorted(self.sources, there[touch]).tolist(),
                            strict=True):
                clash.setdefault(a, set()).add(b)
                clash.setdefault(b, set()).add(a)
            bad = np.unique(mine)
            good = ~np.isin(owner, bad)
            parts.append((owner[good], link[good], dist[link[good]], pred[link[good]]))
            pending = np.union1d(np.setdiff1d(pending, batch), bad)
            batch = _apart(pending, clash)
        owner, link, dist, pred = (np.concatenate(a) for a in zip(*parts, strict=True))
        order = np.argsort(owner * self.n_links + link, kind="stable")
        self.key = (owner * self.n_links + link)[order]
        self.link, self.dist = link[order], dist[order]
        self.ptr = np.searchsorted(self.key, np.arange(self.sources.size + 1) * self.n_links)
        self.ball = owner[order]
        self.edges = (ptr, nbr, w)
        # predecessors as positions among the members; a source points at itself
        pred = pred[order]
        at = self.find(self.ball, np.maximum(pred, 0))
        self.pred = np.where(pred >= 0, at, np.arange(self.key.size))

    def find(self, ball: np.ndarray, link: np.ndarray) -> np.ndarray:
        """Position of each link in the given balls' members, -1 where not a member."""
        want = ball * self.n_links + link
        at = np.minimum(np.searchsorted(self.key, want), max(self.key.size - 1, 0))
        return np.where(self.key.size and (self.key[at] == want), at, -1)

    def borders(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """Edges from a ball's member to a link outside it: (ball, inside, outside, time
        from the source to the outside link through that edge), grouped by ball."""
        ptr, nbr, w = self.edges
        first = ptr[self.link]
        deg = ptr[self.link + 1] - first
        edge = rc.ranges(first, deg)
        at = np.repeat(np.arange(self.link.size), deg)
        ball = self.ball[at]
        out = self.find(ball, nbr[edge]) < 0
        cost = self.dist[at] + w[edge]
        keep = out & np.isfinite(cost)
        return ball[keep], self.link[at[keep]], nbr[edge][keep], cost[keep]

    def path(self, ball: np.ndarray, link: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Paths from each link (a member of its ball) to the ball's source, as CSR."""
        ptr, at = rc.walk(self.pred, self.find(ball, link), self.find(ball, self.sources[ball]),
                          tuning=self.tuning)
        return ptr, self.link[at]


def prove(lm: Landmarks, graph: LinkGraph, weights: np.ndarray, origin: np.ndarray,
          dest: np.ndarray, *, tuning: Tuning = Tuning()
          ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Routes proven fastest by the sharpened bound: (ok, ptr, links) for pairs in the SCC,
    in batches of `tuning.walk_users` (the walks' stacks grow with users x route length)."""
    n = origin.size
    ok = np.zeros(n, dtype=bool)
    parts = []
    for lo in range(0, n, tuning.walk_users):
        users = np.arange(lo, min(n, lo + tuning.walk_users))
        good, ptr, links = _prove(lm, graph, weights, origin[users], dest[users],
                                  tuning=tuning)
        ok[users] = good
        parts.append((users[good], *rc.select(ptr, links, good)))
    return ok, *rc.merge(n, parts)


def _prove(lm: Landmarks, graph: LinkGraph, weights: np.ndarray, origin: np.ndarray,
           dest: np.ndarray, *, tuning: Tuning) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    n = origin.size
    out = Balls(graph.forward(weights), graph.fwd_ptr, graph.conn_to, weights, origin,
                tuning=tuning)
    into = Balls(graph.reverse(weights), graph.rev_ptr, graph.conn_from[graph.rev_order],
                 weights[graph.rev_order], dest, tuning=tuning)
    fo, bd = out.of, into.of
    ok = np.zeros(n, dtype=bool)
    parts = []
    # short trips: one end inside the other's ball, where the times are exact
    d_in = out.find(fo, dest) >= 0
    o_in = (into.find(bd, origin) >= 0) & ~d_in
    if d_in.any():
        users = np.flatnonzero(d_in)
        p, links = out.path(fo[users], dest[users])
        parts.append((users, p, rc.reverse(p, links)))
    if o_in.any():
        users = np.flatnonzero(o_in)
        parts.append((users, *into.path(bd[users], origin[users])))
    ok[d_in | o_in] = True
    bound, exits, entries, direct = _best_pairs(lm, out, into, fo, bd,
                                                  pair_cells=tuning.pair_cells)
    todo = np.flatnonzero(~ok & np.isfinite(bound))
    if not todo.size:
        return ok, *rc.merge(n, parts)
    _, x_in, x_out, _ = out.borders()
    _, n_in, n_out, _ = into.borders()
    exits, entries, direct = exits[todo], entries[todo], direct[todo]
    start = x_out[exits]
    head = out.path(fo[todo], x_in[exits])
    head = (head[0], rc.reverse(*head))
    # from the exit: inside the destination's ball already, or a tight walk to an entry
    goal = np.where(direct, start, n_out[np.maximum(entries, 0)])
    walked, middle = _walk_between(lm, graph, weights, start, goal, tuning=tuning)
    tail = into.path(bd[todo], np.where(direct, start, n_in[np.maximum(entries, 0)]))
    middle = rc.select(*middle, ~direct)  # a direct tail starts on the exit link itself
    middle = rc.merge(todo.size, [(np.flatnonzero(~direct), *middle)])
    ptr, links = rc.concat([head, middle, tail])
    cost = rc.route_weights(graph, weights, ptr, links)
    a, b = tuning.proof
    good = (walked | direct) & (cost <= bound[todo] * (1 + a) + b)
    parts.append((todo[good], *rc.select(ptr, links, good)))
    ok[todo[good]] = True
    return ok, *rc.merge(n, parts)


def _walk_between(lm: Landmarks, graph: LinkGraph, weights: np.ndarray, start: np.ndarray,
                  goal: np.ndarray, *, tuning: Tuning
                  ) -> tuple[np.ndarray, tuple[np.ndarray, np.ndarray]]:
    """Tight walks start -> goal, forward and backward side by side (the bound that misleads
    one is often exact for the other): (ok, routes); a failed walk's route is empty."""
    n, n_links = start.size, graph.n_links
    ends = np.concatenate([start, goal + n_links]), np.concatenate([goal, start + n_links])
    ok, p, links = _descend(lm, weights, *ends, graph, tuning=tuning)
    fwd, bwd = ok[:n], ok[n:] & ~ok[:n]
    parts = [(np.flatnonzero(fwd), *rc.select(p[: n + 1], links[: p[n]], fwd))]
    p2, l2 = rc.select(p[n:] - p[n], links[p[n]:] - n_links, bwd)
    parts.append((np.flatnonzero(bwd), p2, rc.reverse(p2, l2)))
    return fwd | bwd, rc.merge(n, parts)


def _best_pairs(lm: Landmarks, out: Balls, into: Balls, fo: np.ndarray, bd: np.ndarray,
                *, pair_cells: int) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Per user the bound min over exits e and entries f of time(o -> e) + lb(e, f) +
    time(f -> d), or through an exit inside the destination's ball: (bound, exit index,
    entry index, whether the exit is inside the destination's ball)."""
    n = fo.size
    xb, _, xv, xc = out.borders()
    nb, _, np_, nc = into.borders()
    xc = np.where(lm.in_scc[xv], xc, np.inf)  # a link outside the SCC leads nowhere useful
    nc = np.where(lm.in_scc[np_], nc, np.inf)
    x_ptr = np.searchsorted(xb, np.arange(out.sources.size + 1))
    n_ptr = np.searchsorted(nb, np.arange(into.sources.size + 1))
    x_cnt, n_cnt = np.diff(x_ptr)[fo], np.diff(n_ptr)[bd]
    ex_w, en_w = max(int(x_cnt.max(initial=0)), 1), max(int(n_cnt.max(initial=0)), 1)
    ex = np.where(np.arange(ex_w) < x_cnt[:, None], x_ptr[fo][:, None] + np.arange(ex_w), -1)
    en = np.where(np.arange(en_w) < n_cnt[:, None], n_ptr[bd][:, None] + np.arange(en_w), -1)
    ex_cost = np.where(ex >= 0, xc[np.maximum(ex, 0)], np.inf)
    en_cost = np.where(en >= 0, nc[np.maximum(en, 0)], np.inf)
    ex_link, en_link = xv[np.maximum(ex, 0)], np_[np.maximum(en, 0)]
    best = np.full(n, np.inf)
    exit_at = np.zeros(n, dtype=np.int64)
    entry_at = np.full(n, -1, dtype=np.int64)
    # exits already inside the destination's ball: exact from there on
    inside = into.find(np.repeat(bd, ex_w).reshape(n, ex_w), ex_link)
    direct = np.where(inside >= 0, ex_cost + into.dist[np.maximum(inside, 0)], np.inf)
    k = np.argmin(direct, axis=1)
    rows = np.arange(n)
    best = direct[rows, k]
    exit_at = np.where(ex[rows, k] >= 0, ex[rows, k], 0)
    into_at = np.where(np.isfinite(best), inside[rows, k], -1)
    step = max(1, pair_cells // (ex_w * en_w))
    for lo in range(0, n, step):
        at = slice(lo, lo + step)
        bound = np.zeros((ex_link[at].shape[0], ex_w, en_w))
        ex_phi, en_phi = lm.at(ex_link[at]), lm.at(en_link[at])
        for r in range(lm.phi.shape[0]):
            bound = np.maximum(bound, ex_phi[r][:, :, None] - en_phi[r][:, None, :])
        total = ex_cost[at][:, :, None] + bound + en_cost[at][:, None, :]
        flat = total.reshape(total.shape[0], -1).argmin(axis=1)
        value = total.reshape(total.shape[0], -1)[np.arange(flat.size), flat]
        better = value < best[at]
        users = np.arange(lo, lo + flat.size)[better]
        e, f = np.divmod(flat[better], en_w)
        best[users] = value[better]
        exit_at[users] = ex[users, e]
        entry_at[users] = en[users, f]
        into_at[users] = -1
    return best, exit_at, entry_at, into_at >= 0


class _Walks:
    """The state of many depth-first walks: a stack of links (and potentials) per walk."""

    def __init__(self, start: np.ndarray, h: np.ndarray, goal: np.ndarray, n_links: int,
                 tuning: Tuning) -> None:
        n, depth = start.size, tuning.walk_stack
        self.stack, self.hstack = np.zeros((n, depth), dtype=np.int64), np.zeros((n, depth))
        self.stack[:, 0], self.hstack[:, 0] = start, h
        self.cur, self.h, self.goal = start.copy(), h.copy(), goal
        self.depth, self.backs = np.zeros(n, dtype=np.int64), np.zeros(n, dtype=np.int64)
        self.active = start != goal
        self.dead = np.zeros(0, dtype=np.int64)  # sorted walk * n_links + link
        self.n_links, self.max_backtracks = n_links, tuning.max_backtracks
        self.partner = (np.arange(n) + n // 2) % n  # the walk the other way for the same trip

    def alive(self, walk: np.ndarray, link: np.ndarray) -> np.ndarray:
        if not self.dead.size:
            return np.ones(link.shape, dtype=bool)
        key = walk[:, None] * self.n_links + link
        at = np.minimum(np.searchsorted(self.dead, key), self.dead.size - 1)
        return self.dead[at] != key

    def advance(self, walk: np.ndarray, link: np.ndarray, h: np.ndarray) -> None:
        if int(self.depth[walk].max()) + 1 >= self.stack.shape[1]:
            self.stack = np.hstack([self.stack, np.zeros_like(self.stack)])
            self.hstack = np.hstack([self.hstack, np.zeros_like(self.hstack)])
        self.depth[walk] += 1
        self.cur[walk], self.h[walk] = link, h
        self.stack[walk, self.depth[walk]], self.hstack[walk, self.depth[walk]] = link, h
        there = link == self.goal[walk]
        self.active[walk] = ~there
        self.active[self.partner[walk[there]]] = False  # the trip has its route

    def step_back(self, walk: np.ndarray) -> None:
        """The walks' links are dead ends: back one link; a stuck start, or too many steps
        back, ends the walk."""
        new = np.sort(walk * self.n_links + self.cur[walk])
        self.dead = np.insert(self.dead, np.searchsorted(self.dead, new), new)
        self.backs[walk] += 1
        self.depth[walk] = np.maximum(self.depth[walk] - 1, 0)
        self.active[walk] = ((self.stack[walk, 0] != self.cur[walk])
                             & (self.backs[walk] <= self.max_backtracks))
        self.cur[walk] = self.stack[walk, self.depth[walk]]
        self.h[walk] = self.hstack[walk, self.depth[walk]]

    def routes(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        n = self.cur.size
        reached = self.cur == self.goal
        lengths = np.where(reached, self.depth + 1, 0)
        links = self.stack[np.repeat(np.arange(n), lengths),
                           rc.ranges(np.zeros(n, np.int64), lengths)]
        return reached, np.concatenate(([0], np.cumsum(lengths))), links


def _descend(lm: Landmarks, weights: np.ndarray, start: np.ndarray, goal: np.ndarray,
             graph: LinkGraph, *, tuning: Tuning
             ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Depth-first walks over exactly tight edges from start to goal, all at once. A walk is
    on the forward graph (links below n_links, potential lb(y, goal)) or on the backward one
    (links shifted by n_links, potential lb(goal, y)). A link from which no tight path reaches
    the goal is dead for that walk (tightness does not depend on the way there): the walk
    steps back from it and never enters it again. Returns (reached, ptr, links)."""
    nbr, conn, n_links, tight_s = lm.walk_next, lm.walk_conn, graph.n_links, tuning.tight_s
    if nbr is None or conn is None:
        raise ValueError("walks need landmarks built with walk tables")
    weight = np.where(conn >= 0, weights[conn], np.inf)
    weight[weight <= 2 * tight_s] = np.inf  # a walk must lose height at every step
    sign = np.where(start < n_links, 1.0, -1.0)
    top = lm.at(goal % n_links) * sign  # (R, walks)

    def potential(y: np.ndarray, i: np.ndarray) -> np.ndarray:
        gap = lm.at(y % n_links) * sign[i][:, None] - top[:, i][:, :, None]
        return np.maximum(gap.max(axis=0), 0.0)

    walks = _Walks(start, potential(start[:, None], np.arange(start.size))[:, 0], goal,
                   2 * n_links, tuning)
    for step in range(2 * n_links + 2 * tuning.max_backtracks):
        idx = np.flatnonzero(walks.active)
        if not idx.size:
            break
        y, w = nbr[walks.cur[idx]], weight[walks.cur[idx]]
        hy = potential(y, idx)
        tight = (np.abs(walks.h[idx, None] - w - hy) <= tight_s) & walks.alive(idx, y)
        moves = tight.any(axis=1)
        # alternate the first and the last choice: a staircase through a grid's rectangle of
        # tied routes stays off its edges, where one blocked link ends every tight path
        pick = (np.argmax(tight, axis=1) if step % 2 == 0
                else tight.shape[1] - 1 - np.argmax(tight[:, ::-1], axis=1))
        rows = np.flatnonzero(moves)
        if rows.size:
            walks.advance(idx[rows], y[rows, pick[rows]], hy[rows, pick[rows]])
        if rows.size < idx.size:
            walks.step_back(idx[~moves])
    return walks.routes()
