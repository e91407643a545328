"""`smdt bench planner --json` runs end to end on a small grid (no timing asserted)."""

from __future__ import annotations

import json
import subprocess
import sys


def test_bench_planner_compares_every_cost_with_networkx() -> None:
    done = subprocess.run(
        [sys.executable, "-m", "smdt.cli", "bench", "planner", "--json", "--net", "grid:6",
         "--users", "60", "--events", "3", "--repeat", "1", "--no-sumo"],
        capture_output=True, text=True, check=True, timeout=300)
    out = json.loads(done.stdout)
    assert out["replanned"] > 0
    assert out["costs_differ"] == {"networkx": 0}
    assert out["costs_agree"] is True
    assert out["smdt_ms"] > 0
    assert out["networkx_ms"] > 0
