"""Active probes per radio: `GET /healthz` on the cloud through that link, at a sub-second interval.

Each probe is a fresh connection (it measures the path, not a pooled socket), leaves by the
link's own interface (links.interface), and runs on a
worker, so a probe that hangs until its timeout does not delay the next one: a dead link is
seen `probe_timeout_s + (down_count - 1) * probe_interval_s` after it died. Results go to a
queue the daemon's loop drains into the link trackers.
"""

from __future__ import annotations

import math
import queue
import threading
import time
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass

import requests

from smdt.agents.cav.links.interface import http_session
from smdt.config import LinkConfig

HEALTH_PATH = "/healthz"


@dataclass(frozen=True)
class ProbeResult:
    link: str
    sent_at: float  # monotonic
    rtt_ms: float | None  # None: lost (timeout, refused, reset, non-2xx)
    error: str = ""


def http_probe(url: str, timeout_s: float,
               session: requests.Session | None = None) -> tuple[float | None, str]:
    """One GET (through SESSION: the link's interface); (RTT in ms or None, why it failed)."""
    t0 = time.perf_counter()
    get = session.get if session is not None else requests.get
    try:
        resp = get(url, timeout=(timeout_s, timeout_s), headers={"Connection": "close"})
    except requests.RequestException as err:
        return None, type(err).__name__
    rtt = (time.perf_counter() - t0) * 1e3
    if rtt > timeout_s * 1e3:
        return None, "late"
    if not 200 <= resp.status_code < 300:
        return None, f"HTTP {resp.status_code}"
    return rtt, ""


class Prober:
    """One scheduling thread and a small worker pool per link."""

    def __init__(self, links: list[LinkConfig], results: queue.SimpleQueue[ProbeResult], *,
                 probe: Callable[[str, float], tuple[float | None, str]] | None = None,
                 clock: Callable[[], float] = time.monotonic) -> None:
        self.links = links
        self.results = results
        # by default each link probes through its own interface (links.interface)
        self._sessions = ({} if probe is not None
                          else {link.name: http_session(link) for link in links})
        self.probe = probe
        self.clock = clock
        self._stop = threading.Event()
        self._threads: list[threading.Thread] = []
        self._pools: list[ThreadPoolExecutor] = []

    def start(self) -> None:
        for link in self.links:
            workers = math.ceil(link.probe_timeout_s / link.probe_interval_s) + 1
            pool = ThreadPoolExecutor(max_workers=workers, thread_name_prefix=f"probe-{link.name}")
            self._pools.append(pool)
            t = threading.Thread(target=self._schedule, args=(link, pool),
                                 name=f"probe-{link.name}", daemon=True)
            t.start()
            self._threads.append(t)

    def _schedule(self, link: LinkConfig, pool: ThreadPoolExecutor) -> None:
        url = link.http.rstrip("/") + HEALTH_PATH
        next_at = self.clock()
        while not self._stop.is_set():
            sent_at = self.clock()
            try:
                pool.submit(self._one, link.name, url, link.probe_timeout_s, sent_at)
            except RuntimeError:  # pool shut down
                return
            next_at += link.probe_interval_s
            self._stop.wait(max(0.0, next_at - self.clock()))

    def _one(self, name: str, url: str, timeout_s: float, sent_at: float) -> None:
        if self.probe is not None:
            rtt, error = self.probe(url, timeout_s)
        else:
            rtt, error = http_probe(url, timeout_s, self._sessions[name])
        self.results.put(ProbeResult(name, sent_at, rtt, error))

    def stop(self) -> None:
        self._stop.set()
        for t in self._threads:
            t.join(timeout=2.0)
        for pool in self._pools:
            pool.shutdown(wait=False, cancel_futures=True)
        for session in self._sessions.values():
            session.close()
