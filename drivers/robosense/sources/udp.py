"""UDP receiver for a RoboSense unit: MSOP and DIFOP sockets feeding a LidarStream."""

from __future__ import annotations

import selectors
import socket
import threading
import time
from typing import Any

from smdt.drivers.robosense.errors import LidarSourceError
from smdt.drivers.robosense.models import DIFOP_PORT, MSOP_PORT, LidarModel
from smdt.drivers.robosense.sources.base import LidarSource

RECV_SIZE = 2048  # > 1248, so an oversized datagram still shows up as the wrong length
POLL_S = 0.1  # how often the loop looks at the stop flag while the unit is silent


class UdpLidarSource(LidarSource):
    """Binds `host:msop_port` and `host:difop_port` at construction (port 0 picks a free one).

    `host` is the RSU's own address on the sensor's network (a real unit sends to the host IP
    set in its web page, RoboSense default 192.168.1.102), not loopback; with `sensor_host`
    (the unit's address, default 192.168.1.200) datagrams from any other sender are dropped
    and counted as `wrong_source` (issue 13: a forged DIFOP from the field network).

    MSOP datagrams are collected for up to `batch_window_s` (or `max_batch` packets) and decoded
    together: one numpy pass per batch rather than per packet, for a few ms of latency.
    """

    def __init__(
        self,
        model: LidarModel | str,
        *,
        host: str = "0.0.0.0",
        msop_port: int = MSOP_PORT,
        difop_port: int = DIFOP_PORT,
        rcvbuf: int = 8 << 20,
        max_batch: int = 128,
        batch_window_s: float = 0.005,
        **options: Any,
    ) -> None:
        super().__init__(model, **options)
        self._max_batch = max(1, max_batch)
        self._window = max(0.0, batch_window_s)
        self._msop = self._bind(host, msop_port, rcvbuf)
        try:
            self._difop = self._bind(host, difop_port, 1 << 16)
        except LidarSourceError:
            self._msop.close()
            raise

    @staticmethod
    def _bind(host: str, port: int, rcvbuf: int) -> socket.socket:
        sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        try:
            sock.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, rcvbuf)
            sock.bind((host, port))
        except OSError as err:
            sock.close()
            raise LidarSourceError(f"cannot bind LiDAR UDP socket {host}:{port}: {err}") from err
        sock.setblocking(False)
        return sock

    @property
    def msop_address(self) -> tuple[str, int]:
        return self._msop.getsockname()

    @property
    def difop_address(self) -> tuple[str, int]:
        return self._difop.getsockname()

    def _run(self, stop: threading.Event) -> None:
        batch: list[bytes] = []
        deadline = 0.0
        with selectors.DefaultSelector() as sel:
            sel.register(self._msop, selectors.EVENT_READ, "msop")
            sel.register(self._difop, selectors.EVENT_READ, "difop")
            while not stop.is_set():
                wait = POLL_S if not batch else max(0.0, deadline - time.monotonic())
                for key, _ in sel.select(wait):
                    if key.data == "difop":
                        self._flush(batch)  # keep MSOP/DIFOP in arrival order
                        self._drain_difop()
                        continue
                    if not batch:
                        deadline = time.monotonic() + self._window
                    self._drain_msop(batch)
                if batch and (len(batch) >= self._max_batch or time.monotonic() >= deadline):
                    self._flush(batch)
            self._flush(batch)

    def _flush(self, batch: list[bytes]) -> None:
        if batch:
            self._handle_msop(list(batch))
            batch.clear()

    def _drain_msop(self, batch: list[bytes]) -> None:
        while len(batch) < self._max_batch:
            try:
                payload, sender = self._msop.recvfrom(RECV_SIZE)
            except OSError:  # nothing left (BlockingIOError), or an ICMP error: not fatal
                return
            if self._from_sensor(sender[0]):
                batch.append(payload)

    def _drain_difop(self) -> None:
        while True:
            try:
                payload, sender = self._difop.recvfrom(RECV_SIZE)
            except OSError:
                return
            if self._from_sensor(sender[0]):
                self._handle_difop(payload)

    def _close(self) -> None:
        self._msop.close()
        self._difop.close()
