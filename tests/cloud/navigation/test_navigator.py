"""The navigator's event-triggered re-plan (Algorithm 1) with and without spreading its users."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from smdt.cloud.events.book import EventBook
from smdt.cloud.navigation.navigator import Navigator, Trip
from smdt.cloud.routing import OK, LinkGraph, Load, Tuning, plan_routes
from smdt.config import Thresholds
from smdt.roadnet.sumo import load_roadnet


def _stream_through_busiest_link(deploy_dir: Path, slices: int) -> tuple[int, set[tuple]]:
    """30 users on one trip through the city's busiest link; the link closes; how many of
    them (not on it any more) were re-planned, and their distinct new routes."""
    net = load_roadnet(deploy_dir / "sim" / "city.net.xml")
    graph = LinkGraph.from_roadnet(net)
    t = net.link_length / net.link_v_free
    rng = np.random.default_rng(0)
    o, d = rng.integers(0, net.n_links, 500), rng.integers(0, net.n_links, 500)
    free = plan_routes(graph, o, d, t)
    inner = [free.route(i)[1:-1] for i in range(o.size) if free.status[i] == OK]
    event = int(np.bincount(np.concatenate(inner), minlength=net.n_links).argmax())
    trip = next(i for i in range(o.size)
                if free.status[i] == OK and event in free.route(i)[1:-1].tolist())
    nav = Navigator(net, graph, net.link_v_free, 1.0, 3.048,
                    tuning=Tuning(assign_slices=slices, assign_horizon_s=5.0))
    book = EventBook(net.node_ids, net.link_ids, net.node_xy, net.node_xy[net.link_to],
                     Thresholds())
    none = np.zeros(net.n_links, dtype=bool)
    ids = [f"u{k}" for k in range(30)]
    nav.request_many(ids, [Trip(int(o[trip]), 0.0, int(d[trip]), 0.0)] * 30, 0.0, v_max=1.0,
                     t=t, blocked=none, events=book)
    book.inject("accident", "link", event, 1.0, evidence=["test"])
    blocked = graph.blocked_links(book.event_nodes(), book.event_links())
    load = Load(net.link_length, net.link_v_free, np.zeros(net.n_links), net.link_k_max,
                Thresholds().floor_speed_mps)
    changed = nav.algorithm1(1.0, t=t, before=none, blocked=blocked, events=book, load=load)
    assert all(not blocked[r.links].any() for r in changed)
    return len(changed), {tuple(r.links.tolist()) for r in changed}


def test_all_or_nothing_sends_a_stream_down_one_detour_and_the_spread_down_several(
        deploy_dir: Path) -> None:
    n_herd, herd = _stream_through_busiest_link(deploy_dir, slices=1)
    n_spread, spread = _stream_through_busiest_link(deploy_dir, slices=4)
    assert n_herd == n_spread == 30
    assert len(herd) == 1
    assert 1 < len(spread) <= 4
