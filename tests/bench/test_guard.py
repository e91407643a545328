"""`smdt bench guard --json` runs end to end on a small scene (no timing asserted)."""

from __future__ import annotations

import json
import subprocess
import sys


def test_bench_guard_json() -> None:
    done = subprocess.run(
        [sys.executable, "-m", "smdt.cli", "bench", "guard", "--json", "--ghosts", "20",
         "--ids", "200", "--replies", "20"],
        capture_output=True, text=True, check=True, timeout=300,
    )
    r = json.loads(done.stdout)
    assert (r["users"], r["baseline_users"]) == (0, 20)  # the guard made no user for a ghost
    assert r["metrics_bytes"] < r["baseline_metrics_bytes"]
    assert "x199" not in done.stdout
    assert min(r["sign_us"], r["verify_us"], r["encode_us"]) > 0


def test_bench_guard_refuses_zero() -> None:
    done = subprocess.run([sys.executable, "-m", "smdt.cli", "bench", "guard", "--ghosts", "0"],
                          check=False, capture_output=True, text=True, timeout=60)
    assert done.returncode == 2
    assert "at least 1" in done.stderr
