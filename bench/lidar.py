"""`smdt bench lidar`: RoboSense decode throughput (packets/s) beside the sensor's own packet rate,
and detection plus tracking time per RS80 frame of a busy intersection.

Packets come from the fake unit rendering a street scene; the measured path is the receiver's
(LidarStream.feed_msop: validate, order, decode, assemble frames) in receiver-sized batches.
The baseline is a per-point struct.unpack decoder of the same packets, in the same run.
Detection runs on frames the driver decodes from the fake RS80 on its pole at the busy
intersection of fakes/lidar/traffic_scene.py (20 cars, a bus, 5 cyclists, 18 pedestrians), beside
the Euclidean-cluster baseline (bench/detect_baseline.py) on the same frames.
"""

from __future__ import annotations

import argparse
import importlib
import json
import math
import time
from collections.abc import Callable, Sequence
from dataclasses import replace
from typing import Any

import numpy as np

from smdt.agents.rsu.detector.frame import validate_frame
from smdt.agents.rsu.detector.pose import SensorPose
from smdt.bench.detect_baseline import detect_baseline
from smdt.bench.lidar_naive import decode_naive
from smdt.drivers.robosense import MODELS, LidarFrame, LidarModel, LidarStream, MsopDecoder
from smdt.fakes.lidar.point_cloud import lidar_scene
from smdt.fakes.lidar.scene import Box, Scene
from smdt.fakes.lidar.traffic_scene import intersection
from smdt.fakes.lidar.unit import FakeLidar

# Hook for the detector part: `bench_detector(model_name, pose) -> Callable[[LidarFrame], Any]`.
# When that module imports, detect_ms_per_frame is measured on the decoded frames; until then
# it is reported as null, never estimated.
DETECT_HOOK = "smdt.bench.detect:bench_detector"
DETECT_TARGET_MS = 50.0
BUSY_T0 = 1_717_000_000.0  # the fake unit's clock at scene time 0
BATCH_PACKETS = 128  # what UdpLidarSource drains and decodes at a time (its max_batch)
MOUNT_HEIGHT_M = {"RS32": 1.9, "RS80": 4.5}  # CAV roof, RSU pole


def street_scene(model: str) -> Scene:
    """An intersection: buildings on four corners, moving cars, a cyclist, pedestrians."""
    ground = -MOUNT_HEIGHT_M.get(model, 2.0)

    # label, x, y, length, width, height, yaw, vx, vy
    objects = [
        *(("building", sx * 32.0, sy * 30.0, 40.0, 36.0, 15.0, 0.0, 0.0, 0.0)
          for sx in (-1, 1) for sy in (-1, 1)),
        ("car", -18.0, -3.5, 4.6, 1.9, 1.6, 0.0, 8.0, 0.0),
        ("car", 12.0, 3.5, 4.4, 1.8, 1.5, math.pi, -7.0, 0.0),
        ("car", 3.5, 20.0, 4.8, 2.0, 1.8, -math.pi / 2, 0.0, -6.0),
        ("bus", -3.5, -25.0, 12.0, 2.6, 3.2, math.pi / 2, 0.0, 5.0),
        ("cyclist", 8.0, -7.5, 1.8, 0.6, 1.7, 0.0, 4.0, 0.0),
        ("pedestrian", -9.0, 9.0, 0.6, 0.6, 1.75, 0.0, 0.0, 1.2),
        ("pedestrian", -10.0, 9.6, 0.6, 0.6, 1.65, 0.0, 0.0, 1.1),
    ]  # fmt: skip
    boxes = tuple(
        Box(x, y, ground + h / 2, length, w, h, yaw, label, vx, vy)
        for label, x, y, length, w, h, yaw, vx, vy in objects
    )
    return Scene(boxes=boxes, ground_z=ground)


def _best_rate(
    run: Callable[..., int],
    seconds: float,
    min_runs: int = 3,
    setup: Callable[[], Any] | None = None,
) -> float:
    """Best (least disturbed) items/s over repeated runs within `seconds`; `setup` (untimed)
    makes the argument of each run."""
    best = 0.0
    deadline = time.perf_counter() + seconds
    runs = 0
    while runs < min_runs or time.perf_counter() < deadline:
        args = () if setup is None else (setup(),)
        t0 = time.perf_counter()
        items = run(*args)
        best = max(best, items / (time.perf_counter() - t0))
        runs += 1
    return best


