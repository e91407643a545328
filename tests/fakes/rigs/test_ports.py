"""The race-free port helpers: a daemon binds port 0 and reports what it got (ports.json in its
runtime folder); a zenoh session's bound locator from its admin space; an in-process HTTP app
on a socket bound here; a port that refuses connections while it is held."""

from __future__ import annotations

import ast
import os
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


# ---- the guard: no helper anywhere picks a port by binding 0, closing and handing it on ----

SKIP_DIRS = {"__pycache__", "node_modules", "build", "dist"}
OLD_NAME = "free" + "_port"  # spelled so that this file does not match itself


def _binds_port_0(node: ast.AST) -> str | None:
    """The receiver of a ``X.bind((host, 0))`` call (as source), else None."""
    if not (isinstance(node, ast.Call) and isinstance(node.func, ast.Attribute)
            and node.func.attr == "bind" and len(node.args) == 1):
        return None
    address = node.args[0]
    if (isinstance(address, ast.Tuple) and len(address.elts) >= 2
            and isinstance(address.elts[1], ast.Constant) and address.elts[1].value == 0):
        return ast.unparse(node.func.value)
    return None


def _inside(node: ast.AST, block: ast.With) -> bool:
    return any(node is sub for stmt in block.body for sub in ast.walk(stmt))


def racy_helpers(source: str, name: str = "<source>") -> list[str]:
    """Functions of `source` that bind a socket to port 0 and let the port out after the
    socket is closed: a value returned (a return leaves the socket's `with` and closes it) or
    yielded outside that `with`, or returned from a function that calls ``.close()`` on it."""
    found = []
    for fn in ast.walk(ast.parse(source, name)):
        if not isinstance(fn, ast.FunctionDef | ast.AsyncFunctionDef):
            continue
        nodes = list(ast.walk(fn))
        bound = {r for n in nodes if (r := _binds_port_0(n)) is not None}
        if not bound:
            continue
        returns = [n for n in nodes if isinstance(n, ast.Return) and n.value is not None]
        yields = [n for n in nodes if isinstance(n, ast.Yield | ast.YieldFrom)]
        handlers = [n for n in nodes if isinstance(n, ast.ExceptHandler)]
        for sock in bound:
            withs = [w for w in nodes if isinstance(w, ast.With | ast.AsyncWith) and any(
                item.optional_vars is not None and ast.unparse(item.optional_vars) == sock
                for item in w.items)]
            closes = [n for n in nodes if isinstance(n, ast.Call)
                      and isinstance(n.func, ast.Attribute) and n.func.attr == "close"
                      and ast.unparse(n.func.value) == sock
                      and not any(_inside(n, h) for h in handlers)]  # type: ignore[arg-type]
            racy = (bool(withs) and (bool(returns) or any(
                        not any(_inside(y, w) for w in withs) for y in yields))) \
                or (bool(closes) and bool(returns or yields))
            if racy:
                found.append(f"{name}:{fn.lineno} {fn.name}() binds {sock} to port 0, "
                             f"closes it and hands the port on")
    return found


def _repo_files(suffix: str) -> list[Path]:
    out = []
    for folder, dirs, files in os.walk(ROOT):
        dirs[:] = [d for d in dirs if not d.startswith(".") and d not in SKIP_DIRS
                   and not d.endswith(".egg-info")]
        out += [Path(folder) / f for f in files if f.endswith(suffix)]
    return sorted(out)


def test_the_guard_catches_bind_0_close_return_helpers() -> None:
    racy = '''
def a():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    return port

def b(kind):
    s = socket.socket(socket.AF_INET, kind)
    s.bind(("", 0))
    port = s.getsockname()[1]
    s.close()
    return port

def c():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]
'''
    held = '''
@contextlib.contextmanager
def held():
    with socket.socket() as sock:
        sock.bind(("127.0.0.1", 0))
        yield sock.getsockname()[1]

def server(host, port):
    sock = socket.socket()
    try:
        sock.bind((host, port))
    except OSError:
        sock.close()
        raise
    return sock

class Held:
    def __init__(self):
        self.sock = socket.socket()
        self.sock.bind(("127.0.0.1", 0))
    def stop(self):
        self.sock.close()
'''
    assert [line.split()[1] for line in racy_helpers(racy)] == ["a()", "b()", "c()"]
    assert racy_helpers(held) == []


def test_no_file_in_the_repository_picks_a_port_by_binding_0_and_closing() -> None:
    """Issue 14: whoever listens binds port 0 itself and reports what it got; no helper binds
    0, closes and hands the number on (the old helper of that name is gone too)."""
    this = Path(__file__).resolve()
    found, named = [], []
    for path in _repo_files(".py"):
        if path.resolve() == this:
            continue
        name, text = str(path.relative_to(ROOT)), path.read_text(encoding="utf-8")
        if "bind" in text:
            found += racy_helpers(text, name)
        named += [f"{name}:{n}" for n, line in enumerate(text.splitlines(), 1)
                  if OLD_NAME in line]
    assert found == [], "\n".join(found)
    assert named == [], f"{OLD_NAME} is gone: use smdt.fakes.rigs.ports instead\n" + \
        "\n".join(named)
