"""`smdt bench load --json` on a small scale: a real cloud, real publishers, the promised keys."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

pytestmark = pytest.mark.timeout(300)


def test_load_bench_reports_each_step_and_what_was_held() -> None:
    done = subprocess.run([sys.executable, "-m", "smdt.cli", "bench", "load", "--json",
                           "--steps", "2,20", "--warmup-s", "2", "--measure-s", "3",
                           "--soak-s", "2"],
                          capture_output=True, text=True, timeout=280, check=False)
    assert done.returncode == 0, done.stderr[-3000:]
    out = json.loads(done.stdout)
    assert [s["rsus"] for s in out["steps"]] == [2, 20]
    for step in out["steps"]:
        assert {"rsus", "objects_per_s", "dt_age_p50_ms", "dt_age_p99_ms", "cloud_rss_mb",
                "shed"} <= set(step)
        assert step["objects_per_s"] > 0
        assert step["cloud_rss_mb"] > 0
        assert 0.0 <= step["pdr_min"] <= 1.0  # the worst sender's smdt_source_pdr so far
    # 20 RSUs x 10 Hz x 20 objects = 4,000 objects/s offered; most of it is taken in
    assert out["steps"][1]["objects_per_s"] > 5 * out["steps"][0]["objects_per_s"]
    assert out["transport"] == "mutual TLS + access control"  # the default
    assert out["max_rsus_held"] in (0, 2, 20)
    if out["max_rsus_held"]:
        assert out["soak"]["seconds"] == 2
