"""The RSU's built-in detector: one LiDAR frame in, tracked objects in the map frame out.

Stages: validate -> crop (range, region of interest) -> map frame -> ground plane ->
cells and connected components -> L-shape boxes -> shape classes -> tracker.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass, field, replace

import numpy as np
from numpy.typing import NDArray

from smdt.agents.rsu.detector.boxfit import fit_footprints
from smdt.agents.rsu.detector.classify import classify, complete_boxes
from smdt.agents.rsu.detector.cluster import (
    Clusters,
    group,
    join_roofs,
    label_cells,
    label_spans,
    merge_linked,
)
from smdt.agents.rsu.detector.detections import Detections, TrackedObject
from smdt.agents.rsu.detector.frame import PointFrame, PointFrameLike, validate_frame
from smdt.agents.rsu.detector.ground import GroundPlane, fit_ground
from smdt.agents.rsu.detector.pose import SensorPose
from smdt.agents.rsu.detector.range_image import (
    ScanPoints,
    azimuth_columns,
    ring_elevations,
    scan_links,
)
from smdt.agents.rsu.tracking.tracker import Tracker, TrackerConfig


@dataclass(frozen=True, slots=True)
class DetectorConfig:
    """min_range, max_range: sensor distance band kept (m); roi: map-frame (xmin, xmax,
    ymin, ymax) kept, None for all; ground_tolerance: height above the ground plane below
    which points are road (m); max_tilt_deg: steepest ground accepted; max_object_height:
    points higher above the road are ignored (signal arms, canopies; m); cell, reach: grid
    square (m) and neighbourhood (squares) of the clustering; min_points, max_points: cluster
    sizes kept; azimuth_step_deg: the sensor's horizontal resolution (range-image columns);
    top_band: how far below a fragment's top (m) a point still counts as its top surface;
    max_roof_span: the longest (m) two fragments joined at roof level may span together;
    max_length: longer boxes are dropped as structure (m); min_existence: tracks below it
    are not reported."""

    min_range: float = 1.0
    max_range: float = 120.0
    roi: tuple[float, float, float, float] | None = None
    ground_tolerance: float = 0.2
    max_tilt_deg: float = 12.0
    max_object_height: float = 4.0
    cell: float = 0.25
    reach: int = 1
    azimuth_step_deg: float = 0.2
    top_band: float = 0.2
    max_roof_span: float = 6.5
    min_points: int = 4
    max_points: int = 30000
    max_length: float = 16.0
    min_existence: float = 0.0
    seed: int = 0
    tracker: TrackerConfig = field(default_factory=TrackerConfig)

    def __post_init__(self) -> None:
        positive = ("max_range", "ground_tolerance", "max_object_height", "cell",
                    "azimuth_step_deg", "top_band", "max_roof_span", "max_length")  # fmt: skip
        for name in positive:
            if not getattr(self, name) > 0:
                raise ValueError(f"DetectorConfig.{name} must be positive")
        if not 0 <= self.min_range < self.max_range:
            raise ValueError("DetectorConfig.min_range must be within 0..max_range")
        if not 0 < self.max_tilt_deg < 45:
            raise ValueError("DetectorConfig.max_tilt_deg must be within 0..45")
        if self.reach < 1 or not 1 <= self.min_points <= self.max_points:
            raise ValueError("DetectorConfig.reach, min_points, max_points must be 1 <= ...")
        if self.roi is not None and not (self.roi[0] < self.roi[1] and self.roi[2] < self.roi[3]):
            raise ValueError("DetectorConfig.roi must be (xmin, xmax, ymin, ymax), min < max")


@dataclass(frozen=True, slots=True)
class FrameCounts:
    """Points received, dropped as non-finite, kept by the range and region crops, on the
    ground, in the object height band (the rest are higher); clusters kept."""

    points: int
    dropped: int
    cropped: int
    ground: int
    objects: int
    clusters: int


@dataclass(frozen=True, slots=True)
class FrameResult:
    """objects: reported tracks at `stamp` (map frame); detections: this frame's boxes (map
    frame, before tracking); t_rsu: seconds spent in `process`; stage_seconds per stage."""

    stamp: float
    objects: list[TrackedObject]
    detections: Detections
    ground: GroundPlane
    counts: FrameCounts
    t_rsu: float
    stage_seconds: dict[str, float]


@dataclass(frozen=True, slots=True)
class _Above:
    """The points between the road and the object height limit: frame index, map ground
    position, height above the road."""

    src: NDArray[np.int64]
    x: NDArray[np.float64]
    y: NDArray[np.float64]
    h: NDArray[np.float64]


def _above_ground(
    frame: PointFrame, pose: SensorPose, cfg: DetectorConfig, prior: GroundPlane | None
) -> tuple[_Above, GroundPlane, tuple[int, int]]:
    """Crop, move to the map frame, fit the road; the points above it, the plane, and how
    many points the crops kept and the road took."""
    x, y, z = frame.x, frame.y, frame.z
    dist2 = x * x + y * y + z * z
    keep = np.flatnonzero((dist2 >= cfg.min_range**2) & (dist2 <= cfg.max_range**2))
    mx, my, mz = pose.columns_to_map(x[keep], y[keep], z[keep])
    if cfg.roi is not None:
        x0, x1, y0, y1 = cfg.roi
        inside = (mx >= x0) & (mx <= x1) & (my >= y0) & (my <= y1)
        keep, mx, my, mz = keep[inside], mx[inside], my[inside], mz[inside]
    plane = fit_ground(
        mx, my, mz, tolerance=cfg.ground_tolerance, max_tilt_deg=cfg.max_tilt_deg,
        prior=prior, seed=cfg.seed,
    )  # fmt: skip
    h = plane.height(mx, my, mz)
    road = h < cfg.ground_tolerance
    above = np.flatnonzero(~road & (h <= cfg.max_object_height))
    points = _Above(keep[above], mx[above], my[above], h[above])
    return points, plane, (keep.shape[0], int(np.count_nonzero(road)))


def _segment(
    frame: PointFrame, pose: SensorPose, cfg: DetectorConfig, pts: _Above, plane: GroundPlane
) -> Clusters:
    """Clusters of the points above the road (indexing them). Structure longer than any
    object is set aside first, before the costlier range-image links."""
    labels, n = label_cells(pts.x, pts.y, cfg.cell, cfg.reach)
    small = (label_spans(labels, n, pts.x, pts.y) <= cfg.max_length)[labels]
    idx = np.flatnonzero(small)
    labels, src = labels[idx], pts.src[idx]
    ox, oy, h = pts.x[idx], pts.y[idx], pts.h[idx]
    n_rings = int(frame.ring.max()) + 1 if len(frame) else 1
    # Each ring's elevation is one number: a few thousand points pin it down.
    few = pts.src[:: max(1, pts.src.shape[0] // 4000)]
    ring_elev = ring_elevations(frame.x[few], frame.y[few], frame.z[few], frame.ring[few], n_rings)
    column, n_columns = azimuth_columns(frame.x[src], frame.y[src], cfg.azimuth_step_deg)
    sensor_h = float(plane.height(*pose.translation))
    image = ScanPoints(frame.ring[src], column, n_columns, ox, oy, h)
    links = scan_links(image, (pose.x, pose.y, sensor_h), ring_elev)
    labels, n = merge_linked(labels, n, links.near_a, links.near_b)
    flat = (links.flat_a, links.flat_b)
    labels, n = join_roofs(
        labels, n, (ox, oy, h), flat, top_band=cfg.top_band, max_union=cfg.max_roof_span
    )
    clusters = group(labels, n, cfg.min_points, cfg.max_points)
    # Cluster members index the kept points; map them back to all points above the road.
    return Clusters(idx[clusters.order], clusters.starts, clusters.counts)


def detect(
    frame: PointFrame, pose: SensorPose, config: DetectorConfig, prior: GroundPlane | None = None
) -> tuple[Detections, GroundPlane, FrameCounts]:
    """Boxes (map frame) in one validated frame; `prior` is a ground plane to start from."""
    cfg = config
    pts, plane, (cropped, ground) = _above_ground(frame, pose, cfg, prior)
    clusters = _segment(frame, pose, cfg, pts, plane)
    counts = FrameCounts(len(frame), 0, cropped, ground, pts.src.shape[0], len(clusters))
    if len(clusters) == 0:
        return Detections.empty(), plane, counts
    h = pts.h
    top = np.maximum.reduceat(h[clusters.order], clusters.starts)
    # Orientation from the faces: roof stripes follow the beams' cones, not the body.
    faces = np.ones(h.shape[0], bool)
    faces[clusters.order] = h[clusters.order] < np.repeat(top - cfg.top_band, clusters.counts)
    fp = fit_footprints(pts.x, pts.y, clusters, prefer=faces)
    seen = np.add.reduceat(frame.t[pts.src[clusters.order]], clusters.starts) / clusters.counts
    label, prob = classify(fp.length, fp.width, top, clusters.counts)
    box = complete_boxes(fp, label, (pose.x, pose.y))
    z = plane.z_at(box.x, box.y) + top / 2
    det = Detections(
        box.x, box.y, z, box.yaw, box.length, box.width, top, label, prob, clusters.counts, seen
    )
    return det.select(fp.length <= cfg.max_length), plane, counts


class Detector:
    """Frames in, tracked objects out; keeps the tracker and last ground plane between frames.

    `clock` only measures T_RSU; the algorithm runs on the frame's own stamps.
    """

    def __init__(
        self,
        pose: SensorPose,
        config: DetectorConfig | None = None,
        clock: Callable[[], float] = time.perf_counter,
    ) -> None:
        self.pose = pose
        self.config = config or DetectorConfig()
        self.tracker = Tracker(self.config.tracker)
        self._clock = clock
        self._ground: GroundPlane | None = None

    def process(self, frame: PointFrameLike) -> FrameResult:
        """Detect and track one frame. Raises PointFrameError for a malformed frame."""
        start = self._clock()
        clean, dropped = validate_frame(frame)
        checked = self._clock()
        det, plane, counts = detect(clean, self.pose, self.config, self._ground)
        detected = self._clock()
        if plane.fitted:
            self._ground = plane
        tracks = self.tracker.update(det, clean.stamp)
        objects = [o for o in tracks if o.existence >= self.config.min_existence]
        end = self._clock()
        stages = {
            "validate": checked - start,
            "detect": detected - checked,
            "track": end - detected,
        }
        counts = replace(counts, points=counts.points + dropped, dropped=dropped)
        return FrameResult(clean.stamp, objects, det, plane, counts, end - start, stages)
