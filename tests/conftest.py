"""Fixtures the test folders share: the repository's deploy/ files, the field network and
deployment loaded once per run, loopback zenoh sessions, rmw_zenoh's key format, a polling wait,
a real ROS 1 master with rospy listeners (Debian's ros-core / python3-rospy);
and the field made secure (a CA and a certificate per device in a tmp folder).

Loopback ports: never pick one by binding 0, closing and passing the number on (a race with
every ephemeral port the host opens meanwhile; tests/fakes/rigs/test_ports.py fails on any such
helper in the repository). Whoever listens binds
port 0 and says what it got; smdt.fakes.rigs.ports, which the rigs, demo and benches use too:
- a daemon: port 0 in its config, then ``start_daemon(name, argv, tmp_path)`` -> ``.ports``
  (its $RUNTIME_DIRECTORY/ports.json), or the `start_daemon` fixture here (stopped at the end);
- a zenoh session: ``listening_session(mode)`` -> (session, locator), or `zenoh_pair`/`router`;
- an in-process HTTP app: ``HttpThread(app).start().port``;
- a port that refuses connections: ``with refusing_port() as port: ...``.
"""

from __future__ import annotations

import datetime as dt
import json
import os
import queue
import re
import shutil
import subprocess
import threading
import time
import xmlrpc.client
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import pytest
import yaml
import zenoh

from smdt.bound_ports import port_of
from smdt.config import Deployment, ZenohConfig, load_deployment, parse_deployment
from smdt.drivers.autoware import types
from smdt.fakes.rigs.ports import Daemon, listening_session
from smdt.fakes.rigs.ports import start_daemon as _start_daemon
from smdt.roadnet.net import RoadNet
from smdt.roadnet.sumo import load_roadnet
from smdt.security import pki
from smdt.security.tls import cloud_settings
from smdt.transport import listen_locators, open_session

ROOT = Path(__file__).resolve().parents[1]
DEPLOY = ROOT / "deploy"

Wait = Callable[..., bool]


@pytest.fixture(scope="session")
def repo_root() -> Path:
    """The checkout: systemd/, deploy/ and the source folders."""
    return ROOT


@pytest.fixture(scope="session")
def deploy_dir() -> Path:
    """deploy/: field.yaml, field.net.xml, field_vehicle.dbc, sim/, install.sh."""
    return DEPLOY


@pytest.fixture(scope="session")
def field_net() -> RoadNet:
    """deploy/field.net.xml, loaded once (RoadNet is frozen, so tests share it)."""
    return load_roadnet(DEPLOY / "field.net.xml")


@pytest.fixture(scope="session")
def field_deployment() -> Deployment:
    """deploy/field.yaml, loaded once (the model is frozen)."""
    return load_deployment(DEPLOY / "field.yaml")


def make_secure_field(folder: Path, zenoh_port: int = 0) -> Deployment:
    """deploy/field.yaml with TLS on: a CA and every device's certificate (the cloud's for
    127.0.0.1 and localhost) in `folder`, the router on tls/127.0.0.1:`zenoh_port`, HTTPS links.
    Port 0 (the default): whoever opens the router binds the port; `at_router` then points the
    edge at the locator it bound."""
    now = dt.datetime.now(dt.timezone.utc)
    data = yaml.safe_load((DEPLOY / "field.yaml").read_text(encoding="utf-8"))
    pki.init_folder(folder, now)
    pki.issue_into(folder, pki.CLOUD_ID, ["127.0.0.1", "localhost"], now)
    endpoint = f"tls/127.0.0.1:{zenoh_port}"
    data["transport"] = {"cloud": {"mode": "router", "listen": [endpoint]},
                         "edge": {"mode": "client", "connect": [endpoint]},
                         "tls": {"ca": str(folder / pki.CA_CERT), "dir": str(folder)}}
    for device in [*data["rsus"], *data["cavs"]]:
        pki.issue_into(folder, device["id"], ["127.0.0.1"], now)
        for link in device.get("links", []):
            link["http"] = link["http"].replace("http://", "https://", 1)
            link["zenoh"] = link["zenoh"].replace("tcp/", "tls/", 1)
    return parse_deployment(data, "field.yaml (secure)", DEPLOY)


