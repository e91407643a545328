"""Fixtures the test folders share: the repository's deploy/ files, the field network and
deployment loaded once per run, loopback zenoh sessions, rmw_zenoh's key format, a polling wait.

Loopback ports: never pick one by binding 0, closing and passing the number on (the old
``free_port``, a race with every ephemeral port the host opens meanwhile). Whoever listens binds
port 0 and says what it got; smdt.fakes.rigs.ports, which the rigs, demo and benches use too:
- a daemon: port 0 in its config, then ``start_daemon(name, argv, tmp_path)`` -> ``.ports``
  (its $RUNTIME_DIRECTORY/ports.json), or the `start_daemon` fixture here (stopped at the end);
- a zenoh session: ``listening_session(mode)`` -> (session, locator), or `zenoh_pair`/`router`;
- an in-process HTTP app: ``HttpThread(app).start().port``;
- a port that refuses connections: ``with refusing_port() as port: ...``.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

import pytest
import zenoh

from smdt.bound_ports import port_of
from smdt.config import Deployment, ZenohConfig, load_deployment
from smdt.drivers.autoware import types
from smdt.fakes.rigs.ports import Daemon, listening_session
from smdt.fakes.rigs.ports import start_daemon as _start_daemon
from smdt.roadnet.net import RoadNet
from smdt.roadnet.sumo import load_roadnet
from smdt.transport import open_session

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
