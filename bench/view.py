"""`smdt bench view [--json]`: the live view's cost with 2,000 DT objects beside an empty DT,
in one run: building a frame (snapshot, view inputs, frame message, SSE bytes) and its payload
size on the cloud, and drawing it in a real browser (Debian's chromium via Playwright, the
page's own `draw`, median of repeated redraws), each beside the empty DT's figure.

The scene: the field network, `--objects` cars and pedestrians spread over its bounds, all
reported by one RSU and fused by the engine (the same path as the cloud's).
"""

from __future__ import annotations

import argparse
import hashlib
import shutil
import statistics
import time
from pathlib import Path
from typing import Any

import numpy as np
from fastapi import FastAPI

from smdt.bench.output import print_fields
from smdt.cloud.snapshot import build_snapshot
from smdt.cloud.twin import DigitalTwin
from smdt.cloud.view.server import ViewHub, mount
from smdt.cloud.view.source import ViewSource, rsus_of
from smdt.cloud.view.stream import frame_message, sse
from smdt.config import load_deployment
from smdt.fakes.rigs.ports import HttpThread
from smdt.messages import Label

TOKEN = "bench-view-token-0123456789"
FIELD = Path(__file__).resolve().parents[1] / "deploy" / "field.yaml"


def _engine(objects: int, seed: int) -> tuple[DigitalTwin, ViewSource, float]:
    dep = load_deployment(FIELD)
    dt = DigitalTwin.from_deployment(dep)
    src = ViewSource(dt, dep.site, rsus_of(dep))
    now = 1_800_000_000.0
    if objects:
        rng = np.random.default_rng(seed)
        # a 3 m lattice around the network's centre, one object per cell: fusion (gate 2 m)
        # keeps every one of them
        x0, y0, x1, y1 = src.layout.message["bounds"]  # type: ignore[misc]
        side = int(np.ceil(np.sqrt(objects * 1.5)))
        cells = rng.choice(side * side, size=objects, replace=False)
        xy = np.column_stack([(x0 + x1) / 2 + 3.0 * (cells % side - side / 2),
                              (y0 + y1) / 2 + 3.0 * (cells // side - side / 2)])
        label = np.where(rng.random(objects) < 0.3, int(Label.PEDESTRIAN), int(Label.CAR))
        dt.add_reports("rsu-1", now, xy, label=label, yaw=rng.uniform(-np.pi, np.pi, objects),
                       velocity=rng.normal(0, 3, (objects, 2)))
    dt.step(now)
    return dt, src, now


def _build(dt: DigitalTwin, src: ViewSource, now: float, reps: int
           ) -> tuple[float, float, int, dict[str, Any]]:
    """Median ms of the snapshot (the cloud builds it each step anyway) and of the view's own
    part (inputs, frame message, SSE bytes); the frame's size and the frame."""
    snap_ms, view_ms, data, msg = [], [], b"", {}
    for k in range(reps):
        t0 = time.perf_counter()
        snap = build_snapshot(dt, now, k)
        t1 = time.perf_counter()
        msg = frame_message(src.layout, src.inputs(snap, now), now)
        data = sse(msg)
        t2 = time.perf_counter()
        snap_ms.append((t1 - t0) * 1e3)
        view_ms.append((t2 - t1) * 1e3)
    return statistics.median(snap_ms), statistics.median(view_ms), len(data), msg


def _draw_ms(frames: dict[str, dict[str, Any]], net: dict[str, Any], reps: int
             ) -> dict[str, float] | str:
    """Median draw ms of each frame in chromium, or why it could not be measured."""
    chromium = shutil.which("chromium")
    if chromium is None:
        return "no chromium (apt-get install chromium)"
    try:
        from playwright.sync_api import sync_playwright
    except ImportError:
        return "no playwright (pip install playwright)"
    hub = ViewHub()
    hub.set_net(net)
    app = FastAPI()
    mount(app, hub, [hashlib.sha256(TOKEN.encode()).hexdigest()])  # readers are digests
    server = HttpThread(app, name="bench-view").start()  # on a port 0 socket it holds
    out: dict[str, float] = {}
    try:
        with sync_playwright() as pw:
            browser = pw.chromium.launch(executable_path=chromium, args=["--no-sandbox"])
            page = browser.new_page(viewport={"width": 1280, "height": 800})
            page.goto(f"{server.url}/view?token={TOKEN}")
            page.wait_for_function("() => window.__smdt.connected && window.__smdt.net",
                                   timeout=30_000)
            for name, frame in frames.items():
                n = len(frame["objects"]["id"])
                while True:  # the page may connect after a publish: send until it is drawn
                    hub.publish(frame)
                    try:
                        page.wait_for_function(f"() => window.__smdt.drawn.objects === {n}",
                                               timeout=1_000)
                        break
                    except Exception:  # playwright's timeout: send again
                        continue
                page.evaluate("() => { for (let i = 0; i < 5; i++) window.__smdt.redraw(); }")
                samples = page.evaluate(
                    f"() => Array.from({{length: {reps}}}, () => window.__smdt.redraw())")
                out[name] = statistics.median(samples)
            browser.close()
    finally:
        server.stop()
    return out


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(prog="smdt bench view", description=__doc__)
    parser.add_argument("--objects", type=int, default=2000)
    parser.add_argument("--reps", type=int, default=30)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--no-browser", action="store_true", help="only the server side")
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args(argv)
    full, src, now = _engine(args.objects, args.seed)
    empty, src0, _ = _engine(0, args.seed)
    snap_ms, build_ms, size, frame = _build(full, src, now, args.reps)
    snap0_ms, build0_ms, size0, frame0 = _build(empty, src0, now, args.reps)
    n = len(frame["objects"]["id"])
    out: dict[str, Any] = {
        "objects": n,
        "snapshot_ms": round(snap_ms, 3), "snapshot_ms_empty": round(snap0_ms, 3),
        "frame_build_ms": round(build_ms, 3), "frame_build_ms_empty": round(build0_ms, 3),
        "frame_bytes": size, "frame_bytes_empty": size0,
        "net_bytes": len(sse(src.layout.message)),
    }
    if not args.no_browser:
        drawn = _draw_ms({"full": frame, "empty": frame0}, src.layout.message, args.reps)
        if isinstance(drawn, str):
            out["draw"] = f"not measured: {drawn}"
        else:
            out["draw_ms"] = round(drawn["full"], 3)
            out["draw_ms_empty"] = round(drawn["empty"], 3)
    print_fields(out, as_json=args.json, width=22)
    return 0
