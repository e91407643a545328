"""`smdt bench lidar --json` runs briefly and reports its figures beside a baseline (no timing)."""

from __future__ import annotations

import json

import pytest

from smdt.bench import lidar


def test_bench_json_has_figures_and_baseline(capsys) -> None:
    assert lidar.main(["--json", "--seconds", "0.05", "--revolutions", "2"]) == 0
    result = json.loads(capsys.readouterr().out)
    for model in ("RS32", "RS80"):
        row = result[model]
        assert row["packets_per_s"] > 0
        factor = row["packets_per_s"] / row["sensor_packets_per_s"]
        assert row["realtime_factor"] == pytest.approx(factor, rel=0.01)
        assert row["max_abs_diff_vs_baseline_m"] < 0.05  # both decoders agree on the points
        assert result["baseline"][model]["packets_per_s"] > 0
        hook_present = lidar._detect_hook() is not None
        assert (row["detect_ms_per_frame"] is not None) == hook_present
    assert result["RS32"]["sensor_packets_per_s"] == 1501
    assert result["RS80"]["sensor_packets_per_s"] == 4500


def test_bench_text_output(capsys) -> None:
    assert lidar.main(["--seconds", "0.05", "--revolutions", "2", "--models", "RS32"]) == 0
    out = capsys.readouterr().out
    assert "RS32" in out
    assert "baseline" in out
