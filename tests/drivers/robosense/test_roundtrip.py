"""Fake scene -> real MSOP/DIFOP bytes -> decoder -> frames: points lie on what was there."""

from __future__ import annotations

import math

import numpy as np
import pytest

from smdt.drivers.robosense import LidarFrame, LidarStream, decode_difop
from smdt.drivers.robosense.models import RS32, RS80, LidarModel, ReturnMode
from smdt.fakes.lidar.scene import Box, Scene
from smdt.fakes.lidar.unit import FakeLidar, ground_truth, render_revolution

GROUND_Z = -1.8
TOLERANCE_M = 0.03  # 5 mm range steps, 0.01° trig tables, head turning during a block


def scene() -> Scene:
    return Scene(
        boxes=(
            Box(9.0, 2.5, GROUND_Z + 0.8, 4.5, 1.8, 1.6, 0.35, "car", vx=6.0),
            Box(-7.0, -4.0, GROUND_Z + 0.85, 0.6, 0.6, 1.7, 0.0, "pedestrian", vy=1.0),
            Box(3.0, -9.0, GROUND_Z + 0.85, 1.8, 0.6, 1.7, math.pi / 2, "cyclist", vy=4.0),
        ),
        ground_z=GROUND_Z,
    )


def decode_all(fake: FakeLidar, packets: np.ndarray) -> tuple[list[LidarFrame], LidarStream]:
    stream = LidarStream(fake.unit)
    stream.feed_difop(fake.difop())
    frames = stream.feed_msop(packets) + stream.flush()
    return frames, stream


def surface_distance(frame: LidarFrame, sc: Scene) -> tuple[np.ndarray, np.ndarray]:
    """Distance of every point to the nearest surface at its own time, and which surface."""
    pts = frame.xyz().astype(np.float64)
    dist = [np.abs(pts[:, 2] - sc.ground_z)]
    for box in sc.boxes:
        # boxes move: compare each point with the box where it was when that point was fired
        moved = pts - np.outer(frame.t - sc.t_ref, [box.vx, box.vy, 0.0])
        dist.append(box.surface_distance(moved))
    stacked = np.stack(dist)
    return stacked.min(axis=0), stacked.argmin(axis=0)


@pytest.mark.parametrize("model", [RS32, RS80])
@pytest.mark.parametrize("mode", [ReturnMode.STRONGEST, ReturnMode.DUAL])
def test_points_lie_on_ground_and_boxes(model: LidarModel, mode: ReturnMode) -> None:
    sc = scene()
    fake = FakeLidar(model, sc, return_mode=mode, t0=1_717_000_000.0)
    packets = np.concatenate([fake.revolution(0), fake.revolution(1)])
    frames, stream = decode_all(fake, packets)
    assert stream.counters.out_of_order == 0
    complete = [f for f in frames if f.complete]
    assert len(complete) == 2
    for frame in complete:
        dist, surface = surface_distance(frame, sc)
        assert dist.max() < TOLERANCE_M
        hits = np.bincount(surface, minlength=len(sc.boxes) + 1)
        assert hits[0] > 1000  # ground
        assert np.all(hits[1:] > 10)  # every object is seen
        assert frame.ring.min() == 0  # the lowest beam hits the ground all round
        assert frame.ring.max() < model.channels
        assert frame.t.min() >= frame.stamp
        assert frame.t.max() - frame.stamp < 0.1 + 1e-3  # one revolution at 10 Hz
    if mode is ReturnMode.DUAL:
        # two returns a firing: nearest and farthest surface along the same beam
        single = FakeLidar(model, sc)
        single_frame = decode_all(single, single.revolution(0))[0][0]
        assert len(complete[0]) == 2 * len(single_frame)


def test_ring_follows_beam_elevation() -> None:
    fake = FakeLidar(RS80, Scene(boxes=(Box(0, 0, 0, 60, 60, 40, 0, "building"),), ground_z=None))
    frame = decode_all(fake, fake.revolution(0))[0][0]
    elevation = np.degrees(np.arctan2(frame.z, np.hypot(frame.x, frame.y)))
    expected = np.sort(fake.angles.vert_deg)[frame.ring]
    np.testing.assert_allclose(elevation, expected, atol=0.01)


