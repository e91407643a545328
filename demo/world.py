"""The demo's SUMO world (libsumo, its own process): `python -m smdt.demo.world --config
RUN/field.yaml --case 1 --out RUN/world.json --listen tcp/127.0.0.1:0` (port 0: the ports it
bound go to $RUNTIME_DIRECTORY/ports.json as `world` and `autoware.<cav>`).

At 10 Hz it steps SUMO (smdt.fakes.sumo); publishes the vehicles, pedestrians and parked car
as boxes (on its own zenoh endpoint) for the RSUs' fake LiDARs (`smdt.demo.lidars`, one process
each); feeds every CAV's fake Autoware (pose, speed, what its sensors see within
sensing_range_m) and fake ECU; moves each CAV's SUMO vehicle along the path its Autoware last
loaded; and stops a vehicle before what stands on its lane (the fake planner,
smdt.demo.traffic). READY goes to $NOTIFY_SOCKET once SUMO runs and both Autoware endpoints
listen; the case starts when a line `begin` arrives on stdin. Progress goes out as JSON lines
on stdout; the record (tracks, loads, stops, arrival) is written to --out when the case ends,
then the world idles until SIGTERM.
"""

from __future__ import annotations

import argparse
import json
import signal
import sys
import threading
import time
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from smdt.bound_ports import report_ports
from smdt.config import Deployment, ZenohConfig, load_deployment
from smdt.demo.cases import CAR_SIZE, PEDESTRIAN_SIZE, WORLDS, CaseSpec
from smdt.demo.lidars import boxes_key, encode_boxes
from smdt.demo.record import WorldRecord
from smdt.demo.traffic import Traffic
from smdt.demo.vehicles import CavStack, path_edges
from smdt.fakes.lidar.scene import Box
from smdt.messages import Label, Object
from smdt.roadnet.mapmatch import MapMatcher
from smdt.roadnet.sumo import load_roadnet
from smdt.sdnotify import Notifier
from smdt.transport import asks_kernel_port, listen_locators, open_session

TICK_S = 0.1


def emit(stage: str, **fields: Any) -> None:
    """One progress line for the demo's supervisor."""
    print(json.dumps({"stage": stage, "wall": round(time.time(), 3), **fields}), flush=True)


