"""The point-cloud detection benchmark (`smdt bench detect --point-cloud`) runs and reports (its
figures are not checked here)."""

from __future__ import annotations

import json

import pytest

from smdt.bench import detect, detect_chain


def test_run_scores_both_detectors(capsys: pytest.CaptureFixture[str]) -> None:
    assert detect_chain.main(["--point-cloud", "--frames", "3", "--warmup", "1", "--json"]) == 0
    result = json.loads(capsys.readouterr().out)
    assert result["frames"] == 3
    assert set(result["time"]) == {"detector", "baseline"}
    car = result["detections"]["car"]["0-25"]
    assert car["visible"] > 0
    assert 0.0 <= car["recall"] <= 1.0
    assert set(result["baseline_detections"]) == {"car", "pedestrian", "cyclist"}
    assert result["tracks"]["warmup_frames"] == 1


def test_the_table_names_the_baseline(capsys: pytest.CaptureFixture[str]) -> None:
    assert detect_chain.main(["--point-cloud", "--frames", "2", "--warmup", "1"]) == 0
    out = capsys.readouterr().out
    assert "baseline: voxel+Euclid+AABB" in out
    assert "pedestrian 25-50" in out


def test_bad_arguments_are_refused() -> None:
    with pytest.raises(SystemExit):
        detect_chain.main(["--point-cloud", "--frames", "2", "--warmup", "5"])


def test_the_lidar_benchmark_hook_detects_frames() -> None:
    from smdt.agents.rsu.detector.detector import FrameResult
    from smdt.agents.rsu.detector.pose import SensorPose
    from smdt.fakes.lidar.point_cloud import SceneObject, scan

    process = detect.bench_detector("RS80")
    car = SceneObject(1, 15.0, 4.0, 0.3, 4.5, 1.8, 1.5)
    result = process(scan([car], SensorPose(0.0, 0.0, 4.5), 0.0).frame)
    assert isinstance(result, FrameResult)
    assert len(result.detections) == 1
