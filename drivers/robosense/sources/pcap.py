"""Replay a capture as a LiDAR source: as fast as possible, or paced by the capture's clock."""

from __future__ import annotations

import threading
import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any

from smdt.drivers.robosense.models import DIFOP_PORT, MSOP_PORT, LidarModel
from smdt.drivers.robosense.sources.base import LidarSource
from smdt.drivers.robosense.sources.capture import CaptureReader, UdpPayload


class PcapLidarSource(LidarSource):
    """Feeds a capture's MSOP/DIFOP datagrams through the same pipeline as the UDP receiver.

    `realtime` paces packets by their capture timestamps (divided by `speed`); `loop` starts
    over at the end. At the end of the capture the frame in progress is delivered and
    `finished` is set. A bad file raises CaptureError here, at construction. With
    `sensor_host`, datagrams from other senders are dropped and counted, as on the wire.
    """

    def __init__(
        self,
        model: LidarModel | str,
        *,
        path: str | Path,
        msop_port: int = MSOP_PORT,
        difop_port: int = DIFOP_PORT,
        realtime: bool = False,
        speed: float = 1.0,
        loop: bool = False,
        max_batch: int = 128,
        **options: Any,
    ) -> None:
        super().__init__(model, **options)
        self.path = str(path)
        CaptureReader(self.path).close()  # fail on a bad file now, not on the thread
        self._ports = (msop_port, difop_port)
        self._realtime = realtime
        self._speed = speed if speed > 0 else 1.0
        self._loop = loop
        self._max_batch = max(1, max_batch)
        self.replays = 0

    def _run(self, stop: threading.Event) -> None:
        while not stop.is_set():
            self._replay_once(stop)
            self.replays += 1
            if not self._loop:
                break
        self._handle_end()

    def _unit_payloads(self) -> Iterator[UdpPayload]:
        """The capture's datagrams, less those to the unit's ports from another sender."""
        for payload in CaptureReader(self.path):
            if payload.dst_port not in self._ports or self._from_sensor(payload.src):
                yield payload

    def _replay_once(self, stop: threading.Event) -> None:
        msop_port, difop_port = self._ports
        batch: list[bytes] = []
        start_wall: float | None = None
        first_ts = 0.0
        for payload in self._unit_payloads():
            if stop.is_set():
                return
            if self._realtime:
                if start_wall is None:
                    start_wall, first_ts = time.monotonic(), payload.ts
                due = start_wall + (payload.ts - first_ts) / self._speed
                delay = due - time.monotonic()
                if delay > 0:
                    if batch:
                        self._handle_msop(batch)
                        batch = []
                    if stop.wait(delay):  # pacing; returns early when asked to stop
                        return
            if payload.dst_port == msop_port:
                batch.append(payload.data)
                if len(batch) >= self._max_batch:
                    self._handle_msop(batch)
                    batch = []
            elif payload.dst_port == difop_port:
                if batch:
                    self._handle_msop(batch)
                    batch = []
                self._handle_difop(payload.data)
        if batch:
            self._handle_msop(batch)
