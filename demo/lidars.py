"""The fake LiDAR of one RSU, as its own process: `python -m smdt.demo.lidars --config
RUN/field.yaml --id rsu-1 --world tcp/127.0.0.1:PORT` renders the demo world's boxes (published
by the world on `fake/<site>/world/boxes`) from the RSU's pole into RS80 packets and sends them
by UDP to that RSU daemon, at the sensor's own packet rate. READY once it streams.

Each chunk (a twentieth of a second of firings) is rendered from the newest snapshot of the
world's boxes, which carry their velocities, so what moves during a chunk moves in its points.
Packets leave in small bursts at their own timestamps; how far behind the wall clock a burst
went out (render slower than real time) is kept as `max_lag_s`.
"""

from __future__ import annotations

import argparse
import json
import signal
import sys
import threading
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import zenoh

from smdt import keys
from smdt.agents.rsu.detector.pose import SensorPose
from smdt.config import RsuConfig, ZenohConfig, load_deployment
from smdt.fakes.lidar.output import UdpLidarSender
from smdt.fakes.lidar.scene import Box, Scene
from smdt.fakes.lidar.unit import FakeLidar
from smdt.sdnotify import Notifier
from smdt.transport import open_session

CHUNK_S = 0.05
BURST = 45  # packets sent back to back (10 ms of an RS80's stream)
DIFOP_S = 1.0

Snapshot = Callable[[], tuple[tuple[Box, ...], float]]  # boxes (map frame) and their time


MAX_BEHIND_S = 0.1  # one revolution at 600 rpm


@dataclass
class LidarStats:
    packets: int = 0
    chunks: int = 0
    render_cpu_s: float = 0.0
    max_lag_s: float = 0.0
    skipped_packets: int = 0  # packets a lagging render dropped instead of sending stale data


class LidarStream:
    """The fake unit of one RSU; `start()` begins sending, `stop()` ends it."""

    def __init__(self, rsu: RsuConfig, snapshot: Snapshot, *, rpm: int = 600,
                 host: str = "127.0.0.1") -> None:
        self.rsu = rsu
        self.snapshot = snapshot
        self.fake = FakeLidar(rsu.lidar.model, Scene(ground_z=0.0, t_ref=time.time()), rpm=rpm,
                              t0=time.time(), mount=SensorPose(**rsu.pose.model_dump()))
        self.sender = UdpLidarSender(self.fake, host, rsu.lidar.msop_port, rsu.lidar.difop_port)
        self.stats = LidarStats()
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, name=f"lidar-{rsu.id}", daemon=True)

    def start(self) -> LidarStream:
        self._thread.start()
        return self

    def _run(self) -> None:
        fake, sender = self.fake, self.sender
        per_s = 1.0 / (fake.firings_per_packet * fake.unit.block_period_us * 1e-6)
        chunk = max(BURST, round(per_s * CHUNK_S))
        first, next_difop = 0, 0.0
        while not self._stop.is_set():
            # A real unit never sends old data: when rendering fell behind the wall clock (a
            # busy machine), the revolutions it missed are dropped, not sent late.
            behind = time.time() - float(fake.packet_time([first])[0])
            if behind > MAX_BEHIND_S:
                skip = int(behind * per_s)
                first += skip
                self.stats.skipped_packets += skip
            boxes, stamp = self.snapshot()
            fake.scene = Scene(boxes=boxes, ground_z=0.0, t_ref=stamp)
            t0 = time.thread_time()
            rows = fake.render(first, chunk)
            self.stats.render_cpu_s += time.thread_time() - t0
            times = fake.packet_time(range(first, first + chunk))
            for lo in range(0, chunk, BURST):
                due = float(times[lo])
                wait = due - time.time()
                if wait > 0 and self._stop.wait(wait):  # paced at the sensor's rate
                    return
                self.stats.max_lag_s = max(self.stats.max_lag_s, -wait)
                if due >= next_difop:
                    sender.send_difop()
                    next_difop = due + DIFOP_S
                for row in rows[lo:lo + BURST]:
                    sender.send_msop(row.tobytes())
            first += chunk
            self.stats.packets += chunk
            self.stats.chunks += 1

    def stop(self) -> None:
        self._stop.set()
        self._thread.join(timeout=2.0)
        self.sender.close()


def boxes_key(site: str) -> str:
    return keys.rig(site, "world", "boxes")


def encode_boxes(boxes: Sequence[Box], stamp: float) -> bytes:
    rows = [[b.x, b.y, b.z, b.length, b.width, b.height, b.yaw, b.label, b.vx, b.vy]
            for b in boxes]
    return json.dumps({"stamp": stamp, "boxes": rows}).encode()


def decode_boxes(data: bytes) -> tuple[tuple[Box, ...], float]:
    body = json.loads(data)
    boxes = tuple(Box(x, y, z, length, width, height, yaw=yaw, label=label, vx=vx, vy=vy)
                  for x, y, z, length, width, height, yaw, label, vx, vy in body["boxes"])
    return boxes, float(body["stamp"])


class Latest:
    """The newest box snapshot the world published (zenoh callback -> render thread)."""

    def __init__(self) -> None:
        self._value: tuple[tuple[Box, ...], float] | None = None
        self._lock = threading.Lock()
        self.first = threading.Event()

    def put(self, sample: zenoh.Sample) -> None:
        value = decode_boxes(sample.payload.to_bytes())
        with self._lock:
            self._value = value
        self.first.set()

    def get(self) -> tuple[tuple[Box, ...], float]:
        with self._lock:
            assert self._value is not None
            return self._value


def main(argv: Sequence[str]) -> int:
    parser = argparse.ArgumentParser(prog="python -m smdt.demo.lidars",
                                     description=__doc__.splitlines()[0])
    parser.add_argument("--config", required=True)
    parser.add_argument("--id", required=True, help="RSU id")
    parser.add_argument("--world", required=True, help="zenoh locator of the demo world")
    parser.add_argument("--rpm", type=int, default=600, choices=(300, 600, 1200))
    args = parser.parse_args(argv)
    stop = threading.Event()
    signal.signal(signal.SIGTERM, lambda *_: stop.set())
    signal.signal(signal.SIGINT, lambda *_: stop.set())
    dep = load_deployment(args.config)
    rsu = dep.rsu(args.id)
    session = open_session(ZenohConfig(mode="peer", connect=[args.world]))
    latest = Latest()
    sub = session.declare_subscriber(boxes_key(dep.site), latest.put)
    stream = None
    try:
        while not latest.first.wait(0.2):
            if stop.is_set():
                return 0
        stream = LidarStream(rsu, latest.get, rpm=args.rpm).start()
        Notifier().ready(f"{rsu.id}: {rsu.lidar.model} at {args.rpm} rpm")
        while not stop.wait(0.5):
            pass
    finally:
        if stream is not None:
            stream.stop()
            print(json.dumps({"lidar": rsu.id, **vars(stream.stats)}), flush=True)
        sub.undeclare()
        session.close()
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