class World:
    def __init__(self, dep: Deployment, case: CaseSpec, listen: str) -> None:
        self.dep, self.case = dep, case
        self.net = load_roadnet(dep.network.net)
        self.matcher = MapMatcher(self.net)
        self.traffic = Traffic(self.net, dep, case, TICK_S)
        self.record = WorldRecord(case.number)
        self.pedestrians = [Box(x, y, PEDESTRIAN_SIZE[2] / 2, *PEDESTRIAN_SIZE,
                                label="pedestrian") for x, y in case.pedestrians]
        self.record.pedestrians = [list(p) for p in case.pedestrians]
        self.stacks: dict[str, CavStack] = {}
        self._listen = listen
        self.begun_at: float | None = None
        self.done = False
        self._pending: dict[str, list[str]] = {}
        self.overruns = 0

    def open(self) -> None:
        self.session = open_session(ZenohConfig(mode="peer", listen=[self._listen]))
        self.locator = (listen_locators(self.session, "peer")[0]
                        if asks_kernel_port(self._listen) else self._listen)
        self.boxes = self.session.declare_publisher(boxes_key(self.dep.site))
        self.traffic.start()
        for cav in self.dep.cavs:
            self.stacks[cav.id] = CavStack(cav)
        self.tick(time.time())

    # -- one tick --------------------------------------------------------------------------
    def tick(self, now: float) -> None:
        cars = self.traffic.step()
        t = now - self.begun_at if self.begun_at is not None else None
        if t is not None and not self.done:
            self._script(t)
        boxes = tuple(Box(c.pose.x, c.pose.y, CAR_SIZE[2] / 2, *CAR_SIZE, yaw=c.pose.yaw,
                          vx=c.speed * np.cos(c.pose.yaw), vy=c.speed * np.sin(c.pose.yaw))
                      for c in cars.values()) + tuple(self.pedestrians)
        self.boxes.put(encode_boxes(boxes, now))  # what the RSUs' LiDARs render
        self._follow(t)
        self._brakes(t, cars)
        for cav_id, stack in self.stacks.items():
            car = cars.get(cav_id) or self.traffic.last.get(cav_id)
            if car is None:
                continue
            sensed = self._sensed(cav_id, car.pose.x, car.pose.y, boxes)
            stack.publish(car.pose, car.speed if cav_id in cars else 0.0, sensed, now)
            if t is not None:
                self.record.track(cav_id, t, (car.pose.x, car.pose.y), car.road, car.speed)

    def _sensed(self, cav_id: str, x: float, y: float, boxes: Sequence[Box]) -> list[Object]:
        reach = self.dep.cav(cav_id).sensing_range_m
        out = []
        for i, b in enumerate(boxes, start=1):
            d = float(np.hypot(b.x - x, b.y - y))
            if d < 0.5 or d > reach:  # itself, or out of range
                continue
            label = Label.PEDESTRIAN if b.label == "pedestrian" else Label.CAR
            out.append(Object(track_id=i, label=label, x=b.x, y=b.y, z=b.z, yaw=b.yaw, vx=b.vx,
                              vy=b.vy, length=b.length, width=b.width, height=b.height))
        return out

    # -- the case --------------------------------------------------------------------------
    def _script(self, t: float) -> None:
        case, traffic = self.case, self.traffic
        if case.laps:
            self._laps(t)
            return
        if case.lead and case.lead not in traffic.released:
            traffic.release(case.lead)
            self.record.departed[case.lead] = t
            emit("depart", cav=case.lead, t=round(t, 2))
        if case.ego not in traffic.released:
            lead_waited = (case.lead is not None and traffic.stood_for(case.lead)
                           >= case.lead_wait_s and case.lead in self.record.stops)
            if lead_waited or (case.lead is None and t >= case.ego_depart_s) or t > 45.0:
                traffic.release(case.ego)
                self.record.departed[case.ego] = t
                emit("depart", cav=case.ego, t=round(t, 2))
        if case.ego in traffic.arrived and case.ego not in self.record.arrived:
            self.record.arrived[case.ego] = t
            emit("arrive", cav=case.ego, t=round(t, 2))
            self.done = True
        elif t > case.timeout_s:
            emit("timeout", t=round(t, 2))
            self.record.timeout = True
            self.done = True

    def _laps(self, t: float) -> None:
        """The fault field: every CAV drives at once and starts again once it arrived."""
        for cav_id in self.stacks:
            if cav_id not in self.traffic.released:
                self.traffic.release(cav_id)
                emit("depart", cav=cav_id, t=round(t, 2))
            elif cav_id in self.traffic.arrived:
                self.traffic.again(cav_id)
                emit("lap", cav=cav_id, lap=self.traffic.laps[cav_id], t=round(t, 2))
        if t > self.case.timeout_s:
            emit("timeout", t=round(t, 2))
            self.done = True

    def _follow(self, t: float | None) -> None:
        """Whatever path a CAV's Autoware got becomes the SUMO vehicle's route."""
        for cav_id, stack in self.stacks.items():
            path = stack.new_path()
            if path is not None and len(path) >= 2:
                edges = self.traffic.connected(path_edges(self.net, self.matcher, path))
                self._pending[cav_id] = edges
                self.record.load(cav_id, t, edges)
                emit("loaded", cav=cav_id, edges=edges, t=None if t is None else round(t, 2))
            edges = self._pending.get(cav_id)
            if edges and self.traffic.set_route(cav_id, edges):
                del self._pending[cav_id]

    def _brakes(self, t: float | None, cars: dict[str, Any]) -> None:
        obstacles = [(b.x, b.y, b.length) for b in self.pedestrians]
        obstacles += [(c.pose.x, c.pose.y, CAR_SIZE[0]) for c in cars.values() if c.speed < 0.5]
        for cav_id in self.stacks:
            gap = self.traffic.brake_for(cav_id, obstacles)
            if gap is not None and t is not None and cav_id not in self.record.stops:
                self.record.stops[cav_id] = {"t": round(t, 2), "gap_m": round(gap, 2)}
                emit("stop", cav=cav_id, gap_m=round(gap, 2), t=round(t, 2))

    def close(self) -> None:
        for stack in self.stacks.values():
            stack.close()
        self.traffic.close()
        if hasattr(self, "session"):
            self.boxes.undeclare()
            self.session.close()


def _read_begin(begin: threading.Event) -> None:
    for line in sys.stdin:
        if line.strip() == "begin":
            begin.set()
            return


def main(argv: Sequence[str]) -> int:
    parser = argparse.ArgumentParser(prog="python -m smdt.demo.world",
                                     description=__doc__.splitlines()[0])
    parser.add_argument("--config", required=True)
    parser.add_argument("--case", type=int, choices=sorted(WORLDS), required=True)
    parser.add_argument("--out", required=True, help="where the world's record goes (JSON)")
    parser.add_argument("--listen", required=True, help="zenoh locator the LiDARs connect to")
    args = parser.parse_args(argv)
    stop, begin = threading.Event(), threading.Event()
    signal.signal(signal.SIGTERM, lambda *_: stop.set())
    signal.signal(signal.SIGINT, lambda *_: stop.set())
    world = World(load_deployment(args.config), WORLDS[args.case], args.listen)
    notifier = Notifier()
    try:
        world.open()
        report_ports({"world": world.locator,
                      **{f"autoware.{cid}": st.locator for cid, st in world.stacks.items()}},
                     notifier)
        notifier.ready(f"case {args.case}: {len(world.stacks)} CAVs")
        emit("ready")
        threading.Thread(target=_read_begin, args=(begin,), daemon=True).start()
        next_at, written = time.monotonic(), False
        while not stop.is_set():
            if begin.is_set() and world.begun_at is None:
                world.begun_at = time.time()
                emit("begin")
            world.tick(time.time())
            if world.done and not written:
                world.record.overruns = world.overruns
                world.record.parked = [[c.pose.x, c.pose.y] for v, c in world.traffic.last.items()
                                       if v.startswith("parked-")]
                Path(args.out).write_text(json.dumps(world.record.as_dict()))
                emit("done", out=args.out)
                written = True
            next_at += TICK_S
            delay = next_at - time.monotonic()
            if delay < 0:
                world.overruns += 1
                next_at, delay = time.monotonic(), 0.0
            stop.wait(delay)
    finally:
        world.close()
        notifier.stopping()
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
