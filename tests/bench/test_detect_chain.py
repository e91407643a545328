"""The packet-path accuracy benchmark: truth from the decoded points, scoring, target lines."""

from __future__ import annotations

import json
import math
from dataclasses import replace

import pytest

from smdt.agents.rsu.detector.detections import Label
from smdt.agents.rsu.detector.pose import SensorPose
from smdt.bench import detect_chain
from smdt.drivers.robosense import LidarStream
from smdt.fakes.lidar.point_cloud import SceneObject, lidar_scene
from smdt.fakes.lidar.unit import FakeLidar

T0 = detect_chain.T0


def test_truth_counts_the_decoded_points_on_each_object() -> None:
    pose = SensorPose(0.0, 0.0, 4.5, yaw_deg=20.0)
    car = SceneObject(int(Label.CAR), 0.0, -15.0, 0.3, 4.5, 1.8, 1.5, vx=8.0, vy=0.0)
    walker = SceneObject(int(Label.PEDESTRIAN), -10.0, -8.0, 0.0, 0.5, 0.5, 1.7)
    wall = SceneObject(int(Label.UNKNOWN), -20.0, 0.0, 0.0, 2.0, 30.0, 6.0)
    objects = [car, walker, wall]
    world = replace(lidar_scene(objects, 0.0), t_ref=T0)
    fake = FakeLidar("RS80", world, mount=pose, t0=T0)
    stream = LidarStream("RS80", calibration=fake.angles)
    (frame,) = [f for f in stream.feed_msop(fake.revolution(0)) + stream.feed_msop(
        fake.revolution(1)[:10]) if f.complete]
    seen, counts = detect_chain.objects_seen(frame, pose, objects)
    assert counts[0] > 50
    assert counts[1] > 10
    assert (seen[1].x, seen[1].y) == (walker.x, walker.y)  # standing still
    assert counts[2] == 0  # structure is not scored
    # the car is where it was when the beams swept it, not at the frame start
    t_seen = (seen[0].x - car.x) / car.vx
    assert 0.0 < t_seen < 0.1
    clockwise = (pose.yaw_deg - math.degrees(math.atan2(-15.0, 0.0))) % 360  # 110 degrees
    assert t_seen == pytest.approx(clockwise / 360 * 0.1, abs=0.005)


def test_the_benchmark_scores_the_packet_path_beside_the_baseline(capsys) -> None:
    assert detect_chain.main(["--frames", "3", "--warmup", "1", "--json"]) == 0
    result = json.loads(capsys.readouterr().out)
    assert "packets" in result["source"]
    assert result["frames"] == 3
    car = result["detections"]["car"]["0-25"]
    assert car["visible"] > 0
    assert 0.0 <= car["recall"] <= 1.0
    assert set(result["baseline_detections"]) == {"car", "pedestrian", "cyclist"}
    targets = result["targets"]
    assert targets["car_recall_min"] == 0.95
    assert set(targets) >= {"detector", "baseline"}
    assert targets["detector"]["car_within_50m"]["visible"] > 0


def test_the_table_names_the_targets(capsys) -> None:
    assert detect_chain.main(["--frames", "2", "--warmup", "1", "--no-baseline"]) == 0
    out = capsys.readouterr().out
    assert "fake RS80 packets" in out
    assert "targets, cars within 50 m" in out
    assert "baseline " not in out.split("targets")[1]
