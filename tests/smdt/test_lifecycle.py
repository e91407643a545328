"""Daemon lifecycle: sd_notify over a real unix datagram socket, watchdog pacing, signals, logs."""

from __future__ import annotations

import contextlib
import json
import logging
import os
import signal
import socket
import subprocess
import sys
import textwrap
import threading
import time
from pathlib import Path

import pytest

from smdt.lifecycle import Closers, Lifecycle
from smdt.logs import EveryMinute, JsonLines
from smdt.sdnotify import Notifier


@pytest.fixture
def notify_socket(tmp_path: Path):
    path = tmp_path / "notify.sock"
    sock = socket.socket(socket.AF_UNIX, socket.SOCK_DGRAM)
    sock.bind(str(path))
    sock.settimeout(5)
    yield str(path), sock
    sock.close()


def receive(sock: socket.socket) -> dict[str, str]:
    data = sock.recv(4096).decode()
    return dict(line.split("=", 1) for line in data.splitlines())


def test_notifier_sends_ready_watchdog_stopping(notify_socket) -> None:
    path, sock = notify_socket
    n = Notifier(env={"NOTIFY_SOCKET": path, "WATCHDOG_USEC": "2000000"})
    assert n.enabled
    assert n.watchdog_s == 2.0
    assert n.ready("serving 3 RSUs")
    assert receive(sock) == {"READY": "1", "STATUS": "serving 3 RSUs"}
    assert n.watchdog()
    assert receive(sock) == {"WATCHDOG": "1"}
    assert n.stopping()
    assert receive(sock) == {"STOPPING": "1"}
    n.close()


def test_abstract_namespace_socket() -> None:
    name = f"smdt-test-{os.getpid()}-{time.monotonic_ns()}"
    sock = socket.socket(socket.AF_UNIX, socket.SOCK_DGRAM)
    sock.bind("\0" + name)
    sock.settimeout(5)
    try:
        n = Notifier(env={"NOTIFY_SOCKET": "@" + name})
        assert n.ready()
        assert receive(sock)["READY"] == "1"
    finally:
        sock.close()


def test_without_notify_socket_it_is_a_no_op() -> None:
    n = Notifier(env={})
    assert not n.enabled
    assert not n.ready()
    assert n.watchdog_s is None


def test_watchdog_for_another_pid_is_ignored() -> None:
    n = Notifier(env={"WATCHDOG_USEC": "1000000", "WATCHDOG_PID": "1"})
    assert n.watchdog_s is None


def test_pings_stop_when_the_loop_stalls(notify_socket) -> None:
    path, sock = notify_socket
    sock.settimeout(0.05)
    life = Lifecycle("t", Notifier(env={"NOTIFY_SOCKET": path, "WATCHDOG_USEC": "100000"}))
    stall = threading.Event()
    release = threading.Event()

    def step(_now: float) -> None:
        if stall.is_set():
            release.wait(5)

    life.ready()
    runner = threading.Thread(target=life.run, args=(step, 0.01), daemon=True)
    runner.start()

    def count_pings(seconds: float) -> int:
        pings, end = 0, time.monotonic() + seconds
        while time.monotonic() < end:
            with contextlib.suppress(TimeoutError):
                pings += receive(sock).get("WATCHDOG") == "1"
        return pings

    assert count_pings(0.5) >= 4  # every 50 ms while the loop runs
    stall.set()
    time.sleep(0.1)  # let the loop enter the stalled step; drain pings sent before it
    count_pings(0.1)
    assert count_pings(0.6) == 0
    release.set()
    stall.clear()
    assert count_pings(0.5) >= 4
    life.stop.set()
    runner.join(2)


def test_closers_close_last_opened_first_and_reach_every_part(caplog) -> None:
    closed: list[str] = []
    closers = Closers("node")
    closers.push("session", lambda: closed.append("session"))

    def broken() -> None:
        closed.append("bridge")
        raise OSError("already gone")

    closers.push("bridge", broken)
    closers.push("worker", lambda: closed.append("worker"))
    with caplog.at_level(logging.ERROR, logger="smdt.lifecycle"):
        closers.close()
    assert closed == ["worker", "bridge", "session"]
    assert "node: closing bridge failed" in caplog.text
    closers.close()  # each part is closed once
    assert closed == ["worker", "bridge", "session"]


def test_sigterm_drains_and_exits_zero(tmp_path: Path) -> None:
    sock_path = tmp_path / "n.sock"
    sock = socket.socket(socket.AF_UNIX, socket.SOCK_DGRAM)
    sock.bind(str(sock_path))
    sock.settimeout(10)
    script = textwrap.dedent(
        """
        from smdt.lifecycle import Lifecycle
        life = Lifecycle("child")
        life.install_signal_handlers()
        life.ready()
        life.run(lambda now: None, 0.01)
        life.shutdown()
        """
    )
    proc = subprocess.Popen(
        [sys.executable, "-c", script], env={**os.environ, "NOTIFY_SOCKET": str(sock_path)}
    )
    try:
        assert receive(sock)["READY"] == "1"
        proc.send_signal(signal.SIGTERM)
        assert receive(sock)["STOPPING"] == "1"
        assert proc.wait(10) == 0
    finally:
        proc.kill()
        sock.close()


def test_json_lines_formatter() -> None:
    record = logging.makeLogRecord(
        {"name": "smdt.cloud", "levelname": "WARNING", "msg": "bad message from %s",
         "args": ("rsu-1",), "src": "rsu-1", "field": "objects[0].x"}
    )
    line = json.loads(JsonLines().format(record))
    assert line["msg"] == "bad message from rsu-1"
    assert line["level"] == "warning"
    assert line["src"] == "rsu-1"
    assert line["field"] == "objects[0].x"


def test_every_minute_rate_limit() -> None:
    gate = EveryMinute(60)
    assert gate.allow("rsu-1", now=0)
    assert not gate.allow("rsu-1", now=30)
    assert gate.allow("rsu-2", now=30)
    assert gate.allow("rsu-1", now=61)
