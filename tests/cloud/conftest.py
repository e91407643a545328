"""`smdt cloud` as a real process on loopback (deploy/field.yaml on port 0: the daemon binds
and reports its ports, smdt.fakes.rigs.ports), for the daemon, HTTP guard and contract tests of
this folder."""

from __future__ import annotations

import itertools
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

import pytest
import yaml

from smdt.bound_ports import port_of
from smdt.fakes.rigs.ports import Daemon, start_daemon

ROOT = Path(__file__).resolve().parents[2]
CloudProcess = dict[str, Any]


class _Lines:
    """The daemon's log as lines (read when asked: the process writes it as it goes)."""

    def __init__(self, log: Path) -> None:
        self.log = log

    def __iter__(self) -> Iterator[str]:
        return iter(self.log.read_text(errors="replace").splitlines(keepends=True))


@pytest.fixture
def start_cloud(tmp_path: Path) -> Iterator[Callable[..., CloudProcess]]:
    """A factory: start_cloud(cloud=None, **cloud.http keys) starts one `smdt cloud` (`cloud`:
    more keys of its cloud section) and waits until it reported its bound ports (``"ports"``);
    each is stopped at the end of the test if it still runs."""
    daemons: list[Daemon] = []
    counter = itertools.count()

    def start(cloud: dict[str, Any] | None = None, **http: Any) -> CloudProcess:
        n = next(counter)
        data = yaml.safe_load((ROOT / "deploy" / "field.yaml").read_text())
        data["network"]["net"] = str(ROOT / "deploy" / "field.net.xml")
        data["transport"]["cloud"]["listen"] = ["tcp/127.0.0.1:0"]
        data["cloud"]["http"].update(port=0, **http)
        data["cloud"]["thresholds"].update(accident_persist_s=1.0, event_open_s=0.5)
        data["cloud"].update(cloud or {})
        for cav in data["cavs"]:
            cav["can"]["dbc"] = str(ROOT / "deploy" / "field_vehicle.dbc")
        path = tmp_path / f"field-{n}.yaml"
        path.write_text(yaml.safe_dump(data))
        daemon = start_daemon(f"cloud-{n}", ["smdt.cli", "cloud", "--config", str(path)],
                              tmp_path, need=("zenoh", "http"))
        daemons.append(daemon)
        zenoh_at, port = str(daemon.ports["zenoh"]), int(daemon.ports["http"])
        assert port_of(zenoh_at) != 0
        assert port != 0
        return {"zenoh": zenoh_at, "http": f"http://127.0.0.1:{port}", "port": port,
                "proc": daemon.proc, "log": daemon.log, "lines": _Lines(daemon.log),
                "ports": daemon.ports}

    yield start
    for daemon in reversed(daemons):
        daemon.stop()


@pytest.fixture
def cloud(start_cloud: Callable[..., CloudProcess]) -> CloudProcess:
    """One `smdt cloud` with deploy/field.yaml's HTTP settings."""
    return start_cloud()
