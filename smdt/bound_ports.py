"""The ports a daemon bound, told to whoever started it: no port is ever picked by binding 0,
closing and handing the number on (another process may take it in between).

A daemon binds what its config names, or port 0, and then reports what it got, two ways:
- sd_notify ``STATUS=ports name=value ...`` (what `systemctl status` shows), and
- ``$RUNTIME_DIRECTORY/ports.json`` (systemd's ``RuntimeDirectory=``; the first path when it
  lists several), written atomically (temp file + rename), so a reader sees all or nothing.

A server in this process binds with `listen_tcp` (port 0 allowed), serves that socket and
reports ``getsockname()``'s port. A supervisor (the demo, the rigs, tests) reads the file with
`read_ports`; the fakes' helper `smdt.fakes.rigs.ports.wait_ports` waits for it beside the
process.
"""

from __future__ import annotations

import json
import os
import socket
import tempfile
from collections.abc import Mapping
from pathlib import Path
from urllib.parse import urlsplit

from smdt.sdnotify import Notifier

RUNTIME_ENV = "RUNTIME_DIRECTORY"
PORTS_FILE = "ports.json"

Bound = Mapping[str, int | str]


def listen_tcp(host: str, port: int, backlog: int = 128) -> socket.socket:
    """A TCP socket bound to host:port (0: the kernel picks) and listening, for a server
    (uvicorn's ``sockets=``) to serve; its ``getsockname()[1]`` is the port to report. The
    OSError of a failed bind (EADDRINUSE, ...) is raised with the socket closed."""
    family = socket.AF_INET6 if ":" in host else socket.AF_INET
    sock = socket.socket(family, socket.SOCK_STREAM)
    try:
        sock.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        sock.bind((host, port))
        sock.listen(backlog)
    except BaseException:
        sock.close()
        raise
    return sock


def runtime_dir(env: Mapping[str, str] | None = None) -> Path | None:
    """The daemon's runtime folder from $RUNTIME_DIRECTORY (None when not set)."""
    value = (os.environ if env is None else env).get(RUNTIME_ENV, "")
    first = value.split(":", 1)[0]
    return Path(first) if first else None


def status_line(ports: Bound) -> str:
    return "ports " + " ".join(f"{k}={v}" for k, v in ports.items())


def write_ports(folder: Path, ports: Bound) -> Path:
    """ports.json in `folder`, replaced atomically; returns its path."""
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / PORTS_FILE
    fd, tmp = tempfile.mkstemp(prefix=".ports-", suffix=".json", dir=folder)
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as out:
            json.dump(dict(ports), out, sort_keys=True)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return path


def report_ports(ports: Bound, notifier: Notifier | None = None,
                 env: Mapping[str, str] | None = None) -> Path | None:
    """Tell the supervisor what was bound: STATUS= (when under systemd) and ports.json (when
    $RUNTIME_DIRECTORY is set); the file's path, or None without a runtime folder."""
    if notifier is not None:
        notifier.status(status_line(ports))
    folder = runtime_dir(env)
    return write_ports(folder, ports) if folder is not None else None


def read_ports(folder: Path) -> dict[str, int | str] | None:
    """What a daemon reported in `folder`/ports.json; None until it has written it."""
    try:
        text = (folder / PORTS_FILE).read_text(encoding="utf-8")
    except FileNotFoundError:
        return None
    data = json.loads(text)
    if not isinstance(data, dict):
        raise ValueError(f"{folder / PORTS_FILE}: expected a JSON object, "
                         f"got {type(data).__name__}")
    return data


def port_of(address: str) -> int:
    """The port of 'tcp/127.0.0.1:7447', 'http://h:8080/x' or 'h:8080'."""
    if "://" in address:
        port = urlsplit(address).port
        if port is None:
            raise ValueError(f"{address!r} names no port")
        return port
    hostport = address.split("/", 1)[1] if "/" in address else address
    return int(hostport.split("#", 1)[0].split("?", 1)[0].rpartition(":")[2])


def parse_status(text: str) -> dict[str, str] | None:
    """The ports of a ``STATUS=ports name=value ...`` text (`status_line`); None for another
    status."""
    if not text.startswith("ports"):
        return None
    return dict(item.split("=", 1) for item in text[len("ports"):].split() if "=" in item)
