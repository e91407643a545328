"""`smdt bench detect`: the built-in detector's accuracy through the real chain — fake RS80
packets of a busy intersection -> RoboSense driver (DIFOP calibration, frame assembly) ->
detector and tracker — by class and range band, beside the Euclidean-cluster baseline.

Ground truth per frame: the scene's boxes where the beams found them (each object at the mean
firing time of the decoded points on it); objects with fewer than 10 points are occluded.
`--point-cloud` runs the same scoring on the point-cloud stand-in instead (bench/detect.py).
"""

from __future__ import annotations

import argparse
import json
import math
import os
import sys
from collections.abc import Iterator, Sequence
from dataclasses import replace
from typing import Any

import numpy as np
from scipy.spatial import cKDTree

from smdt.agents.rsu.detector.detections import Label
from smdt.agents.rsu.detector.pose import SensorPose
from smdt.bench.detect import PERIOD, ScoredFrame, evaluate, format_report
from smdt.bench.detect import run as run_point_cloud
from smdt.bench.detect_metrics import MATCH_RADIUS
from smdt.drivers.robosense import LidarFrame, LidarStream
from smdt.fakes.lidar.point_cloud import SceneObject, lidar_scene
from smdt.fakes.lidar.scene import SCENE_EPOCH
from smdt.fakes.lidar.traffic_scene import intersection
from smdt.fakes.lidar.unit import FakeLidar

T0 = SCENE_EPOCH  # the fake unit's clock at scene time 0
BATCH_PACKETS = 128  # as the UDP receiver decodes them
ON_BOX_M = 0.1  # a point this far outside a box (range noise) still lies on it
ROAD_M = 0.1  # points lower than this are road
RANGE_NOISE_M = 0.02  # RS80 ranging accuracy is a few cm
TARGET_RECALL, TARGET_ERROR_M, TARGET_RANGE_M = 0.95, 0.3, 50.0


def objects_seen(frame: LidarFrame, pose: SensorPose, objects: list[SceneObject]
               ) -> tuple[list[SceneObject], np.ndarray]:
    """Each road user where the beams found it, and how many decoded points lie on it."""
    x, y, z = (np.asarray(c, np.float64) for c in (frame.x, frame.y, frame.z))
    mx, my, mz = pose.columns_to_map(x, y, z)
    t = np.asarray(frame.t) - T0
    tree = cKDTree(np.column_stack((mx, my)))
    mid = frame.stamp - T0 + PERIOD / 2
    seen, counts = [], np.zeros(len(objects), np.int64)
    for i, obj in enumerate(objects):
        if Label(obj.label) not in MATCH_RADIUS:  # structure is not scored
            seen.append(obj.at(mid))
            continue
        centre = obj.at(mid)
        speed = math.hypot(obj.vx, obj.vy)
        reach = 0.5 * math.hypot(obj.length, obj.width) + ON_BOX_M + speed * PERIOD
        idx = np.asarray(tree.query_ball_point((centre.x, centre.y), reach), dtype=np.int64)
        dt = t[idx] - obj.t0
        dx, dy = mx[idx] - (obj.x + obj.vx * dt), my[idx] - (obj.y + obj.vy * dt)
        c, s = math.cos(obj.yaw), math.sin(obj.yaw)
        on = ((np.abs(c * dx + s * dy) <= obj.length / 2 + ON_BOX_M)
              & (np.abs(c * dy - s * dx) <= obj.width / 2 + ON_BOX_M)
              & (mz[idx] > ROAD_M) & (mz[idx] <= obj.height + ON_BOX_M))
        counts[i] = int(np.count_nonzero(on))
        seen.append(obj.at(float(np.mean(t[idx[on]]))) if counts[i] else centre)
    return seen, counts


def chain_frames(frames: int, seed: int, noise_m: float = RANGE_NOISE_M
                 ) -> Iterator[ScoredFrame]:
    """Complete frames of the intersection as the driver decodes the fake RS80's packets."""
    scene = intersection(seed)
    objects = scene.objects()
    world = replace(lidar_scene(objects, 0.0), t_ref=T0)
    fake = FakeLidar("RS80", world, mount=scene.pose, t0=T0, range_noise_m=noise_m, seed=seed)
    stream = LidarStream("RS80")
    stream.feed_difop(fake.difop())  # calibration from the DIFOP, as on the wire
    emitted, revolution = 0, 0
    while emitted < frames:
        packets = fake.revolution(revolution)
        revolution += 1
        for start in range(0, packets.shape[0], BATCH_PACKETS):
            for frame in stream.feed_msop(packets[start:start + BATCH_PACKETS]):
                if not frame.complete or emitted == frames:
                    continue
                seen, counts = objects_seen(frame, scene.pose, objects)
                at_stamp = [o.at(frame.stamp - T0) for o in objects]
                emitted += 1
                yield ScoredFrame(frame, seen, counts, at_stamp)


