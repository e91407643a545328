"""Each daemon as systemd runs it (Type=notify, WatchdogSec): READY only once it serves, then
WATCHDOG from its main loop; a stalled process (SIGSTOP) sends no pings, a resumed one does
again, and SIGTERM ends it with STOPPING and exit 0. Real processes, a real NOTIFY_SOCKET."""

from __future__ import annotations

import os
import signal
import socket
import subprocess
import sys
import threading
import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest
import requests
import yaml

from smdt.agents.rsu.detector.pose import SensorPose
from smdt.bound_ports import parse_status, port_of
from smdt.fakes.lidar.output import UdpLidarSender
from smdt.fakes.lidar.scene import Scene
from smdt.fakes.lidar.unit import FakeLidar
from smdt.fakes.rigs.cav_field import NET
from smdt.fakes.rigs.ports import refusing_port

WATCHDOG_USEC = 400_000  # pings every 0.2 s
RSU_POSE = {"x": -82.0, "y": -10.0, "z": 4.5, "yaw_deg": 45.0}


def deployment(tmp: Path, p: dict[str, int]) -> Path:
    """The test deployment on ports `p` (0: the daemon that listens there picks it)."""
    cloud_http = f"http://127.0.0.1:{p['http']}"
    dep = {
        "site": "wd", "network": {"net": str(NET)},
        "transport": {"cloud": {"mode": "router", "listen": [f"tcp/127.0.0.1:{p['zenoh']}"]},
                      "edge": {"mode": "client", "connect": [f"tcp/127.0.0.1:{p['zenoh']}"]},
                      "insecure": True},
        "cloud": {"http": {"host": "127.0.0.1", "port": p["http"]}},
        "rsus": [{"id": "rsu-3", "pose": RSU_POSE, "lidar": {
            "model": "RS80", "host": "127.0.0.1", "msop_port": 0, "difop_port": 0}}],
        "cavs": [{"id": "cav-1", "token": "watchdog-test-token-0123", "autoware": {
            "flavour": "universe", "zenoh": {"mapping": "ros2dds",
                                             "connect": [f"tcp/127.0.0.1:{p['aw']}"]}},
            "links": [{"name": "wired", "kind": "ethernet", "priority": 1, "http": cloud_http,
                       "zenoh": f"tcp/127.0.0.1:{p['zenoh']}"}],
            "standalone": {"queue_dir": str(tmp / "cav-state")}}],
    }
    path = tmp / "wd.yaml"
    path.write_text(yaml.safe_dump(dep))
    return path


class Notices:
    """The daemon's side of systemd's notify socket."""

    def __init__(self, path: Path) -> None:
        self.sock = socket.socket(socket.AF_UNIX, socket.SOCK_DGRAM)
        self.sock.bind(str(path))
        self.path = path

    def next(self, key: str, timeout: float) -> bool:
        """Wait for a datagram carrying KEY=1; False on timeout."""
        deadline = time.monotonic() + timeout
        while (left := deadline - time.monotonic()) > 0:
            self.sock.settimeout(left)
            try:
                data = self.sock.recv(4096).decode()
            except TimeoutError:
                return False
            if f"{key}=1" in data.split("\n"):
                return True
        return False

    def ports(self, timeout: float) -> dict[str, str]:
        """The ports of the first STATUS=ports ... datagram (AssertionError on timeout)."""
        deadline = time.monotonic() + timeout
        while (left := deadline - time.monotonic()) > 0:
            self.sock.settimeout(left)
            try:
                data = self.sock.recv(4096).decode()
            except TimeoutError:
                break
            for line in data.split("\n"):
                if line.startswith("STATUS=") and (got := parse_status(line[7:])) is not None:
                    return got
        raise AssertionError("the daemon reported no ports")

    def count(self, key: str, seconds: float) -> int:
        n, end = 0, time.monotonic() + seconds
        while (left := end - time.monotonic()) > 0:
            self.sock.settimeout(left)
            try:
                n += f"{key}=1" in self.sock.recv(4096).decode().split("\n")
            except TimeoutError:
                break
        return n