def at_router(dep: Deployment, locator: str) -> Deployment:
    """`dep` with the cloud's router on `locator` (as bound) and the edge dialling it."""
    transport = dep.transport.model_copy(update={
        "cloud": dep.transport.cloud.model_copy(update={"listen": [locator]}),
        "edge": dep.transport.edge.model_copy(update={"connect": [locator]})})
    return dep.model_copy(update={"transport": transport})


@pytest.fixture
def secure_field(tmp_path: Path) -> Callable[..., Deployment]:
    """`secure_field(zenoh_port=0)`: make_secure_field with its PKI under tmp_path/pki."""
    return lambda port=0: make_secure_field(tmp_path / "pki", port)


@pytest.fixture
def secure_router(secure_field: Callable[..., Deployment]
                  ) -> Iterator[tuple[Deployment, zenoh.Session]]:
    """The secure field's router (TLS + access control) on a loopback port it bound itself:
    (the deployment with its router and edge on that locator, the router's session)."""
    dep = secure_field()
    session = open_session(dep.transport.cloud, cloud_settings(dep))
    try:
        dep = at_router(dep, listen_locators(session, "router")[0])
    except BaseException:
        session.close()
        raise
    yield dep, session
    session.close()


def _wait_until(pred: Callable[[], object], timeout: float = 5.0) -> bool:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if pred():
            return True
        time.sleep(0.005)
    return bool(pred())


@pytest.fixture(scope="session")
def wait_until() -> Wait:
    """`wait_until(pred, timeout=5.0)`: polls pred until it is true; its last answer, as a bool."""
    return _wait_until


@pytest.fixture
def zenoh_pair() -> Iterator[tuple[zenoh.Session, zenoh.Session]]:
    """Two peer sessions on loopback TCP: the first listens, the second dials it."""
    listener, locator = listening_session("peer")
    dialer = open_session(ZenohConfig(mode="peer", connect=[locator]))
    yield listener, dialer
    dialer.close()
    listener.close()


@pytest.fixture
def router() -> Iterator[tuple[int, zenoh.Session]]:
    """A zenoh router listening on a loopback port (bound by itself): (port, session)."""
    session, locator = listening_session("router")
    yield port_of(locator), session
    session.close()


@pytest.fixture
def start_daemon(tmp_path: Path) -> Iterator[Callable[..., Daemon]]:
    """`start_daemon(name, argv, need=(), env=None)`: `python -m argv...` (configure its ports
    as 0) started with its runtime folder under tmp_path; returns once it has written
    ports.json, as a `Daemon` (``.ports``, ``.proc``, ``.log``); SIGTERMed at the end."""
    started: list[Daemon] = []

    def start(name: str, argv: list[str], **kw: Any) -> Daemon:
        started.append(_start_daemon(name, argv, tmp_path, **kw))
        return started[-1]

    yield start
    for daemon in reversed(started):
        daemon.stop()


def _rmw_key(topic: str, typename: str, hash_part: str | None = None) -> str:
    pkg, kind, name = typename.split("/")
    digest = hash_part or types.type_hash(typename)
    return f"0/{topic.strip('/')}/{pkg}::{kind}::dds_::{name}_/{digest}"


@pytest.fixture(scope="session")
def rmw_key() -> Callable[..., str]:
    """`rmw_key(topic, typename, hash_part=None)`: rmw_zenoh's data key (domain 0) as the facts
    (facts/autoware.md) spell it, written out here rather than taken from the bridge."""
    return _rmw_key


ROS1_PYTHON = "/usr/bin/python3"  # Debian's python3-rospy is for the system Python
ROS1_LISTENER = ROOT / "tests" / "drivers" / "autoware" / "ros1" / "listener.py"
ROS1_MSG_DIR = ROOT / "drivers" / "autoware" / "ros1"


