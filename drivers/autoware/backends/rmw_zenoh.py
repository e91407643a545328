"""rmw_zenoh mapping (ROS 2's zenoh middleware, Jazzy and Humble): typed keys, attachments,
liveliness.

Every publisher, subscription, server and client announces itself with a liveliness token under
`@ros2_lv/`, so `ros2 topic list` and ROS 2 subscribers' matching see it. Subscriptions listen
with `*` in place of the type hash and accept any hash whose payload decodes (a differing hash
is counted as `hash_mismatch`); samples, requests and replies without the 33-byte attachment are
counted as `bad_attachment` and dropped, as rmw_zenoh does.

Humble's rmw_zenoh (0.1.x) writes `TypeHashNotSupported` where Jazzy writes the RIHS01 hash, and
its subscriptions, servers and clients use exact keys: a Jazzy-keyed publication or query
reaches no Humble peer. `ros_distro` picks the hash part: `humble`, `jazzy` (RIHS01: Iron and
later), or `auto`: learned per endpoint from the peers' liveliness tokens (a publication goes to
the keys the topic's subscriptions announce, a call to the key its server announces; a server
answers on both keys).
"""

from __future__ import annotations

import itertools
import logging
import threading
import time
from collections.abc import Callable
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

log = logging.getLogger(__name__)
_NODE_ID = 0
_LEARN_TIMEOUT_S = 1.0  # a liveliness query for a service's server, when none is known yet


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
    """One publisher entity; `keys()` says which data keys to put on (one, or in `auto` those
    of the subscriptions present), each declared on first use."""

    def __init__(self, declare: Callable[[str], Any], endpoint: _Endpoint,
                 keys: Callable[[], list[str]]) -> None:
        self._declare = declare
        self._endpoint = endpoint
        self._keys = keys
        self._publishers: dict[str, Any] = {}
        self._lock = threading.Lock()

    def put(self, data: bytes) -> None:
        _, attachment = self._endpoint.next_attachment()
        for key in self._keys():
            with self._lock:
                publisher = self._publishers.get(key)
                if publisher is None:
                    publisher = self._publishers[key] = self._declare(key)
            publisher.put(data, attachment=attachment)

    def close(self) -> None:
        with self._lock:
            publishers = list(self._publishers.values())
        Undeclare(self._endpoint.token, *publishers).close()


