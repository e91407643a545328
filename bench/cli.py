"""`smdt bench NAME`: dispatch to one benchmark module's `main(argv)`."""

from __future__ import annotations

import importlib
import sys
from collections.abc import Sequence

BENCHES: dict[str, tuple[str, str]] = {
    "transport": ("smdt.bench.transport", "ObjectList latency via SMDT pub/sub vs raw zenoh"),
    "planner": ("smdt.bench.planner", "full re-plan beside networkx and SUMO's findRoute"),
    "spread": ("smdt.bench.spread", "one re-plan of many users spread by incremental assignment "
               "beside all-or-nothing: total travel time, model and SUMO"),
    "roadnet": ("smdt.bench.roadnet", "SUMO net loading and map matching beside sumolib/cKDTree"),
    "ingest": ("smdt.bench.ingest", "objects/s through validate, fuse, map-match, link state"),
    "lidar": ("smdt.bench.lidar", "RoboSense decode throughput and detection time per frame"),
    "detect": ("smdt.bench.detect_chain",
               "detector recall and error by range band through fake RS80 packets, vs baseline"),
    "guard": ("smdt.bench.guard", "invented devices' cost with the cloud's ingest guard vs "
              "without; route signing vs encoding"),
    "links": ("smdt.bench.links", "link switch, standalone, resync and T_svc with injected delay"),
    "demo": ("smdt.bench.demo", "smdt demo N times in a row beside K CPU hogs: passes, worst "
             "T_dt/T_svc"),
    "faults": ("smdt.bench.faults", "cloud, RSU and router restarts, link flaps, loss and clock "
               "skew while both CAVs drive: lost, recovery, duplicates, routes kept"),
    "load": ("smdt.bench.load", "RSUs one real cloud takes in: objects/s, DT age, CPU, RSS, shed"),
    "view": ("smdt.bench.view", "live view: frame build, payload and browser draw, 2,000 objects "
                                "beside an empty DT"),
    "sim": ("smdt.bench.sim", "a paper-scale SUMO run with the DT in the loop beside SUMO alone"),
    "events": ("smdt.bench.events", "event detection with the field rules beside the paper's "
               "criteria alone, E = 10 over seeds"),
}


def main(argv: Sequence[str]) -> int:
    args = list(argv)
    if not args or args[0] in {"-h", "--help"}:
        rows = "\n".join(f"  {n:<10} {t}" for n, (_, t) in BENCHES.items())
        sys.stdout.write(f"usage: smdt bench NAME [--json] [...]\n\nbenchmarks:\n{rows}\n")
        return 0 if args else 2
    if args[0] not in BENCHES:
        names = ", ".join(BENCHES)
        sys.stderr.write(f"smdt bench: unknown benchmark {args[0]!r}; one of {names}\n")
        return 2
    module_name, _ = BENCHES[args[0]]
    try:
        module = importlib.import_module(module_name)
    except ModuleNotFoundError as err:
        if err.name and module_name.startswith(err.name):
            sys.stderr.write(f"smdt bench: {args[0]!r} is not available in this build\n")
            return 2
        raise
    return int(module.main(args[1:]) or 0)