def start(argv: list[str], log: Path, notify: Path | None = None) -> subprocess.Popen[bytes]:
    env = {**os.environ, "PYTHONUNBUFFERED": "1"}
    env.pop("NOTIFY_SOCKET", None)
    if notify is not None:
        env.update(NOTIFY_SOCKET=str(notify), WATCHDOG_USEC=str(WATCHDOG_USEC))
    with log.open("wb") as out:
        return subprocess.Popen([sys.executable, "-m", "smdt.cli", *argv], env=env, stdout=out,
                                stderr=subprocess.STDOUT)


def wait_serving(url: str, proc: subprocess.Popen[bytes], timeout: float = 60.0) -> None:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline and proc.poll() is None:
        try:
            if requests.get(url, timeout=1).ok:
                return
        except requests.RequestException:
            pass
        time.sleep(0.1)
    raise AssertionError(f"{url} never answered")


class Lidar:
    """The RSU's fake LiDAR, streaming once `start` has the ports the daemon bound."""

    def __init__(self) -> None:
        self.stop = threading.Event()
        self.thread: threading.Thread | None = None
        self.sender: UdpLidarSender | None = None

    def start(self, msop: int, difop: int) -> None:
        t0 = time.time()
        fake = FakeLidar("RS80", Scene(ground_z=0.0, t_ref=t0), t0=t0,
                         mount=SensorPose(**RSU_POSE))
        sender = self.sender = UdpLidarSender(fake, "127.0.0.1", msop, difop)

        def send() -> None:
            sender.send_difop()
            sender.send(revolutions=1000, stop=self.stop)

        self.thread = threading.Thread(target=send, daemon=True)
        self.thread.start()

    def close(self) -> None:
        self.stop.set()
        if self.thread is not None:
            self.thread.join(5)
        if self.sender is not None:
            self.sender.close()


@pytest.fixture
def lidar() -> Iterator[Lidar]:
    fake = Lidar()
    yield fake
    fake.close()


@pytest.mark.parametrize("role", ["cloud", "rsu", "cav"])
def test_ready_then_watchdog_from_the_loop_and_none_while_stalled(
        tmp_path: Path, lidar: Lidar, start_daemon: Any, role: str) -> None:
    notices = Notices(tmp_path / "notify.sock")
    procs = []
    with refusing_port() as aw:  # no Autoware answers the CAV
        ports = {"zenoh": 0, "http": 0, "aw": aw}
        config = str(deployment(tmp_path, ports))
        if role != "cloud":  # the edge daemons' router and HTTP API, on the ports it bound
            cloud = start_daemon("cloud", ["smdt.cli", "cloud", "--config", config],
                                 need=("zenoh", "http"))
            ports.update(zenoh=port_of(str(cloud.ports["zenoh"])), http=int(cloud.ports["http"]))
            config = str(deployment(tmp_path, ports))
            wait_serving(f"http://127.0.0.1:{ports['http']}/healthz", cloud.proc)
        ids = {"cloud": [], "rsu": ["--id", "rsu-3"], "cav": ["--id", "cav-1"]}[role]
        daemon = start([role, "--config", config, *ids], tmp_path / f"{role}.log",
                       notices.path)
        procs.append(daemon)
        try:
            _ready_then_watchdog(notices, daemon, lidar, role, tmp_path / f"{role}.log")
        finally:
            for proc in reversed(procs):
                if proc.poll() is None:
                    proc.send_signal(signal.SIGTERM)
                    try:
                        proc.wait(15)
                    except subprocess.TimeoutExpired:
                        proc.kill()
            notices.sock.close()


def _ready_then_watchdog(notices: Notices, daemon: subprocess.Popen[bytes], lidar: Lidar,
                         role: str, log: Path) -> None:
    bound = notices.ports(60)  # before READY: an RSU needs its LiDAR to send first
    if role == "rsu":
        lidar.start(int(bound["msop"]), int(bound["difop"]))
    assert notices.next("READY", 60), log.read_text()[-3000:]
    assert notices.count("WATCHDOG", 1.0) >= 3  # from the loop, every 0.2 s
    daemon.send_signal(signal.SIGSTOP)  # the loop stalls
    try:
        notices.count("WATCHDOG", 0.1)  # a ping already on its way
        assert notices.count("WATCHDOG", 1.2) == 0
    finally:
        daemon.send_signal(signal.SIGCONT)
    assert notices.count("WATCHDOG", 1.5) >= 3
    daemon.send_signal(signal.SIGTERM)
    assert notices.next("STOPPING", 15)
    assert daemon.wait(15) == 0