def test_moving_box_moves_between_frames() -> None:
    sc = Scene(boxes=(Box(12.0, 0.0, -1.0, 4.0, 2.0, 1.6, 0.0, "car", vx=10.0),), ground_z=None)
    fake = FakeLidar(RS32, sc)
    frames, _ = decode_all(fake, np.concatenate([fake.revolution(r) for r in range(3)]))
    complete = [f for f in frames if f.complete][:2]
    nearest = [float(f.x[np.abs(f.y) < 0.5].min()) for f in complete]
    # the rear face seen along +x advances 10 m/s * 0.1 s per revolution
    assert nearest[1] - nearest[0] == pytest.approx(1.0, abs=0.05)
    truth = ground_truth(sc, complete[1].stamp)
    assert truth[0].x == pytest.approx(12.0 + 10.0 * (complete[1].stamp - sc.t_ref))


def test_split_angle_starts_frames_there() -> None:
    sc = Scene(ground_z=-1.8)
    fake = FakeLidar(RS32, sc)
    stream = LidarStream(RS32, split_deg=180.0)
    stream.feed_difop(fake.difop())
    frames = stream.feed_msop(np.concatenate([fake.revolution(0), fake.revolution(1)]))
    frame = next(f for f in frames if f.complete)
    first = np.argmin(frame.t)
    azimuth = math.degrees(math.atan2(-frame.y[first], frame.x[first])) % 360
    assert azimuth == pytest.approx(180.0, abs=8.0)  # within the largest horizontal offset


def test_rs32_reserved_bytes_are_zero_and_never_order_packets() -> None:
    """Bytes 1242-1245 are reserved (the manual; real units send 0): a stream of such packets
    decodes to one frame per revolution, ordered by the packet timestamps alone."""
    sc = Scene(ground_z=GROUND_Z)
    fake = FakeLidar(RS32, sc)
    packets = np.concatenate([fake.revolution(r) for r in range(3)])
    assert not packets[:, 1242:1246].any()  # the fake leaves them zero, as the sensor does
    assert np.array_equal(packets[: len(fake.revolution(0))], render_revolution(RS32, sc))
    frames, stream = decode_all(fake, packets)
    assert stream.counters.out_of_order == 0
    complete = [f for f in frames if f.complete]
    assert len(complete) >= 2  # not "one frame of a few hundred points"
    assert all(len(f) > 30_000 for f in complete)  # 32 beams x ~1800 firings on the ground
    # Whatever a unit leaves there changes nothing: random bytes decode identically.
    noisy = packets.copy()
    noisy[:, 1242:1246] = np.random.default_rng(7).integers(0, 256, (len(noisy), 4))
    again, stream2 = decode_all(fake, noisy)
    assert stream2.counters.out_of_order == 0
    assert [len(f) for f in again] == [len(f) for f in frames]


def test_rs32_packets_are_ordered_by_timestamp() -> None:
    fake = FakeLidar(RS32, Scene(ground_z=GROUND_Z))
    packets = fake.revolution(0)
    late = np.concatenate([packets[:100], packets[50:51], packets[100:]])  # a duplicate, late
    _, stream = decode_all(fake, late)
    assert stream.counters.out_of_order == 1
    assert stream.counters.msop == len(packets) + 1


def test_rpm_from_difop_sets_frame_period() -> None:
    fake = FakeLidar(RS80, Scene(ground_z=-3.0), rpm=1200)
    info = decode_difop(fake.difop(), RS80)
    assert info.rpm == 1200
    frames, _ = decode_all(fake, np.concatenate([fake.revolution(r) for r in range(3)]))
    stamps = [f.stamp for f in frames if f.complete]
    assert np.diff(stamps) == pytest.approx(0.05, abs=2e-4)
