"""`smdt bench ingest [--json]`: objects per second through validate (msgspec decode of real
msgpack bytes), fuse, map-match and link-state update on one core, beside a naive per-object
Python baseline in the same run.

The scene: a generated grid network, `--rsus` RSUs each reporting `--objects` vehicles on
random lanes per frame, `--frames` frames at 10 Hz, consecutive RSUs overlapping: a third of
each list are objects the next RSU reports too. Both pipelines consume the same encoded messages.
"""

from __future__ import annotations

import argparse
import gc
import time
from typing import Any

import numpy as np
from scipy.spatial import cKDTree

from smdt.bench.nets import resolve_net
from smdt.bench.output import print_fields
from smdt.cloud.twin import DigitalTwin
from smdt.cloud.twin_config import EngineConfig
from smdt.config import Thresholds
from smdt.messages import Label, Object, ObjectList, decode, encode
from smdt.roadnet.sumo import load_roadnet


def _scene(dt: DigitalTwin, rsus: int, objects: int, frames: int, seed: int) -> list[bytes]:
    """Encoded ObjectLists: frame-major, every RSU once per frame."""
    rng = np.random.default_rng(seed)
    net = dt.net
    lanes = [net.link_shape(i) for i in rng.choice(net.n_links, size=rsus * objects)]
    along = rng.uniform(0.1, 0.6, len(lanes))  # somewhere on the lane, moving along it
    start = np.array([s[0] + a * (s[-1] - s[0]) for s, a in zip(lanes, along, strict=True)])
    step = np.array([(s[-1] - s[0]) / max(np.hypot(*(s[-1] - s[0])), 1e-9) for s in lanes])
    speed = rng.uniform(0.0, 12.0, start.shape[0])
    out = []
    for f in range(frames):
        pos = start + step * (speed * 0.1 * f)[:, None]
        for r in range(rsus):
            # RSU r's list: its own objects, and a third of the list from where its view
            # overlaps r+1's (objects r+1 reports too: fused, not counted twice)
            shared = objects // 3
            own = r * objects + np.arange(objects - shared)
            nxt = ((r + 1) % rsus) * objects + np.arange(shared)
            idx = np.concatenate([own, nxt])
            noise = rng.normal(0, 0.2, (idx.size, 2))
            objs = [Object(track_id=int(i), label=Label.CAR, x=float(p[0]), y=float(p[1]),
                           yaw=float(np.arctan2(step[i, 1], step[i, 0])),
                           vx=float(step[i, 0] * speed[i]), vy=float(step[i, 1] * speed[i]),
                           length=4.5, width=1.8)
                    for i, p in zip(idx.tolist(), pos[idx] + noise, strict=True)]
            out.append(encode(ObjectList(src=f"rsu-{r}", seq=f, stamp=f * 0.1, objects=objs)))
    return out


def _smdt(dt: DigitalTwin, blobs: list[bytes], rsus: int) -> float:
    t0 = time.perf_counter()
    for k, blob in enumerate(blobs):
        msg = decode(blob, ObjectList)
        dt.ingest_objects(msg, msg.stamp, "rsu")
        if (k + 1) % rsus == 0:  # one DT step per frame
            dt.step(msg.stamp)
    return time.perf_counter() - t0


