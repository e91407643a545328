"""Daemon lifecycle shared by cloud, RSU and CAV: signals, sd_notify, watchdog, metrics endpoint,
and `Closers`, which a node uses to close what it opened.

The main loop calls `alive()` once per iteration; only then is WATCHDOG sent, so a stalled
loop stops the pings and systemd restarts the unit. READY is sent by the daemon itself once it
is really serving (`ready()`), never at start-up.
"""

from __future__ import annotations

import logging
import signal
import threading
import time
from collections.abc import Callable
from types import FrameType

from prometheus_client import CollectorRegistry, start_http_server

from smdt.bound_ports import Bound, report_ports, status_line
from smdt.sdnotify import Notifier

log = logging.getLogger(__name__)


class Lifecycle:
    """Stop flag set by SIGTERM/SIGINT, READY/STOPPING notifications and watchdog pacing."""

    def __init__(self, name: str, notifier: Notifier | None = None) -> None:
        self.name = name
        self.notifier = notifier or Notifier()
        self.stop = threading.Event()
        self._last_ping = 0.0
        self._ready = False

    def install_signal_handlers(self) -> None:
        """Call from the main thread: SIGTERM and SIGINT ask the loop to drain and exit."""
        signal.signal(signal.SIGTERM, self._on_signal)
        signal.signal(signal.SIGINT, self._on_signal)

    def _on_signal(self, signum: int, _frame: FrameType | None) -> None:
        log.info("%s: received %s, stopping", self.name, signal.Signals(signum).name)
        self.stop.set()

    def ready(self, status: str = "serving") -> None:
        if not self._ready:
            self._ready = True
            self.notifier.ready(status)
            log.info("%s: ready (%s)", self.name, status)

    def alive(self, now: float | None = None) -> None:
        """Called by the main loop each iteration: pings the watchdog at half its interval."""
        interval = self.notifier.watchdog_s
        if interval is None or not self._ready:
            return
        now = time.monotonic() if now is None else now
        if now - self._last_ping >= interval / 2:
            self._last_ping = now
            self.notifier.watchdog()

    def status(self, text: str) -> None:
        self.notifier.status(text)

    def bound(self, ports: Bound) -> None:
        """Report the ports this daemon bound (STATUS= and $RUNTIME_DIRECTORY/ports.json)."""
        where = report_ports(ports, self.notifier)
        log.info("%s: bound %s%s", self.name, status_line(ports)[6:],
                 f" (reported in {where})" if where else "")

    def run(self, step: Callable[[float], None], period_s: float) -> None:
        """Call `step(monotonic_now)` every `period_s` until stopped; `alive()` after each step."""
        next_at = time.monotonic()
        while not self.stop.is_set():
            now = time.monotonic()
            step(now)
            self.alive(time.monotonic())
            next_at += period_s
            delay = next_at - time.monotonic()
            if delay < 0:  # overran: do not try to catch up with a burst
                next_at = time.monotonic()
                delay = 0.0
            self.stop.wait(delay)

    def shutdown(self) -> None:
        self.notifier.stopping()
        log.info("%s: stopped", self.name)
        self.notifier.close()


class Closers:
    """What a node opened, closed last opened first; a close that fails is logged, the rest run."""

    def __init__(self, name: str) -> None:
        self.name = name
        self._stack: list[tuple[str, Callable[[], object]]] = []

    def push(self, what: str, close: Callable[[], object]) -> None:
        self._stack.append((what, close))

    def close(self) -> None:
        while self._stack:
            what, close = self._stack.pop()
            try:
                close()
            except Exception:  # closing must reach every part
                log.exception("%s: closing %s failed", self.name, what)


def start_metrics(port: int | None, registry: CollectorRegistry,
                  host: str = "127.0.0.1") -> int | None:
    """Serve Prometheus metrics of `registry` on host:port in a background thread; the port
    it bound (port 0: the one the kernel gave), or None when no port is configured."""
    if port is None:
        return None
    server, _thread = start_http_server(port, addr=host, registry=registry)
    bound = int(server.server_address[1])
    log.info("metrics on http://%s:%d/metrics", host, bound)
    return bound
