"""zenoh sessions from the deployment config, and typed publish/subscribe of wire messages."""

from __future__ import annotations

import json
import logging
from collections.abc import Callable, Mapping
from typing import Any, Generic

import zenoh

from smdt.config import ZenohConfig
from smdt.errors import MessageError, TransportError
from smdt.messages import M, decode, encode

log = logging.getLogger(__name__)

OnMessage = Callable[[str, M], None]
OnBadMessage = Callable[[str, bytes, MessageError], None]


def zenoh_config(cfg: ZenohConfig, extra: Mapping[str, Any] | None = None) -> zenoh.Config:
    """A zenoh.Config with explicit endpoints; multicast scouting only when configured.

    `extra` maps config paths to values (TLS and access control: smdt.security.tls)."""
    conf = zenoh.Config()
    conf.insert_json5("mode", json.dumps(cfg.mode))
    conf.insert_json5("scouting/multicast/enabled", json.dumps(cfg.multicast_scouting))
    if cfg.connect:
        conf.insert_json5("connect/endpoints", json.dumps(list(cfg.connect)))
    if cfg.listen:
        conf.insert_json5("listen/endpoints", json.dumps(list(cfg.listen)))
    for path, value in (extra or {}).items():
        conf.insert_json5(path, json.dumps(value))
    if any(asks_kernel_port(loc) for loc in cfg.listen):
        # the only way to learn the port the kernel gave is the session's admin space
        # (`@/<zid>/<mode>` lists its locators); read-only, and only for such sessions
        conf.insert_json5("adminspace/enabled", "true")
        conf.insert_json5("adminspace/permissions", json.dumps({"read": True, "write": False}))
    return conf


def asks_kernel_port(locator: str) -> bool:
    """True for a listen locator on port 0 ('tcp/127.0.0.1:0'): the kernel picks the port."""
    hostport = locator.split("/", 1)[-1].split("#", 1)[0].split("?", 1)[0]
    return hostport.rpartition(":")[2] == "0"


def listen_locators(session: zenoh.Session, mode: str, timeout: float = 5.0) -> list[str]:
    """The locators a router or peer session listens on, ports as bound (read from its admin
    space, enabled by `zenoh_config` when a listen endpoint asks for port 0)."""
    zid = session.info.zid()
    for reply in session.get(f"@/{zid}/{mode}", timeout=timeout):
        if reply.ok is not None:
            info = json.loads(reply.ok.payload.to_bytes())
            return [str(loc) for loc in info.get("locators", [])]
    raise TransportError(f"zenoh {mode} session {zid}: its admin space did not answer "
                         f"(is adminspace enabled?)")


def open_session(cfg: ZenohConfig, extra: Mapping[str, Any] | None = None) -> zenoh.Session:
    """Open a zenoh session as configured; a failure is a TransportError naming the endpoints."""
    try:
        return zenoh.open(zenoh_config(cfg, extra))
    except zenoh.ZError as err:
        where = ", ".join([*cfg.listen, *cfg.connect]) or "no endpoints"
        raise TransportError(f"cannot open zenoh {cfg.mode} session ({where}): {err}") from err


class Publisher(Generic[M]):
    """Publishes one message type on one key; `express` skips batching for latency."""

    def __init__(self, session: zenoh.Session, key: str, *, express: bool = True) -> None:
        self.key = key
        self._pub = session.declare_publisher(
            key, express=express, congestion_control=zenoh.CongestionControl.BLOCK
        )

    def put(self, msg: M) -> None:
        self._pub.put(encode(msg))

    def put_bytes(self, data: bytes) -> None:
        self._pub.put(data)

    def has_subscribers(self) -> bool:
        return bool(self._pub.matching_status.matching)

    def close(self) -> None:
        self._pub.undeclare()


def subscribe(
    session: zenoh.Session,
    key_expr: str,
    msg_type: type[M],
    on_message: OnMessage[M],
    on_bad: OnBadMessage | None = None,
) -> zenoh.Subscriber:
    """Decode every sample on `key_expr` as `msg_type`; bad payloads go to `on_bad`, never raise.

    Callbacks run on zenoh's threads: keep them short and hand work to a queue.
    """

    def handler(sample: zenoh.Sample) -> None:
        key = str(sample.key_expr)
        data = sample.payload.to_bytes()
        try:
            msg = decode(data, msg_type)
        except MessageError as err:
            if on_bad is not None:
                on_bad(key, data, err)
            return
        try:
            on_message(key, msg)
        except Exception:  # a consumer bug must not kill zenoh's callback thread
            log.exception("handler for %s failed", key)

    return session.declare_subscriber(key_expr, handler)
