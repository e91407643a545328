"""The race-free port helpers: a daemon binds port 0 and reports what it got (ports.json in its
runtime folder); a zenoh session's bound locator from its admin space; an in-process HTTP app
on a socket bound here; a port that refuses connections while it is held."""

from __future__ import annotations

import socket
from pathlib import Path
from typing import Any

import pytest
import requests
import yaml
from fastapi import FastAPI

from smdt.bound_ports import port_of, read_ports
from smdt.config import ZenohConfig
from smdt.fakes.rigs.ports import HttpThread, listening_session, refusing_port, wait_ports
from smdt.transport import open_session

ROOT = Path(__file__).resolve().parents[3]


def test_the_cloud_binds_port_0_and_reports_ports_that_serve(tmp_path: Path,
                                                             start_daemon: Any) -> None:
    data = yaml.safe_load((ROOT / "deploy" / "field.yaml").read_text())
    data["network"]["net"] = str(ROOT / "deploy" / "field.net.xml")
    data["transport"]["cloud"]["listen"] = ["tcp/127.0.0.1:0"]
    data["cloud"]["http"]["port"] = 0
    data["cloud"]["metrics_port"] = 0
    for cav in data["cavs"]:
        cav["can"]["dbc"] = str(ROOT / "deploy" / "field_vehicle.dbc")
    config = tmp_path / "field.yaml"
    config.write_text(yaml.safe_dump(data))
    daemon = start_daemon("cloud", ["smdt.cli", "cloud", "--config", str(config)],
                          need=("zenoh", "http", "metrics"))
    ports = daemon.ports
    assert read_ports(daemon.folder) == ports  # what the file says, whole
    assert str(ports["zenoh"]).startswith("tcp/127.0.0.1:")
    http, metrics = int(ports["http"]), int(ports["metrics"])
    assert 0 not in (port_of(str(ports["zenoh"])), http, metrics)
    health = requests.get(f"http://127.0.0.1:{http}/healthz", timeout=10)
    assert health.status_code in (200, 503)
    assert "smdt_" in requests.get(f"http://127.0.0.1:{metrics}/metrics", timeout=10).text
    # the reported zenoh locator is the router's: a client reaches it
    client = open_session(ZenohConfig(mode="client", connect=[str(ports["zenoh"])]))
    try:
        assert client.info.routers_zid()
    finally:
        client.close()
    assert daemon.stop() == 0


def test_a_daemon_that_dies_before_reporting_is_a_clear_error(tmp_path: Path,
                                                               start_daemon: Any) -> None:
    with pytest.raises(RuntimeError, match="exited with 2 before reporting its ports"):
        start_daemon("cloud", ["smdt.cli", "cloud", "--config", str(tmp_path / "none.yaml")])


def test_waiting_for_ports_that_never_come_times_out(tmp_path: Path) -> None:
    with pytest.raises(RuntimeError, match="reported no ports"):
        wait_ports(tmp_path / "silent", timeout=0.2)


@pytest.mark.parametrize("mode", ["router", "peer"])
def test_a_zenoh_session_on_port_0_knows_its_locator(mode: str) -> None:
    listener, locator = listening_session(mode)
    dialer = open_session(ZenohConfig(mode="peer" if mode == "peer" else "client",
                                      connect=[locator]))
    try:
        assert port_of(locator) != 0
        # the dialer got through to the listener: the listener has a transport to it
        assert dialer.info.zid() in [t.zid for t in listener.info.transports()]
    finally:
        dialer.close()
        listener.close()


def test_an_http_app_on_a_socket_bound_here() -> None:
    app = FastAPI()
    app.get("/x")(lambda: {"ok": True})
    server = HttpThread(app).start()
    try:
        assert server.port != 0
        assert requests.get(f"{server.url}/x", timeout=10).json() == {"ok": True}
    finally:
        server.stop()


def test_a_refusing_port_refuses_and_stays_taken() -> None:
    with refusing_port() as port:
        with pytest.raises(ConnectionRefusedError):
            socket.create_connection(("127.0.0.1", port), timeout=5)
        with socket.socket() as other, pytest.raises(OSError, match="in use"):
            other.bind(("127.0.0.1", port))
