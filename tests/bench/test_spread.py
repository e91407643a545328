"""`smdt bench spread --json` runs end to end on a small grid (no timing asserted)."""

from __future__ import annotations

import json
import subprocess
import sys


def _bench(*argv: str) -> dict:
    done = subprocess.run([sys.executable, "-m", "smdt.cli", "bench", *argv, "--json"],
                          capture_output=True, text=True, check=True, timeout=300)
    return json.loads(done.stdout)


def test_bench_spread_drives_both_assignments_in_sumo() -> None:
    out = _bench("spread", "--net", "grid:6", "--users", "40", "--seeds", "2")
    assert out["seeds"] == 2
    assert out["slices"] == 4
    assert 0 < out["mean_users"] <= 40
    for name in ("all_or_nothing", "spread"):
        assert out[f"mean_{name}_sumo_s"] > 0
        assert out[f"mean_{name}_model_s"] > 0
    assert len(out["sumo_gain_pct_each"]) == 2
    # one stream: all-or-nothing gives every user the same route, the spread more than one
    one = _bench("spread", "--net", "grid:6", "--users", "30", "--stream")
    assert one["all_or_nothing_routes"] == 1 < one["spread_routes"] <= 4
