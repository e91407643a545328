"""A whole CAV field on loopback: the real `smdt cloud` and `smdt cav` processes, fake radios,
a fake Autoware (AI loader or Universe AD API) with a vehicle that drives what it was given,
a fake ECU inside the CAV process, and an observer on the cloud's router.

Used by the integration tests and `smdt bench links`; the demo can drive a CAV the same way:
start the cloud, the radios (`radios.Radio` or `python -m smdt.fakes.radio.cav_radios`), a fake
Autoware on the CAV's `autoware.zenoh` endpoint and namespace, feed poses with
`publish_vehicle`, and run `smdt cav` (or `python -m smdt.fakes.vehicle.ecu_host` for CAN).
"""

from __future__ import annotations

import itertools
import json
import os
import signal
import socket
import subprocess
import sys
import threading
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
import requests
import yaml
import zenoh
from prometheus_client.parser import text_string_to_metric_families

from smdt import keys
from smdt.agents.cav.routing.confirmed import default_route
from smdt.bound_ports import PORTS_FILE, port_of
from smdt.config import AutowareZenoh, ZenohConfig, load_deployment
from smdt.drivers.autoware.bridge import open_bridge
from smdt.drivers.autoware.messages import MapPose
from smdt.fakes.autoware.ai import FakeAutowareAi
from smdt.fakes.autoware.universe import FakeAutowareUniverse
from smdt.fakes.radio.cav_radios import Radio
from smdt.fakes.rigs.cav_field import (
    CAV,
    LINKS,
    NET,
    SITE,
    Observer,
    RigOptions,
    rig_deployment,
)
from smdt.fakes.rigs.ports import runtime_env, wait_ports
from smdt.fakes.vehicle.ecu_host import mode_key, set_key
from smdt.fakes.vehicle.motion import VehicleFeed
from smdt.frames import device_frame
from smdt.messages import CavState, Label, Object, ObjectList
from smdt.roadnet.sumo import load_roadnet
from smdt.security.pki import CLOUD_ID
from smdt.security.tls import device_settings, http_verify
from smdt.transport import listen_locators, open_session, subscribe