def _need_ros1() -> str:
    """rosmaster's path, or skip (fail in CI: .ci/run installs ros-core and python3-rospy)."""
    tool = shutil.which("rosmaster")
    ok = tool is not None and subprocess.run(
        [ROS1_PYTHON, "-c", "import rospy, genpy"], capture_output=True, check=False
    ).returncode == 0
    if not ok:
        if os.environ.get("CI"):
            pytest.fail("no ROS 1 in CI: .ci/run must install ros-core and python3-rospy")
        pytest.skip("no ROS 1 master here: apt-get install ros-core python3-rospy")
    assert tool is not None
    return tool


@dataclass
class Ros1Master:
    uri: str
    home: Path

    def env(self) -> dict[str, str]:
        return {**os.environ, "ROS_MASTER_URI": self.uri, "ROS_IP": "127.0.0.1",
                "ROS_HOME": str(self.home), "ROS_LOG_DIR": str(self.home)}


MASTER_URI = re.compile(r"Master initialized: port\[\d+\], uri\[(http://[^\]]+)\]")


def _master_uri(log: Path) -> str | None:
    """The URI a rosmaster bound, from its master.log ("Master initialized: port[0],
    uri[http://127.0.0.1:PORT/]", rosmaster/master.py); None until it has written it."""
    try:
        match = MASTER_URI.search(log.read_text(errors="replace"))
    except FileNotFoundError:
        return None
    return match.group(1).rstrip("/") if match else None


@pytest.fixture
def rosmaster(tmp_path: Path) -> Iterator[Ros1Master]:
    """A real ROS 1 master (rosmaster --core) on a loopback port it bound itself (-p 0), up
    when yielded; its URI is read from what it logged (ROS_LOG_DIR/master.log)."""
    tool = _need_ros1()
    home = tmp_path / "ros"
    home.mkdir()
    env = {k: v for k, v in Ros1Master("", home).env().items() if k != "ROS_MASTER_URI"}
    proc = subprocess.Popen([tool, "--core", "-p", "0"], env=env,
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        assert _wait_until(lambda: _master_uri(home / "master.log") is not None
                           or proc.poll() is not None, 30.0), "rosmaster logged no URI"
        uri = _master_uri(home / "master.log")
        assert uri is not None, f"rosmaster exited with {proc.returncode} before binding"
        master = Ros1Master(uri, home)

        def answers() -> bool:
            try:
                return xmlrpc.client.ServerProxy(master.uri).getPid("/test")[0] == 1
            except OSError:
                return False

        assert _wait_until(answers, 30.0), f"rosmaster did not come up on {master.uri}"
        yield master
    finally:
        proc.terminate()
        proc.wait(timeout=30)


class Ros1Listener:
    """A rospy subscriber of autoware_msgs/LaneArray (or std_msgs/String) in its own process
    (see listener.py)."""

    def __init__(self, master: Ros1Master, topic: str, string: bool = False) -> None:
        self.proc = subprocess.Popen(
            [ROS1_PYTHON, str(ROS1_LISTENER), "--msg-dir", str(ROS1_MSG_DIR), "--topic", topic,
             *(["--string"] if string else [])],
            env=master.env(), stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True)
        self.lines: queue.Queue[str] = queue.Queue()
        assert self.proc.stdout is not None
        threading.Thread(target=lambda: [self.lines.put(x) for x in self.proc.stdout],
                         daemon=True).start()
        self.hello = self.next(60.0)

    def next(self, timeout: float = 30.0) -> dict[str, Any]:
        """The next line the listener printed (a received LaneArray after the hello)."""
        return dict(json.loads(self.lines.get(timeout=timeout)))

    def close(self) -> None:
        assert self.proc.stdin is not None
        self.proc.stdin.close()
        try:
            self.proc.wait(timeout=30)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait()


@pytest.fixture
def ros1_listener(rosmaster: Ros1Master) -> Iterator[Callable[..., Ros1Listener]]:
    """`ros1_listener(topic, string=False)`: starts a rospy subscriber (LaneArray, or
    std_msgs/String) on the fixture's master."""
    started: list[Ros1Listener] = []

    def start(topic: str = "/based/lane_waypoints_raw", string: bool = False) -> Ros1Listener:
        started.append(Ros1Listener(rosmaster, topic, string))
        return started[-1]

    yield start
    for listener in started:
        listener.close()
