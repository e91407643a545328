"""Benchmark of the RSU's built-in detector: time per frame (detection + tracking) on a busy
intersection and accuracy by range band, beside the Euclidean-cluster baseline of one run.

Run: `smdt bench detect --point-cloud [--frames N] [--seed S] [--json]` (bench/detect_chain.py).
For other benchmarks: `run()` and `format_report()`, and `bench_detector()`, the lidar
benchmark's detect hook.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Iterable, Iterator
from dataclasses import dataclass
from typing import Any

import numpy as np

from smdt.agents.rsu.detector.detections import Detections, Label, TrackedObject
from smdt.agents.rsu.detector.detector import Detector, FrameResult
from smdt.agents.rsu.detector.frame import PointFrameLike, validate_frame
from smdt.agents.rsu.detector.pose import SensorPose
from smdt.bench.detect_baseline import detect_baseline
from smdt.bench.detect_metrics import CLASSES, Boxes, Scorer
from smdt.fakes.lidar.point_cloud import SceneObject, scan
from smdt.fakes.lidar.traffic_scene import intersection

PERIOD = 0.1  # s, an RS80 at 10 Hz
DROPOUT = 0.03  # share of returns lost
TARGET_MS = 50.0


def _boxes(det: Detections) -> Boxes:
    zero = np.zeros(len(det))
    return Boxes(det.x, det.y, det.yaw, det.label, zero, zero, np.full(len(det), -1))


def _track_boxes(tracks: list[TrackedObject]) -> Boxes:
    def col(name: str, dtype: type = float) -> np.ndarray:
        return np.array([getattr(t, name) for t in tracks], dtype=dtype)

    return Boxes(
        col("x"), col("y"), col("yaw"), col("label", int), col("vx"), col("vy"),
        col("track_id", int),
    )  # fmt: skip


def _times(wall: list[float], cpu: list[float]) -> dict[str, float]:
    w = np.array(wall) * 1e3
    return {
        "median_ms": float(np.median(w)),
        "p95_ms": float(np.quantile(w, 0.95)),
        "max_ms": float(np.max(w)),
        "cpu_median_ms": float(np.median(np.array(cpu) * 1e3)),
    }


@dataclass(frozen=True)
class ScoredFrame:
    """One frame to score: the points, the truth where the sensor saw each object (`seen`),
    the points that fell on each, and the truth at the frame stamp (for the tracks)."""

    frame: PointFrameLike
    seen: list[SceneObject]
    points_on: np.ndarray
    at_stamp: list[SceneObject]


def evaluate(
    frames: Iterable[ScoredFrame], pose: SensorPose, users: list[SceneObject], *,
    warmup: int = 5, baseline: bool = True, source: str = "RS80-like point cloud",
) -> dict[str, Any]:
    """Detect and track `frames` with a fresh Detector at `pose`, score both (and, with
    `baseline`, the Euclidean-cluster baseline on the same frames); `users` are the road
    users whose classes the report counts."""
    detector = Detector(pose)
    sensor = (pose.x, pose.y)
    scored = {"ours": Scorer(sensor), "baseline": Scorer(sensor)}
    tracked = Scorer(sensor, directed_yaw=True)
    wall: dict[str, list[float]] = {"ours": [], "baseline": []}
    cpu: dict[str, list[float]] = {"ours": [], "baseline": []}
    stages: dict[str, list[float]] = {}
    points = []
    for k, item in enumerate(frames):
        points.append(len(np.asarray(item.frame.x)))
        w0, c0 = time.perf_counter(), time.process_time()
        result = detector.process(item.frame)
        wall["ours"].append(time.perf_counter() - w0)
        cpu["ours"].append(time.process_time() - c0)
        for name, seconds in result.stage_seconds.items():
            stages.setdefault(name, []).append(seconds * 1e3)
        scored["ours"].add(item.seen, item.points_on, _boxes(result.detections))
        if k >= warmup:
            tracked.add(item.at_stamp, item.points_on, _track_boxes(result.objects))
        if baseline:
            clean, _ = validate_frame(item.frame)
            w0, c0 = time.perf_counter(), time.process_time()
            naive = detect_baseline(clean, pose)
            wall["baseline"].append(time.perf_counter() - w0)
            cpu["baseline"].append(time.process_time() - c0)
            scored["baseline"].add(item.seen, item.points_on, _boxes(naive))
    counts = np.bincount([o.label for o in users], minlength=len(Label))
    return {
        "frames": len(points),
        "source": source,
        "points_per_frame": float(np.mean(points)),
        "objects": {label.name.lower(): int(counts[label]) for label in Label if counts[label]},
        "target_ms": TARGET_MS,
        "time": {
            "detector": _times(wall["ours"], cpu["ours"]),
            **({"baseline": _times(wall["baseline"], cpu["baseline"])} if baseline else {}),
        },
        "stage_median_ms": {name: float(np.median(v)) for name, v in stages.items()},
        "detections": scored["ours"].summary(),
        **({"baseline_detections": scored["baseline"].summary()} if baseline else {}),
        "tracks": {"warmup_frames": warmup, **tracked.summary()},
        "id_switches": tracked.id_switches,
    }


def cast_frames(frames: int, seed: int) -> Iterator[ScoredFrame]:
    """The intersection scene cast by the point-cloud stand-in, one frame per period."""
    scene = intersection(seed)
    for k in range(frames):
        stamp = k * PERIOD
        objects = [o.at(stamp) for o in scene.objects()]
        cast = scan(objects, scene.pose, stamp, dropout=DROPOUT, seed=seed * 1000 + k)
        yield ScoredFrame(cast.frame, cast.objects, cast.points_on, objects)


def run(frames: int = 20, seed: int = 0, warmup: int = 5, baseline: bool = True) -> dict[str, Any]:
    """Cast `frames` frames of the intersection scene, detect and track them, score both
    and (with `baseline`) the Euclidean-cluster baseline on the same frames."""
    scene = intersection(seed)
    result = evaluate(cast_frames(frames, seed), scene.pose, scene.users, warmup=warmup,
                      baseline=baseline)
    return {"frames": result.pop("frames"), "seed": seed, **result}


def bench_detector(
    model_name: str, pose: SensorPose | None = None
) -> Callable[[PointFrameLike], FrameResult]:
    """The lidar benchmark's detector hook: `Detector.process` for a sensor at `pose`, by
    default level at the origin at the model's mounting height above a flat road."""
    from smdt.bench.lidar import MOUNT_HEIGHT_M

    return Detector(pose or SensorPose(0.0, 0.0, MOUNT_HEIGHT_M.get(model_name, 2.0))).process


