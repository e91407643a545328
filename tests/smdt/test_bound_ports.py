"""smdt.bound_ports: a daemon's bound ports as STATUS= over a real notify socket and as an
atomically written ports.json in $RUNTIME_DIRECTORY."""

from __future__ import annotations

import socket
from pathlib import Path

import pytest

from smdt.bound_ports import (
    listen_tcp,
    parse_status,
    port_of,
    read_ports,
    report_ports,
    runtime_dir,
    status_line,
)
from smdt.sdnotify import Notifier


def test_report_goes_to_status_and_to_the_runtime_folder(tmp_path: Path) -> None:
    path = tmp_path / "notify.sock"
    with socket.socket(socket.AF_UNIX, socket.SOCK_DGRAM) as sock:
        sock.bind(str(path))
        sock.settimeout(5)
        notifier = Notifier(str(path), env={})
        folder = tmp_path / "run" / "smdt-cloud"
        ports = {"http": 41234, "zenoh": "tcp/127.0.0.1:40001"}
        written = report_ports(ports, notifier, env={"RUNTIME_DIRECTORY": f"{folder}:/other"})
        assert written == folder / "ports.json"
        text = sock.recv(4096).decode()
    assert text == "STATUS=" + status_line(ports)
    assert parse_status(text.removeprefix("STATUS=")) == {"http": "41234",
                                                          "zenoh": "tcp/127.0.0.1:40001"}
    assert read_ports(folder) == ports
    assert not [p for p in folder.iterdir() if p.name != "ports.json"]  # no temp file left
    notifier.close()


def test_without_a_runtime_folder_nothing_is_written(tmp_path: Path) -> None:
    assert runtime_dir({}) is None
    assert report_ports({"http": 1}, None, env={}) is None
    assert read_ports(tmp_path) is None


def test_a_ports_file_that_is_not_an_object_is_an_error(tmp_path: Path) -> None:
    (tmp_path / "ports.json").write_text("[1, 2]")
    with pytest.raises(ValueError, match=r"ports\.json: expected a JSON object"):
        read_ports(tmp_path)


def test_other_statuses_are_not_ports() -> None:
    assert parse_status("serving") is None


@pytest.mark.parametrize(("address", "port"), [
    ("tcp/127.0.0.1:7447", 7447), ("tcp/[::1]:7448", 7448), ("http://h:8080/x", 8080),
    ("127.0.0.1:9", 9), ("tcp/127.0.0.1:0", 0), ("tcp/10.0.0.1:7447#iface=eth0", 7447)])
def test_port_of(address: str, port: int) -> None:
    assert port_of(address) == port


def test_listen_tcp_binds_port_0_and_keeps_it() -> None:
    with listen_tcp("127.0.0.1", 0) as server:
        port = int(server.getsockname()[1])
        assert port != 0
        with socket.create_connection(("127.0.0.1", port), timeout=5):
            conn, _peer = server.accept()  # listening: the connect was queued, not refused
            conn.close()
        # the port stays this socket's while it is open: a second bind of it fails
        with pytest.raises(OSError, match="in use"), listen_tcp("127.0.0.1", port):
            pass
