"""`smdt bench ingest --json` runs end to end on a small scene (no timing asserted)."""

from __future__ import annotations

import json
import subprocess
import sys


def test_bench_ingest_json() -> None:
    done = subprocess.run(
        [sys.executable, "-m", "smdt.cli", "bench", "ingest", "--json", "--net", "grid:6",
         "--rsus", "20", "--objects", "10", "--frames", "4", "--repeat", "2"],
        capture_output=True, text=True, check=True, timeout=120,
    )
    result = json.loads(done.stdout)
    assert result["objects"] == 20 * 10 * 4
    assert len(result["objects_per_s_runs"]) == 2
    assert result["objects_per_s"] == max(result["objects_per_s_runs"])
    assert result["baseline_objects_per_s"] > 0
    assert result["speedup"] > 0
    # half of each list is also seen by the neighbour RSU: fused, not counted twice
    assert 0 < result["dt_objects"] < 20 * 10


def test_bench_ingest_refuses_zero_repeats() -> None:
    done = subprocess.run(
        [sys.executable, "-m", "smdt.cli", "bench", "ingest", "--repeat", "0"],
        check=False, capture_output=True, text=True, timeout=60,
    )
    assert done.returncode == 2
    assert "--repeat must be at least 1" in done.stderr
