"""The planner's one entry, `plan_routes`: fastest routes for a batch of (origin, destination)
link pairs, by plain trees, by goal-directed bounded search or by loops, whichever fits.

Blocked links are +inf for a route that can avoid them; a user whose destination cannot be
reached around them gets the route that crosses the fewest of them (status DEGRADED); one that
cannot be reached at all is UNREACHABLE. A route that starts or ends on a blocked link is
DEGRADED too.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from smdt.cloud.routing import assign, predict, pruned, trees
from smdt.cloud.routing import csr as rc
from smdt.cloud.routing.assign import Load
from smdt.cloud.routing.bounds import Landmarks
from smdt.cloud.routing.graph import LinkGraph
from smdt.cloud.routing.tuning import Tuning

OK, DEGRADED, UNREACHABLE = 0, 1, 2
Hint = np.ndarray | Callable[[], np.ndarray] | None
STATUS = ("ok", "degraded", "unreachable")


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


def plan_routes(
    graph: LinkGraph,
    origin: np.ndarray,
    dest: np.ndarray,
    t_link: np.ndarray,
    *,
    blocked: np.ndarray | None = None,
    loop: np.ndarray | None = None,
    landmarks: Landmarks | None = None,
    hint: Hint = None,
    load: Load | None = None,
    t_free: np.ndarray | None = None,
    tuning: Tuning = Tuning(),
) -> PlanResult:
    """Fastest route for each (origin link, destination link) pair on journey times `t_link`.

    `blocked` (n_links,) bool: links with +inf journey time. `loop[i]`: user i must leave its
    link and come back (its destination lies behind it on the same link). With `landmarks`
    (large networks) each pair is searched goal-directed instead of by trees; `hint` (an
    expected cost per pair, e.g. of the old route, or a function giving it when the search
    needs it) only speeds that search up. With `load` the batch is spread (routing.assign):
    planned in `tuning.assign_slices` slices, each on the journey times plus the delay the
    users before it add (costs are on those times).
    With `t_free` and a finite `tuning.queue_fade_s`, the delay over free flow on each link
    fades by the time the batch can reach it (routing.predict)."""
    origin, dest = np.asarray(origin, np.int64), np.asarray(dest, np.int64)
    t_link = np.asarray(t_link, np.float64)
    blocked = np.zeros(graph.n_links, bool) if blocked is None else np.asarray(blocked, bool)
    loop = np.zeros(origin.size, bool) if loop is None else np.asarray(loop, bool)
    if t_free is not None and np.isfinite(tuning.queue_fade_s) and origin.size:
        t_link = predict.ahead(t_link, t_free, predict.reach(graph, t_free, origin),
                               tuning.queue_fade_s)
    if load is None or tuning.assign_slices <= 1 or origin.size < 2:
        return _plan(graph, origin, dest, t_link, blocked=blocked, loop=loop,
                     landmarks=landmarks, hint=hint, tuning=tuning)
    hint = hint() if callable(hint) else hint
    extra = np.zeros(graph.n_links)
    present = assign.presence(t_link, tuning.assign_horizon_s)
    status, cost = np.zeros(origin.size, np.int8), np.zeros(origin.size)
    parts = []
    for users in assign.slices(origin.size, tuning.assign_slices):
        res = _plan(graph, origin[users], dest[users], t_link + load.delay(extra),
                    blocked=blocked, loop=loop[users], landmarks=landmarks,
                    hint=None if hint is None else hint[users], tuning=tuning)
        status[users], cost[users] = res.status, res.cost
        parts.append((users, res.ptr, res.links))
        extra += assign.vehicles_on(res.ptr, res.links, present)
    return PlanResult(status, cost, *rc.merge(origin.size, parts))


def _plan(graph: LinkGraph, origin: np.ndarray, dest: np.ndarray, t_link: np.ndarray, *,
          blocked: np.ndarray, loop: np.ndarray, landmarks: Landmarks | None,
          hint: Hint, tuning: Tuning) -> PlanResult:
    """One all-or-nothing plan: every user on its fastest route on `t_link`."""
    # one search: a blocked link costs block_penalty_s more than any real route, so a route
    # around the events wins whenever one exists, and otherwise the one crossing fewest of them
    penalised = np.where(blocked, t_link + tuning.block_penalty_s, t_link)
    if landmarks is not None and not landmarks.usable(penalised, tuning):
        landmarks = None  # journey times below free flow: the potentials would not be exact
    cost, ptr, links = _search(graph, graph.weights(penalised), origin, dest, loop=loop,
                               blocked=blocked, landmarks=landmarks, hint=hint, tuning=tuning)
    status = np.where(np.isfinite(cost), OK, UNREACHABLE).astype(np.int8)
    seg = np.repeat(np.arange(origin.size), np.diff(ptr))
    crosses = np.bincount(seg, weights=blocked[links], minlength=origin.size) > 0
    status[(status == OK) & crosses] = DEGRADED
    real = rc.route_weights(graph, graph.weights(t_link), ptr, links)
    return PlanResult(status, np.where(status == UNREACHABLE, np.inf, real), ptr, links)


def _search(graph: LinkGraph, weights: np.ndarray, origin: np.ndarray, dest: np.ndarray, *,
            loop: np.ndarray, blocked: np.ndarray, landmarks: Landmarks | None,
            hint: Hint, tuning: Tuning) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Loops apart; the rest goal-directed when there are landmarks and enough work for it,
    by trees otherwise."""
    # a few trees on a small network cost less than the bounded search's fixed steps, and
    # so do trees whose cells the pruned subgraphs would nearly fill
    roots = min(np.unique(origin).size, np.unique(dest).size)
    cells = roots * graph.n_links
    if (landmarks is not None and not loop.any() and cells > tuning.tree_links
            and _pruned_links(landmarks, origin, dest, tuning) <= tuning.tree_share * cells):
        return _goal_directed(graph, weights, origin, dest, blocked=blocked,
                              landmarks=landmarks, hint=hint, tuning=tuning)
    if not loop.any():
        return trees.paths(graph, weights, origin, dest, tuning=tuning)
    cost = np.full(origin.size, np.inf)
    parts = []
    for mask, fn in ((~loop, lambda: trees.paths(graph, weights, origin[~loop], dest[~loop],
                                                 tuning=tuning)),
                     (loop, lambda: trees.loops(graph, weights, origin[loop], tuning=tuning))):
        c, p, r = fn()
        cost[mask] = c
        parts.append((np.flatnonzero(mask), p, r))
    return cost, *rc.merge(origin.size, parts)


