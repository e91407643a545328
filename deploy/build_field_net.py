"""Build the paper's field network (deploy/field.net.xml) from its sources with netconvert.

Usage: python deploy/build_field_net.py [OUTPUT]   (default: field.net.xml beside this script)
The field is in Tokyo: left-hand traffic; SUMO coordinates equal the source coordinates.
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

from smdt.sumo_home import sumo_binary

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
    target = os.path.relpath(output, HERE)
    done = subprocess.run(
        [sumo_binary("netconvert"), *SOURCES, *OPTIONS, "--output-file", target],
        cwd=HERE,
        capture_output=True,
        text=True,
        check=False,
    )
    if done.returncode != 0:
        raise SystemExit(f"netconvert failed ({done.returncode}):\n{done.stderr}")
    return output


if __name__ == "__main__":
    out = build(Path(sys.argv[1]) if len(sys.argv) > 1 else HERE / "field.net.xml")
    print(out)