def _fmt(value: float | None, spec: str) -> str:
    return "-" if value is None else format(value, spec)


def format_report(result: dict[str, Any]) -> str:
    """The human-readable table of a `run()` result."""
    objs = ", ".join(f"{n} {k}" for k, n in result["objects"].items())
    lines = [
        f"detect: {result['frames']} frames of a busy intersection, "
        f"{result['points_per_frame'] / 1000:.0f}k points/frame ({result['source']}), {objs}",
        f"{'time per frame':<34}{'median':>8}{'p95':>8}{'max':>8}{'cpu med':>9}",
    ]
    names = {"detector": "detector + tracker (this)", "baseline": "baseline: voxel+Euclid+AABB"}
    for key, t in result["time"].items():
        lines.append(
            f"  {names[key]:<32}{t['median_ms']:>8.1f}{t['p95_ms']:>8.1f}{t['max_ms']:>8.1f}"
            f"{t['cpu_median_ms']:>9.1f}  ms"
        )
    lines.append(f"  target <= {result['target_ms']:.0f} ms; stages (median ms): " + ", ".join(
        f"{k} {v:.1f}" for k, v in result["stage_median_ms"].items()))  # fmt: skip
    lines.append("per-frame detections, visible objects (>= 10 points):")
    lines.append(
        f"  {'class':<11}{'band m':<8}{'vis':>5}{'recall':>8}{'any-cls':>8}{'err m':>7}"
        f"{'p95 m':>7}{'yaw95':>7} | {'base rec':>8}{'err m':>7}{'p95 m':>7}"
    )
    base = result.get("baseline_detections", {})
    for cls in CLASSES:
        for band, s in result["detections"][cls].items():
            b = base.get(cls, {}).get(band, {})
            lines.append(
                f"  {cls:<11}{band:<8}{s['visible']:>5}{_fmt(s['recall'], '.3f'):>8}"
                f"{_fmt(s['recall_any_class'], '.3f'):>8}{_fmt(s['pos_err_mean_m'], '.2f'):>7}"
                f"{_fmt(s['pos_err_p95_m'], '.2f'):>7}{_fmt(s['yaw_err_p95_deg'], '.1f'):>7} | "
                f"{_fmt(b.get('recall'), '.3f'):>8}{_fmt(b.get('pos_err_mean_m'), '.2f'):>7}"
                f"{_fmt(b.get('pos_err_p95_m'), '.2f'):>7}"
            )
    tr = result["tracks"]
    lines.append(
        f"tracks after {tr['warmup_frames']} warm-up frames (id switches: {result['id_switches']}):"
    )
    lines.append(f"  {'class':<11}{'band m':<8}{'vis':>5}{'recall':>8}{'err m':>7}"
                 f"{'speed err':>10}{'p95':>7}")  # fmt: skip
    for cls in CLASSES:
        for band, s in tr[cls].items():
            lines.append(
                f"  {cls:<11}{band:<8}{s['visible']:>5}{_fmt(s['recall'], '.3f'):>8}"
                f"{_fmt(s['pos_err_mean_m'], '.2f'):>7}{_fmt(s['speed_err_mean_mps'], '.2f'):>10}"
                f"{_fmt(s['speed_err_p95_mps'], '.2f'):>7}"
            )
    return "\n".join(lines)
