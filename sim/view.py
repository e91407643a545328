"""`smdt sim run --view`: the cloud's live view (cloud/view) for the engine of a simulation run.

The same page and stream as `smdt cloud` serves, from a uvicorn thread in the simulation's
process; each DT step becomes a frame whose CAVs are the run's CAV users (their SUMO pose, the
route the engine holds for them) and whose `truth` is SUMO's ground truth (every vehicle and
pedestrian), which the page draws faded under what the DT believes. While the view is on, the
run is paced to `speed` × real time, so a person can follow it.
"""

from __future__ import annotations

import hashlib
import threading
import time
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np
import uvicorn
from fastapi import FastAPI

from smdt.bound_ports import RUNTIME_ENV, listen_tcp, report_ports
from smdt.cloud.snapshot import build_snapshot
from smdt.cloud.twin import DigitalTwin
from smdt.cloud.view.server import ViewHub, mount
from smdt.cloud.view.source import ViewSource
from smdt.cloud.view.stream import CavView, RsuView, frame_message
from smdt.errors import TransportError
from smdt.fakes.sumo.world import Vehicles

START_S = 15.0


@dataclass(frozen=True)
class ViewSpec:
    """Where the view listens and how fast the run goes while it is on. Port 0: the kernel
    picks; the view reports the port it bound as "view" in ports.json (smdt.bound_ports) in
    `runtime_dir`, else in $RUNTIME_DIRECTORY when set."""

    port: int
    token: str
    host: str = "127.0.0.1"
    speed: float = 1.0  # simulated seconds per wall second
    runtime_dir: Path | None = None

    @property
    def url(self) -> str:
        return f"http://{self.host}:{self.port}/view?token={self.token}"


class SimView:
    """The view server of one run; `step` after each engine step, `close` at the end."""

    def __init__(self, spec: ViewSpec, engine: DigitalTwin, rsu_ids: list[str],
                 rsu_xy: np.ndarray, rsu_range_m: float) -> None:
        self.spec, self.engine = spec, engine
        rsus = [RsuView(r, float(x), float(y), rsu_range_m)
                for r, (x, y) in zip(rsu_ids, rsu_xy.tolist(), strict=True)]
        self.source = ViewSource(engine, "sim", rsus)
        self.hub = ViewHub()
        self.hub.set_net(self.source.layout.message)
        app = FastAPI(docs_url=None, redoc_url=None, openapi_url=None)
        mount(app, self.hub, [hashlib.sha256(spec.token.encode()).hexdigest()])
        try:
            self.sock = listen_tcp(spec.host, spec.port)
        except OSError as err:
            raise TransportError(f"cannot bind the view on {spec.host}:{spec.port}: {err}"
                                 ) from err
        self.port = int(self.sock.getsockname()[1])
        self.server = uvicorn.Server(uvicorn.Config(app, log_config=None, access_log=False,
                                                    lifespan="off"))
        self.thread = threading.Thread(target=self.server.run, kwargs={"sockets": [self.sock]},
                                       name="view", daemon=True)
        self.thread.start()
        deadline = time.monotonic() + START_S
        while not self.server.started:
            if not self.thread.is_alive() or time.monotonic() > deadline:
                self.close()
                raise TransportError(f"view did not start on {spec.host}:{self.port}")
            time.sleep(0.01)
        env = None if spec.runtime_dir is None else {RUNTIME_ENV: str(spec.runtime_dir)}
        report_ports({"view": self.port}, env=env)
        self._seq = 0
        self._t0: tuple[float, float] | None = None  # (sim t, wall) when pacing began

    def step(self, t: float, veh: Vehicles, users: np.ndarray, truth_xy: np.ndarray) -> None:
        """Publish the frame of sim time `t` (users: rows of `veh` that are CAV users)."""
        if self._t0 is None:
            self._t0 = (t, time.monotonic())
        if self.hub.watched:
            self._seq += 1
            snap = build_snapshot(self.engine, t, self._seq)
            store = self.engine.nav.store.users
            cavs = []
            for row in users.tolist():
                vid = veh.ids[row]
                user = store.get(vid)
                route = user.current if user is not None else None
                cavs.append(CavView(
                    vid, float(veh.xy[row, 0]), float(veh.xy[row, 1]), float(veh.yaw[row]),
                    float(veh.speed[row]), "autonomous", "sim", t,
                    route.route_id if route else "", route.version if route else 0,
                    tuple(int(i) for i in route.links.tolist()) if route else ()))
            inputs = self.source.inputs(snap, t, truth=truth_xy)
            inputs = replace(inputs, cavs=cavs)
            self.hub.publish(frame_message(self.source.layout, inputs, t))
        # pacing, so a person can follow the run (the view's only effect on it)
        t_sim0, wall0 = self._t0
        ahead = (t - t_sim0) / self.spec.speed - (time.monotonic() - wall0)
        if ahead > 0:
            time.sleep(ahead)

    def close(self) -> None:
        self.server.should_exit = True
        if self.thread.is_alive():
            self.thread.join(timeout=5.0)
        self.sock.close()
