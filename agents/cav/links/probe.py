"""Active probes per radio: `GET /healthz` on the cloud through that link, at a sub-second interval.

A probe measures the link's round trip, not the cost of opening a connection: each link keeps
its connections to the cloud open (HTTP/1.1 keep-alive) and a probe is one request on one of
them. Opening a connection (TCP connect and, over https, the TLS handshake, resumed from the
link's last TLS session where the server allows: ssl.SSLSocket.session / session_reused) is
timed on its own and reported beside the RTT (`ProbeResult.handshake_ms`), never added to it.
At most one connection per link is being opened at a time; a probe that finds none open waits
for it. Connections leave by the link's own interface and source address (links.interface).

The link policy's timing is unchanged: a probe not answered within `probe_timeout_s` of being
due is reported lost at that moment (whether it waited for a handshake or for its answer), so
a dead link is still seen `probe_timeout_s + (down_count - 1) * probe_interval_s` after it
died. The late answer is still read (up to `SLOW_S`) so that one slow reply does not cost the
connection and the next probes a new handshake; a connection that fails or stays silent that
long is closed. A handshake too may take `SLOW_S`: on a starved host a TLS handshake can take
seconds, and cutting it short would leave the link with no connection at all (every probe then
lost while the host could still answer one on an open connection in time). Results go to a
queue the daemon's loop drains into the link trackers.

Python's http.client and ssl are used directly (not requests) because a probe must know whether
its request opened a connection, and TLS resumption needs the session handed to wrap_socket.
"""

from __future__ import annotations

import contextlib
import heapq
import http.client
import itertools
import math
import queue
import socket
import ssl
import threading
import time
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from urllib.parse import urlsplit

import requests

from smdt.config import LinkConfig

HEALTH_PATH = "/healthz"
SLOW_S = 10.0  # how long a handshake, or a late answer, may take before its connection is dropped


def in_flight(link: LinkConfig) -> int:
    """How many of a link's probes can wait for their answer at once (each until its timeout):
    the open connections it keeps, so that a slow path does not cost handshakes."""
    return math.ceil(link.probe_timeout_s / link.probe_interval_s) + 1
EXPIRED = "expired"  # LinkProbe._take: the probe's deadline passed while it waited


@dataclass(frozen=True)
class ProbeResult:
    link: str
    sent_at: float  # the prober's clock (monotonic)
    rtt_ms: float | None  # None: lost (timeout, refused, reset, non-2xx)
    error: str = ""
    # a connection's opening (TCP + TLS), with the first result posted after it (that of the
    # probe that opened it, unless its deadline posted it lost meanwhile); None: no new one
    handshake_ms: float | None = None
    resumed: bool = False  # that handshake resumed the link's TLS session


def http_probe(url: str, timeout_s: float, session: requests.Session | None = None, *,
               verify: str | bool = True) -> tuple[float | None, str]:
    """One GET on a fresh connection (through SESSION: the link's interface); (RTT in ms or
    None, why it failed). A one-off check; the daemon's probes are `LinkProbe`s."""
    t0 = time.perf_counter()
    get = session.get if session is not None else requests.get
    try:
        resp = get(url, timeout=(timeout_s, timeout_s), headers={"Connection": "close"},
                   verify=verify)
    except requests.RequestException as err:
        return None, type(err).__name__
    rtt = (time.perf_counter() - t0) * 1e3
    if rtt > timeout_s * 1e3:
        return None, "late"
    if not 200 <= resp.status_code < 300:
        return None, f"HTTP {resp.status_code}"
    return rtt, ""


def client_context(verify: str | bool) -> ssl.SSLContext:
    """The TLS client context of a link: the field's CA file, the system's roots (True), or no
    verification (False, as requests' `verify=False`)."""
    if verify is False:
        ctx = ssl.create_default_context()
        ctx.check_hostname = False
        ctx.verify_mode = ssl.CERT_NONE
        return ctx
    return ssl.create_default_context(cafile=verify if isinstance(verify, str) else None)


