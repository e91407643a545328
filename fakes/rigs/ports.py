"""Loopback ports for rigs, the demo, benches and tests, without a race: whoever listens binds
port 0 itself and says what it got; nothing hands a probed port number to another process.

Never bind port 0, close and hand the number on (a race with every ephemeral port the host
opens meanwhile; tests/fakes/rigs/test_ports.py fails on any such helper in the repository).
Instead:

- a daemon (`smdt cloud|rsu|cav`, the fake radios, the demo's world): give port 0 in its config
  (``tcp/127.0.0.1:0``, ``http.port: 0``, ``metrics_port: 0``, ``msop_port: 0``) and start it
  with `start_daemon` (or set ``RUNTIME_DIRECTORY`` with `runtime_env` and call `wait_ports`):
  the daemon writes ``$RUNTIME_DIRECTORY/ports.json`` (smdt.bound_ports) once it has bound;
- a zenoh session in this process: `listening_session()` -> (session, its bound locator);
- an HTTP app in this process: `HttpThread(app).start()` -> ``.port`` / ``.url``;
- a port where nothing answers (a refused connect): `refusing_port()` holds it bound, unlistened;
- a plain socket: bind ``("127.0.0.1", 0)`` and read ``getsockname()`` on the same socket.
"""

from __future__ import annotations

import contextlib
import os
import socket
import subprocess
import sys
import threading
import time
from collections.abc import Iterable, Iterator, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import uvicorn
import zenoh

from smdt.bound_ports import RUNTIME_ENV, listen_tcp, read_ports
from smdt.config import ZenohConfig
from smdt.transport import listen_locators, open_session

ANY_PORT = "tcp/127.0.0.1:0"


def runtime_env(folder: Path) -> dict[str, str]:
    """The environment entry that makes a daemon report its ports in `folder`/ports.json."""
    folder.mkdir(parents=True, exist_ok=True)
    return {RUNTIME_ENV: str(folder)}


def wait_ports(folder: Path, proc: subprocess.Popen[Any] | None = None, *,
               timeout: float = 60.0, need: Iterable[str] = (),
               log: Path | None = None) -> dict[str, int | str]:
    """Block until `folder`/ports.json exists (and names every key of `need`); RuntimeError if
    the process exits first or the time runs out (with the end of `log`, if given)."""
    need = tuple(need)
    deadline = time.monotonic() + timeout
    while True:
        ports = read_ports(folder)
        if ports is not None and all(k in ports for k in need):
            return ports
        why = None
        if proc is not None and proc.poll() is not None:
            why = f"exited with {proc.returncode} before reporting its ports"
        elif time.monotonic() > deadline:
            why = f"reported no ports ({', '.join(need) or 'any'}) within {timeout:.0f} s"
        if why is not None:
            tail = ""
            if log is not None and log.exists():
                tail = "\n" + "\n".join(log.read_text(errors="replace").splitlines()[-30:])
            raise RuntimeError(f"{folder.name}: {why}{tail}")
        time.sleep(0.02)


@dataclass
class Daemon:
    """A `python -m ...` process started by `start_daemon`, with the ports it reported."""

    name: str
    proc: subprocess.Popen[bytes]
    ports: dict[str, int | str]
    log: Path
    folder: Path = field(repr=False)

    def stop(self, timeout: float = 15.0) -> int:
        """SIGTERM, then a kill after `timeout`; the exit code."""
        if self.proc.poll() is None:
            self.proc.terminate()
            try:
                self.proc.wait(timeout)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait()
        return int(self.proc.returncode)


def start_daemon(name: str, argv: list[str], workdir: Path, *, need: Iterable[str] = (),
                 timeout: float = 60.0, env: Mapping[str, str] | None = None) -> Daemon:
    """Start `python -m argv...` with its runtime folder under `workdir`/name and wait until it
    reports its ports (configure them as 0). Its output goes to `workdir`/name.log."""
    folder = workdir / f"{name}.run"
    log = workdir / f"{name}.log"
    full_env = {**os.environ, "PYTHONUNBUFFERED": "1", **(env or {}), **runtime_env(folder)}
    with log.open("wb") as out:
        proc = subprocess.Popen([sys.executable, "-m", *argv], stdout=out,
                                stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL, env=full_env)
    try:
        ports = wait_ports(folder, proc, timeout=timeout, need=need, log=log)
    except BaseException:
        proc.kill()
        proc.wait()
        raise
    return Daemon(name, proc, ports, log, folder)


def listening_session(mode: str = "peer", **cfg: Any) -> tuple[zenoh.Session, str]:
    """A zenoh router or peer session listening on loopback port 0, and the locator it bound."""
    session = open_session(ZenohConfig(mode=mode, listen=[ANY_PORT], **cfg))  # type: ignore[arg-type]
    try:
        return session, listen_locators(session, mode)[0]
    except BaseException:
        session.close()
        raise


@contextlib.contextmanager
def refusing_port() -> Iterator[int]:
    """A loopback TCP port held bound but not listening: connects to it are refused, and no
    other socket can take it while the block runs."""
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as sock:
        sock.bind(("127.0.0.1", 0))
        yield int(sock.getsockname()[1])


class HttpThread:
    """An ASGI app served by uvicorn on a thread, on a socket bound here (port 0 by default)."""

    def __init__(self, app: Any, host: str = "127.0.0.1", port: int = 0,
                 name: str = "http", ssl: dict[str, str] | None = None) -> None:
        """`ssl`: uvicorn's ssl options (ssl_certfile, ssl_keyfile) to serve HTTPS."""
        self.sock = listen_tcp(host, port)
        self.host, self.port = host, int(self.sock.getsockname()[1])
        self.url = f"{'https' if ssl else 'http'}://{host}:{self.port}"
        self.server = uvicorn.Server(uvicorn.Config(app, log_level="warning", lifespan="off",
                                                    **(ssl or {})))
        self._thread = threading.Thread(target=self.server.run, kwargs={"sockets": [self.sock]},
                                        name=name, daemon=True)

    def start(self, timeout: float = 15.0) -> HttpThread:
        self._thread.start()
        deadline = time.monotonic() + timeout
        while not self.server.started:
            if time.monotonic() > deadline or not self._thread.is_alive():
                self.stop()
                raise RuntimeError(f"HTTP server on {self.url} did not start")
            self._thread.join(0.01)
        return self

    @property
    def alive(self) -> bool:
        return self._thread.is_alive()

    def stop(self) -> None:
        self.server.should_exit = True
        if self._thread.is_alive():
            self._thread.join(timeout=5.0)
        self.sock.close()
