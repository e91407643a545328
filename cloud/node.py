"""`CloudNode`: the cloud's zenoh side and HTTP server around one `CloudService`.

The constructor opens the zenoh session (subscribers to every device stream, the DT publishers);
`open()` starts the HTTP API (uvicorn in a thread; the live view at /view) and, when
configured, the Foxglove WebSocket server; `step()` drains what zenoh callbacks queued
(cloud.ingest_queue: bounded per source, oldest shed first) into the engine, steps it, pushes
changed routes on cav/<id>/route and publishes the snapshot and event changes; `close()` stops
HTTP, then zenoh.

Only the deployment's devices reach the engine: an arrival on the key of an id the deployment
does not list, or whose `src` is not the key's device, is dropped in the zenoh callback and
counted in one bounded counter (`smdt_ingest_foreign{reason}`), so no invented id gets a stream,
a metric label, a DT object or a user (TLS and access control at the router are the first
line; this is the second).
"""

from __future__ import annotations

import logging
import socket
import threading
import time
from dataclasses import dataclass
from typing import Any

import uvicorn
import zenoh

from smdt import keys
from smdt.cloud.api import create_app
from smdt.cloud.ingest_queue import IngestQueue
from smdt.cloud.service import CloudService
from smdt.cloud.view.stream import frame_message
from smdt.errors import MessageError, TransportError
from smdt.lifecycle import Closers
from smdt.logs import EveryMinute
from smdt.messages import CavState, Health, ObjectList, encode
from smdt.security.tls import cloud_settings, uvicorn_ssl
from smdt.transport import (
    Publisher,
    asks_kernel_port,
    listen_locators,
    open_session,
    subscribe,
)

log = logging.getLogger("smdt.cloud")
STREAMS: tuple[tuple[str, str, type[Any]], ...] = (
    ("rsu", "objects", ObjectList), ("cav", "objects", ObjectList),
    ("cav", "state", CavState), ("rsu", "health", Health),
)
HTTP_START_S = 15.0


@dataclass(frozen=True)
class Arrival:
    role: str
    topic: str
    device: str
    received: float
    msg: Any = None
    error: MessageError | None = None


def _shed_record(a: Arrival) -> tuple[str, str, int, float, float] | None:
    """What the seq counters need of a shed arrival (not its objects)."""
    if a.msg is None or a.error is not None:
        return None
    return f"{a.role}/{a.topic}", a.msg.src, a.msg.seq, a.msg.stamp, a.received


