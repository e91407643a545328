"""rmw_zenoh mapping (ROS 2 Jazzy's zenoh middleware): typed keys, attachments, liveliness.

Every publisher, subscription, server and client announces itself with a liveliness token under
`@ros2_lv/`, so `ros2 topic list` and ROS 2 subscribers' matching see it. Subscriptions listen
with `*` in place of the type hash and accept any hash whose payload decodes (a differing hash
is counted as `hash_mismatch`); samples, requests and replies without the 33-byte attachment are
counted as `bad_attachment` and dropped, as rmw_zenoh does.
"""

from __future__ import annotations

import itertools
import threading
import time
from typing import TYPE_CHECKING, Any

import zenoh

from smdt.drivers.autoware.backends import rmw_zenoh_wire as wire
from smdt.drivers.autoware.backends.zenoh_common import Undeclare, ZenohBridge, fully_qualified
from smdt.drivers.autoware.bridge import (
    DEFAULT_QOS,
    Handle,
    OnBad,
    OnPayload,
    OnRequest,
    QoS,
    RawPublisher,
)
from smdt.drivers.autoware.errors import AttachmentError
from smdt.drivers.autoware.types import dds_type_name, type_hash

if TYPE_CHECKING:
    from smdt.config import AutowareZenoh

_NODE_ID = 0


class _Endpoint:
    """One announced entity: its liveliness token, GID and sequence numbers (starting at 1)."""

    def __init__(self, session: zenoh.Session, token_key: str) -> None:
        self.token = session.liveliness().declare_token(token_key)
        self.gid = wire.gid_of(token_key)
        self._seq = itertools.count(1)
        self._lock = threading.Lock()

    def next_attachment(self) -> tuple[int, bytes]:
        with self._lock:
            seq = next(self._seq)
        return seq, wire.pack_attachment(seq, time.time_ns(), self.gid)


class _Publisher:
    def __init__(self, publisher: Any, endpoint: _Endpoint) -> None:
        self._publisher = publisher
        self._endpoint = endpoint

    def put(self, data: bytes) -> None:
        _, attachment = self._endpoint.next_attachment()
        self._publisher.put(data, attachment=attachment)

    def close(self) -> None:
        Undeclare(self._endpoint.token, self._publisher).close()


class RmwZenohBridge(ZenohBridge):
    """Speaks to ROS 2 nodes running rmw_zenoh_cpp, through their zenoh router."""

    mapping = "rmw_zenoh"

    def __init__(self, cfg: AutowareZenoh, *, session: zenoh.Session | None = None,
                 node_name: str = "smdt_bridge", on_bad: OnBad | None = None) -> None:
        super().__init__(cfg, session=session, node_name=node_name, on_bad=on_bad)
        self.domain_id = cfg.domain_id
        self.namespace = "/" + cfg.namespace.strip("/")
        self.zid = str(self.session.zid())
        self._entity_ids = itertools.count(1)
        self._clients: dict[str, _Endpoint] = {}
        self._clients_lock = threading.Lock()
        self._node_token = self.session.liveliness().declare_token(wire.node_token(
            domain_id=self.domain_id, zid=self.zid, node_id=_NODE_ID, namespace=self.namespace,
            node=node_name))

    def data_key(self, name: str, typename: str, hash_part: str | None = None) -> str:
        """The key of a topic or service; `hash_part` defaults to the type's own RIHS01 hash."""
        return wire.topic_key(self.domain_id, fully_qualified(name, self.namespace),
                              dds_type_name(typename), hash_part or type_hash(typename))

    def _endpoint(self, kind: wire.EntityKind, name: str, typename: str, qos: QoS) -> _Endpoint:
        token = wire.entity_token(
            domain_id=self.domain_id, zid=self.zid, node_id=_NODE_ID,
            entity_id=next(self._entity_ids), kind=kind, namespace=self.namespace,
            node=self.node_name, name="/" + fully_qualified(name, self.namespace),
            dds_type=dds_type_name(typename), type_hash=type_hash(typename),
            qos=wire.qos_keyexpr(reliable=qos.reliable, transient_local=qos.transient_local,
                                 depth=qos.depth))
        return _Endpoint(self.session, token)

    def _declare_subscriber(self, topic: str, msgtype: str, on_payload: OnPayload,
                            qos: QoS) -> Handle:
        ours = type_hash(msgtype)

        def on_sample(sample: zenoh.Sample) -> None:
            key = str(sample.key_expr)
            attachment = sample.attachment.to_bytes() if sample.attachment is not None else None
            try:
                meta = wire.unpack_attachment(attachment, key)
            except AttachmentError as err:
                self.report(err)
                return
            if key.rsplit("/", 1)[-1] != ours:
                self.count("hash_mismatch")
            on_payload(key, sample.payload.to_bytes(), meta.source_timestamp_ns / 1e9)

        endpoint = self._endpoint("MS", topic, msgtype, qos)
        subscriber = self.zenoh_subscriber(self.data_key(topic, msgtype, "*"), on_sample, qos)
        return Undeclare(endpoint.token, subscriber)

    def _declare_publisher(self, topic: str, msgtype: str, qos: QoS) -> RawPublisher:
        endpoint = self._endpoint("MP", topic, msgtype, qos)
        return _Publisher(self.zenoh_publisher(self.data_key(topic, msgtype), qos), endpoint)

    def _request(self, service: str, srvtype: str, data: bytes, timeout: float) -> bytes:
        key = self.data_key(service, srvtype)
        with self._clients_lock:
            client = self._clients.get(key)
            if client is None:
                client = self._clients[key] = self._endpoint("SC", service, srvtype, DEFAULT_QOS)
        seq, attachment = client.next_attachment()

        def ours(sample: zenoh.Sample) -> bool:
            raw = sample.attachment.to_bytes() if sample.attachment is not None else None
            try:
                meta = wire.unpack_attachment(raw, key)
            except AttachmentError as err:
                self.report(err)
                return False
            return meta.sequence_number == seq and meta.gid == client.gid

        sample = self.zenoh_query(key, data, timeout, attachment=attachment,
                                  target=zenoh.QueryTarget.ALL_COMPLETE, accept=ours)
        return sample.payload.to_bytes()

    def _declare_server(self, service: str, srvtype: str, on_request: OnRequest,
                        concurrent: bool) -> Handle:
        key = self.data_key(service, srvtype)
        endpoint = self._endpoint("SS", service, srvtype, DEFAULT_QOS)

        def on_query(query: zenoh.Query) -> None:
            raw = query.attachment.to_bytes() if query.attachment is not None else None
            try:
                meta = wire.unpack_attachment(raw, key)
            except AttachmentError as err:  # rmw_zenoh cannot take such a request either
                self.report(err)
                return
            reply = on_request(key, query.payload.to_bytes() if query.payload is not None else b"")
            if reply is not None:
                query.reply(key, reply, attachment=wire.pack_attachment(
                    meta.sequence_number, time.time_ns(), meta.gid))

        return Undeclare(endpoint.token,
                         self.zenoh_queryable(key, on_query, concurrent=concurrent))

    def _shutdown(self) -> None:
        Undeclare(self._node_token, *(c.token for c in self._clients.values())).close()
        super()._shutdown()