class NaiveDt:
    """The baseline: one object at a time, a dict grid for gating, one match call per object."""

    def __init__(self, dt: DigitalTwin, th: Thresholds) -> None:
        self.dt, self.th = dt, th
        self.objs: dict[int, list[float]] = {}  # id -> [x, y, vx, vy, last]
        self.grid: dict[tuple[int, int], set[int]] = {}
        self.next_id = 0
        self.count: dict[int, int] = {}
        self.tree = cKDTree(dt.net.node_xy)  # unused by design: kept for parity of set-up

    def _cell(self, x: float, y: float) -> tuple[int, int]:
        g = self.th.fusion_gate_m
        return int(x // g), int(y // g)

    def add(self, o: Object, now: float) -> None:
        cx, cy = self._cell(o.x, o.y)
        best, best_d = None, self.th.fusion_gate_m
        for dx in (-1, 0, 1):
            for dy in (-1, 0, 1):
                for j in self.grid.get((cx + dx, cy + dy), ()):
                    x, y, vx, vy, last = self.objs[j]
                    d = ((x + vx * (now - last) - o.x) ** 2 + (y + vy * (now - last) - o.y) ** 2)
                    if d**0.5 <= best_d:
                        best, best_d = j, d**0.5
        if best is None:
            best = self.next_id
            self.next_id += 1
        else:
            old = self.objs[best]
            self.grid.get(self._cell(old[0], old[1]), set()).discard(best)
        self.objs[best] = [o.x, o.y, o.vx, o.vy, now]
        self.grid.setdefault((cx, cy), set()).add(best)

    def step(self, now: float) -> None:
        counts: dict[int, int] = {}
        for j, (x, y, vx, vy, last) in list(self.objs.items()):
            if now - last > self.th.object_ttl_s:
                del self.objs[j]
                continue
            res = self.dt.matcher.match(np.array([[x, y]]), np.array([np.arctan2(vy, vx)]))
            link = int(res.link[0])
            if link >= 0:
                counts[link] = counts.get(link, 0) + 1
        self.count = counts


def _naive(dt: DigitalTwin, blobs: list[bytes], rsus: int) -> float:
    base = NaiveDt(dt, dt.config.thresholds)
    t0 = time.perf_counter()
    for k, blob in enumerate(blobs):
        msg = decode(blob, ObjectList)
        for o in msg.objects:
            base.add(o, msg.stamp)
        if (k + 1) % rsus == 0:
            base.step(msg.stamp)
    return time.perf_counter() - t0


def run(net_spec: str, rsus: int, objects: int, frames: int, seed: int, *,
        repeat: int = 3) -> dict[str, Any]:
    net = load_roadnet(resolve_net(net_spec))
    gc.collect()  # sumolib's parse is cyclic garbage: not inside the timed part
    dt = DigitalTwin(net, EngineConfig())
    blobs = _scene(dt, rsus, objects, frames, seed)
    n = rsus * objects * frames
    # the least disturbed of `repeat` runs, each on a fresh engine (a shared machine's
    # neighbours only ever slow a run down); every run's rate is reported too
    runs = [_smdt(dt, blobs, rsus)]
    for _ in range(repeat - 1):
        dt = DigitalTwin(net, EngineConfig())
        runs.append(_smdt(dt, blobs, rsus))
    ours = min(runs)
    naive_frames = max(2, frames // 10)  # the baseline is slow: a tenth of the frames
    base = _naive(DigitalTwin(net, EngineConfig()), blobs[: naive_frames * rsus], rsus)
    return {
        "net": net_spec, "links": net.n_links, "rsus": rsus, "objects_per_list": objects,
        "frames": frames, "objects": n, "dt_objects": len(dt.fusion.objects),
        "seconds": round(ours, 3), "objects_per_s": round(n / ours),
        "objects_per_s_runs": [round(n / r) for r in runs],
        "baseline_objects": naive_frames * rsus * objects,
        "baseline_objects_per_s": round(naive_frames * rsus * objects / base),
        "speedup": round((n / ours) / (naive_frames * rsus * objects / base), 1),
    }


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(prog="smdt bench ingest", description=__doc__.splitlines()[0])
    parser.add_argument("--net", default="grid:60", help="file, field, city, rand:N or grid:K")
    parser.add_argument("--rsus", type=int, default=1000)
    parser.add_argument("--objects", type=int, default=20, help="objects per list")
    parser.add_argument("--frames", type=int, default=10)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--repeat", type=int, default=3,
                        help="timed runs of SMDT's pipeline; the fastest is reported")
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args(argv)
    if args.repeat < 1:
        parser.error("--repeat must be at least 1")
    out = run(args.net, args.rsus, args.objects, args.frames, args.seed, repeat=args.repeat)
    print_fields(out, as_json=args.json, width=24)
    return 0
