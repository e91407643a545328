"""`smdt bench planner --net NET --users N --events E [--json]`: Algorithm 1's full re-plan beside
networkx per-user Dijkstra and SUMO's own router (libsumo simulation.findRoute) per user.

N users get random origin/destination links and initial routes (on free-flow journey times);
E events are opened on links of their routes (alternately a link event and a node event at the
link's end). Timed: the full event-triggered re-plan of the engine (find the users whose
remaining route touches a blocked link, re-plan them in one batch, install new versions), and
the same users re-planned one by one by networkx on the same link graph and by SUMO on the same
network with the blocked edges closed. Route costs are compared on the same weights. When more
users are affected than --baseline-users, the baselines are timed on that many and scaled.
Each of the three is timed --repeat times and its best kept (the host is shared).
"""

from __future__ import annotations

import argparse
import gc
import time
from typing import Any

import numpy as np

from smdt.bench.nets import resolve_net
from smdt.bench.output import print_fields
from smdt.cloud.events.book import EventBook
from smdt.cloud.navigation.navigator import Navigator, Trip
from smdt.cloud.routing import OK, LinkGraph, plan_routes
from smdt.config import Thresholds
from smdt.roadnet.net import RoadNet
from smdt.roadnet.sumo import load_roadnet


def _setup(net: RoadNet, users: int, events: int, seed: int
           ) -> tuple[Navigator, EventBook, np.ndarray, np.ndarray]:
    rng = np.random.default_rng(seed)
    graph = LinkGraph.from_roadnet(net)
    t = net.link_length / net.link_v_free
    nav = Navigator(net, graph, net.link_v_free, 1.0, 3.048)
    book = EventBook(net.node_ids, net.link_ids, net.node_xy, net.node_xy[net.link_to],
                     Thresholds())
    none = np.zeros(net.n_links, dtype=bool)
    made = 0
    while len(nav.store.users) < users:
        k = int(1.2 * (users - len(nav.store.users))) + 1
        o, d = rng.integers(0, net.n_links, k), rng.integers(0, net.n_links, k)
        ids = [f"u{made + i}" for i in range(k)]
        made += k
        trips = [Trip(int(a), 0.0, int(b), float(net.link_length[b]))
                 for a, b in zip(o.tolist(), d.tolist(), strict=True)]
        # v_max 1 m/s: S_thre (0.16 m) never locks a user's next link, so every re-plan starts
        # on the user's current link, as the per-user baselines do
        routes = nav.request_many(ids, trips, 0.0, v_max=1.0, t=t, blocked=none, events=book)
        for r in routes:  # keep users with a real trip (3 links or more), up to N
            if (r.status != "ok" or r.links.size < 3 or len(nav.store.users) > users) and \
                    r.user_id in nav.store.users:
                nav.store.remove(r.user_id)
    # events on links inside users' routes (not their first or last link)
    inner = np.unique(np.concatenate([u.current.links[1:-1] for u in nav.store.users.values()]))
    for j, link in enumerate(rng.choice(inner, size=min(events, inner.size), replace=False)):
        if j % 2 == 0:
            book.inject("accident", "link", int(link), 1.0, evidence=["bench"])
        else:
            book.inject("pedestrian_gathering", "node", int(net.link_to[link]), 1.0,
                        evidence=["bench"])
    blocked = graph.blocked_links(book.event_nodes(), book.event_links())
    return nav, book, t, blocked


def _networkx(graph: LinkGraph, t: np.ndarray, blocked: np.ndarray,
              pairs: list[tuple[int, int]], repeat: int) -> tuple[float, list[float]]:
    import networkx as nx

    g = nx.DiGraph()
    w = graph.weights(np.where(blocked, np.inf, t))
    ok = np.isfinite(w)
    g.add_weighted_edges_from(zip(graph.conn_from[ok].tolist(), graph.conn_to[ok].tolist(),
                                  w[ok].tolist(), strict=True))
    best = np.inf
    for _ in range(repeat):
        costs = []
        t0 = time.perf_counter()
        for a, b in pairs:
            try:
                costs.append(nx.dijkstra_path_length(g, a, b) if a in g and b in g else np.inf)
            except nx.NetworkXNoPath:
                costs.append(np.inf)
        best = min(best, (time.perf_counter() - t0) * 1e3)
    return best, costs


def _sumo(net: RoadNet, net_file: str, graph: LinkGraph, *, t: np.ndarray, blocked: np.ndarray,
          pairs: list[tuple[int, int]], repeat: int) -> tuple[float, list[float]]:
    import libsumo

    from smdt.sumo_home import sumo_binary

    libsumo.start([sumo_binary("sumo"), "-n", net_file, "--begin", "0", "--end", "10",
                   "--no-step-log", "true", "--no-warnings", "true",
                   "--weights.minor-penalty", "0", "--weights.turnaround-penalty", "0",
                   "--weights.tls-penalty", "0"])  # SUMO adds penalties to plain times by default
    try:
        for i in np.flatnonzero(blocked).tolist():
            for lane in range(libsumo.edge.getLaneNumber(str(net.link_ids[i]))):
                libsumo.lane.setDisallowed(f"{net.link_ids[i]}_{lane}", ["passenger"])
        costs, ms = [], np.inf
        for _ in range(repeat):
            t0 = time.perf_counter()
            routes = [_find_route(libsumo, str(net.link_ids[a]), str(net.link_ids[b]))
                      for a, b in pairs]
            ms = min(ms, (time.perf_counter() - t0) * 1e3)
        for edges in routes:
            links = [net.link(e) for e in edges]
            costs.append(graph.path_cost(np.array(links), np.where(blocked, np.inf, t))
                         if links else np.inf)
        return ms, costs
    finally:
        libsumo.close()