class _Connection(http.client.HTTPConnection):
    """A keep-alive connection of one link: bound to its interface/source, TLS when the link's
    URL is https, resuming the link's last TLS session."""

    def __init__(self, probe: LinkProbe) -> None:
        super().__init__(probe.host, probe.port, timeout=probe.slow_s)
        self.probe = probe
        self.handshake_ms = math.nan
        self.resumed = False
        self.dialling: socket.socket | None = None
        self.reported = False  # its handshake went out with a probe's result

    def result(self, report: _Report, rtt_ms: float | None, error: str = "") -> None:
        """Post `report` with this connection's handshake, if no result carried it yet (the
        probe that opened it may have been posted lost by its deadline meanwhile)."""
        handshake = None if self.reported else self.handshake_ms
        if report.post(rtt_ms, error, handshake, self.resumed and handshake is not None):
            self.reported = True

    def interrupt(self) -> None:
        """Wake whatever waits on this connection (from another thread): its socket fails."""
        for sock in (self.sock, self.dialling):
            if sock is not None:
                with contextlib.suppress(OSError):
                    sock.shutdown(socket.SHUT_RDWR)

    def connect(self) -> None:
        p = self.probe
        t0 = time.perf_counter()
        family, kind, proto, _, addr = socket.getaddrinfo(p.host, p.port,
                                                          type=socket.SOCK_STREAM)[0]
        sock = socket.socket(family, kind, proto)
        self.dialling = sock  # so that LinkProbe.close can interrupt a hanging handshake
        try:
            sock.settimeout(p.slow_s)
            if p.interface:
                sock.setsockopt(socket.SOL_SOCKET, socket.SO_BINDTODEVICE, p.interface.encode())
            if p.source:
                sock.bind((p.source, 0))
            sock.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
            sock.connect(addr)
            if p.context is not None:
                sock = p.context.wrap_socket(sock, server_hostname=p.host, session=p.session,
                                             do_handshake_on_connect=False)
                self.dialling = sock  # the wrapped socket owns the descriptor now
                sock.do_handshake()
                self.resumed = sock.session_reused
        except BaseException:
            sock.close()
            raise
        self.sock = sock
        self.handshake_ms = (time.perf_counter() - t0) * 1e3

    def remember_session(self) -> None:
        """Keep the TLS session for the link's next handshake (TLS 1.3 sends its tickets after
        the handshake: they are known once an answer has been read)."""
        if isinstance(self.sock, ssl.SSLSocket) and self.sock.session is not None:
            self.probe.session = self.sock.session


class _Report:
    """One probe's result, posted once: by the probe, or as lost when its deadline passes."""

    def __init__(self, link: str, sent_at: float, deadline: float,
                 results: queue.SimpleQueue[ProbeResult]) -> None:
        self.link, self.sent_at, self.deadline = link, sent_at, deadline
        self.results = results
        self.stage = "queued"
        self._lock = threading.Lock()
        self._done = False

    def post(self, rtt_ms: float | None, error: str = "", handshake_ms: float | None = None,
             resumed: bool = False) -> bool:
        """Post the result; False when it had been posted already (by the deadline)."""
        with self._lock:
            if self._done:
                return False
            self._done = True
        self.results.put(ProbeResult(self.link, self.sent_at, rtt_ms, error, handshake_ms,
                                     resumed))
        return True

    def expire(self) -> None:
        self.post(None, f"timeout ({self.stage})")


class _Deadlines:
    """Posts every probe that is still open at its deadline as lost (one thread per prober)."""

    def __init__(self) -> None:
        self._heap: list[tuple[float, int, _Report]] = []
        self._cond = threading.Condition()
        self._count = itertools.count()
        self._stop = False
        self._thread = threading.Thread(target=self._run, name="probe-deadlines", daemon=True)

    def start(self) -> None:
        self._thread.start()

    def add(self, report: _Report) -> None:
        with self._cond:
            heapq.heappush(self._heap, (report.deadline, next(self._count), report))
            self._cond.notify()

    def _run(self) -> None:
        while True:
            with self._cond:
                while not self._stop and (not self._heap
                                          or self._heap[0][0] > time.monotonic()):
                    wait = self._heap[0][0] - time.monotonic() if self._heap else None
                    self._cond.wait(wait)
                if self._stop:
                    return
                _, _, report = heapq.heappop(self._heap)
            report.expire()

    def stop(self) -> None:
        with self._cond:
            self._stop = True
            self._cond.notify()
        self._thread.join(timeout=2.0)