class RmwZenohBridge(ZenohBridge):
    """Speaks to ROS 2 nodes running rmw_zenoh_cpp, through their zenoh router."""

    mapping = "rmw_zenoh"

    def __init__(self, cfg: AutowareZenoh, *, session: zenoh.Session | None = None,
                 node_name: str = "smdt_bridge", on_bad: OnBad | None = None) -> None:
        super().__init__(cfg, session=session, node_name=node_name, on_bad=on_bad)
        self.domain_id = cfg.domain_id
        self.namespace = "/" + cfg.namespace.strip("/")
        self.ros_distro = cfg.ros_distro
        self.zid = str(self.session.zid())
        self._entity_ids = itertools.count(1)
        self._clients: dict[str, _Endpoint] = {}
        self._clients_lock = threading.Lock()
        self._peers: dict[str, wire.EntityToken] = {}  # alive tokens of other sessions
        self._peers_lock = threading.Lock()
        self._peer_watch = self.session.liveliness().declare_subscriber(
            f"{wire.ADMIN_SPACE}/{self.domain_id}/**", self._on_token, history=True)
        self._node_token = self.session.liveliness().declare_token(wire.node_token(
            domain_id=self.domain_id, zid=self.zid, node_id=_NODE_ID, namespace=self.namespace,
            node=node_name))

    # -- which type hash: configured, or learned from the peers ----------------------------
    def _on_token(self, sample: zenoh.Sample) -> None:
        key = str(sample.key_expr)
        if sample.kind == zenoh.SampleKind.DELETE:
            with self._peers_lock:
                self._peers.pop(key, None)
            return
        token = wire.parse_entity_token(key)
        if token is None or token.zid == self.zid:
            return
        with self._peers_lock:
            new_distro = not any(t.type_hash == token.type_hash for t in self._peers.values())
            self._peers[key] = token
        if new_distro:
            log.info("rmw_zenoh peer %s announces %s", token.zid,
                     "Humble (TypeHashNotSupported)" if token.type_hash == wire.HUMBLE_TYPE_HASH
                     else "type hashes (Iron or later)")

    def peer_hashes(self, kinds: tuple[str, ...], name: str, dds_type: str) -> list[str]:
        """Type-hash parts the peers' `kinds` endpoints for `name` (fully qualified) announce."""
        with self._peers_lock:
            found = {t.type_hash for t in self._peers.values()
                     if t.kind in kinds and t.name == name and t.dds_type == dds_type}
        return sorted(found)

    def learned_distro(self) -> str | None:
        """'humble' once a peer announced TypeHashNotSupported, 'jazzy' for RIHS01 only."""
        with self._peers_lock:
            hashes = {t.type_hash for t in self._peers.values()}
        if wire.HUMBLE_TYPE_HASH in hashes:
            return "humble"
        return "jazzy" if hashes else None

    def _own_hash(self, typename: str) -> str:
        """The hash our tokens carry: the configured distro's, or in auto the learned one."""
        distro = self.ros_distro if self.ros_distro != "auto" else self.learned_distro()
        return wire.HUMBLE_TYPE_HASH if distro == "humble" else type_hash(typename)

    def _hashes_for(self, kinds: tuple[str, ...], name: str, typename: str) -> list[str]:
        """Hash parts to send to: fixed by the config, or those the matching peers announce
        (ours first; a foreign RIHS01 hash is another definition: counted, not used)."""
        if self.ros_distro == "humble":
            return [wire.HUMBLE_TYPE_HASH]
        ours = type_hash(typename)
        if self.ros_distro == "jazzy":
            return [ours]
        found = self.peer_hashes(kinds, "/" + fully_qualified(name, self.namespace),
                                 dds_type_name(typename))
        usable = [h for h in (ours, wire.HUMBLE_TYPE_HASH) if h in found]
        if len(usable) < len(found):
            self.count("hash_mismatch")
        return usable or [self._own_hash(typename)]

    def _learn_server(self, service: str, timeout: float) -> None:
        """Ask the router for the service's server tokens (the watcher may not have them yet)."""
        name = wire.mangle("/" + fully_qualified(service, self.namespace))
        replies = self.session.liveliness().get(
            f"{wire.ADMIN_SPACE}/{self.domain_id}/*/*/*/SS/*/*/*/{name}/**", timeout=timeout)
        for reply in replies:
            if reply.ok is not None:
                self._on_token(reply.ok)

    # -- keys and endpoints ----------------------------------------------------------------
    def data_key(self, name: str, typename: str, hash_part: str | None = None) -> str:
        """The key of a topic or service; `hash_part` defaults to the hash our tokens carry."""
        return wire.topic_key(self.domain_id, fully_qualified(name, self.namespace),
                              dds_type_name(typename), hash_part or self._own_hash(typename))

    def _endpoint(self, kind: wire.EntityKind, name: str, typename: str, qos: QoS,
                  hash_part: str | None = None) -> _Endpoint:
        token = wire.entity_token(
            domain_id=self.domain_id, zid=self.zid, node_id=_NODE_ID,
            entity_id=next(self._entity_ids), kind=kind, namespace=self.namespace,
            node=self.node_name, name="/" + fully_qualified(name, self.namespace),
            dds_type=dds_type_name(typename), type_hash=hash_part or self._own_hash(typename),
            qos=wire.qos_keyexpr(reliable=qos.reliable, transient_local=qos.transient_local,
                                 depth=qos.depth))
        return _Endpoint(self.session, token)

    def _declare_subscriber(self, topic: str, msgtype: str, on_payload: OnPayload,
                            qos: QoS) -> Handle:
        accepted = {type_hash(msgtype), wire.HUMBLE_TYPE_HASH}

        def on_sample(sample: zenoh.Sample) -> None:
            key = str(sample.key_expr)
            attachment = sample.attachment.to_bytes() if sample.attachment is not None else None
            try:
                meta = wire.unpack_attachment(attachment, key)
            except AttachmentError as err:
                self.report(err)
                return
            if key.rsplit("/", 1)[-1] not in accepted:
                self.count("hash_mismatch")
            on_payload(key, sample.payload.to_bytes(), meta.source_timestamp_ns / 1e9)

        endpoint = self._endpoint("MS", topic, msgtype, qos)
        subscriber = self.zenoh_subscriber(self.data_key(topic, msgtype, "*"), on_sample, qos)
        return Undeclare(endpoint.token, subscriber)

    def _declare_publisher(self, topic: str, msgtype: str, qos: QoS) -> RawPublisher:
        endpoint = self._endpoint("MP", topic, msgtype, qos)

        def keys() -> list[str]:
            return [self.data_key(topic, msgtype, h)
                    for h in self._hashes_for(("MS",), topic, msgtype)]

        return _Publisher(lambda key: self.zenoh_publisher(key, qos), endpoint, keys)

    def _request(self, service: str, srvtype: str, data: bytes, timeout: float) -> bytes:
        hashes = self._hashes_for(("SS",), service, srvtype)
        if self.ros_distro == "auto" and not self.peer_hashes(
                ("SS",), "/" + fully_qualified(service, self.namespace), dds_type_name(srvtype)):
            self._learn_server(service, min(_LEARN_TIMEOUT_S, timeout / 2))
            hashes = self._hashes_for(("SS",), service, srvtype)
        key = self.data_key(service, srvtype, hashes[0])
        with self._clients_lock:
            client = self._clients.get(key)
            if client is None:
                client = self._clients[key] = self._endpoint("SC", service, srvtype,
                                                             DEFAULT_QOS, hashes[0])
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
        """A server per hash part: in auto both, since clients of either distro may come."""
        hashes = ([type_hash(srvtype), wire.HUMBLE_TYPE_HASH] if self.ros_distro == "auto"
                  else [self._own_hash(srvtype)])
        entities: list[Any] = []
        for hash_part in hashes:
            key = self.data_key(service, srvtype, hash_part)
            endpoint = self._endpoint("SS", service, srvtype, DEFAULT_QOS, hash_part)
            entities += [endpoint.token, self.zenoh_queryable(
                key, self._query_handler(key, on_request), concurrent=concurrent)]
        return Undeclare(*entities)

    def _query_handler(self, key: str, on_request: OnRequest) -> Callable[[zenoh.Query], None]:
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

        return on_query

    def _shutdown(self) -> None:
        Undeclare(self._peer_watch, self._node_token,
                  *(c.token for c in self._clients.values())).close()
        super()._shutdown()
