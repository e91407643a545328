"""zenoh-bridge-ros2dds mapping: key = [namespace/]ROS name, payload = CDR, no attachment.

Services are zenoh queries: the request CDR is the query payload, the response CDR the reply
(the bridge adds and strips DDS's request header itself).
"""

from __future__ import annotations

import time
from typing import Any

import zenoh
from typing_extensions import override

from smdt.drivers.autoware.backends.zenoh_common import Undeclare, ZenohBridge, check_ros_name
from smdt.drivers.autoware.bridge import Handle, OnPayload, OnRequest, QoS, RawPublisher


class _Publisher:
    def __init__(self, publisher: Any) -> None:
        self._publisher = publisher

    def put(self, data: bytes) -> None:
        self._publisher.put(data)

    def close(self) -> None:
        Undeclare(self._publisher).close()


class Ros2DdsBridge(ZenohBridge):
    """Talks to a zenoh-bridge-ros2dds (or another instance of this backend) over zenoh."""

    mapping = "ros2dds"

    def key(self, name: str) -> str:
        """`/perception/x` -> `perception/x`, behind the bridge's namespace when one is set."""
        check_ros_name(name)
        return "/".join(p for p in (self.cfg.namespace.strip("/"), name.strip("/")) if p)

    @override
    def _declare_subscriber(self, topic: str, msgtype: str, on_payload: OnPayload,
                            qos: QoS) -> Handle:
        key = self.key(topic)

        def on_sample(sample: zenoh.Sample) -> None:
            on_payload(str(sample.key_expr), sample.payload.to_bytes(), time.time())

        return Undeclare(self.zenoh_subscriber(key, on_sample, qos))

    @override
    def _declare_publisher(self, topic: str, msgtype: str, qos: QoS) -> RawPublisher:
        return _Publisher(self.zenoh_publisher(self.key(topic), qos))

    @override
    def _request(self, service: str, srvtype: str, data: bytes, timeout: float) -> bytes:
        return self.zenoh_query(self.key(service), data, timeout).payload.to_bytes()

    @override
    def _declare_server(self, service: str, srvtype: str, on_request: OnRequest,
                        concurrent: bool) -> Handle:
        key = self.key(service)

        def on_query(query: zenoh.Query) -> None:
            data = query.payload.to_bytes() if query.payload is not None else b""
            reply = on_request(key, data)
            if reply is not None:
                query.reply(key, reply)

        return Undeclare(self.zenoh_queryable(key, on_query, concurrent=concurrent))
