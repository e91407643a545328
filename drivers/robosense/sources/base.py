"""A LiDAR source (UDP receiver, pcap replay, ...) behind one small interface, picked by name.

Subclasses override `_run` (read payloads, hand them to `_handle_msop` / `_handle_difop`) and
optionally `_close`; threading, frame delivery and counters live here once.
"""

from __future__ import annotations

import importlib
import logging
import queue
import threading
from abc import ABC, abstractmethod
from collections.abc import Callable, Sequence
from types import TracebackType
from typing import Any

import numpy as np
from typing_extensions import Self

from smdt.drivers.robosense.diagnosis import Diagnosis
from smdt.drivers.robosense.errors import LidarSourceError
from smdt.drivers.robosense.frames import LidarFrame
from smdt.drivers.robosense.models import LidarModel
from smdt.drivers.robosense.stream import LidarStream
from smdt.logs import EveryMinute

log = logging.getLogger(__name__)

FrameCallback = Callable[[LidarFrame], None]

# name -> "module:Class"; imported only when picked, so a source's dependencies stay optional.
SOURCES: dict[str, str] = {
    "udp": "smdt.drivers.robosense.sources.udp:UdpLidarSource",
    "pcap": "smdt.drivers.robosense.sources.pcap:PcapLidarSource",
}


