"""`smdt bench lidar --json` runs briefly and reports its figures beside a baseline (no timing)."""

from __future__ import annotations

import json

import pytest

from smdt.bench import lidar


def test_bench_json_has_figures_and_baseline(capsys) -> None:
    assert lidar.main(["--json", "--seconds", "0.05", "--revolutions", "2",
                       "--detect-frames", "2"]) == 0
    result = json.loads(capsys.readouterr().out)
    for model in ("RS32", "RS80"):
        row = result[model]
        assert row["packets_per_s"] > 0
        factor = row["packets_per_s"] / row["sensor_packets_per_s"]
        assert row["realtime_factor"] == pytest.approx(factor, rel=0.01)
        assert row["max_abs_diff_vs_baseline_m"] < 0.05  # both decoders agree on the points
        assert result["baseline"][model]["packets_per_s"] > 0
    assert lidar._detect_hook() is not None
    detect = result["detect"]
    assert result["detect_ms_per_frame"] == detect["detector"]["median_ms"] > 0
    assert detect["frames"] == 2
    assert detect["points_per_frame"] > 100_000  # an RS80 turn of a busy street
    assert detect["baseline"]["median_ms"] > 0
    assert result["RS32"]["sensor_packets_per_s"] == 1501
    assert result["RS80"]["sensor_packets_per_s"] == 4500


def test_bench_text_output(capsys) -> None:
    assert lidar.main(["--seconds", "0.05", "--revolutions", "2", "--models", "RS32",
                       "--detect-frames", "0"]) == 0
    out = capsys.readouterr().out
    assert "RS32" in out
    assert "baseline" in out
    assert "detect_ms_per_frame: n/a" in out


def test_busy_frames_come_from_the_driver() -> None:
    frames, pose = lidar.busy_intersection_frames(2)
    assert [f.seq for f in frames] == [0, 1]
    assert all(f.complete and f.model == "RS80" for f in frames)
    assert frames[1].stamp - frames[0].stamp == pytest.approx(0.1, abs=1e-3)
    assert pose.pitch_deg == 3.0  # the pole's tilt reaches the packets through the fake's mount