class CavRig:
    def __init__(self, workdir: Path, options: RigOptions | None = None) -> None:
        self.dir, self.o = workdir, options or RigOptions()
        # 0 until whoever listens there has bound it: the cloud (zenoh, http) and the CAV
        # (metrics) report theirs in ports.json, the fake Autoware and radios are in-process
        self.ports = dict.fromkeys(("zenoh", "http", "autoware", "metrics"), 0)
        self.radios: dict[str, Radio] = {}
        self.config = self.dir / "rig.yaml"
        self._write_config()
        self.observer = Observer()
        self.procs: dict[str, subprocess.Popen[str]] = {}
        self.lines: dict[str, list[str]] = {}
        self.lines_changed = threading.Condition()
        self.notices: list[str] = []  # sd_notify datagrams from the CAV
        self.ecu_modes: list[dict[str, Any]] = []  # every SMDT_MODE_CMD the fake ECU decoded
        self.ecu_changed = threading.Condition()
        self._closers: list[Callable[[], None]] = []

    def _write_config(self) -> None:
        """(Re)write rig.yaml with the ports known so far; a process reads it when it starts."""
        self.config.write_text(yaml.safe_dump(self.deployment()))
        self.dep = load_deployment(self.config)

    def _link_address(self, name: str) -> tuple[str, str]:
        if self.o.link_hosts:
            host = self.o.link_hosts[name]
            return (f"http://{host}:{self.ports['http']}", f"tcp/{host}:{self.ports['zenoh']}")
        radio = self.radios.get(name)
        if radio is None:  # not started yet: nothing dials a link before the radios are up
            return ("http://127.0.0.1:0", "tcp/127.0.0.1:0")
        return (radio.http_url, radio.zenoh_locator)

    def deployment(self) -> dict[str, Any]:
        return rig_deployment(self.o, self.ports, self._link_address, self.dir)

    # -- processes ---------------------------------------------------------------------------
    def _spawn(self, name: str, argv: list[str], ready: str, *, timeout: float = 60.0,
               wrapper: tuple[str, ...] = (), env_extra: dict[str, str] | None = None
               ) -> dict[str, int | str]:
        """Start a process, wait for its `ready` line; the ports it reported."""
        folder = self.dir / f"{name}.run"
        if (folder / PORTS_FILE).exists():
            (folder / PORTS_FILE).unlink()  # a restart reports afresh
        env = {**os.environ, "PYTHONUNBUFFERED": "1", **(env_extra or {}), **runtime_env(folder)}
        proc = subprocess.Popen([*wrapper, sys.executable, "-m", *argv], stdout=subprocess.PIPE,
                                stderr=subprocess.STDOUT, text=True, env=env)
        self.procs[name], self.lines[name] = proc, []
        seen = threading.Event()

        def read() -> None:
            assert proc.stdout is not None
            for line in proc.stdout:
                with self.lines_changed:
                    self.lines[name].append(line)
                    self.lines_changed.notify_all()
                if ready in line:
                    seen.set()

        threading.Thread(target=read, name=f"read-{name}", daemon=True).start()
        if not seen.wait(timeout):
            raise RuntimeError(f"{name} did not get ready:\n{''.join(self.lines[name][-40:])}")
        return wait_ports(folder, proc, timeout=timeout)  # written before READY

    def start_cloud(self) -> CavRig:
        """Only the cloud process (for tests that run CAV parts in-process), then the radios
        in front of it (unless the links are real networks)."""
        bound = self._spawn("cloud", ["smdt.cli", "cloud", "--config", str(self.config)],
                            ": ready (")
        self.ports["zenoh"], self.ports["http"] = port_of(str(bound["zenoh"])), int(bound["http"])
        if not self.o.link_hosts:
            self.radios = {
                name: Radio(name, {"http": ("127.0.0.1", self.ports["http"]),
                                   "zenoh": ("127.0.0.1", self.ports["zenoh"])}).start()
                for name, _ in LINKS}
            self._closers.append(lambda: [r.stop() for r in self.radios.values()])
        self._write_config()
        return self

    @property
    def cloud_url(self) -> str:
        return f"{'https' if self.o.tls else 'http'}://127.0.0.1:{self.ports['http']}"

    @property
    def verify(self) -> str | bool:
        """requests' `verify` for the cloud's HTTP: the rig's CA file with TLS."""
        return http_verify(self.dep)

    @property
    def zenoh_locator(self) -> str:
        """The cloud router's locator on loopback (tls/ with TLS on)."""
        return f"{'tls' if self.o.tls else 'tcp'}/127.0.0.1:{self.ports['zenoh']}"

    def start(self) -> CavRig:
        self.start_cloud()
        self._observe()
        self._autoware()
        self._write_config()
        if self.o.notify:
            self._notify_socket()
        self.start_cav()
        return self

    def start_cav(self) -> None:
        cav = ["--config", str(self.config), "--id", CAV]
        env = ({"NOTIFY_SOCKET": str(self.dir / "notify.sock"), "WATCHDOG_USEC": "2000000"}
               if self.o.notify else None)
        if self.o.can:
            bound = self._spawn("cav", ["smdt.fakes.vehicle.ecu_host", "--report",
                                        f"tcp/{self.o.autoware_host}:{self.ports['autoware']}",
                                        "--", *cav], ": ready (", wrapper=self.o.cav_wrapper,
                                env_extra=env)
        else:
            bound = self._spawn("cav", ["smdt.cli", "cav", *cav], ": ready (",
                                wrapper=self.o.cav_wrapper, env_extra=env)
        self.ports["metrics"] = int(bound["metrics"])

    def stop_cav(self) -> int | None:
        proc = self.procs.pop("cav")
        proc.send_signal(signal.SIGTERM)
        try:
            return proc.wait(timeout=15)
        except subprocess.TimeoutExpired:
            proc.kill()
            return proc.wait()

    def _notify_socket(self) -> None:
        sock = socket.socket(socket.AF_UNIX, socket.SOCK_DGRAM)
        sock.bind(str(self.dir / "notify.sock"))
        sock.settimeout(0.2)

        def read() -> None:
            while sock.fileno() >= 0:
                try:
                    data = sock.recv(4096)
                except TimeoutError:
                    continue
                except OSError:
                    return
                with self.lines_changed:
                    self.notices.append(data.decode())
                    self.lines_changed.notify_all()

        threading.Thread(target=read, name="sd-notify", daemon=True).start()
        self._closers.append(sock.close)

    def _observe(self) -> None:
        # the observer sits on the cloud's side: its certificate is the cloud's (the site)
        s = open_session(ZenohConfig(mode="client", connect=[self.zenoh_locator]),
                         device_settings(self.dep, CLOUD_ID))
        subs = [subscribe(s, keys.cav_state(SITE, CAV), CavState, self.observer.on_state),
                subscribe(s, keys.cav_objects(SITE, CAV), ObjectList, self.observer.on_objects)]
        self._closers.append(lambda: ([x.undeclare() for x in subs], s.close()))

    def _autoware(self) -> None:
        s = open_session(ZenohConfig(mode="peer", listen=[f"tcp/{self.o.autoware_host}:0"]))
        self.ports["autoware"] = port_of(listen_locators(s, "peer")[0])
        self.autoware_session = s
        bridge = open_bridge(AutowareZenoh(mapping="ros2dds", namespace="cav1"), session=s)
        start = self._default_path()
        frame = device_frame(self.dep.cav(CAV).frame, NET, "rig frame")
        if not frame.is_identity:  # Autoware drives in its own map frame
            start = frame.to_device(start, np.zeros(len(start)), np.zeros(len(start)))[0]
        if self.o.flavour == "ai":
            self.ai = FakeAutowareAi(bridge, s, "cav1", load_delay_s=self.o.load_delay_s)
            path = lambda: self.ai.lane_xy() if self.ai.loader.lanes else start  # noqa: E731
            publish = self.ai.publish_vehicle
            if self.o.objects:
                publish = self._with_objects(self.ai)
        else:
            self.universe = FakeAutowareUniverse(bridge)
            path = lambda: start  # noqa: E731  (the demo's world would follow the route)
            publish = self.universe.publish_vehicle
        self.feed = VehicleFeed(path, publish, speed_mps=self.o.speed_mps,
                                start_s=self.o.start_s).start()
        def on_ecu(smp: zenoh.Sample) -> None:
            with self.ecu_changed:
                self.ecu_modes.append(json.loads(smp.payload.to_bytes()))
                self.ecu_changed.notify_all()

        sub = s.declare_subscriber(mode_key(SITE, CAV), on_ecu)
        self._ecu_set = s.declare_publisher(set_key(SITE, CAV))
        self._closers.append(lambda: (self.feed.stop(), sub.undeclare(), bridge.close(),
                                      s.close()))

    @staticmethod
    def _with_objects(fake: FakeAutowareAi) -> Callable[[MapPose, float], None]:
        ticks = itertools.count()

        def publish(pose: MapPose, speed: float) -> None:
            fake.publish_vehicle(pose, speed)
            if next(ticks) % 2 == 0:
                fake.publish_objects([Object(track_id=7, label=Label.PEDESTRIAN, x=pose.x + 4.0,
                                             y=pose.y + 4.0, length=0.5, width=0.5,
                                             height=1.7)])

        return publish

    def _default_path(self) -> np.ndarray:
        net = load_roadnet(NET)
        route = default_route(self.dep, self.dep.cav(CAV), net, 10.0)
        assert route is not None
        return route.waypoints.xy

    def wait_ecu(self, pred: Callable[[list[dict[str, Any]]], bool], timeout: float) -> bool:
        with self.ecu_changed:
            return self.ecu_changed.wait_for(lambda: pred(self.ecu_modes), timeout)

    def set_ecu(self, **values: Any) -> None:
        self._ecu_set.put(json.dumps(values).encode())

    # -- observation -------------------------------------------------------------------------
    def metrics(self) -> dict[str, float]:
        """The CAV daemon's Prometheus samples as {'name{label=value,...}': value}."""
        text = requests.get(f"http://127.0.0.1:{self.ports['metrics']}/metrics", timeout=2).text
        out = {}
        for fam in text_string_to_metric_families(text):
            for smp in fam.samples:
                labels = ",".join(f"{k}={v}" for k, v in sorted(smp.labels.items()))
                out[f"{smp.name}{{{labels}}}" if labels else smp.name] = smp.value
        return out

    def wait_log(self, name: str, contains: str, timeout: float) -> bool:
        """Block until a log line of process `name` contains `contains`."""
        with self.lines_changed:
            return self.lines_changed.wait_for(
                lambda: any(contains in line for line in self.lines.get(name, [])), timeout)

    def log_lines(self, name: str, contains: str) -> list[dict[str, Any]]:
        out = []
        for line in list(self.lines.get(name, [])):
            if contains in line and line.startswith("{"):
                out.append(json.loads(line))
        return out

    def stop(self) -> dict[str, int | None]:
        codes: dict[str, int | None] = {}
        for name in ("cav", "cloud"):
            proc = self.procs.get(name)
            if proc is None:
                continue
            if proc.poll() is None:
                proc.send_signal(signal.SIGTERM)
                try:
                    proc.wait(timeout=15)
                except subprocess.TimeoutExpired:
                    proc.kill()
                    proc.wait()
            codes[name] = proc.returncode
        for closer in reversed(self._closers):
            closer()
        self._closers.clear()
        return codes
