"""Build the simulated city of deploy/sim/paper.yaml (city.net.xml) with netgenerate, seeded.

Usage: python deploy/sim/build_city_net.py [OUTPUT]   (default: city.net.xml beside this script)
A perturbed 10 x 9 grid (90 non-signalised priority junctions, ~130 m blocks) whose edges are
drawn at random from two road types (city.typ.xml: 2-lane 60 km/h arterials, 1-lane 40 km/h
local streets); left-hand traffic as in Tokyo, where the paper's simulation is set.
"""

from __future__ import annotations

import os
import sys
from pathlib import Path

from smdt.errors import SmdtError
from smdt.sumo_home import run_sumo_program

HERE = Path(__file__).resolve().parent
SEED = 3
OPTIONS = (
    "--grid", "--grid.x-number", "10", "--grid.y-number", "9", "--grid.length", "130",
    "--perturb-x", "25", "--perturb-y", "25", "--seed", str(SEED),
    "--type-files", "city.typ.xml", "--random-type",
    "--default-junction-type", "priority",  # no traffic lights: the paper's setup
    "--no-turnarounds.except-deadend", "true",
    "--lefthand", "true",
)


def arguments(output: Path) -> list[str]:
    """netgenerate's arguments (run inside deploy/sim/) that write `output`."""
    return [*OPTIONS, "--output-file", os.path.relpath(output, HERE)]


def build(output: Path) -> Path:
    """Run netgenerate; return the written network."""
    output = output.resolve()
    run_sumo_program("netgenerate", arguments(output), HERE)
    return output


if __name__ == "__main__":
    try:
        print(build(Path(sys.argv[1]) if len(sys.argv) > 1 else HERE / "city.net.xml"))
    except SmdtError as err:
        raise SystemExit(str(err)) from None