def run(frames: int = 20, seed: int = 0, warmup: int = 5, baseline: bool = True,
        noise_m: float = RANGE_NOISE_M) -> dict[str, Any]:
    scene = intersection(seed)
    result = evaluate(chain_frames(frames, seed, noise_m), scene.pose, scene.users,
                      warmup=warmup, baseline=baseline,
                      source="fake RS80 packets -> RoboSense driver")
    return {"frames": result.pop("frames"), "seed": seed, "range_noise_m": noise_m, **result,
            "targets": targets(result)}


def _pooled(bands: dict[str, dict[str, Any]], upto: float) -> dict[str, float | None]:
    """Recall and mean position error over the bands that end within `upto` metres."""
    rows = [s for band, s in bands.items() if float(band.split("-")[1]) <= upto and s["visible"]]
    visible = sum(s["visible"] for s in rows)
    found = sum(s["recall"] * s["visible"] for s in rows)
    err = sum((s["pos_err_mean_m"] or 0.0) * s["recall"] * s["visible"] for s in rows)
    return {"visible": visible, "recall": found / visible if visible else None,
            "pos_err_mean_m": err / found if found else None}


def targets(result: dict[str, Any]) -> dict[str, Any]:
    """The issue's car targets within 50 m (and pedestrians, reported beside), per detector."""
    out: dict[str, Any] = {"car_recall_min": TARGET_RECALL, "car_error_max_m": TARGET_ERROR_M}
    for name, key in (("detector", "detections"), ("baseline", "baseline_detections")):
        if key not in result:
            continue
        car = _pooled(result[key]["car"], TARGET_RANGE_M)
        met = (car["recall"] is not None and car["recall"] >= TARGET_RECALL
               and car["pos_err_mean_m"] is not None and car["pos_err_mean_m"] <= TARGET_ERROR_M)
        out[name] = {"car_within_50m": car, "met": met,
                     "pedestrian_within_50m": _pooled(result[key]["pedestrian"], TARGET_RANGE_M)}
    return out


def format_targets(t: dict[str, Any]) -> str:
    lines = [f"targets, cars within {TARGET_RANGE_M:.0f} m: recall >= {t['car_recall_min']}, "
             f"mean error <= {t['car_error_max_m']} m"]
    for name in ("detector", "baseline"):
        if name in t:
            car, ped = t[name]["car_within_50m"], t[name]["pedestrian_within_50m"]
            lines.append(
                f"  {name:<9} cars: recall {car['recall']:.3f}, error {car['pos_err_mean_m']:.2f} m"
                f" -> {'met' if t[name]['met'] else 'NOT met'}; pedestrians: recall "
                f"{ped['recall']:.3f}, error {ped['pos_err_mean_m']:.2f} m")
    return "\n".join(lines)


def main(argv: Sequence[str]) -> int:
    parser = argparse.ArgumentParser(prog="smdt bench detect", description=__doc__)
    parser.add_argument("--frames", type=int, default=20, help="frames to score (10 Hz)")
    parser.add_argument("--seed", type=int, default=0, help="scene and noise seed")
    parser.add_argument("--warmup", type=int, default=5, help="frames before tracks are scored")
    parser.add_argument("--noise", type=float, default=RANGE_NOISE_M, help="range noise (m)")
    parser.add_argument("--no-baseline", action="store_true", help="skip the baseline")
    parser.add_argument("--point-cloud", action="store_true",
                        help="score on the point-cloud stand-in instead of packets")
    parser.add_argument("--cpu", type=int, help="pin this process to one CPU core")
    parser.add_argument("--json", action="store_true", help="print the result as JSON")
    args = parser.parse_args(list(argv))
    if args.frames <= args.warmup:
        parser.error("--frames must exceed --warmup")
    if args.cpu is not None:
        os.sched_setaffinity(0, {args.cpu})
    if args.point_cloud:
        result = run_point_cloud(args.frames, args.seed, args.warmup, not args.no_baseline)
        result["targets"] = targets(result)
    else:
        result = run(args.frames, args.seed, args.warmup, not args.no_baseline, args.noise)
    text = json.dumps(result, indent=2) if args.json else (
        format_report(result) + "\n" + format_targets(result["targets"]))
    sys.stdout.write(text + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
