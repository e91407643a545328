"""What both zenoh mappings share: the session, QoS-aware publishers and subscribers, queries.

TRANSIENT_LOCAL is what zenoh-bridge-ros2dds and rmw_zenoh both build: an advanced publisher
with a cache, publisher detection and sample-miss heartbeats, read by an advanced subscriber
that queries the cache of every publisher it detects, late joiners included.
"""

from __future__ import annotations

import logging
import re
import time
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from typing import TYPE_CHECKING, Any

import zenoh
import zenoh.ext as zext

from smdt.config import ZenohConfig
from smdt.drivers.autoware.bridge import AutowareBridge, OnBad, QoS
from smdt.drivers.autoware.errors import BridgeTimeoutError, ServiceUnavailableError
from smdt.transport import open_session

if TYPE_CHECKING:
    from smdt.config import AutowareZenoh

log = logging.getLogger(__name__)

DEFAULT_ROUTER = "tcp/127.0.0.1:7447"  # where rmw_zenohd and zenoh-bridge-ros2dds listen
HEARTBEAT_S = 0.5  # rmw_zenoh's SAMPLE_MISS_DETECTION_HEARTBEAT_PERIOD
_ROS_NAME = re.compile(r"^/?[A-Za-z_~][A-Za-z0-9_]*(/[A-Za-z_][A-Za-z0-9_]*)*/?$")


def check_ros_name(name: str) -> str:
    """A ROS 2 topic or service name; anything else (e.g. zenoh wildcards) is a ValueError."""
    if not _ROS_NAME.match(name):
        raise ValueError(f"{name!r} is not a valid ROS 2 topic or service name")
    return name


def fully_qualified(name: str, namespace: str) -> str:
    """ROS 2 name resolution for absolute and relative names, without leading/trailing '/'."""
    check_ros_name(name)
    if name.startswith("/"):
        return name.strip("/")
    return "/".join(part for part in (namespace.strip("/"), name.strip("/")) if part)


class Undeclare:
    """A Handle for zenoh entities with undeclare(); closing twice or after the session is fine."""

    def __init__(self, *entities: Any) -> None:
        self._entities = entities

    def close(self) -> None:
        for entity in self._entities:
            try:
                entity.undeclare()
            except zenoh.ZError:
                log.debug("undeclare after session close", exc_info=True)
        self._entities = ()


class ZenohBridge(AutowareBridge):
    """A bridge over one zenoh session: its own (a peer dialling cfg.connect) or a shared one."""

    def __init__(self, cfg: AutowareZenoh, *, session: zenoh.Session | None = None,
                 node_name: str = "smdt_bridge", on_bad: OnBad | None = None) -> None:
        super().__init__(on_bad=on_bad)
        self.cfg = cfg
        self.node_name = node_name
        self._own_session = session is None
        self.session = session if session is not None else open_session(
            ZenohConfig(mode="peer", connect=list(cfg.connect) or [DEFAULT_ROUTER]))
        self._workers: ThreadPoolExecutor | None = None

    def _shutdown(self) -> None:
        if self._workers is not None:
            self._workers.shutdown(wait=True, cancel_futures=True)
        if self._own_session:
            self.session.close()

    def zenoh_subscriber(self, key: str, on_sample: Callable[[zenoh.Sample], None],
                         qos: QoS) -> Any:
        def guarded(sample: zenoh.Sample) -> None:
            try:
                on_sample(sample)
            except Exception:  # never let an exception into zenoh's callback thread
                self.count("callback_errors")
                log.exception("sample handler for %s failed", key)

        if not qos.transient_local:
            return self.session.declare_subscriber(key, guarded)
        return zext.declare_advanced_subscriber(
            self.session, key, guarded,
            history=zext.HistoryConfig(detect_late_publishers=True, max_samples=qos.depth),
            recovery=zext.RecoveryConfig(periodic_queries=None, heartbeat=True)
            if qos.reliable else None,
            subscriber_detection=True,
        )

    def zenoh_publisher(self, key: str, qos: QoS) -> Any:
        reliability = zenoh.Reliability.RELIABLE if qos.reliable else zenoh.Reliability.BEST_EFFORT
        if not qos.transient_local:
            return self.session.declare_publisher(key, reliability=reliability)
        # Miss detection also makes the cache sequence by number, which needs no HLC timestamps.
        return zext.declare_advanced_publisher(
            self.session, key, reliability=reliability,
            cache=zext.CacheConfig(max(qos.depth, 1)),
            sample_miss_detection=zext.MissDetectionConfig(
                heartbeat=None, sporadic_heartbeat=HEARTBEAT_S),
            publisher_detection=True,
        )

    def zenoh_query(self, key: str, data: bytes, timeout: float, *,
                    attachment: bytes | None = None,
                    target: zenoh.QueryTarget | None = None,
                    accept: Callable[[zenoh.Sample], bool] = lambda _s: True) -> zenoh.Sample:
        """The first reply `accept` takes.

        Raises BridgeTimeoutError when none came in time, ServiceUnavailableError when the query
        finished early without one (no server).
        """
        started = time.monotonic()
        replies = self.session.get(
            key, payload=data, attachment=attachment, target=target, timeout=timeout,
            consolidation=zenoh.ConsolidationMode.NONE,
        )
        for reply in replies:
            sample = reply.ok
            if sample is None:
                self.count("reply_errors")
                log.warning("%s answered with an error: %s", key, reply.err)
            elif accept(sample):
                return sample
        elapsed = time.monotonic() - started
        if elapsed >= 0.9 * timeout:
            self.count("call_timeouts")
            raise BridgeTimeoutError(f"{key}: no reply within {timeout:g} s")
        self.count("call_unavailable")
        raise ServiceUnavailableError(f"{key}: no service server answered")

    def zenoh_queryable(self, key: str, on_query: Callable[[zenoh.Query], None], *,
                        concurrent: bool = False) -> Any:
        """A complete queryable; with `concurrent`, queries are answered on worker threads
        (a zenoh Query may be replied to after its callback returned)."""
        def guarded(query: zenoh.Query) -> None:
            try:
                on_query(query)
            except Exception:
                self.count("handler_errors")
                log.exception("query handler for %s failed", key)

        if concurrent:
            with self._lock:
                if self._workers is None:
                    self._workers = ThreadPoolExecutor(max_workers=4,
                                                       thread_name_prefix=f"{self.mapping}-srv")
                workers = self._workers
            return self.session.declare_queryable(
                key, lambda query: workers.submit(guarded, query), complete=True)
        return self.session.declare_queryable(key, guarded, complete=True)
