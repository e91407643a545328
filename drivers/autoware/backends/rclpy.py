"""rclpy backend, for an Autoware PC with ROS 2 installed: raw CDR in and out of rclpy.

Subscriptions take serialized messages (raw=True) and publishers send bytes, so the same
rosbags decoding serves all three mappings. Service calls cross rclpy's message classes through
rclpy.serialization. rclpy is imported when this backend is constructed, never before.
"""

from __future__ import annotations

import importlib
import threading
import time
from typing import TYPE_CHECKING, Any

from smdt.drivers.autoware.bridge import (
    AutowareBridge,
    Handle,
    OnBad,
    OnPayload,
    OnRequest,
    QoS,
    RawPublisher,
)
from smdt.drivers.autoware.errors import (
    BackendUnavailableError,
    BridgeTimeoutError,
    ServiceUnavailableError,
)

if TYPE_CHECKING:
    import zenoh

    from smdt.config import AutowareZenoh


def _import(name: str) -> Any:
    try:
        return importlib.import_module(name)
    except ImportError as err:
        raise BackendUnavailableError(
            f"the 'rclpy' Autoware mapping needs ROS 2's {name} (source a ROS 2 setup, or pick "
            f"mapping ros2dds or rmw_zenoh): {err}") from err


class _Destroy:
    def __init__(self, node: Any, entity: Any, kind: str) -> None:
        self._node, self._entity, self._kind = node, entity, kind

    def close(self) -> None:
        getattr(self._node, f"destroy_{self._kind}")(self._entity)


class _Publisher(_Destroy):
    def put(self, data: bytes) -> None:
        self._entity.publish(data)  # rclpy publishes bytes as an already serialized message


class RclpyBridge(AutowareBridge):
    """A ROS 2 node of its own, spun by a multi-threaded executor on a daemon thread."""

    mapping = "rclpy"

    def __init__(self, cfg: AutowareZenoh, *, session: zenoh.Session | None = None,
                 node_name: str = "smdt_bridge", on_bad: OnBad | None = None) -> None:
        if session is not None:
            raise ValueError("the rclpy mapping does not use a zenoh session")
        self._rclpy = _import("rclpy")
        self._qos_mod = _import("rclpy.qos")
        self._serial = _import("rclpy.serialization")
        self._util = _import("rosidl_runtime_py.utilities")
        executors = _import("rclpy.executors")
        super().__init__(on_bad=on_bad)
        self._context = self._rclpy.Context()
        self._rclpy.init(context=self._context, domain_id=cfg.domain_id)
        self._node = _import("rclpy.node").Node(
            node_name, namespace="/" + cfg.namespace.strip("/"), context=self._context)
        self._executor = executors.MultiThreadedExecutor(context=self._context)
        self._executor.add_node(self._node)
        self._spinner = threading.Thread(target=self._executor.spin, daemon=True,
                                         name=f"rclpy-{node_name}")
        self._spinner.start()
        self._clients: dict[str, Any] = {}

    def _profile(self, qos: QoS) -> Any:
        q = self._qos_mod
        return q.QoSProfile(
            depth=qos.depth, history=q.HistoryPolicy.KEEP_LAST,
            reliability=q.ReliabilityPolicy.RELIABLE if qos.reliable
            else q.ReliabilityPolicy.BEST_EFFORT,
            durability=q.DurabilityPolicy.TRANSIENT_LOCAL if qos.transient_local
            else q.DurabilityPolicy.VOLATILE)

    def _declare_subscriber(self, topic: str, msgtype: str, on_payload: OnPayload,
                            qos: QoS) -> Handle:
        sub = self._node.create_subscription(
            self._util.get_message(msgtype), topic,
            lambda data: on_payload(topic, bytes(data), time.time()), self._profile(qos),
            raw=True)
        return _Destroy(self._node, sub, "subscription")

    def _declare_publisher(self, topic: str, msgtype: str, qos: QoS) -> RawPublisher:
        pub = self._node.create_publisher(self._util.get_message(msgtype), topic,
                                          self._profile(qos))
        return _Publisher(self._node, pub, "publisher")

    def _request(self, service: str, srvtype: str, data: bytes, timeout: float) -> bytes:
        srv = self._util.get_service(srvtype)
        client = self._clients.get(service)
        if client is None:
            client = self._clients[service] = self._node.create_client(srv, service)
        if not client.wait_for_service(timeout_sec=timeout):
            self.count("call_unavailable")
            raise ServiceUnavailableError(f"{service}: no service server")
        done = threading.Event()
        future = client.call_async(self._serial.deserialize_message(data, srv.Request))
        future.add_done_callback(lambda _f: done.set())
        if not done.wait(timeout):
            future.cancel()
            self.count("call_timeouts")
            raise BridgeTimeoutError(f"{service}: no reply within {timeout:g} s")
        return bytes(self._serial.serialize_message(future.result()))

    def _declare_server(self, service: str, srvtype: str, on_request: OnRequest,
                        concurrent: bool) -> Handle:
        srv = self._util.get_service(srvtype)
        group = _import("rclpy.callback_groups")
        callback_group = (group.ReentrantCallbackGroup() if concurrent
                          else group.MutuallyExclusiveCallbackGroup())

        def callback(request: Any, response: Any) -> Any:
            reply = on_request(service, bytes(self._serial.serialize_message(request)))
            return response if reply is None else self._serial.deserialize_message(
                reply, srv.Response)

        return _Destroy(self._node, self._node.create_service(
            srv, service, callback, callback_group=callback_group), "service")

    def _shutdown(self) -> None:
        self._executor.shutdown()
        self._node.destroy_node()
        self._rclpy.shutdown(context=self._context)
