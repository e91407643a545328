"""The whole detector: point frames from a pole in, tracked map-frame objects out."""

from __future__ import annotations

import dataclasses
import itertools
import math
from dataclasses import replace
from types import SimpleNamespace

import msgspec
import numpy as np
import pytest

from smdt.agents.rsu.detector.detections import Label
from smdt.agents.rsu.detector.detector import Detector, DetectorConfig
from smdt.agents.rsu.detector.frame import PointFrameError
from smdt.agents.rsu.detector.pose import SensorPose
from smdt.agents.rsu.tracking.tracker import TrackerConfig
from smdt.fakes.lidar.point_cloud import SceneObject, scan
from smdt.messages import Object

# An RSU on a 4.5 m pole at the south-east corner of a crossing, in UTM-like coordinates.
POSE = SensorPose(352010.0, 4012990.0, 4.5, yaw_deg=135.0, pitch_deg=3.0, roll_deg=0.5)
OX, OY = 352000.0, 4013000.0


def _world() -> list[SceneObject]:
    car, ped = int(Label.CAR), int(Label.PEDESTRIAN)
    return [
        # two cars whose paths cross in the middle, 0.6 s apart
        SceneObject(car, OX - 20.0, OY - 1.75, 0.0, 4.5, 1.8, 1.5, vx=10.0),
        SceneObject(car, OX + 1.75, OY + 26.0, -math.pi / 2, 4.4, 1.8, 1.5, vy=-10.0),
        # a parked car, two pedestrians crossing each other's path on the crosswalk
        SceneObject(car, OX - 12.0, OY + 5.25, 0.0, 4.6, 1.9, 1.6),
        SceneObject(ped, OX - 4.0, OY - 9.0, 0.0, 0.5, 0.45, 1.75, vx=1.4),
        SceneObject(ped, OX + 3.0, OY - 10.5, math.pi, 0.5, 0.45, 1.7, vx=-1.3),
    ]


def _run(frames: int) -> tuple[list[list], list[list[SceneObject]], Detector]:
    detector = Detector(POSE)
    outputs, truths = [], []
    world = [replace(o, t0=1000.0) for o in _world()]
    for k in range(frames):
        stamp = 1000.0 + 0.1 * k
        objects = [o.at(stamp) for o in world]
        cast = scan(objects, POSE, stamp, dropout=0.02, range_noise=0.03, seed=k)
        outputs.append(detector.process(cast.frame).objects)
        truths.append(objects)
    return outputs, truths, detector


@pytest.fixture(scope="module")
def run() -> tuple[list[list], list[list[SceneObject]], Detector]:
    return _run(25)


def test_every_road_user_keeps_one_id(run) -> None:
    outputs, truths, _ = run
    seen: dict[int, set[int]] = {}
    for objects, truth in zip(outputs[3:], truths[3:], strict=True):
        for k, obj in enumerate(truth):
            near = [o for o in objects if math.hypot(o.x - obj.x, o.y - obj.y) < 1.0]
            assert len(near) == 1, (k, obj)
            seen.setdefault(k, set()).add(near[0].track_id)
    assert all(len(ids) == 1 for ids in seen.values()), seen
    assert len({next(iter(ids)) for ids in seen.values()}) == len(seen)


def test_map_frame_positions_speeds_and_classes(run) -> None:
    outputs, truths, _ = run
    last, truth = outputs[-1], truths[-1]
    for obj in truth:
        (o,) = [o for o in last if math.hypot(o.x - obj.x, o.y - obj.y) < 1.0]
        assert o.label == obj.label
        assert math.hypot(o.x - obj.x, o.y - obj.y) < 0.3
        assert math.hypot(o.vx - obj.vx, o.vy - obj.vy) < 0.5
        if obj.label == Label.CAR and math.hypot(obj.vx, obj.vy) > 1:
            assert math.cos(o.yaw - obj.yaw) > math.cos(math.radians(5))
        assert 0.0 < o.existence <= 1.0


def test_t_rsu_is_measured_with_the_given_clock() -> None:
    ticks = itertools.count(start=0.0, step=0.004)
    detector = Detector(POSE, clock=lambda: next(ticks))
    cast = scan(_world(), POSE, 5.0, seed=1)
    result = detector.process(cast.frame)
    assert result.t_rsu == pytest.approx(0.012)
    assert set(result.stage_seconds) == {"validate", "detect", "track"}
    assert result.counts.points == len(cast.frame)
    assert result.stamp == 5.0
    assert result.ground.fitted


def test_a_malformed_frame_raises_and_leaves_the_tracker_alone() -> None:
    detector = Detector(POSE)
    cast = scan(_world(), POSE, 5.0, seed=1)
    detector.process(cast.frame)
    f = cast.frame
    bad = SimpleNamespace(x=f.x, y=f.y[:-1], z=f.z, intensity=f.intensity, ring=f.ring, t=f.t,
                          stamp=f.stamp + 0.1)  # fmt: skip
    with pytest.raises(PointFrameError, match="y"):
        detector.process(bad)
    assert len(detector.tracker) > 0
    assert np.isfinite(detector.process(cast.frame).t_rsu)


@pytest.mark.parametrize(
    ("overrides", "field"),
    [
        ({"cell": 0.0}, "cell"),
        ({"min_range": 200.0}, "min_range"),
        ({"roi": (10.0, 0.0, 0.0, 10.0)}, "roi"),
        ({"max_tilt_deg": 60.0}, "max_tilt_deg"),
    ],
)
def test_bad_settings_are_refused_by_name(overrides: dict, field: str) -> None:
    with pytest.raises(ValueError, match=field):
        DetectorConfig(**overrides)


def test_bad_tracker_settings_are_refused_by_name() -> None:
    with pytest.raises(ValueError, match="birth_hits"):
        TrackerConfig(birth_hits=0)
    with pytest.raises(ValueError, match="accel_std"):
        TrackerConfig(accel_std=-1.0)


def test_empty_and_tiny_frames_give_nothing_and_do_not_fail() -> None:
    detector = Detector(POSE)
    for n in (0, 1, 30):
        frame = SimpleNamespace(
            x=np.full(n, 5.0), y=np.zeros(n), z=np.full(n, -4.0), intensity=np.zeros(n, np.uint8),
            ring=np.zeros(n, np.uint16), t=np.full(n, 9.0), stamp=9.0,
        )  # fmt: skip
        result = detector.process(frame)
        assert result.objects == []
        assert result.counts.points == n


def test_tracked_objects_convert_to_the_wire_object(run) -> None:
    outputs, _, _ = run
    for obj in outputs[-1]:
        wire = msgspec.convert(dataclasses.asdict(obj), Object)  # validates every bound
        assert wire.track_id == obj.track_id
        assert wire.existence == obj.existence