def _goal_directed(graph: LinkGraph, weights: np.ndarray, origin: np.ndarray,
                   dest: np.ndarray, *, blocked: np.ndarray, landmarks: Landmarks,
                   hint: Hint, tuning: Tuning
                   ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Bounded searches for pairs inside the strongly connected core; trees for the others
    and for those the bounded rounds leave open."""
    hint = hint() if callable(hint) else hint
    inside = np.flatnonzero(landmarks.in_scc[origin] & landmarks.in_scc[dest])
    cost = np.full(origin.size, np.inf)
    parts = []
    rest = np.ones(origin.size, dtype=bool)
    if inside.size:
        o, d = origin[inside], dest[inside]
        floor = np.where(blocked[d] & (o != d), tuning.block_penalty_s, 0.0)
        c, p, r, done = pruned.search(landmarks, graph, weights, o, d, blocked=blocked,
                                      floor=floor, hint=None if hint is None else hint[inside],
                                      tuning=tuning)
        keep = np.repeat(done, np.diff(p))
        cost[inside[done]] = c[done]
        parts.append((inside[done], np.concatenate(([0], np.cumsum(np.diff(p)[done]))),
                      r[keep]))
        rest[inside[done]] = False
    if rest.any():
        c, p, r = trees.paths(graph, weights, origin[rest], dest[rest], tuning=tuning)
        cost[rest] = c
        parts.append((np.flatnonzero(rest), p, r))
    return cost, *rc.merge(origin.size, parts)


def _pruned_links(landmarks: Landmarks, origin: np.ndarray, dest: np.ndarray,
                  tuning: Tuning) -> float:
    """With the exact table: about how many links the users' first pruned subgraphs hold
    (from an even sample of `tuning.tree_share_sample` users; 0 with landmarks, whose
    subgraphs are not known before the search)."""
    exact = landmarks.exact
    if exact is None:
        return 0.0
    step = max(1, origin.size // tuning.tree_share_sample)
    o, d = origin[::step], dest[::step]
    lb = exact.between(o, d)
    ok = np.isfinite(lb)
    a, b = tuning.slack_exact
    kept = exact.via(o[ok], d[ok], lb[ok] * (1 + a) + b).sum()
    return float(kept) * origin.size / o.size
