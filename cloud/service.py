"""The cloud service around one engine: a lock, the CAVs' tokens, replies and what is published.

The HTTP API and the node's zenoh loop (`node.CloudNode`) both go through this object, so the
engine is only ever touched under `lock`, and replies and pushes are built the same way.
"""

from __future__ import annotations

import hashlib
import hmac
import itertools
import logging
import threading
import time
from collections.abc import Callable

from smdt.cloud.http_guard import AuthFailures
from smdt.cloud.metrics import CloudMetrics
from smdt.cloud.navigation.route_log import RouteLog
from smdt.cloud.navigation.route_store import RouteVersion
from smdt.cloud.snapshot import build_snapshot
from smdt.cloud.twin import DigitalTwin
from smdt.cloud.view.server import ViewHub, operator_readers
from smdt.cloud.view.source import ViewSource, rsus_of
from smdt.config import Deployment
from smdt.errors import ConfigError
from smdt.messages import Event, RouteReply, RouteRequest, Snapshot
from smdt.route_signature import RouteSigner

log = logging.getLogger("smdt.cloud")


def route_signer(dep: Deployment) -> RouteSigner | None:
    """The cloud's route signer from the deployment (None, with a warning, when it has none:
    CAVs then take no pushed route). The key must be the half of `route_public_key`."""
    cloud = dep.cloud
    if cloud.route_signing_key is None:
        log.warning("cloud.route_signing_key is not set: routes go out unsigned and CAVs "
                    "install no pushed route")
        return None
    signer = RouteSigner.from_file(cloud.route_signing_key)
    if signer.public_text != cloud.route_public_key:
        raise ConfigError(str(cloud.route_signing_key), [(
            "cloud.route_public_key", "is not the public half of cloud.route_signing_key")])
    return signer


class CloudService:
    def __init__(self, dep: Deployment, engine: DigitalTwin | None = None,
                 clock: Callable[[], float] = time.time) -> None:
        self.dep = dep
        self.engine = engine or DigitalTwin.from_deployment(dep)
        self.clock = clock
        self.lock = threading.RLock()
        self.metrics = CloudMetrics(self.engine.ingest, clock)
        self.auth_failures = AuthFailures()
        # only digests are kept: a memory dump or a log of this object holds no usable token
        self._cavs = [(bytes.fromhex(c.token_digest()), c.id) for c in dep.cavs]
        self._readers = [bytes.fromhex(r.token_digest()) for r in dep.cloud.http.readers]
        http = dep.cloud.http
        scheme = "https" if dep.transport.tls is not None or http.cert is not None else "http"
        self.base_url = (http.public_url or f"{scheme}://{http.host}:{http.port}").rstrip("/")
        self._seq = itertools.count(1)
        self.ready = False
        self.src = self.engine.config.src
        self.signer = route_signer(dep)
        self.view_source = ViewSource(self.engine, dep.site, rsus_of(dep), self.metrics)
        self.view = ViewHub()
        self.view.set_net(self.view_source.layout.message)
        self.readers = operator_readers(http)
        self.given = RouteLog()  # every reply served or pushed, for GET /v1/cavs/{id}/routes

    def cav_for_token(self, token: str) -> str | None:
        """The CAV a bearer token belongs to: its sha256 against every CAV's, each compare of
        two 32-byte digests in constant time, and every one made whatever matches."""
        given = hashlib.sha256(token.encode()).digest()
        found = None
        for digest, cav_id in self._cavs:
            if hmac.compare_digest(digest, given):
                found = cav_id
        return found

    def is_reader(self, token: str) -> bool:
        """Whether a bearer token is one of the operators' read tokens (cloud.http.readers)."""
        given = hashlib.sha256(token.encode()).digest()
        return sum(hmac.compare_digest(d, given) for d in self._readers) > 0

    def reply(self, route: RouteVersion, now: float, cav_id: str | None = None) -> RouteReply:
        ok = route.status != "unreachable"
        net = self.engine.net
        nodes = []
        if ok and route.links.size:
            nodes = [str(net.node_ids[net.link_from[route.links[0]]])] + [
                str(net.node_ids[n]) for n in net.link_to[route.links]]
        url = (f"{self.base_url}/v1/routes/{route.route_id}/waypoints.csv?version={route.version}"
               if ok else "")
        reply = RouteReply(
            src=self.src, seq=next(self._seq), stamp=now, cav_id=cav_id or route.user_id,
            status=route.status, reason=route.reason,  # type: ignore[arg-type]
            route_id=route.route_id if ok else "", version=route.version if ok else 0,
            links=[str(net.link_ids[i]) for i in route.links] if ok else [],
            nodes=nodes, length_m=route.length_m, eta_s=max(route.eta_s, 0.0),
            avoided_events=route.avoided, waypoints_url=url,
            sha256=route.sha256() if ok else "", planner_ms=route.planner_ms,
        )
        return self.signer.sign(reply) if self.signer is not None else reply

    def request_route(self, cav_id: str, req: RouteRequest) -> RouteReply:
        """Serve a CAV's route request (raises engine.PlaceError for unusable places)."""
        now = self.clock()
        with self.lock:
            route = None
            if req.reason == "reroute_failed":
                # Autoware kept its old route: the cloud records that instead of a new plan
                self.engine.update_user(cav_id, now, x=req.x, y=req.y, yaw=req.yaw,
                                        speed=req.speed)
                route = self.engine.keep_driven_route(cav_id, now)
            if route is None:
                route = self.engine.request_route(cav_id, now, x=req.x, y=req.y, yaw=req.yaw,
                                                  speed=req.speed, destination=req.destination)
            reply = self.reply(route, now, cav_id)
        self.given.add(reply, "served")
        self.metrics.observe("cloud_planning", route.planner_ms / 1e3)
        self.metrics.routes.labels(route.status, "http").inc()
        return reply

    def snapshot(self) -> Snapshot:
        now = self.clock()
        with self.lock:
            return build_snapshot(self.engine, now, next(self._seq))

    def events(self) -> tuple[list[Event], list[Event]]:
        with self.lock:
            return self.engine.events.active(), self.engine.events.cleared()
