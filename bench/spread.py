"""`smdt bench spread [--net NET] [--users N] [--slices K] [--json]`: one re-plan of many users
around an event, spread by incremental assignment (routing.assign) beside all-or-nothing, in
the same run: total travel time in the planner's static model and in SUMO.

N users whose free-flow routes share the network's busiest link (of 3,000 random trips; with
--stream N users on one such trip) are re-planned when an accident closes that link, once
all-or-nothing (every user on the route that is fastest on the empty network) and once in K
slices (horizon: --horizon-s, by default --depart-s). Both sets of routes are then
driven in SUMO on the same network with that link closed, the users departing from the start
of their routes over --depart-s seconds in the same order: mean travel time, and the time the
last one arrives. Users without a way around are left out of both. With --seeds, several
scenarios (seeds) and the means.
"""

from __future__ import annotations

import argparse
import gc
from typing import Any

import numpy as np

from smdt.bench.nets import ROOT, resolve_net
from smdt.bench.output import print_fields
from smdt.cloud.routing import OK, LinkGraph, Load, PlanResult, Tuning, assign, plan_routes
from smdt.config import Thresholds
from smdt.fakes.sumo.world import SumoWorld
from smdt.roadnet.net import RoadNet
from smdt.roadnet.sumo import load_roadnet

PAPER_CITY = str(ROOT / "deploy" / "sim" / "city.net.xml")


def _scenario(net: RoadNet, graph: LinkGraph, t: np.ndarray, users: int, *, stream: bool,
              seed: int) -> tuple[int, np.ndarray, np.ndarray]:
    """(event link, origins, destinations): trips through the link most free-flow routes of
    3,000 random trips use; with `stream`, all N users on one of those trips."""
    rng = np.random.default_rng(seed)
    o, d = rng.integers(0, net.n_links, 3000), rng.integers(0, net.n_links, 3000)
    free = plan_routes(graph, o, d, t)
    inner = np.concatenate([free.route(i)[1:-1] for i in range(o.size)
                            if free.status[i] == OK and free.route(i).size > 2])
    event = int(np.bincount(inner, minlength=net.n_links).argmax())
    through = np.array([i for i in range(o.size) if free.status[i] == OK
                        and event in free.route(i)[1:-1].tolist()])
    pick = (np.full(users, rng.choice(through)) if stream
            else rng.permutation(through)[:users])
    return event, o[pick], d[pick]


def _drive(net: RoadNet, plans: dict[str, PlanResult], users: np.ndarray, event: int,
           depart: np.ndarray) -> dict[str, tuple[float, float]]:
    """Per plan: SUMO's mean travel time and last arrival (s) of the users' routes."""
    import libsumo

    out = {}
    for name, plan in plans.items():
        with SumoWorld(net, step_s=0.5, seed=0) as world:
            for lane in range(libsumo.edge.getLaneNumber(str(net.link_ids[event]))):
                libsumo.lane.setDisallowed(f"{net.link_ids[event]}_{lane}", ["passenger"])
            for k, i in enumerate(users.tolist()):
                world.add(f"v{k}", plan.route(i).tolist(), float(depart[k]))
            start: dict[str, float] = {}
            took: list[float] = []
            while world.pending() > 0 and world.time < 3600:
                now = world.step()
                start.update(dict.fromkeys(world.departed, now))
                took += [now - start.pop(v, now) for v in world.arrived]
            out[name] = (float(np.mean(took)) if took else float("nan"), world.time)
    return out


def run(spec: str, *, users: int, slices: int, depart_s: float, stream: bool, seed: int,
        horizon_s: float | None = None) -> dict[str, Any]:
    net = load_roadnet(str(resolve_net(spec)))
    gc.collect()
    graph = LinkGraph.from_roadnet(net)
    t = net.link_length / net.link_v_free
    event, origin, dest = _scenario(net, graph, t, users, stream=stream, seed=seed)
    blocked = np.zeros(net.n_links, dtype=bool)
    blocked[event] = True
    load = Load(net.link_length, net.link_v_free, np.zeros(net.n_links), net.link_k_max,
                Thresholds().floor_speed_mps)
    plans = {"all_or_nothing": plan_routes(graph, origin, dest, t, blocked=blocked, load=load,
                                           tuning=Tuning(assign_slices=1)),
             "spread": plan_routes(graph, origin, dest, t, blocked=blocked, load=load,
                                   tuning=Tuning(assign_slices=slices,
                                                 assign_horizon_s=horizon_s or depart_s))}
    both = np.flatnonzero((plans["all_or_nothing"].status == OK)
                          & (plans["spread"].status == OK))
    out: dict[str, Any] = {"net": spec, "event_link": str(net.link_ids[event]),
                           "trips": "stream" if stream else "random",
                           "users": int(both.size), "slices": slices}
    for name, plan in plans.items():
        routes = {tuple(plan.route(i).tolist()) for i in both.tolist()}
        static = assign.loaded_costs(graph, t, load, (plan.ptr, plan.links),
                                     assign.presence(t, depart_s))
        out[f"{name}_routes"] = len(routes)
        out[f"{name}_model_s"] = round(float(static[both].mean()), 1)
    depart = np.sort(np.random.default_rng(seed + 1).uniform(0, depart_s, both.size))
    for name, (mean, last) in _drive(net, plans, both, event, depart).items():
        out[f"{name}_sumo_s"] = round(mean, 1)
        out[f"{name}_sumo_last_s"] = round(last, 1)
    a, s = out["all_or_nothing_sumo_s"], out["spread_sumo_s"]
    out["sumo_gain_pct"] = round(100 * (a - s) / a, 1) if a > 0 else None
    return out


def _means(runs: list[dict[str, Any]]) -> dict[str, Any]:
    """Several scenarios: the first's description, the means of the figures, each gain."""
    out = {k: runs[0][k] for k in ("net", "trips", "slices")}
    out["seeds"] = len(runs)
    for key in ("users", "all_or_nothing_model_s", "spread_model_s", "all_or_nothing_sumo_s",
                "spread_sumo_s"):
        out[f"mean_{key}"] = round(float(np.mean([r[key] for r in runs])), 1)
    a, s = out["mean_all_or_nothing_sumo_s"], out["mean_spread_sumo_s"]
    out["mean_sumo_gain_pct"] = round(100 * (a - s) / a, 1)
    out["sumo_gain_pct_each"] = [r["sumo_gain_pct"] for r in runs]
    return out


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(prog="smdt bench spread",
                                     description=__doc__.splitlines()[0])
    parser.add_argument("--net", default=PAPER_CITY,
                        help="file, field, city, rand:N or grid:K (default: the paper's city)")
    parser.add_argument("--users", type=int, default=200)
    parser.add_argument("--slices", type=int, default=4)
    parser.add_argument("--depart-s", type=float, default=60.0,
                        help="the users depart over this many seconds")
    parser.add_argument("--horizon-s", type=float,
                        help="the spread's Tuning.assign_horizon_s (default: --depart-s)")
    parser.add_argument("--stream", action="store_true",
                        help="all users on one trip (a stream), not on random trips")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--seeds", type=int, default=1,
                        help="scenarios --seed, --seed + 1, ...: the means, and each gain")
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args(argv)
    runs = [run(args.net, users=args.users, slices=args.slices, depart_s=args.depart_s,
                stream=args.stream, seed=args.seed + k, horizon_s=args.horizon_s)
            for k in range(args.seeds)]
    out = runs[0] if len(runs) == 1 else _means(runs)
    print_fields(out, as_json=args.json, width=28)
    return 0
