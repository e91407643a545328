"""Build the paper's field network (deploy/field.net.xml) from its sources with netconvert.

Usage: python deploy/build_field_net.py [OUTPUT]   (default: field.net.xml beside this script)
The field is in Tokyo: left-hand traffic; SUMO coordinates equal the source coordinates.
"""

from __future__ import annotations

import os
import sys
from pathlib import Path

from smdt.errors import SmdtError
from smdt.sumo_home import run_sumo_program

HERE = Path(__file__).resolve().parent
SOURCES = ("--node-files", "field.nod.xml", "--edge-files", "field.edg.xml")
OPTIONS = (
    "--lefthand",
    "true",
    "--offset.disable-normalization",
    "true",
    # U-turns only where a road ends (O, E): in the field nobody turns around at a corner
    "--no-turnarounds.except-deadend",
    "true",
)


def build(output: Path) -> Path:
    """Run netconvert on the sources beside this script; return the written network."""
    output = output.resolve()
    # run inside deploy/ so the file names recorded in the net's header stay relative
    run_sumo_program("netconvert", [*SOURCES, *OPTIONS, "--output-file",
                                    os.path.relpath(output, HERE)], HERE)
    return output


if __name__ == "__main__":
    try:
        print(build(Path(sys.argv[1]) if len(sys.argv) > 1 else HERE / "field.net.xml"))
    except SmdtError as err:
        raise SystemExit(str(err)) from None
