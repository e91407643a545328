"""The planner's tuning: every threshold, batch size and tolerance of routing and navigation in
one frozen record, passed explicitly (defaults are the values the benchmarks were tuned on)."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Tuning:
    """Knobs of speed against memory, mostly: within their sane ranges they change neither a
    route's cost nor its status, at most which of equally fast routes is returned (but for
    the spreading of a batch, which is meant to)."""

    # ---- choosing the method (planner) ---------------------------------------------------
    tree_links: int = 20_000
    """Roots x links at or below which plain trees are used instead of the bounded search
    (and a pruned round's leftovers go to trees): trees' whole-network cost against the
    bounded search's fixed steps per call."""
    tree_share: float = 0.24
    """With the exact table, trees are used too when the users' first pruned subgraphs
    would hold more links than this share of the trees' roots x links: the pruned search
    costs several times a tree's per link (measured with `smdt bench planner`: 0.07-0.22
    favoured the pruned search, 0.26-0.41 trees, on OSM, random and grid networks)."""
    tree_share_sample: int = 64
    """Users sampled for that estimate."""
    block_penalty_s: float = 1e7
    """Added per blocked link, so a route around the events wins whenever one exists and
    otherwise the one crossing fewest: must exceed any real trip; larger costs float precision
    of the real times beneath it."""

    # ---- plain trees (trees) -------------------------------------------------------------
    tree_cells: int = 4_000_000
    """Distance + predecessor cells per scipy Dijkstra call (roots x links): memory against
    the number of calls."""

    # ---- reading routes off predecessors (csr.walk) --------------------------------------
    py_walk_users: int = 128
    """At or below this many paths the walk runs in Python: numpy's per-step call cost
    against Python's per-link cost."""

    # ---- proofs by tight walks (descent) -------------------------------------------------
    ball_s: float = 20.0
    """Radius (s) of the exact balls around both ends of a trip: sharper bounds near the
    ends (turn restrictions) against the cost of the balls and of their exit x entry pairs."""
    max_backtracks: int = 32
    """Steps back per walk before it gives up and the pruned search takes over: more routes
    proven by walks against time lost on walks that will not succeed."""
    tight_s: float = 1e-7
    """Slack (s) within which a link counts as tight: float noise of the potentials against
    walks that lose no height."""
    proof: tuple[float, float] = (1e-12, 1e-9)
    """A walked route within lb x (1 + a) + b of the lower bound counts as fastest: float
    noise against accepting a route that is not quite the fastest."""
    walk_users: int = 2048
    """Users per batch of walks: the walks' stacks grow with users x route length."""
    walk_stack: int = 64
    """First depth of the walks' stacks (doubled when full): memory against copies."""
    pair_cells: int = 2_000_000
    """Users x exits x entries per evaluation of the sharpened bound: memory against calls."""

    # ---- pruned searches (pruned) --------------------------------------------------------
    slack: tuple[float, float] = (0.05, 10.0)
    """First upper bound with landmark bounds: lb x (1 + a) + b seconds. Wider: fewer
    rounds, bigger pruned subgraphs."""
    slack_exact: tuple[float, float] = (0.0, 20.0)
    """The same with the exact table (small networks), whose subgraphs stay small."""
    grow: float = 4.0
    """When no route fits under the bound, its slack above the lower bound grows this much:
    fewer rounds against bigger subgraphs."""
    rounds: int = 3
    """Pruned rounds before the users still open go to plain trees."""
    block_cells: int = 1_500_000
    """Links in the pruned subgraphs of one Dijkstra call: memory against calls."""
    table_cells: int = 4_000_000
    """Users x cells (or links, with the exact table) of one call's lookup table: memory
    against calls."""
    tol: float = 1e-9
    """Relative and absolute slack of the upper bounds (float noise of sums of times)."""

    # ---- lower bounds (bounds) -----------------------------------------------------------
    n_landmarks: int = 8
    """Landmarks on large networks: tighter bounds against memory and time per bound."""
    exact_max_links: int = 4096
    """Up to this many links the whole free-flow table is kept instead (two uint16 tables
    of n^2 cells: 32 MB each at the default)."""
    cell_divisor: int = 8
    """Cells hold about sqrt(links in the SCC) / cell_divisor links (at least 2): finer
    cells prune closer to the bound but cost more per user."""
    free_flow_tol: float = 1e-12
    """Journey times this much (relative) below free flow still count as free flow, so the
    bounds stay usable; below that the planner falls back to trees."""

    # ---- spreading a batch (assign) -----------------------------------------------------
    assign_slices: int = 1
    """With a load (the traffic state), a batch is planned in this many slices, each on the
    journey times its predecessors' users add to (1: all-or-nothing): a spread that stays
    off the next jam against one plan's cost per slice. Unlike the knobs above, this one
    changes routes. 1 by default: `smdt bench spread` finds it buys travel time in SUMO on
    grids and random networks but not on the paper's city."""
    assign_horizon_s: float = 60.0
    """A re-plan's users pass any one link within about this many seconds of each other: a
    user assigned to a link counts as its journey time / horizon vehicles on it (at most
    one) for the slices after it. Shorter: users meet on their detour together."""

    # ---- journey times ahead (predict) ---------------------------------------------------
    queue_fade_s: float = float("inf")
    """Time constant (s) with which the delay over free flow seen on a link now fades by
    the time a user can reach it (inf: journey times as they are now). Unlike the speed
    knobs, this one changes routes."""

    # ---- the route store (navigation) ----------------------------------------------------
    keep_versions: int = 4
    """Versions kept per route, so a CAV can fetch the waypoint file it was told of:
    memory against a late fetch finding its version gone."""
