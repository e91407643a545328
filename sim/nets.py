"""Small generated networks for scenarios and tests: a square grid of priority junctions
(netgenerate), with junction ids A0, A1, ... and edge ids such as A1B1 (from A1 to B1)."""

from __future__ import annotations

import subprocess
from pathlib import Path

from smdt.errors import SmdtError
from smdt.sumo_home import sumo_binary


def grid_net(output: Path, *, number: int = 5, length_m: float = 100.0, lanes: int = 1,
             speed_mps: float = 13.89) -> Path:
    """A number x number grid with `length_m` blocks and no traffic lights."""
    args = [sumo_binary("netgenerate"), "--grid", "--grid.number", str(number),
            "--grid.length", str(length_m), "--default.lanenumber", str(lanes),
            "--default.speed", str(speed_mps), "--default-junction-type", "priority",
            "--no-turnarounds.except-deadend", "true", "--output-file", str(output)]
    done = subprocess.run(args, capture_output=True, text=True, check=False, timeout=120)
    if done.returncode != 0:
        raise SmdtError(f"netgenerate failed ({done.returncode}): {done.stderr.strip()}")
    return output
