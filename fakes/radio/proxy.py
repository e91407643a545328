"""A radio link on loopback: a TCP proxy that injects delay, bandwidth limits, loss and outages.

Each CAV radio (WiMAX, Wi-Fi, WiGig) gets one proxy in front of the cloud's HTTP and zenoh
ports. Faults are changed at runtime from any thread (`set`, `cut`, `restore`, `outage_in`):
- delay: one-way, uniform in [min, max] ms per chunk, order kept (a later chunk never overtakes);
- bandwidth: serialisation time per chunk at `bandwidth_bps`, both directions;
- loss: a share of new connections is reset at once (what a lost SYN/probe looks like end to end);
- segment loss and reordering (`loss_pct`, `reorder_pct`, per chunk): every link carries TCP
  (zenoh, HTTP), whose receiver gets the bytes whole and in order, so above TCP a lost segment
  is the stream stalling one retransmission timeout (`RTO_S`, Linux's minimum) and a segment
  that came late is the stream held until it arrives (up to `REORDER_S`); the later chunks wait
  behind it (head-of-line blocking), as they do on a real link;
- outage "blackhole": nothing is forwarded, bytes are discarded (the radio is out of range);
  every connection that lived through it is reset when it ends, as the association is gone;
- outage "refuse": every connection is reset and new ones are refused (the interface is down).
"""

from __future__ import annotations

import asyncio
import contextlib
import random
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass, field, replace
from typing import Any, Literal

Outage = Literal["blackhole", "refuse"]
CHUNK = 65536
RTO_S = 0.2  # TCP_RTO_MIN of Linux: the least a lost segment holds the stream up
REORDER_S = 0.03  # how late a reordered segment comes, at most
Dest = Callable[[], asyncio.StreamWriter | None]


@dataclass(frozen=True)
class Faults:
    delay_ms: tuple[float, float] = (0.0, 0.0)
    bandwidth_bps: float | None = None
    drop_conn_pct: float = 0.0
    loss_pct: float = 0.0
    reorder_pct: float = 0.0
    outage: Outage | None = None


@dataclass
class ProxyStats:
    accepted: int = 0
    dropped: int = 0  # reset at accept by loss or refusal
    reset: int = 0  # reset after an outage
    bytes_up: int = 0  # client -> target
    bytes_down: int = 0
    discarded: int = 0  # bytes eaten by a blackhole
    lost: int = 0  # chunks held for a retransmission (loss_pct)
    reordered: int = 0  # chunks held for a late segment (reorder_pct)


@dataclass(eq=False)
class _Conn:
    client: asyncio.StreamWriter
    upstream: asyncio.StreamWriter | None = None
    saw_outage: bool = False
    tasks: list[asyncio.Task[None]] = field(default_factory=list)

    def abort(self) -> None:
        for w in (self.client, self.upstream):
            if w is not None:
                w.transport.abort()
        for task in self.tasks:
            task.cancel()