class CloudNode:
    """The cloud daemon's serving parts; the engine is only touched under `service.lock`."""

    def __init__(self, service: CloudService) -> None:
        self.service = service
        self.dep = service.dep
        # bounded per source, newest kept: a cloud that falls behind sheds old lists
        self.inbox: IngestQueue[Arrival] = IngestQueue(self.dep.cloud.ingest_per_source,
                                                       summarize=_shed_record)
        self._shed_seen: dict[str, int] = {}
        self.limiter = EveryMinute()
        self.devices = {"rsu": frozenset(r.id for r in self.dep.rsus),
                        "cav": frozenset(c.id for c in self.dep.cavs)}
        self._pubs: dict[str, Publisher[Any]] = {}
        self._subs: list[zenoh.Subscriber] = []
        self._closers = Closers("cloud")
        self.foxglove: Any = None  # view.foxglove.FoxgloveLive when cloud.foxglove.enabled
        self.session = open_session(self.dep.transport.cloud, cloud_settings(self.dep))
        self._closers.push("zenoh session", self.session.close)
        try:
            self._closers.push("publishers", self._close_publishers)
            self._closers.push("subscribers", self._undeclare_subscribers)
            site = self.dep.site
            for role, topic, msg_type in STREAMS:
                on_message, on_bad = self._on(role, topic)
                self._subs.append(subscribe(self.session, keys.all_of(site, role, topic),
                                            msg_type, on_message, on_bad))
            self._pubs["snapshot"] = Publisher(self.session, keys.dt_snapshot(site),
                                               express=False)
            self._pubs["events"] = Publisher(self.session, keys.dt_events(site))
        except BaseException:
            self._closers.close()
            raise

    def open(self) -> None:
        """Start the HTTP API; returns once it listens (TransportError if it does not). The
        socket is bound here, so `http_port` is the port served (port 0: the kernel's pick)."""
        http = self.dep.cloud.http
        family = socket.AF_INET6 if ":" in http.host else socket.AF_INET
        sock = socket.socket(family, socket.SOCK_STREAM)
        try:
            sock.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
            sock.bind((http.host, http.port))
            sock.listen(2048)
        except OSError as err:
            sock.close()
            raise TransportError(f"cannot bind HTTP {http.host}:{http.port}: {err}") from err
        self._closers.push("HTTP socket", sock.close)
        self.http_port = int(sock.getsockname()[1])
        if http.public_url is None:
            scheme = "https" if uvicorn_ssl(self.dep) else "http"
            self.service.base_url = f"{scheme}://{http.host}:{self.http_port}"
        config = uvicorn.Config(create_app(self.service), log_config=None, access_log=False,
                                lifespan="off", limit_concurrency=http.max_concurrency,
                                timeout_keep_alive=http.keep_alive_s,
                                **uvicorn_ssl(self.dep))
        server = uvicorn.Server(config)
        thread = threading.Thread(target=server.run, kwargs={"sockets": [sock]}, name="http",
                                  daemon=True)

        def stop_http() -> None:
            server.should_exit = True
            thread.join(timeout=5.0)

        if self.dep.cloud.foxglove.enabled:
            self._open_foxglove()
        thread.start()
        self._closers.push("HTTP server", stop_http)
        deadline = time.monotonic() + HTTP_START_S
        while not server.started:
            if not thread.is_alive() or time.monotonic() > deadline:
                raise TransportError(f"HTTP server did not start on {http.host}:{self.http_port}")
            time.sleep(0.01)
        if self.service.readers:
            log.info("live view at %s/view (an operator read token is required)",
                     self.service.base_url)
        else:
            log.info("live view off: no operator read token in cloud.http.readers")

    def _open_foxglove(self) -> None:
        from smdt.cloud.view.foxglove import FoxgloveLive  # noqa: PLC0415  (opt-in: the SDK
        # loads only when the deployment asks for it)

        config = self.dep.cloud.foxglove
        self.foxglove = FoxgloveLive(config, f"smdt {self.dep.site}")
        self._closers.push("Foxglove server", self.foxglove.close)
        log.info("Foxglove WebSocket server on %s:%d", config.host, self.foxglove.port)

    def zenoh_locators(self) -> list[str]:
        """The locators the cloud's router listens on, as bound."""
        cfg = self.dep.transport.cloud
        if not any(asks_kernel_port(loc) for loc in cfg.listen):
            return list(cfg.listen)
        return listen_locators(self.session, cfg.mode)

    def close(self) -> None:
        """Stop HTTP, then undeclare the subscribers and publishers and close the session."""
        self._closers.close()

    def _undeclare_subscribers(self) -> None:
        for sub in self._subs:
            sub.undeclare()

    def _close_publishers(self) -> None:
        for pub in self._pubs.values():
            pub.close()

    # ---- zenoh ---------------------------------------------------------------------------
    def _configured(self, role: str, key: str) -> str | None:
        """The key's device when the deployment lists it in `role`; else counted, None."""
        parsed = keys.parse_device_key(key)
        if parsed is None or parsed.device not in self.devices[role]:
            self._foreign("unknown_device", key)
            return None
        return parsed.device

    def _foreign(self, reason: str, key: str) -> None:
        self.service.metrics.foreign.labels(reason).inc()
        if self.limiter.allow(f"foreign/{reason}"):  # one line a minute, whatever the flood
            log.warning("dropped an arrival on %s: %s (counted in smdt_ingest_foreign)",
                        key[:160], reason.replace("_", " "))

    def _on(self, role: str, topic: str) -> tuple[Any, Any]:
        def on_message(key: str, msg: Any) -> None:
            device = self._configured(role, key)
            if device is None:
                return
            if msg.src != device:  # another device (or an invented one) on this device's key
                self._foreign("src_not_key", key)
                return
            self.inbox.put(Arrival(role, topic, device, time.time(), msg))

        def on_bad(key: str, _data: bytes, err: MessageError) -> None:
            device = self._configured(role, key)
            if device is not None:
                self.inbox.put(Arrival(role, topic, device, time.time(), error=err))

        return on_message, on_bad

    def _route_pub(self, cav_id: str) -> Publisher[Any]:
        pub = self._pubs.get(f"route/{cav_id}")
        if pub is None:
            pub = self._pubs[f"route/{cav_id}"] = Publisher(self.session,
                                                             keys.cav_route(self.dep.site, cav_id))
        return pub

    # ---- the loop ------------------------------------------------------------------------
    def _apply(self, a: Arrival) -> None:
        engine, metrics = self.service.engine, self.service.metrics
        stream = f"{a.role}/{a.topic}"
        if a.error is not None:
            engine.ingest.reject(stream, a.device)
            if self.limiter.allow(f"{stream}/{a.device}"):
                log.warning("bad message on %s from %s: %s", stream, a.device, a.error)
            return
        msg = a.msg
        if isinstance(msg, ObjectList):
            if not engine.ingest_objects(msg, a.received, a.role):
                return
            metrics.observe("dt_age", self.service.clock() - msg.stamp)
            if a.role == "rsu":
                metrics.observe("i2c", a.received - msg.stamp)
                if msg.sensed_at > 0:
                    metrics.observe("rsu_compute", msg.stamp - msg.sensed_at)
            else:
                metrics.observe("v2c", a.received - msg.stamp)
        elif isinstance(msg, CavState):
            if engine.ingest_state(msg, a.received):
                metrics.observe("v2c", a.received - msg.stamp)
                metrics.observe("localization", msg.localization_ms / 1e3)
        elif isinstance(msg, Health) and engine.ingest.accept(stream, msg.src, msg.seq,
                                                              msg.stamp, a.received):
            metrics.rsu_reported.labels(msg.src).set(msg.t_rsu_ms / 1e3)
            engine.rsu_health[msg.src] = (msg, a.received)

    def step(self, _monotonic: float) -> None:
        service = self.service
        now = service.clock()
        with service.lock:
            for record in self.inbox.take_shed():  # received, not applied: still delivered
                if record is not None:
                    service.engine.ingest.accept(*record)
            for arrival in self.inbox.drain():
                self._apply(arrival)
            result = service.engine.step(now)
            replies = [service.reply(r, now) for r in result.replanned]
            snap = service.snapshot()
            watched = service.view.watched or self.foxglove is not None
            view = service.view_source.inputs(snap, now) if watched else None
            snapshot = encode(snap)
        for stream, n in list(self.inbox.shed.items()):
            if n > self._shed_seen.get(stream, 0):
                service.metrics.shed.labels(stream).inc(n - self._shed_seen.get(stream, 0))
                self._shed_seen[stream] = n
        if view is not None:
            frame = frame_message(service.view_source.layout, view, now)
            if service.view.watched:
                service.view.publish(frame)
            if self.foxglove is not None:
                self.foxglove.publish(service.view_source.layout.message, frame)
        service.metrics.observe("cloud_monitoring", result.monitoring_ms / 1e3)
        if result.replanned:
            service.metrics.observe("cloud_planning", result.planning_ms / 1e3)
        for reply in replies:
            self._route_pub(reply.cav_id).put(reply)
            service.given.add(reply, "pushed")
            service.metrics.routes.labels(reply.status, "push").inc()
            log.info("pushed route %s v%d to %s (%s)", reply.route_id, reply.version,
                     reply.cav_id, reply.status)
        for event in (*result.opened, *result.cleared):
            self._pubs["events"].put(event)
            log.info("event %s %s on %s %s", event.event_id, event.state, event.where,
                     event.element)
        self._pubs["snapshot"].put_bytes(snapshot)