class LinkProbe:
    """The probes of one link: its open connections and the one probe's request on one."""

    def __init__(self, link: LinkConfig, verify: str | bool = True, slow_s: float = SLOW_S) -> None:
        self.slow_s = slow_s
        self.keep = in_flight(link)  # open connections kept between probes
        url = urlsplit(link.http.rstrip("/") + HEALTH_PATH)
        if url.scheme not in ("http", "https") or url.hostname is None:
            raise ValueError(f"link {link.name}: http {link.http!r} is not an http(s) URL")
        self.name = link.name
        self.timeout_s = link.probe_timeout_s
        self.host = url.hostname
        self.port = url.port or (443 if url.scheme == "https" else 80)
        self.path = url.path
        self.interface = link.interface
        self.source = str(link.source) if link.source else None
        self.context = client_context(verify) if url.scheme == "https" else None
        self.session: ssl.SSLSession | None = None
        self._idle: list[_Connection] = []
        self._open: set[_Connection] = set()  # every connection not closed yet, busy or idle
        self._dialling = False
        self._cond = threading.Condition()
        self._closed = False

    def _take(self, report: _Report) -> tuple[_Connection, bool] | str:
        """An open connection and whether this probe opened it (else an idle one), or why
        there is none."""
        report.stage = "connection"  # waiting for an idle one or the one being opened
        with self._cond:
            while True:
                if self._closed:
                    return "closed"
                if self._idle:
                    return self._idle.pop(), False
                if not self._dialling:
                    self._dialling = True
                    break
                left = report.deadline - time.monotonic()
                if left <= 0:
                    return EXPIRED
                self._cond.wait(left)
        report.stage = "handshake"
        conn = _Connection(self)
        with self._cond:
            self._open.add(conn)
        try:
            conn.connect()
        except (OSError, ssl.SSLError) as err:
            self._drop(conn)
            return f"connect: {type(err).__name__}"
        finally:
            with self._cond:
                self._dialling = False
                self._cond.notify_all()
        return conn, True

    def _give_back(self, conn: _Connection) -> None:
        with self._cond:
            if not self._closed and len(self._idle) < self.keep:
                self._idle.append(conn)
                self._cond.notify()
                return
        self._drop(conn)

    def _drop(self, conn: _Connection) -> None:
        with self._cond:
            self._open.discard(conn)
        conn.close()

    def run(self, report: _Report) -> None:
        """Probe once; the result goes to `report` (which its deadline may have posted already)."""
        if time.monotonic() >= report.deadline:  # waited for a worker past its timeout: lost
            return
        for attempt in range(2):
            took = self._take(report)
            if took == EXPIRED:
                report.expire()  # as its deadline posts it: "timeout (connection)"
                return
            if isinstance(took, str):
                report.post(None, took)
                return
            conn, new = took
            report.stage = "request"
            t0 = time.perf_counter()
            try:
                conn.request("GET", self.path, headers={"Connection": "keep-alive"})
                resp = conn.getresponse()
                resp.read()
            except (OSError, http.client.HTTPException) as err:
                self._drop(conn)
                # a kept connection the server or radio has closed meanwhile: one more try on
                # another (a new one when none is open); a fresh one failing is the link's answer
                if not new and attempt == 0 and not isinstance(err, TimeoutError):
                    continue
                conn.result(report, None, type(err).__name__)
                return
            rtt = (time.perf_counter() - t0) * 1e3
            conn.remember_session()
            if resp.will_close:
                self._drop(conn)
            else:
                self._give_back(conn)
            if not 200 <= resp.status < 300:
                conn.result(report, None, f"HTTP {resp.status}")
            elif rtt > self.timeout_s * 1e3:
                conn.result(report, None, "late")
            else:
                conn.result(report, rtt)
            return

    def close(self) -> None:
        with self._cond:
            self._closed = True
            idle, self._idle = self._idle, []
            busy = self._open - set(idle)
            self._cond.notify_all()
        for conn in idle:
            self._drop(conn)
        for conn in busy:  # a handshake or a late answer still waited on: end it now
            conn.interrupt()


class Prober:
    """One scheduling thread and a small worker pool per link, one deadline thread in all."""

    def __init__(self, links: list[LinkConfig], results: queue.SimpleQueue[ProbeResult], *,
                 clock: Callable[[], float] = time.monotonic,
                 verify: str | bool = True, slow_s: float = SLOW_S) -> None:
        self.links = links
        self.results = results
        self.verify = verify  # the field's CA file with TLS (smdt.security.tls)
        self.probes = {link.name: LinkProbe(link, verify, slow_s) for link in links}
        self.clock = clock
        self._deadlines = _Deadlines()
        self._stop = threading.Event()
        self._threads: list[threading.Thread] = []
        self._pools: list[ThreadPoolExecutor] = []

    def start(self) -> None:
        self._deadlines.start()
        for link in self.links:
            # threads start on demand: most probes end at their deadline, and few hold a worker
            # for a handshake or a late answer (SLOW_S each: one handshake at a time, `keep`
            # connections)
            workers = 3 * in_flight(link) + 2
            pool = ThreadPoolExecutor(max_workers=workers, thread_name_prefix=f"probe-{link.name}")
            self._pools.append(pool)
            t = threading.Thread(target=self._schedule, args=(link, pool),
                                 name=f"probe-{link.name}", daemon=True)
            t.start()
            self._threads.append(t)

    def _schedule(self, link: LinkConfig, pool: ThreadPoolExecutor) -> None:
        probe = self.probes[link.name]
        next_at = self.clock()
        while not self._stop.is_set():
            report = _Report(link.name, self.clock(), time.monotonic() + link.probe_timeout_s,
                             self.results)
            self._deadlines.add(report)  # a probe still queued for a worker times out too
            try:
                pool.submit(probe.run, report)
            except RuntimeError:  # pool shut down
                return
            next_at += link.probe_interval_s
            self._stop.wait(max(0.0, next_at - self.clock()))

    def stop(self) -> None:
        self._stop.set()
        for t in self._threads:
            t.join(timeout=2.0)
        for pool in self._pools:
            pool.shutdown(wait=False, cancel_futures=True)
        for probe in self.probes.values():
            probe.close()
        self._deadlines.stop()
