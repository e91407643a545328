"""`CloudNode`: the cloud's zenoh side and HTTP server around one `CloudService`.

The constructor opens the zenoh session (subscribers to every device stream, the DT publishers);
`open()` starts the HTTP API (uvicorn in a thread); `step()` drains what zenoh callbacks queued
(cloud.ingest_queue: bounded per source, oldest shed first) into the engine, steps it, pushes
changed routes on cav/<id>/route and publishes the snapshot and event changes; `close()` stops
HTTP, then zenoh.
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
from smdt.errors import MessageError, TransportError
from smdt.lifecycle import Closers
from smdt.logs import EveryMinute
from smdt.messages import CavState, Health, ObjectList, encode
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


class CloudNode:
    """The cloud daemon's serving parts; the engine is only touched under `service.lock`."""

    def __init__(self, service: CloudService) -> None:
        self.service = service
        self.dep = service.dep
        # bounded per source, newest kept: a cloud that falls behind sheds old lists
        self.inbox: IngestQueue[Arrival] = IngestQueue(self.dep.cloud.ingest_per_source)
        self._shed_seen: dict[str, int] = {}
        self.limiter = EveryMinute()
        self._pubs: dict[str, Publisher[Any]] = {}
        self._subs: list[zenoh.Subscriber] = []
        self._closers = Closers("cloud")
        self.session = open_session(self.dep.transport.cloud)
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
            self.service.base_url = f"http://{http.host}:{self.http_port}"
        config = uvicorn.Config(create_app(self.service), log_config=None, access_log=False,
                                lifespan="off")
        server = uvicorn.Server(config)
        thread = threading.Thread(target=server.run, kwargs={"sockets": [sock]}, name="http",
                                  daemon=True)

        def stop_http() -> None:
            server.should_exit = True
            thread.join(timeout=5.0)

        thread.start()
        self._closers.push("HTTP server", stop_http)
        deadline = time.monotonic() + HTTP_START_S
        while not server.started:
            if not thread.is_alive() or time.monotonic() > deadline:
                raise TransportError(f"HTTP server did not start on {http.host}:{self.http_port}")
            time.sleep(0.01)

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
    def _on(self, role: str, topic: str) -> tuple[Any, Any]:
        def on_message(key: str, msg: Any) -> None:
            parsed = keys.parse_device_key(key)
            device = parsed.device if parsed else "?"
            if parsed and msg.src != parsed.device:
                err = MessageError(type(msg).__name__, "src",
                                   f"{msg.src!r} does not match the key's device {device!r}")
                self.inbox.put(Arrival(role, topic, device, time.time(), error=err))
                return
            self.inbox.put(Arrival(role, topic, device, time.time(), msg))

        def on_bad(key: str, _data: bytes, err: MessageError) -> None:
            parsed = keys.parse_device_key(key)
            self.inbox.put(Arrival(role, topic, parsed.device if parsed else "?", time.time(),
                                   error=err))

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

    def step(self, _monotonic: float) -> None:
        service = self.service
        now = service.clock()
        with service.lock:
            for arrival in self.inbox.drain():
                self._apply(arrival)
            result = service.engine.step(now)
            replies = [service.reply(r, now) for r in result.replanned]
            snapshot = encode(service.snapshot())
        for stream, n in list(self.inbox.shed.items()):
            if n > self._shed_seen.get(stream, 0):
                service.metrics.shed.labels(stream).inc(n - self._shed_seen.get(stream, 0))
                self._shed_seen[stream] = n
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
