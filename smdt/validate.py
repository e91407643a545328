"""`smdt validate FILE`: print `ok`, or every problem of a deployment YAML with its path.

Beyond the schema it checks that the files the deployment names exist, and that its routes,
destinations and PoC places name edges of its road network, joined by the net's connections.
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence
from pathlib import Path

import yaml

from smdt.config import Deployment, PlaceConfig, load_deployment, missing_files
from smdt.errors import ConfigError, RoadNetError
from smdt.roadnet.sumo import load_roadnet


def network_problems(dep: Deployment) -> list[tuple[str, str]]:
    """Routes and places of the deployment that its road network cannot drive."""
    try:
        net = load_roadnet(dep.network.net)
    except RoadNetError as err:
        return [("network.net", err.reason)]
    ids = {str(e): i for i, e in enumerate(net.link_ids)}
    found: list[tuple[str, str]] = []

    def place(where: str, p: PlaceConfig | None) -> None:
        if p is None:
            return
        if p.edge not in ids:
            found.append((f"{where}.edge", f"no edge {p.edge!r} in {net.file}"))
        elif p.pos > net.link_length[ids[p.edge]]:
            length = float(net.link_length[ids[p.edge]])
            found.append((f"{where}.pos", f"{p.pos} m is past the end of {p.edge} ({length} m)"))

    for i, route in enumerate(dep.routes):
        unknown = [e for e in route.edges if e not in ids]
        if unknown:
            found.append((f"routes[{i}].edges", f"no edge(s) {', '.join(unknown)} in {net.file}"))
            continue
        try:
            net.route_length([ids[e] for e in route.edges])
        except RoadNetError as err:
            found.append((f"routes[{i}].edges", err.reason))
    for i, cav in enumerate(dep.cavs):
        place(f"cavs[{i}].destination", cav.destination)
    if dep.poc is not None:
        place("poc.origin", dep.poc.origin)
        place("poc.destination", dep.poc.destination)
    return found


SIMULATION_KEYS = {"demand", "sweep", "rerouting"}  # sim/config.py's, never a deployment's


def _is_simulation(file: str) -> bool:
    try:
        data = yaml.safe_load(Path(file).read_text(encoding="utf-8"))
    except (OSError, yaml.YAMLError):
        return False  # load_deployment says what is wrong with it
    return isinstance(data, dict) and bool(SIMULATION_KEYS & data.keys())


def main(argv: Sequence[str]) -> int:
    parser = argparse.ArgumentParser(prog="smdt validate", description=__doc__)
    parser.add_argument("file", help="deployment YAML, e.g. deploy/field.yaml")
    args = parser.parse_args(argv)
    if _is_simulation(args.file):
        print(f"{args.file}: a simulation config, not a deployment: check it with "
              f"`smdt sim validate {args.file}`")
        return 1
    try:
        deployment = load_deployment(args.file)
        problems = missing_files(deployment)
        if not any(path == "network.net" for path, _ in problems):
            problems += network_problems(deployment)
        if problems:
            raise ConfigError(args.file, problems)
    except ConfigError as err:
        print(err)  # one "FILE: PATH: MESSAGE" line per problem
        return 1
    print("ok")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
