"""Multi-object tracker: constant-velocity Kalman tracks, gated optimal assignment, birth after
N hits, deletion after M misses, stable ids, label voting and yaw smoothing.

Time only enters as arguments: each detection carries the instant it was seen (a spinning
LiDAR sweeps objects up to one period apart) and `update` gets the frame stamp the returned
tracks are predicted to.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields

import numpy as np
from numpy.typing import NDArray
from scipy.optimize import linear_sum_assignment

from smdt.agents.rsu.detector.detections import N_LABELS, Detections, Label, TrackedObject
from smdt.agents.rsu.tracking import kalman
from smdt.agents.rsu.tracking.track_boxes import TrackBoxes, merge_fragments

Array = NDArray[np.float64]
INFEASIBLE = 1e9


@dataclass(frozen=True, slots=True)
class TrackerConfig:
    """birth_hits: detections before a track is reported; max_misses: frames a reported
    track coasts unseen before deletion (tentative ones: tentative_max_misses); gates:
    Mahalanobis chi-square (2 dof) and a hard distance (m); label_penalty: added cost when
    two known labels differ; accel_std (m/s^2), position_std (m), initial_speed_std (m/s):
    filter noise; smoothing: share of a new measurement in yaw, size, z and existence;
    heading_min_speed (m/s): above it the velocity decides which way the box faces;
    birth_margin (m): a detection this close to a live track's box is a fragment of it and
    starts no track; fragment_growth (m): pieces inside one reported track's box are
    merged when their union outgrows the box by at most this; max_pedestrian_speed (m/s):
    a faster "pedestrian" is reported as a cyclist (seen end-on, a bicycle has a
    pedestrian's footprint); partial_view_std: measurement noise (m) added per metre a box
    is shorter than its track; shrink_factor: share of `smoothing` with which sizes shrink."""

    birth_hits: int = 3
    max_misses: int = 5
    tentative_max_misses: int = 1
    gate_chi2: float = 16.0
    max_gate_distance: float = 5.0
    label_penalty: float = 4.0
    accel_std: float = 2.0
    position_std: float = 0.2
    initial_speed_std: float = 5.0
    smoothing: float = 0.3
    heading_min_speed: float = 1.0
    birth_margin: float = 0.5
    fragment_growth: float = 1.0
    partial_view_std: float = 0.5
    shrink_factor: float = 0.25
    max_pedestrian_speed: float = 3.0

    def __post_init__(self) -> None:
        if self.birth_hits < 1 or self.max_misses < 0 or self.tentative_max_misses < 0:
            raise ValueError("TrackerConfig.birth_hits must be >= 1, the misses >= 0")
        for f in fields(self):
            value = getattr(self, f.name)
            if isinstance(value, float) and not value >= 0:
                raise ValueError(f"TrackerConfig.{f.name} must be >= 0")
        if not 0 < self.smoothing <= 1 or not 0 < self.shrink_factor <= 1:
            raise ValueError("TrackerConfig.smoothing and shrink_factor must be within 0..1")


@dataclass(slots=True)
class _Table:
    """Every live track as one row of each array."""

    ids: NDArray[np.int64]
    state: Array  # (n, 4): x, y, vx, vy
    cov: Array  # (n, 4, 4)
    t: Array  # instant the state refers to
    hits: NDArray[np.int64]
    misses: NDArray[np.int64]
    votes: Array  # (n, N_LABELS) probability-weighted label votes
    yaw: Array
    z: Array
    length: Array
    width: Array
    height: Array
    existence: Array

    @classmethod
    def empty(cls) -> _Table:
        f, i = np.empty(0), np.empty(0, np.int64)
        return cls(
            i, np.empty((0, 4)), np.empty((0, 4, 4)), f, i, i,
            np.empty((0, N_LABELS)), f, f, f, f, f, f,
        )  # fmt: skip

    def __len__(self) -> int:
        return int(self.ids.shape[0])

    def keep(self, mask: NDArray[np.bool_]) -> _Table:
        return _Table(*(getattr(self, f.name)[mask] for f in fields(self)))

    def extend(self, other: _Table) -> _Table:
        return _Table(
            *(np.concatenate((getattr(self, f.name), getattr(other, f.name))) for f in fields(self))
        )


def _boxes(tr: _Table) -> TrackBoxes:
    x, y, vx, vy = tr.state.T
    return TrackBoxes(x, y, vx, vy, tr.t, tr.yaw, tr.length, tr.width)


def _fold_half_turn(angle: Array) -> Array:
    """Wrap into [-pi/2, pi/2): the difference between two axes of a box."""
    return (angle + math.pi / 2) % math.pi - math.pi / 2


def _wrap(angle: Array) -> Array:
    return (angle + math.pi) % (2 * math.pi) - math.pi


class Tracker:
    """Tracks detections (map frame) across frames; `update` returns the reported tracks."""

    def __init__(self, config: TrackerConfig | None = None, first_id: int = 1) -> None:
        self.config = config or TrackerConfig()
        self._tracks = _Table.empty()
        self._next_id = first_id
        self._stamp: float | None = None
        self.resets = 0

    def __len__(self) -> int:
        return len(self._tracks)

    def reset(self) -> None:
        """Forget every track (ids keep counting up, so none is ever reused)."""
        self._tracks = _Table.empty()
        self._stamp = None

    def update(self, detections: Detections, stamp: float) -> list[TrackedObject]:
        """Fold one frame's detections in and report tracks predicted to `stamp`.

        A stamp earlier than the last one (a replay restarted, a clock stepped) resets the
        tracker rather than predicting backwards; `resets` counts it.
        """
        if self._stamp is not None and stamp < self._stamp:
            self.reset()
            self.resets += 1
        self._stamp = stamp
        cfg = self.config
        tr = self._tracks
        confirmed = tr.hits >= cfg.birth_hits
        detections = merge_fragments(detections, _boxes(tr.keep(confirmed)), cfg.fragment_growth)
        rows, cols = self._associate(tr, detections)
        matched = np.zeros(len(tr), bool)
        matched[rows] = True
        if rows.size:
            self._correct(tr, rows, detections.select(cols))
        tr.misses[~matched] += 1
        tr.existence[~matched] *= 1.0 - cfg.smoothing
        confirmed = tr.hits >= cfg.birth_hits
        allowed = np.where(confirmed, cfg.max_misses, cfg.tentative_max_misses)
        tr = tr.keep(tr.misses <= allowed)
        unmatched = np.ones(len(detections), bool)
        unmatched[cols] = False
        unmatched &= ~_boxes(tr).contains(detections, cfg.birth_margin).any(axis=0)
        self._tracks = tr.extend(self._births(detections.select(unmatched)))
        return self._report(stamp)

    def _associate(self, tr: _Table, det: Detections) -> tuple[NDArray[np.intp], NDArray[np.intp]]:
        cfg = self.config
        if len(tr) == 0 or len(det) == 0:
            empty = np.empty(0, np.intp)
            return empty, empty
        dt = det.t[None, :] - tr.t[:, None]
        pred = tr.state[:, None, :2] + tr.state[:, None, 2:] * dt[..., None]
        mid = np.full(len(tr), float(np.mean(det.t))) - tr.t
        _, cov = kalman.predict(tr.state, tr.cov, mid, cfg.accel_std)
        s_inv = np.linalg.inv(kalman.innovation_cov(cov, cfg.position_std**2))
        r = np.stack((det.x, det.y), axis=1)[None, :, :] - pred
        d2 = np.einsum("tdi,tij,tdj->td", r, s_inv, r)
        feasible = (d2 < cfg.gate_chi2) & (np.hypot(r[..., 0], r[..., 1]) < cfg.max_gate_distance)
        track_label = np.argmax(tr.votes, axis=1)
        known = (track_label[:, None] != Label.UNKNOWN) & (det.label[None, :] != Label.UNKNOWN)
        differ = known & (track_label[:, None] != det.label[None, :])
        cost = d2 + np.where(differ, cfg.label_penalty, 0.0)
        rows, cols = linear_sum_assignment(np.where(feasible, cost, INFEASIBLE))
        ok = feasible[rows, cols]
        return rows[ok], cols[ok]

    def _correct(self, tr: _Table, rows: NDArray[np.intp], det: Detections) -> None:
        cfg = self.config
        a = cfg.smoothing
        x, p = kalman.predict(tr.state[rows], tr.cov[rows], det.t - tr.t[rows], cfg.accel_std)
        # A box shorter than its track saw part of the object: its centre is off by up to
        # half of what is missing, so it counts for less.
        missing = np.maximum(tr.length[rows] - det.length, 0.0)
        std = cfg.position_std + cfg.partial_view_std * missing
        x, p = kalman.update(x, p, np.stack((det.x, det.y), axis=1), std * std)
        tr.state[rows], tr.cov[rows], tr.t[rows] = x, p, det.t
        tr.hits[rows] += 1
        tr.misses[rows] = 0
        tr.votes[rows, det.label] += det.probability
        tr.yaw[rows] += a * _fold_half_turn(det.yaw - tr.yaw[rows])
        tr.z[rows] += a * (det.z - tr.z[rows])
        # Sizes grow quickly and shrink slowly: a partial view under-reports them.
        for name in ("length", "width", "height"):
            col = getattr(tr, name)
            change = getattr(det, name) - col[rows]
            col[rows] += np.where(change > 0, a, a * cfg.shrink_factor) * change
        tr.existence[rows] += a * (det.probability - tr.existence[rows])
        # Point the box the way it moves once the motion is clear.
        speed = np.hypot(x[:, 2], x[:, 3])
        heading = np.arctan2(x[:, 3], x[:, 2])
        moving = speed > cfg.heading_min_speed
        small = np.argmax(tr.votes[rows], axis=1) == Label.PEDESTRIAN
        yaw = tr.yaw[rows]
        backwards = np.cos(yaw - heading) < 0
        yaw = np.where(moving & backwards, yaw + math.pi, yaw)
        # A pedestrian's box axis says little about where it walks.
        tr.yaw[rows] = _wrap(np.where(moving & small, heading, yaw))

    def _births(self, det: Detections) -> _Table:
        cfg = self.config
        n = len(det)
        ids = np.arange(self._next_id, self._next_id + n, dtype=np.int64)
        self._next_id += n
        state = np.column_stack((det.x, det.y, np.zeros(n), np.zeros(n)))
        var = [cfg.position_std**2] * 2 + [cfg.initial_speed_std**2] * 2
        cov = np.broadcast_to(np.diag(var), (n, 4, 4)).copy()
        votes = np.zeros((n, N_LABELS))
        votes[np.arange(n), det.label] = det.probability
        return _Table(
            ids, state, cov, det.t.copy(), np.ones(n, np.int64), np.zeros(n, np.int64),
            votes, det.yaw.copy(), det.z.copy(), det.length.copy(), det.width.copy(),
            det.height.copy(), det.probability.copy(),
        )  # fmt: skip

    def _report(self, stamp: float) -> list[TrackedObject]:
        tr = self._tracks
        shown = np.flatnonzero(tr.hits >= self.config.birth_hits)
        dt = stamp - tr.t[shown]
        x = tr.state[shown, 0] + tr.state[shown, 2] * dt
        y = tr.state[shown, 1] + tr.state[shown, 3] * dt
        labels = np.argmax(tr.votes[shown], axis=1)
        speed = np.hypot(tr.state[shown, 2], tr.state[shown, 3])
        fast = (labels == Label.PEDESTRIAN) & (speed > self.config.max_pedestrian_speed)
        labels[fast] = Label.BICYCLE
        return [
            TrackedObject(
                track_id=int(tr.ids[k]),
                label=int(labels[i]),
                x=float(x[i]),
                y=float(y[i]),
                z=float(tr.z[k]),
                yaw=float(tr.yaw[k]),
                vx=float(tr.state[k, 2]),
                vy=float(tr.state[k, 3]),
                length=float(tr.length[k]),
                width=float(tr.width[k]),
                height=float(tr.height[k]),
                existence=float(tr.existence[k]),
            )
            for i, k in enumerate(shown)
        ]