def _detect_hook() -> Callable[[str, SensorPose], Callable[[LidarFrame], Any]] | None:
    module_name, _, attr = DETECT_HOOK.partition(":")
    try:
        module = importlib.import_module(module_name)
    except ModuleNotFoundError as err:
        if err.name and module_name.startswith(err.name):
            return None
        raise
    return getattr(module, attr, None)


def bench_model(model: LidarModel, *, seconds: float, revolutions: int) -> dict[str, Any]:
    fake = FakeLidar(model, street_scene(model.name))
    packets = np.concatenate([fake.revolution(r) for r in range(revolutions)])
    calib = fake.angles
    warm = fake.packets_per_revolution  # revolution 0 builds the decoder; the rest is timed
    timed = packets[warm:]
    frames: list[LidarFrame] = []

    def fresh_stream() -> LidarStream:
        stream = LidarStream(model, calibration=calib)
        stream.feed_msop(packets[:warm])
        return stream

    def pipeline(stream: LidarStream) -> int:
        frames.clear()
        for start in range(0, timed.shape[0], BATCH_PACKETS):
            frames.extend(stream.feed_msop(timed[start : start + BATCH_PACKETS]))
        return int(timed.shape[0])

    rate = _best_rate(pipeline, seconds, setup=fresh_stream)
    decoder = MsopDecoder(model, calib)
    def decode_only() -> int:
        decoder.decode(timed)
        return int(timed.shape[0])

    decode_rate = _best_rate(decode_only, seconds / 2)
    points = len(decoder.decode(timed))
    sample_rows = timed[:: max(1, timed.shape[0] // 24)][:24]
    sample = [row.tobytes() for row in sample_rows]

    def naive_decode() -> int:
        decode_naive(sample, model, calib)
        return len(sample)

    naive_rate = _best_rate(naive_decode, min(1.0, seconds), min_runs=2)
    fast = decoder.decode(sample_rows)
    naive = np.array(decode_naive(sample, model, calib))
    diff = float(np.abs(naive[:, :3] - np.stack([fast.x, fast.y, fast.z], 1)).max())
    sensor = model.packets_per_second()
    total_channels = timed.shape[0] * model.blocks_per_packet * model.channels
    result: dict[str, Any] = {
        "packets_per_s": round(rate),
        "realtime_factor": round(rate / sensor, 2),
        "sensor_packets_per_s": round(sensor),
        "decode_only_packets_per_s": round(decode_rate),
        "points_per_s": round(rate * points / timed.shape[0]),
        "valid_point_fraction": round(points / total_channels, 3),
        "batch_packets": BATCH_PACKETS,
        "packets_timed": int(timed.shape[0]),
        "baseline_packets_per_s": round(naive_rate, 1),
        "speedup_vs_baseline": round(rate / naive_rate, 1),
        "max_abs_diff_vs_baseline_m": round(diff, 4),
    }
    return result


def busy_intersection_frames(frames: int) -> tuple[list[LidarFrame], SensorPose]:
    """`frames` complete RS80 frames of the busy intersection, decoded by the driver (DIFOP
    calibration, receiver-sized batches), and the pole's pose in the map frame."""
    scene = intersection(0)
    world = replace(lidar_scene(scene.objects(), 0.0), t_ref=BUSY_T0)
    fake = FakeLidar("RS80", world, mount=scene.pose, t0=BUSY_T0, range_noise_m=0.02)
    stream = LidarStream("RS80")
    stream.feed_difop(fake.difop())
    out: list[LidarFrame] = []
    for revolution in range(frames + 1):
        packets = fake.revolution(revolution)
        for start in range(0, packets.shape[0], BATCH_PACKETS):
            out += [f for f in stream.feed_msop(packets[start : start + BATCH_PACKETS])
                    if f.complete]  # fmt: skip
    return out[:frames], scene.pose


def _ms(samples: list[float]) -> dict[str, float]:
    ms = np.array(samples) * 1e3
    return {"median_ms": round(float(np.median(ms)), 2), "mean_ms": round(float(ms.mean()), 2),
            "p95_ms": round(float(np.quantile(ms, 0.95)), 2), "max_ms": round(float(ms.max()), 2)}


def bench_detect(frames: int) -> dict[str, Any] | None:
    """Detection + tracking per busy RS80 frame (all frames timed, tracks build up over the
    first three), beside the baseline on the same frames; None without a detector hook."""
    hook = _detect_hook()
    if hook is None:
        return None
    decoded, pose = busy_intersection_frames(frames)
    detect = hook("RS80", pose)
    wall, cpu, base = [], [], []
    for frame in decoded:
        w0, c0 = time.perf_counter(), time.process_time()
        detect(frame)
        wall.append(time.perf_counter() - w0)
        cpu.append(time.process_time() - c0)
        clean, _ = validate_frame(frame)
        w0 = time.perf_counter()
        detect_baseline(clean, pose)
        base.append(time.perf_counter() - w0)
    return {
        "scene": "busy intersection (fakes/lidar/traffic_scene.py), RS80 packets -> driver",
        "frames": len(decoded),
        "points_per_frame": round(float(np.mean([len(f) for f in decoded]))),
        "target_ms": DETECT_TARGET_MS,
        "detector": {**_ms(wall), "cpu_median_ms": round(float(np.median(cpu)) * 1e3, 2)},
        "baseline": {"method": "voxel grid + Euclidean clusters + axis-aligned boxes", **_ms(base)},
    }


def main(argv: Sequence[str]) -> int:
    parser = argparse.ArgumentParser(prog="smdt bench lidar", description=__doc__)
    parser.add_argument("--json", action="store_true", help="print one JSON object")
    parser.add_argument("--seconds", type=float, default=2.0, help="time budget per figure")
    parser.add_argument("--revolutions", type=int, default=4, help="revolutions rendered (>= 2)")
    parser.add_argument("--models", nargs="+", default=sorted(MODELS), type=str.upper,
                        choices=sorted(MODELS))  # fmt: skip
    parser.add_argument("--detect-frames", type=int, default=8,
                        help="busy RS80 frames to detect on (0: skip detection)")
    args = parser.parse_args(list(argv))
    revolutions = max(2, args.revolutions)
    results: dict[str, Any] = {
        name: bench_model(MODELS[name], seconds=args.seconds, revolutions=revolutions)
        for name in args.models
    }
    results["baseline"] = {
        "method": "per-point struct.unpack + math decoder (bench/lidar_naive.py), same packets",
        **{
            name: {
                "packets_per_s": r["baseline_packets_per_s"],
                "realtime_factor": round(
                    r["baseline_packets_per_s"] / r["sensor_packets_per_s"], 3
                ),
            }
            for name, r in results.items()
        },
    }
    results["detect_hook"] = DETECT_HOOK
    detect = bench_detect(args.detect_frames) if args.detect_frames > 0 else None
    results["detect"] = detect
    results["detect_ms_per_frame"] = detect["detector"]["median_ms"] if detect else None
    if args.json:
        print(json.dumps(results, indent=2))
        return 0
    print(f"RoboSense decode, one core, batches of {BATCH_PACKETS} packets (noisy shared machine)")
    columns = ("pkt/s", "sensor", "x real", "decode", "baseline", "speedup")
    print(f"{'model':6} " + " ".join(f"{c:>9}" for c in columns))
    for name in args.models:
        r = results[name]
        keys = (
            "packets_per_s", "sensor_packets_per_s", "realtime_factor",
            "decode_only_packets_per_s", "baseline_packets_per_s", "speedup_vs_baseline",
        )  # fmt: skip
        print(f"{name:6} " + " ".join(f"{r[k]:>9}" for k in keys))
        print(f"       valid points {r['valid_point_fraction']:.0%}, "
              f"max |vectorized - baseline| {r['max_abs_diff_vs_baseline_m']} m")
    if detect is None:
        print("detect_ms_per_frame: n/a (no detector hook, or --detect-frames 0)")
        return 0
    d, b = detect["detector"], detect["baseline"]
    print(f"detection + tracking per RS80 frame, {detect['scene']}, {detect['frames']} frames, "
          f"{detect['points_per_frame'] / 1000:.0f}k points:")
    for name, t in (("this", d), ("baseline", b)):
        print(f"  {name:<9} median {t['median_ms']:6.1f}  p95 {t['p95_ms']:6.1f}  "
              f"max {t['max_ms']:6.1f} ms")
    print(f"  (this: cpu median {d['cpu_median_ms']:.1f} ms, target <= "
          f"{detect['target_ms']:.0f} ms; baseline: {b['method']})")
    print(f"detect_ms_per_frame {results['detect_ms_per_frame']}")
    return 0
