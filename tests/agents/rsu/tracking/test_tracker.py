"""The multi-object tracker on synthetic detections: ids, velocities, births, deaths."""

from __future__ import annotations

import math

import numpy as np
import pytest

from smdt.agents.rsu.detector.detections import Detections, Label, TrackedObject
from smdt.agents.rsu.tracking.tracker import Tracker, TrackerConfig

DT = 0.1


def _det(rows: list[tuple[float, float, int]], t: float, yaw: float = 0.0, noise: float = 0.0,
         rng: np.random.Generator | None = None) -> Detections:  # fmt: skip
    """Detections at (x, y, label); cars 4.5 x 1.8, others 0.5 x 0.5."""
    n = len(rows)
    x = np.array([r[0] for r in rows], float)
    y = np.array([r[1] for r in rows], float)
    if noise and rng is not None:
        x += rng.normal(0, noise, n)
        y += rng.normal(0, noise, n)
    label = np.array([r[2] for r in rows], np.int64)
    car = label == Label.CAR
    return Detections(
        x, y, np.full(n, 0.8), np.full(n, yaw), np.where(car, 4.5, 0.5), np.where(car, 1.8, 0.5),
        np.full(n, 1.6), label, np.full(n, 0.9), np.full(n, 100), np.full(n, t),
    )  # fmt: skip


def _by_id(tracks: list[TrackedObject]) -> dict[int, TrackedObject]:
    return {t.track_id: t for t in tracks}


def test_a_track_is_reported_after_n_hits_and_dropped_after_m_misses() -> None:
    tr = Tracker(TrackerConfig(birth_hits=3, max_misses=2))
    assert tr.update(_det([(0, 0, Label.CAR)], 0.0), 0.0) == []
    assert tr.update(_det([(0, 0, Label.CAR)], 0.1), 0.1) == []
    out = tr.update(_det([(0, 0, Label.CAR)], 0.2), 0.2)
    assert [t.track_id for t in out] == [1]
    for k in (3, 4):  # coasts through two missed frames
        assert len(tr.update(Detections.empty(), k * DT)) == 1
    assert tr.update(Detections.empty(), 0.5) == []
    assert len(tr) == 0


def test_a_one_off_detection_never_becomes_a_track() -> None:
    tr = Tracker()
    tr.update(_det([(5, 5, Label.PEDESTRIAN)], 0.0), 0.0)
    for k in range(1, 6):
        assert tr.update(Detections.empty(), k * DT) == []
    assert len(tr) == 0


@pytest.mark.parametrize(("vx", "vy"), [(12.0, 0.0), (-5.0, 8.0), (1.2, -0.8)])
def test_velocity_converges_within_half_a_metre_per_second(vx: float, vy: float) -> None:
    rng = np.random.default_rng(4)
    tr = Tracker()
    for k in range(12):
        t = k * DT
        out = tr.update(_det([(10 + vx * t, 3 + vy * t, Label.CAR)], t, noise=0.05, rng=rng), t)
    (track,) = out
    assert math.hypot(track.vx - vx, track.vy - vy) < 0.5
    assert track.x == pytest.approx(10 + vx * 1.1, abs=0.2)
    assert track.track_id == 1


def test_crossing_pedestrians_keep_their_ids() -> None:
    # One walks east, one north; their paths cross at (0, 0) half a second apart.
    rng = np.random.default_rng(5)
    tr = Tracker()
    ids: dict[str, set[int]] = {"east": set(), "north": set()}
    for k in range(40):
        t = k * DT
        east = (-3.0 + 1.4 * t, 0.0)
        north = (0.0, -3.7 + 1.4 * t)
        rows = [(*east, Label.PEDESTRIAN), (*north, Label.PEDESTRIAN)]
        for track in tr.update(_det(rows, t, noise=0.03, rng=rng), t):
            near_east = math.dist((track.x, track.y), east) < 0.4
            ids["east" if near_east else "north"].add(track.track_id)
    assert len(ids["east"]) == 1
    assert len(ids["north"]) == 1
    assert ids["east"] != ids["north"]


def test_cars_through_an_intersection_keep_ids_and_speeds() -> None:
    tr = Tracker()
    for k in range(30):
        t = k * DT
        rows = [(-15 + 10 * t, -1.75, Label.CAR), (1.75, 20 - 8 * t, Label.CAR)]
        out = _by_id(tr.update(_det(rows, t), t))
    assert set(out) == {1, 2}
    assert out[1].vx == pytest.approx(10, abs=0.3)
    assert out[2].vy == pytest.approx(-8, abs=0.3)


def test_yaw_points_the_way_the_object_moves() -> None:
    tr = Tracker()
    for k in range(10):
        t = k * DT
        # the detector only knows the axis: it reports yaw 0 for a car driving west
        out = tr.update(_det([(50 - 10 * t, 0.0, Label.CAR)], t, yaw=0.0), t)
    assert abs(abs(out[0].yaw) - math.pi) < 0.05


def test_labels_are_voted_and_fast_pedestrians_are_cyclists() -> None:
    tr = Tracker()
    for k in range(8):
        t = k * DT
        label = Label.UNKNOWN if k % 3 == 0 else Label.PEDESTRIAN
        out = tr.update(_det([(5 * t, 0.0, label)], t), t)
    assert out[0].label == Label.BICYCLE  # 5 m/s is no walking pace
    tr = Tracker()
    for k in range(8):
        t = k * DT
        label = Label.UNKNOWN if k % 3 == 0 else Label.PEDESTRIAN
        out = tr.update(_det([(1.2 * t, 0.0, label)], t), t)
    assert out[0].label == Label.PEDESTRIAN


def test_tracks_are_reported_at_the_frame_stamp() -> None:
    # Detections seen 60 ms into the sweep; the frame stamp is the sweep's start.
    tr = Tracker()
    for k in range(10):
        stamp = k * DT
        seen = stamp + 0.06
        out = tr.update(_det([(10 * seen, 0.0, Label.CAR)], seen), stamp)
    assert out[0].x == pytest.approx(10 * 0.9, abs=0.1)


def test_time_going_backwards_resets() -> None:
    tr = Tracker()
    for k in range(5):
        tr.update(_det([(0, 0, Label.CAR)], k * DT), k * DT)
    assert tr.update(_det([(0, 0, Label.CAR)], 0.0), 0.0) == []
    assert tr.resets == 1
    for k in range(1, 3):
        out = tr.update(_det([(0, 0, Label.CAR)], k * DT), k * DT)
    assert [t.track_id for t in out] == [2]  # ids are never reused


def test_a_fragment_of_a_tracked_car_starts_no_track() -> None:
    tr = Tracker()
    for k in range(6):
        t = k * DT
        rows = [(10 * t, 0.0, Label.CAR)]
        if k >= 3:  # the car's front breaks off as a small piece
            rows.append((10 * t + 1.8, 0.0, Label.UNKNOWN))
        out = tr.update(_det(rows, t), t)
    assert [t.track_id for t in out] == [1]
