"""One small interface to Autoware's ROS 2 graph; backends are picked by name, imported lazily.

Like python-can's BusABC: decoding, counting and error reporting live once here, and a backend
overrides four raw operations on CDR bytes (declare a subscriber or a publisher, send a
request, declare a server) and its shutdown. Messages are rosbags objects of the types in
`autoware_types`.
"""

from __future__ import annotations

import importlib
import importlib.util
import logging
import threading
import time
from abc import ABC, abstractmethod
from collections import Counter
from collections.abc import Callable
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, ClassVar, Protocol

from smdt.drivers.autoware import types
from smdt.drivers.autoware.errors import (
    AttachmentError,
    BackendUnavailableError,
    BridgeClosedError,
    BridgeError,
    CdrError,
)

if TYPE_CHECKING:
    import zenoh

    from smdt.config import AutowareZenoh

log = logging.getLogger(__name__)

OnMessage = Callable[[Any, float], None]  # (decoded message, source time in s since epoch)
OnBad = Callable[[BridgeError], None]
ServiceHandler = Callable[[Any], Any]  # request message -> response message
OnPayload = Callable[[str, bytes, float], None]  # (where, CDR bytes, source time)
OnRequest = Callable[[str, bytes], bytes | None]  # (where, request CDR) -> response CDR

_LOG_EVERY_S = 60.0


@dataclass(frozen=True)
class QoS:
    """The ROS 2 QoS fields that change what goes on the wire."""

    depth: int = 10
    reliable: bool = True
    transient_local: bool = False


DEFAULT_QOS = QoS()
SENSOR_QOS = QoS(depth=1)  # Autoware perception and localization publishers use depth 1
LATCHED_QOS = QoS(depth=1, transient_local=True)  # AD API state topics, e.g. /api/routing/state


class Handle(Protocol):
    def close(self) -> None: ...


class RawPublisher(Protocol):
    def put(self, data: bytes) -> None: ...
    def close(self) -> None: ...


