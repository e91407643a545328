"""`smdt bench transport --json` runs end to end and reports both paths and TLS beside
plain (no timing asserted)."""

from __future__ import annotations

import json
import subprocess
import sys


def test_bench_transport_json() -> None:
    done = subprocess.run(
        [sys.executable, "-m", "smdt.cli", "bench", "transport", "--json", "--messages", "100"],
        capture_output=True, text=True, check=True, timeout=120,
    )
    result = json.loads(done.stdout)
    for key in ("smdt_p50_ms", "smdt_p99_ms", "raw_p50_ms", "raw_p99_ms", "ratio_p99"):
        assert result[key] > 0
    assert result["messages"] == 100
    tls = result["tls"]
    for key in ("plain_p50_ms", "plain_p99_ms", "tls_p50_ms", "tls_p99_ms"):
        assert tls[key] > 0
    assert tls["messages"] == 100