class RadioProxy:
    """Listens on host:port (0 picks a free port) and forwards to target, with `Faults`."""

    def __init__(self, name: str, target: tuple[str, int], *, host: str = "127.0.0.1",
                 port: int = 0, faults: Faults | None = None, seed: int | None = None) -> None:
        self.name = name
        self.target = target
        self.host = host
        self.port = port
        self.faults = faults or Faults()
        self.stats = ProxyStats()
        self.cut_at: float | None = None  # time.time() of the last cut, for measurements
        self._rng = random.Random(seed)
        self._conns: set[_Conn] = set()
        self._loop = asyncio.new_event_loop()
        self._server: asyncio.Server | None = None
        self._thread = threading.Thread(target=self._loop.run_forever, name=f"radio-{name}",
                                        daemon=True)

    def start(self) -> RadioProxy:
        self._thread.start()
        fut = asyncio.run_coroutine_threadsafe(self._listen(), self._loop)
        fut.result(timeout=5)
        return self

    async def _listen(self) -> None:
        self._server = await asyncio.start_server(self._handle, self.host, self.port,
                                                  reuse_address=True)
        self.port = self._server.sockets[0].getsockname()[1]

    # -- runtime control (any thread) --------------------------------------------------------

    def set(self, **changes: Any) -> None:
        """Change faults, e.g. set(delay_ms=(20, 42), bandwidth_bps=2e6)."""
        self._call(self._apply, replace(self.faults, **changes))

    def cut(self, mode: Outage = "blackhole") -> None:
        self.cut_at = time.time()
        self._call(self._apply, replace(self.faults, outage=mode))

    def restore(self) -> None:
        self._call(self._apply, replace(self.faults, outage=None))

    def outage_in(self, start_s: float, duration_s: float, mode: Outage = "blackhole") -> None:
        """Schedule an outage window relative to now."""
        self._loop.call_soon_threadsafe(self._loop.call_later, start_s, self.cut, mode)
        self._loop.call_soon_threadsafe(self._loop.call_later, start_s + duration_s,
                                        self.restore)

    def _call(self, fn: Callable[[Faults], None], faults: Faults) -> None:
        if threading.current_thread() is self._thread:
            fn(faults)
            return
        done = threading.Event()

        def run() -> None:
            fn(faults)
            done.set()

        self._loop.call_soon_threadsafe(run)
        done.wait(5)

    def _apply(self, faults: Faults) -> None:
        was = self.faults.outage
        self.faults = faults
        if faults.outage == "refuse":
            for conn in list(self._conns):
                conn.abort()
                self.stats.reset += 1
            self._conns.clear()
        elif faults.outage == "blackhole":
            for conn in self._conns:
                conn.saw_outage = True
        elif was is not None:
            for conn in [c for c in self._conns if c.saw_outage]:
                conn.abort()
                self._conns.discard(conn)
                self.stats.reset += 1

    # -- forwarding -------------------------------------------------------------------------

    async def _handle(self, reader: asyncio.StreamReader, writer: asyncio.StreamWriter) -> None:
        self.stats.accepted += 1
        f = self.faults
        if f.outage == "refuse" or (f.drop_conn_pct and self._rng.random() * 100 < f.drop_conn_pct):
            self.stats.dropped += 1
            writer.transport.abort()
            return
        conn = _Conn(client=writer, saw_outage=f.outage == "blackhole")
        self._conns.add(conn)
        up_reader: asyncio.StreamReader | None = None
        if not conn.saw_outage:
            try:
                up_reader, conn.upstream = await asyncio.open_connection(*self.target)
            except OSError:
                conn.abort()
                self._conns.discard(conn)
                return
        try:
            pumps = [self._pump(conn, reader, lambda: conn.upstream, up=True)]
            if up_reader is not None:
                pumps.append(self._pump(conn, up_reader, lambda: conn.client, up=False))
            await asyncio.gather(*pumps)
        except OSError:
            pass
        finally:
            conn.abort()
            self._conns.discard(conn)

    async def _pump(self, conn: _Conn, reader: asyncio.StreamReader, dest: Dest,
                    *, up: bool) -> None:
        queue: asyncio.Queue[tuple[float, bytes] | None] = asyncio.Queue()
        writer_task = asyncio.ensure_future(self._deliver(queue, dest))
        conn.tasks.append(writer_task)
        tx_free = 0.0
        while True:
            data = await reader.read(CHUNK)
            if not data:
                break
            f = self.faults
            if f.outage is not None or (conn.saw_outage and conn.upstream is None):
                conn.saw_outage = True
                self.stats.discarded += len(data)
                continue
            now = self._loop.time()
            tx_free = max(tx_free, now)
            if f.bandwidth_bps:
                tx_free += len(data) * 8 / f.bandwidth_bps
            lo, hi = f.delay_ms
            delay = (lo + (hi - lo) * self._rng.random()) / 1000.0 if hi > 0 else 0.0
            if f.loss_pct and self._rng.random() * 100 < f.loss_pct:
                delay += RTO_S
                self.stats.lost += 1
            elif f.reorder_pct and self._rng.random() * 100 < f.reorder_pct:
                delay += REORDER_S * self._rng.random()
                self.stats.reordered += 1
            await queue.put((tx_free + delay, data))
            if up:
                self.stats.bytes_up += len(data)
            else:
                self.stats.bytes_down += len(data)
        await queue.put(None)
        with contextlib.suppress(asyncio.CancelledError):
            await writer_task

    async def _deliver(self, queue: asyncio.Queue[tuple[float, bytes] | None],
                       dest: Dest) -> None:
        last = 0.0
        while True:
            item = await queue.get()
            writer = dest()
            if item is None:
                if writer is not None and writer.can_write_eof():
                    with contextlib.suppress(OSError):
                        writer.write_eof()
                return
            release, data = item
            release = max(release, last)  # jittered delay never reorders
            last = release
            wait = release - self._loop.time()
            if wait > 0:
                await asyncio.sleep(wait)
            if writer is None or self.faults.outage is not None:
                continue
            writer.write(data)
            await writer.drain()

    def stop(self) -> None:
        async def close() -> None:
            if self._server is not None:
                self._server.close()
            for conn in list(self._conns):
                conn.abort()
            self._conns.clear()

        if self._thread.is_alive():
            asyncio.run_coroutine_threadsafe(close(), self._loop).result(timeout=5)
            self._loop.call_soon_threadsafe(self._loop.stop)
            self._thread.join(timeout=5)
        self._loop.close()