class AutowareBridge(ABC):
    """subscribe / publish / call / serve over one backend; bad bytes are counted, never raised."""

    mapping: ClassVar[str]

    def __init__(self, *, on_bad: OnBad | None = None) -> None:
        self._on_bad = on_bad
        self._lock = threading.Lock()
        self._counts: Counter[str] = Counter()
        self._last_log: dict[tuple[str, str], float] = {}
        self._publishers: dict[str, tuple[str, QoS, RawPublisher]] = {}
        self._handles: list[Handle] = []
        self._closed = False

    # -- public API ------------------------------------------------------------------------
    def subscribe(self, topic: str, msgtype: str, callback: OnMessage, *,
                  qos: QoS = DEFAULT_QOS) -> Handle:
        """Call `callback(msg, stamp)` for every valid message on `topic`, on a backend thread."""
        self._check_open()
        types.check_type(msgtype)

        def on_payload(where: str, data: bytes, stamp: float) -> None:
            try:
                msg = types.deserialize(data, msgtype, where)
            except CdrError as err:
                self.report(err)
                return
            self.count("received")
            try:
                callback(msg, stamp)
            except Exception:  # a consumer bug must not kill the backend's thread
                self.count("callback_errors")
                log.exception("callback for %s failed", where)

        return self._track(self._declare_subscriber(topic, msgtype, on_payload, qos))

    def publish(self, topic: str, msgtype: str, msg: object, *, qos: QoS = DEFAULT_QOS) -> None:
        """Serialize and send; the first publish on a topic declares its publisher."""
        self._check_open()
        with self._lock:
            known = self._publishers.get(topic)
            if known is None:
                types.check_type(msgtype)
                known = (msgtype, qos, self._declare_publisher(topic, msgtype, qos))
                self._publishers[topic] = known
        if known[0] != msgtype:
            raise ValueError(f"{topic} is published as {known[0]}, not {msgtype}")
        known[2].put(types.serialize(msg, msgtype))
        self.count("published")

    def call(self, service: str, srvtype: str, request: object, *, timeout: float = 2.0) -> Any:
        """Send a request and wait for the response.

        Raises BridgeTimeoutError, ServiceUnavailableError, or CdrError for a malformed reply.
        """
        self._check_open()
        types.check_type(srvtype, service=True)
        data = types.serialize(request, f"{srvtype}_Request")
        self.count("calls")
        reply = self._request(service, srvtype, data, timeout)
        try:
            return types.deserialize(reply, f"{srvtype}_Response", service)
        except CdrError as err:
            self.report(err)
            raise

    def serve(self, service: str, srvtype: str, handler: ServiceHandler, *,
              concurrent: bool = False) -> Handle:
        """Answer requests on `service` with `handler(request) -> response`.

        Requests are handled one at a time unless `concurrent`: then each runs on a worker
        thread, so a slow handler does not hold back the next request.
        """
        self._check_open()
        types.check_type(srvtype, service=True)

        def on_request(where: str, data: bytes) -> bytes | None:
            try:
                request = types.deserialize(data, f"{srvtype}_Request", where)
            except CdrError as err:
                self.report(err)
                return None
            try:
                response = handler(request)
                reply = types.serialize(response, f"{srvtype}_Response")
            except Exception:  # the server keeps serving; the client times out
                self.count("handler_errors")
                log.exception("handler for %s failed", where)
                return None
            self.count("requests_served")
            return reply

        return self._track(self._declare_server(service, srvtype, on_request, concurrent))

    def counters(self) -> dict[str, int]:
        """received, published, malformed, bad_attachment, calls, ... since start."""
        with self._lock:
            return dict(self._counts)

    def close(self) -> None:
        with self._lock:
            if self._closed:
                return
            self._closed = True
            handles = [*self._handles, *(p for _, _, p in self._publishers.values())]
        for handle in reversed(handles):
            handle.close()
        self._shutdown()

    def __enter__(self) -> AutowareBridge:
        return self

    def __exit__(self, *_exc: object) -> None:
        self.close()

    # -- for backends ----------------------------------------------------------------------
    def count(self, key: str, n: int = 1) -> None:
        with self._lock:
            self._counts[key] += n

    def report(self, err: BridgeError) -> None:
        """Count a bad sample or request, tell `on_bad`, log at most once a minute per kind."""
        kind = {CdrError: "malformed", AttachmentError: "bad_attachment"}.get(type(err), "errors")
        where = getattr(err, "where", "")
        now = time.monotonic()
        with self._lock:
            self._counts[kind] += 1
            last = self._last_log.get((kind, where))
            if last is None or now - last >= _LOG_EVERY_S:
                self._last_log[(kind, where)] = now
                log.warning("%s (%d %s so far)", err, self._counts[kind], kind)
        if self._on_bad is not None:
            try:
                self._on_bad(err)
            except Exception:
                log.exception("on_bad callback failed")

    def _check_open(self) -> None:
        if self._closed:
            raise BridgeClosedError(f"{self.mapping} bridge is closed")

    def _track(self, handle: Handle) -> Handle:
        with self._lock:
            self._handles.append(handle)
        return handle

    @abstractmethod
    def _declare_subscriber(self, topic: str, msgtype: str, on_payload: OnPayload,
                            qos: QoS) -> Handle: ...

    @abstractmethod
    def _declare_publisher(self, topic: str, msgtype: str, qos: QoS) -> RawPublisher: ...

    @abstractmethod
    def _request(self, service: str, srvtype: str, data: bytes, timeout: float) -> bytes: ...

    @abstractmethod
    def _declare_server(self, service: str, srvtype: str, on_request: OnRequest,
                        concurrent: bool) -> Handle: ...

    @abstractmethod
    def _shutdown(self) -> None: ...


# Backend name -> (module, class); imported only when picked, so rclpy is needed only for rclpy.
BACKENDS: dict[str, tuple[str, str]] = {
    "ros2dds": ("smdt.drivers.autoware.backends.ros2dds", "Ros2DdsBridge"),
    "rmw_zenoh": ("smdt.drivers.autoware.backends.rmw_zenoh", "RmwZenohBridge"),
    "rclpy": ("smdt.drivers.autoware.backends.rclpy", "RclpyBridge"),
}


def rclpy_available() -> bool:
    return importlib.util.find_spec("rclpy") is not None


def resolve_mapping(mapping: str) -> str:
    """'auto' -> 'rclpy' where rclpy is importable, else 'ros2dds'; other names unchanged."""
    if mapping == "auto":
        return "rclpy" if rclpy_available() else "ros2dds"
    if mapping not in BACKENDS:
        names = ", ".join(["auto", *BACKENDS])
        raise ValueError(f"unknown Autoware mapping {mapping!r} (one of {names})")
    return mapping


def open_bridge(cfg: AutowareZenoh, *, session: zenoh.Session | None = None,
                node_name: str = "smdt_bridge", on_bad: OnBad | None = None) -> AutowareBridge:
    """The backend `cfg.mapping` names; `session` lets a process share one zenoh session."""
    module_name, class_name = BACKENDS[resolve_mapping(cfg.mapping)]
    try:
        module = importlib.import_module(module_name)
    except ImportError as err:
        raise BackendUnavailableError(
            f"Autoware mapping {cfg.mapping!r} cannot load: {err}") from err
    backend: Callable[..., AutowareBridge] = getattr(module, class_name)
    return backend(cfg, session=session, node_name=node_name, on_bad=on_bad)