class LidarSource(ABC):
    """Turns one unit's packets into frames on a background thread.

    Frames go to `on_frame` when given: it is called on the source's thread, once per frame, in
    order, and should return quickly; an exception it raises is logged and counted
    (`callback_errors`), never fatal. Without a callback, frames wait in a bounded queue read
    with `recv`; when it is full the oldest frame is dropped (`frames_dropped`).
    `sensor_host`: the unit's IP address; a payload from any other address is dropped and
    counted (`wrong_source`) before it reaches the stream (None: any sender is taken).
    Keyword options (calibration, return_mode, rpm, min_range, max_range, split_deg,
    calendar_tz) are those of LidarStream.
    """

    def __init__(
        self,
        model: LidarModel | str,
        *,
        on_frame: FrameCallback | None = None,
        queue_size: int = 16,
        sensor_host: str | None = None,
        **stream_options: Any,
    ) -> None:
        self.stream = LidarStream(model, **stream_options)
        self.sensor_host = sensor_host
        self._limiter = EveryMinute()
        self._on_frame = on_frame
        self._frames: queue.Queue[LidarFrame] = queue.Queue(maxsize=max(1, queue_size))
        self._lock = threading.Lock()
        self._changed = threading.Condition(self._lock)
        self._stop = threading.Event()
        self._thread: threading.Thread | None = None
        self.finished = threading.Event()
        self.error: BaseException | None = None
        self._frames_dropped = 0
        self._callback_errors = 0

    @property
    def model(self) -> LidarModel:
        return self.stream.model

    @property
    def counters(self) -> dict[str, int]:
        """A consistent snapshot of the stream's counters plus delivery counters."""
        with self._lock:
            snap = self.stream.counters.as_dict()
            snap["frames_dropped"] = self._frames_dropped
            snap["callback_errors"] = self._callback_errors
        return snap

    @property
    def temperature_c(self) -> float | None:
        """The unit's temperature from its latest good MSOP packet (None before one)."""
        with self._lock:
            return self.stream.temperature_c

    @property
    def diagnosis(self) -> Diagnosis | None:
        """The latest trusted DIFOP's diagnosis block (None before one)."""
        with self._lock:
            return self.stream.diagnosis

    def wait_for(self, counter: str, value: int, timeout: float | None = None) -> bool:
        """Block until `counters[counter] >= value` (True) or `timeout` s pass (False)."""
        with self._changed:
            return self._changed.wait_for(
                lambda: getattr(self.stream.counters, counter) >= value, timeout
            )

    def start(self) -> Self:
        if self._thread is None:
            name = f"{type(self).__name__}-{self.model.name}"
            self._thread = threading.Thread(target=self._main, name=name, daemon=True)
            self._thread.start()
        return self

    def stop(self, timeout: float = 5.0) -> None:
        self._stop.set()
        if self._thread is not None and self._thread is not threading.current_thread():
            self._thread.join(timeout)
        self._close()

    def recv(self, timeout: float | None = None) -> LidarFrame | None:
        """The next queued frame, or None after `timeout` seconds (only without `on_frame`)."""
        try:
            return self._frames.get(timeout=timeout)
        except queue.Empty:
            return None

    def __enter__(self) -> Self:
        return self.start()

    def __exit__(
        self,
        exc_type: type[BaseException] | None,
        exc: BaseException | None,
        tb: TracebackType | None,
    ) -> None:
        self.stop()

    @abstractmethod
    def _run(self, stop: threading.Event) -> None:
        """Read payloads until `stop` is set (or the input ends)."""

    def _close(self) -> None:  # noqa: B027 - optional hook; most sources hold nothing to close
        """Release sockets or files; called once the thread has stopped."""

    def _main(self) -> None:
        try:
            self._run(self._stop)
        except Exception as err:  # a source must report, not kill its daemon
            self.error = err
            log.exception("LiDAR source %s stopped", type(self).__name__)
        finally:
            self.finished.set()

    def _from_sensor(self, address: str) -> bool:
        """Is `address` the unit's? Counts (and logs once a minute) a payload that is not."""
        if self.sensor_host is None or address == self.sensor_host:
            return True
        with self._changed:
            self.stream.count_wrong_source()
            count = self.stream.counters.wrong_source
        if self._limiter.allow("wrong_source"):
            log.warning("LiDAR packet from %s dropped: only the sensor %s is accepted "
                        "(%d dropped so far, logged once a minute)", address, self.sensor_host,
                        count)
        return False

    def _handle_difop(self, payload: bytes) -> None:
        with self._changed:
            self.stream.feed_difop(payload)
            self._changed.notify_all()

    def _handle_msop(self, payloads: Sequence[bytes] | np.ndarray) -> None:
        with self._changed:
            frames = self.stream.feed_msop(payloads)
        self._deliver(frames)
        with self._changed:  # after delivery, so a waiter on `frames` finds them queued
            self._changed.notify_all()

    def _handle_end(self) -> None:
        """End of a finite input: hand over the frame in progress."""
        with self._changed:
            frames = self.stream.flush()
        self._deliver(frames)
        with self._changed:
            self._changed.notify_all()

    def _deliver(self, frames: list[LidarFrame]) -> None:
        for frame in frames:
            if self._on_frame is not None:
                try:
                    self._on_frame(frame)
                except Exception:
                    with self._lock:
                        self._callback_errors += 1
                    log.exception("LiDAR frame callback failed on frame %d", frame.seq)
                continue
            while True:
                try:
                    self._frames.put_nowait(frame)
                    break
                except queue.Full:
                    try:
                        self._frames.get_nowait()
                    except queue.Empty:
                        continue
                    with self._lock:
                        self._frames_dropped += 1


def source_class(kind: str) -> type[LidarSource]:
    """The LidarSource class registered as `kind` ("udp", "pcap"), or named "module:Class"."""
    target = SOURCES.get(kind, kind if ":" in kind else None)
    if target is None:
        raise LidarSourceError(
            f"unknown LiDAR source {kind!r}; one of {', '.join(SOURCES)} or 'module:Class'"
        )
    module_name, _, attr = target.partition(":")
    try:
        cls = getattr(importlib.import_module(module_name), attr)
    except (ImportError, AttributeError) as err:
        raise LidarSourceError(f"cannot load LiDAR source {target}: {err}") from err
    if not (isinstance(cls, type) and issubclass(cls, LidarSource)):
        raise LidarSourceError(f"{target} is not a LidarSource")
    return cls


def open_source(kind: str, model: LidarModel | str, **options: Any) -> LidarSource:
    """Build (not start) the source named `kind`, e.g. from `lidar: {source: udp, ...}`."""
    return source_class(kind)(model, **options)
