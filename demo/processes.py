"""The demo's process supervisor: every part is its own OS process with its own NOTIFY_SOCKET
(a real unix datagram socket, as systemd gives a Type=notify unit), so "ready" means what
systemd would see; logs go to one file per process; stop is SIGTERM, then a kill."""

from __future__ import annotations

import contextlib
import os
import signal
import socket
import subprocess
import sys
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, BinaryIO

from smdt.errors import SmdtError

WATCHDOG_USEC = 10_000_000  # the units' WatchdogSec order of magnitude: pings every 5 s
STOP_S = 15.0


class DemoError(SmdtError, RuntimeError):
    """A part of the demo did not start, or the case could not be run."""


@dataclass
class Child:
    name: str
    proc: subprocess.Popen[bytes]
    log: Path
    notices: list[str] = field(default_factory=list)
    ready: threading.Event = field(default_factory=threading.Event)
    started: float = field(default_factory=time.monotonic)
    ready_after_s: float | None = None
    argv: list[str] = field(default_factory=list)
    spawn_kw: dict[str, Any] = field(default_factory=dict, repr=False)

    def tail(self, lines: int = 25) -> str:
        try:
            text = self.log.read_text(encoding="utf-8", errors="replace")
        except OSError:
            return ""
        return "\n".join(text.splitlines()[-lines:])

    def cpu_s(self) -> float | None:
        """CPU seconds (user + system) the process has used so far (Linux /proc)."""
        try:
            fields = Path(f"/proc/{self.proc.pid}/stat").read_text().rsplit(")", 1)[1].split()
        except (OSError, IndexError):
            return None
        return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")

    def count(self, key: str) -> int:
        return sum(1 for n in list(self.notices) if f"{key}=1" in n.split("\n"))


class Supervisor:
    def __init__(self, logs: Path, sockets: Path) -> None:
        self.logs, self.sockets = logs, sockets
        logs.mkdir(parents=True, exist_ok=True)
        self.children: dict[str, Child] = {}
        self._socks: list[socket.socket] = []

    def spawn(self, name: str, argv: list[str], *, on_line: Callable[[str], None] | None = None,
              notify: bool = True, nice: int = 0, env: dict[str, str] | None = None,
              append: bool = False) -> Child:
        """Start `python -m argv...`; with `on_line`, stdout also goes line by line to it (and
        stdin is a pipe the caller may write to); `nice` lowers its scheduling priority; `env`
        adds to the environment (e.g. RUNTIME_DIRECTORY); `append` keeps the log of a part
        started before under the same name (a restart)."""
        spawn_kw = {"on_line": on_line, "notify": notify, "nice": nice, "env": env}
        env = {**os.environ, "PYTHONUNBUFFERED": "1", "OPENBLAS_NUM_THREADS": "1",
               "OMP_NUM_THREADS": "1", **(env or {})}
        env.pop("NOTIFY_SOCKET", None)
        sock = None
        if notify:
            path = self.sockets / f"{name}.sock"
            path.unlink(missing_ok=True)
            sock = socket.socket(socket.AF_UNIX, socket.SOCK_DGRAM)
            sock.bind(str(path))
            self._socks.append(sock)
            env.update(NOTIFY_SOCKET=str(path), WATCHDOG_USEC=str(WATCHDOG_USEC))
        log = self.logs / f"{name}.log"
        out = log.open("ab" if append else "wb")
        piped = on_line is not None
        proc = subprocess.Popen([sys.executable, "-m", *argv], env=env,
                                stdout=subprocess.PIPE if piped else out,
                                stderr=subprocess.STDOUT, stdin=subprocess.PIPE if piped else
                                subprocess.DEVNULL)
        if nice:
            # relative to ours, as nice(1) does; 19 is the lowest priority there is
            with contextlib.suppress(ProcessLookupError):  # it may have exited already
                os.setpriority(os.PRIO_PROCESS, proc.pid,
                               min(os.getpriority(os.PRIO_PROCESS, 0) + nice, 19))
        child = self.children[name] = Child(name, proc, log, argv=list(argv), spawn_kw=spawn_kw)
        if sock is not None:
            threading.Thread(target=self._notices, args=(child, sock), daemon=True,
                             name=f"notify-{name}").start()
        if piped:
            assert on_line is not None
            threading.Thread(target=self._lines, args=(child, out, on_line), daemon=True,
                             name=f"stdout-{name}").start()
        else:
            out.close()
        return child

    @staticmethod
    def _notices(child: Child, sock: socket.socket) -> None:
        sock.settimeout(0.5)
        while True:
            try:
                data = sock.recv(4096).decode(errors="replace")
            except TimeoutError:
                if child.proc.poll() is not None:
                    return
                continue
            except OSError:
                return
            child.notices.append(data)
            if "READY=1" in data.split("\n") and not child.ready.is_set():
                child.ready_after_s = time.monotonic() - child.started
                child.ready.set()

    @staticmethod
    def _lines(child: Child, out: BinaryIO, on_line: Callable[[str], None]) -> None:
        assert child.proc.stdout is not None
        with out:
            for raw in child.proc.stdout:
                out.write(raw)
                out.flush()
                on_line(raw.decode(errors="replace").rstrip("\n"))

    def wait_ready(self, names: list[str], timeout: float) -> None:
        """Block until every named child sent READY=1; a DemoError naming the first that died
        or stayed silent, with the end of its log."""
        deadline = time.monotonic() + timeout
        for name in names:
            child = self.children[name]
            while not child.ready.wait(0.1):
                if child.proc.poll() is not None:
                    raise DemoError(f"{name} exited with {child.proc.returncode} before READY:\n"
                                    f"{child.tail()}")
                if time.monotonic() > deadline:
                    raise DemoError(f"{name} sent no READY within {timeout:.0f} s:\n"
                                    f"{child.tail()}")

    def send(self, name: str, line: str) -> None:
        stdin = self.children[name].proc.stdin
        assert stdin is not None
        stdin.write(f"{line}\n".encode())
        stdin.flush()

    def stop(self, names: list[str]) -> dict[str, int | None]:
        """SIGTERM the named children together, wait, kill what is left; their exit codes."""
        for name in names:
            proc = self.children[name].proc
            if proc.poll() is None:
                proc.send_signal(signal.SIGTERM)
        deadline = time.monotonic() + STOP_S
        codes: dict[str, int | None] = {}
        for name in names:
            proc = self.children[name].proc
            try:
                codes[name] = proc.wait(timeout=max(0.1, deadline - time.monotonic()))
            except subprocess.TimeoutExpired:
                proc.kill()
                proc.wait()
                codes[name] = None  # did not stop on SIGTERM
        return codes

    def kill(self, name: str) -> int:
        """SIGKILL one child (a crash: nothing is drained or flushed) and reap it."""
        proc = self.children[name].proc
        if proc.poll() is None:
            proc.send_signal(signal.SIGKILL)
        return proc.wait()

    def restart(self, name: str, argv: list[str] | None = None) -> Child:
        """Start a child that has exited again, as systemd's Restart= would: the same command
        (or `argv`), environment and notify socket, its log continued."""
        old = self.children[name]
        if old.proc.poll() is None:
            raise DemoError(f"{name} still runs (pid {old.proc.pid}): stop or kill it first")
        return self.spawn(name, argv or old.argv, append=True, **old.spawn_kw)

    def close(self) -> None:
        running = [n for n, c in self.children.items() if c.proc.poll() is None]
        if running:
            self.stop(running)
        for sock in self._socks:
            sock.close()