def _find_route(libsumo: Any, a: str, b: str) -> list[str]:
    """SUMO's route, or [] when it has none (it raises for a closed departure edge)."""
    try:
        return list(libsumo.simulation.findRoute(a, b).edges)
    except libsumo.TraCIException:
        return []


def run(spec: str, *, users: int, events: int, seed: int, baseline_users: int,
        sumo: bool = True, repeat: int = 3) -> dict[str, Any]:
    net_file = str(resolve_net(spec))
    net = load_roadnet(net_file)
    gc.collect()  # sumolib's parse is cyclic garbage: not inside the timed part
    nav, book, t, blocked = _setup(net, users, events, seed)
    saved = {u: user.current for u, user in nav.store.users.items()}
    plan_routes(nav.graph, [0], [0], t)  # warm the kernel once
    none = np.zeros(net.n_links, dtype=bool)
    best, changed = np.inf, []
    for _ in range(repeat):
        for u, route in saved.items():  # back to the routes before the events
            nav.store.put(nav.store.users[u], route)  # type: ignore[arg-type]
        t0 = time.perf_counter()
        changed = nav.algorithm1(2.0, t=t, before=none, blocked=blocked, events=book)
        best = min(best, (time.perf_counter() - t0) * 1e3)
    affected = _touching(saved, blocked)
    rng = np.random.default_rng(seed + 1)
    sample = [affected[i] for i in rng.permutation(len(affected))[:baseline_users]]
    pairs = [(int(saved[u].links[0]), int(nav.store.users[u].dest_link)) for u in sample]
    kernel = plan_routes(nav.graph, [a for a, _ in pairs], [b for _, b in pairs], t,
                            blocked=blocked)
    ours = np.where(kernel.status == OK, kernel.cost, np.inf)
    # a user standing on an event link is flagged by us, routed by networkx, refused by SUMO:
    # costs are compared for the users who are not
    compare = ~blocked[np.array([a for a, _ in pairs], dtype=np.int64)]
    nx_ms, nx_costs = _networkx(nav.graph, t, blocked, pairs, repeat)
    scale = len(affected) / max(len(sample), 1)
    out: dict[str, Any] = {
        "net": spec, "nodes": net.n_nodes, "links": net.n_links, "users": users,
        "events": len(book.active()), "replanned": len(affected), "changed": len(changed),
        "no_way_around": int((kernel.status != OK).sum()),
        "baseline_users": len(sample), "compared": int(compare.sum()), "smdt_ms": round(best, 3),
        "networkx_ms": round(nx_ms * scale, 3),
    }
    differ = {"networkx": _differ(ours[compare], np.asarray(nx_costs)[compare])}
    if sumo:
        sumo_ms, sumo_costs = _sumo(net, net_file, nav.graph, t=t, blocked=blocked, pairs=pairs,
                                    repeat=repeat)
        out["sumo_ms"] = round(sumo_ms * scale, 3)
        differ["sumo"] = _differ(ours[compare], np.asarray(sumo_costs)[compare])
    else:
        out["sumo_ms"] = None
    out["speedup_vs_networkx"] = round(out["networkx_ms"] / max(best, 1e-9), 1)
    out["speedup_vs_sumo"] = round(out["sumo_ms"] / max(best, 1e-9), 1) if sumo else None
    out["costs_agree"] = not any(differ.values())
    # SUMO's router weighs junctions its own way: a pair or two may differ by a fraction of
    # a second where networkx, on the planner's own weights, agrees with every route
    out["costs_differ"] = differ
    return out


def _differ(ours: np.ndarray, theirs: np.ndarray) -> int:
    """Users whose costs differ: a route on one side only, or another cost."""
    other = np.asarray(theirs, dtype=np.float64)
    same = np.isclose(ours, other, rtol=1e-9, atol=1e-6) | (np.isinf(ours) & np.isinf(other))
    return int((~same).sum())


def _touching(saved: dict[str, Any], blocked: np.ndarray) -> list[str]:
    return [u for u, r in saved.items() if blocked[r.links].any()]


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(prog="smdt bench planner", description=__doc__.splitlines()[0])
    parser.add_argument("--net", default="field", help="file, field, city, rand:N or grid:K")
    parser.add_argument("--users", type=int, default=100)
    parser.add_argument("--events", type=int, default=5)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--baseline-users", type=int, default=200,
                        help="time the slow baselines on at most this many users, then scale")
    parser.add_argument("--no-sumo", action="store_true", help="skip the libsumo baseline")
    parser.add_argument("--repeat", type=int, default=3,
                        help="each of the three is timed this many times, the best kept")
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args(argv)
    out = run(args.net, users=args.users, events=args.events, seed=args.seed,
              baseline_users=args.baseline_users, sumo=not args.no_sumo, repeat=args.repeat)
    print_fields(out, as_json=args.json, width=20)
    return 0
