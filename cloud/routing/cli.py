"""`smdt route --net NET --from EDGE --to EDGE`: the fastest route on free-flow times, through the
same planner as the cloud (links joined by the network's connections, so turn restrictions hold).
"""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Sequence

import numpy as np

from smdt.cloud.routing import OK, LinkGraph, plan_routes
from smdt.errors import SmdtError
from smdt.roadnet.sumo import load_roadnet

VALUE_OPTIONS = ("--from", "--to", "--block-edge", "--block-node", "--net")


def _join_values(argv: Sequence[str]) -> list[str]:
    """`--from -E1` -> `--from=-E1`: SUMO edge ids may start with '-', which argparse would
    otherwise take for an option."""
    out, args = [], list(argv)
    i = 0
    while i < len(args):
        if args[i] in VALUE_OPTIONS and i + 1 < len(args):
            out.append(f"{args[i]}={args[i + 1]}")
            i += 2
        else:
            out.append(args[i])
            i += 1
    return out


def _ids(values: list[str]) -> list[str]:
    return [v for item in values for v in item.split(",") if v]


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(prog="smdt route", description=__doc__.splitlines()[0])
    parser.add_argument("--net", required=True, help="SUMO network (.net.xml[.gz])")
    parser.add_argument("--from", dest="origin", required=True, help="edge to start on")
    parser.add_argument("--to", dest="dest", required=True, help="edge to arrive on")
    parser.add_argument("--block-edge", action="append", default=[], metavar="E[,E...]",
                        help="edges with an event (+inf journey time)")
    parser.add_argument("--block-node", action="append", default=[], metavar="N[,N...]",
                        help="junctions with an event: every edge into them is blocked")
    parser.add_argument("--json", action="store_true", help="print one JSON object")
    args = parser.parse_args(_join_values(argv))
    net = load_roadnet(args.net)
    try:
        a, b = net.link(args.origin), net.link(args.dest)
        edges = np.array([net.link(e) for e in _ids(args.block_edge)], dtype=np.int64)
        nodes = np.array([net.node(n) for n in _ids(args.block_node)], dtype=np.int64)
    except SmdtError as err:
        sys.stderr.write(f"smdt route: {err}\n")
        return 2
    graph = LinkGraph.from_roadnet(net)
    t_free = net.link_length / net.link_v_free
    blocked = graph.blocked_links(nodes, edges)
    res = plan_routes(graph, [a], [b], t_free, blocked=blocked)
    if res.status[0] != OK:
        why = "avoiding the blocked edges and nodes" if blocked.any() else "on this network"
        sys.stderr.write(f"smdt route: no route from {args.origin} to {args.dest} {why}\n")
        return 2
    links = res.route(0)
    out = {
        "edges": [str(net.link_ids[i]) for i in links],
        "nodes": [str(net.node_ids[net.link_from[links[0]]])]
        + [str(net.node_ids[n]) for n in net.link_to[links]],
        "length_m": round(float(net.route_length(links)), 3),
        "time_s": round(float(t_free[a] + res.cost[0]), 3),
    }
    if args.json:
        print(json.dumps(out))
    else:
        print(f"edges:  {' '.join(out['edges'])}")
        print(f"nodes:  {' '.join(out['nodes'])}")
        print(f"length: {out['length_m']:.1f} m")
        print(f"time:   {out['time_s']:.1f} s")
    return 0
