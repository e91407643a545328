"""`smdt bench roadnet`: network loading and map matching, each beside a baseline.

Loading is compared with sumolib's own reader (which it wraps); matching N positions with the
exact grid index is compared with a cKDTree k-nearest-pieces search (k=8, not exact) and with
sumolib's per-point geometry (timed on a sample, scaled to N). Timings are the best of a few
runs on a shared machine: read them as orders of magnitude.
"""

from __future__ import annotations

import argparse
import json
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
import sumolib
from scipy.spatial import cKDTree
from sumolib import geomhelper

from smdt.roadnet.lanepieces import lane_pieces, seg_dist
from smdt.roadnet.mapmatch import MapMatcher
from smdt.roadnet.net import RoadNet
from smdt.roadnet.sumo import load_roadnet
from smdt.sumo_home import sumo_tools_dir


def _best(fn: Callable[[], Any], repeat: int) -> float:
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        fn()
        times.append(time.perf_counter() - start)
    return min(times)


def _positions(matcher: MapMatcher, n: int) -> tuple[np.ndarray, np.ndarray]:
    """Vehicles spread by length over the lanes, 0.7 m position noise, 0.1 rad heading noise."""
    p, rng = matcher.index.pieces, np.random.default_rng(0)
    pick = rng.choice(p["len"].size, n, p=p["len"] / p["len"].sum())
    u = rng.random(n)
    xy = np.c_[p["ax"][pick] + u * p["bx"][pick], p["ay"][pick] + u * p["by"][pick]]
    yaw = np.arctan2(p["uy"][pick], p["ux"][pick]) + rng.normal(0, 0.1, n)
    return xy + rng.normal(0, 0.7, (n, 2)), yaw


def _kdtree_match(net: RoadNet, max_dist: float) -> Callable[[np.ndarray], np.ndarray]:
    p = lane_pieces(net, 2.0, junctions=True)
    tree = cKDTree(np.c_[p["ax"] + p["bx"] / 2, p["ay"] + p["by"] / 2])
    reach = max_dist + float(p["len"].max()) / 2

    def match(xy: np.ndarray) -> np.ndarray:
        _, idx = tree.query(xy, k=8, distance_upper_bound=reach)
        valid = idx < p["len"].size
        cand = np.where(valid, idx, 0)
        d, _ = seg_dist(xy[:, 0, None], xy[:, 1, None], p, cand)
        d = np.where(valid & (d <= max_dist), d, np.inf)
        return p["lane"][cand[np.arange(len(xy)), np.argmin(d, axis=1)]]

    return match


def _sumolib_per_point(net: RoadNet, xy: np.ndarray, max_dist: float) -> None:
    shapes = [[tuple(q) for q in net.lane_shape(i).tolist()] for i in range(len(net.lane_ids))]
    lo = np.minimum.reduceat(net.lane_xy, net.lane_ptr[:-1]) - max_dist
    hi = np.maximum.reduceat(net.lane_xy, net.lane_ptr[:-1]) + max_dist
    for point in xy:
        near = np.flatnonzero(np.all((lo <= point) & (point <= hi), axis=1))
        pt = (float(point[0]), float(point[1]))
        min((geomhelper.polygonOffsetAndDistanceToPoint(pt, shapes[i])[1], i) for i in near)


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(prog="smdt bench roadnet", description=__doc__)
    parser.add_argument("--net", type=Path, help="a .net.xml (default: SUMO's DRT city net)")
    parser.add_argument("-n", type=int, default=100_000, help="positions to match")
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--all-edges", action="store_true", help="keep non-car edges too")
    parser.add_argument("--json", action="store_true", help="print one JSON object")
    args = parser.parse_args(argv)
    path = args.net or sumo_tools_dir() / "game" / "DRT" / "osm.net.xml"
    max_dist = 5.0

    vclass = None if args.all_edges else "passenger"
    net = load_roadnet(path, vclass=vclass)
    res: dict[str, Any] = {
        "net": str(path),
        "nodes": net.n_nodes,
        "links": net.n_links,
        "conns": net.n_conns,
        "positions": args.n,
    }
    res["load_s"] = _best(lambda: load_roadnet(path, vclass=vclass), args.repeat)
    res["sumolib_readnet_s"] = _best(
        lambda: sumolib.net.readNet(str(path), withInternal=True, withFoes=False), args.repeat
    )
    res["index_build_s"] = _best(lambda: MapMatcher(net, max_dist=max_dist), args.repeat)
    matcher = MapMatcher(net, max_dist=max_dist)
    xy, yaw = _positions(matcher, args.n)
    res["match_ms"] = 1e3 * _best(lambda: matcher.match(xy), args.repeat)
    res["match_heading_ms"] = 1e3 * _best(lambda: matcher.match(xy, yaw), args.repeat)
    kd = _kdtree_match(net, max_dist)
    res["kdtree_k8_ms"] = 1e3 * _best(lambda: kd(xy), args.repeat)
    sample = xy[:500]
    per_point = _best(lambda: _sumolib_per_point(net, sample, max_dist), 1) / len(sample)
    res["sumolib_per_point_ms"] = 1e3 * per_point * args.n
    res["matched_share"] = float(matcher.match(xy, yaw).matched.mean())
    if args.json:
        print(json.dumps(res))
        return 0
    rows = [
        ("load_roadnet", res["load_s"] * 1e3, ""),
        ("  baseline sumolib readNet", res["sumolib_readnet_s"] * 1e3, "the parse it wraps"),
        ("MapMatcher index build", res["index_build_s"] * 1e3, ""),
        (f"match {args.n} positions", res["match_ms"], "no heading"),
        (
            f"match {args.n} with heading",
            res["match_heading_ms"],
            f"{100 * res['matched_share']:.1f} % matched",
        ),
        ("  baseline cKDTree k=8", res["kdtree_k8_ms"], "inexact, no heading"),
        ("  baseline sumolib per point", res["sumolib_per_point_ms"], "sample, scaled"),
    ]
    print(f"network {path.name}: {net.n_nodes} nodes, {net.n_links} links, {net.n_conns} conns")
    for name, ms, note in rows:
        print(f"{name:<32}{ms:10.1f} ms  {note}")
    return 0
