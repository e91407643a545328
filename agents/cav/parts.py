"""Builds the CAV daemon's parts from the deployment: one place that opens things, one that closes.

Network (the deployment's SUMO net, for junctions and the default route), disk queue and route
memory (standalone.queue_dir), one zenoh session + HTTP client + prober per link, the Autoware
side (a zenoh session shared by the bridge and, for Autoware.AI, the loader trigger), the route
sink by flavour, the CAN vehicle, and the route service.
"""

from __future__ import annotations

import logging
import queue
from dataclasses import dataclass, field
from pathlib import Path

import zenoh

from smdt import keys
from smdt.agents.cav.autoware.ai import AiWaypointSink, ZenohLoaderTrigger
from smdt.agents.cav.autoware.listen import AutowareInputs
from smdt.agents.cav.autoware.local_commands import subscribe_destination
from smdt.agents.cav.autoware.sink import RouteSink
from smdt.agents.cav.autoware.universe import UniverseRouteSink
from smdt.agents.cav.links.cloud_client import CloudClient
from smdt.agents.cav.links.probe import Prober, ProbeResult
from smdt.agents.cav.links.zenoh_sessions import ZenohLink
from smdt.agents.cav.metrics import CavMetrics
from smdt.agents.cav.routing.confirmed import DrivenRoute, RouteMemory, default_route
from smdt.agents.cav.routing.service import RouteService
from smdt.agents.cav.uplink.outbox import DiskQueue
from smdt.config import CavConfig, Deployment, ZenohConfig, s_thre, service_budget_s
from smdt.drivers.autoware.backends.zenoh_common import DEFAULT_ROUTER
from smdt.drivers.autoware.bridge import AutowareBridge, open_bridge, resolve_mapping
from smdt.drivers.autoware.routing import RoutingClient
from smdt.drivers.can.vehicle import CanVehicle
from smdt.errors import MessageError
from smdt.logs import EveryMinute
from smdt.messages import Object, Place
from smdt.roadnet.net import RoadNet
from smdt.roadnet.sumo import load_roadnet
from smdt.transport import open_session

log = logging.getLogger("smdt.cav")


def max_gap_m(dep: Deployment) -> float:
    """Largest step between waypoints the CAV accepts as a connected path."""
    return max(3.0, 3.0 * dep.cloud.waypoint_spacing_m)


@dataclass
class Parts:
    dep: Deployment
    cav: CavConfig
    metrics: CavMetrics
    queue: DiskQueue
    memory: RouteMemory
    net: RoadNet | None = None
    endpoints: dict[str, ZenohLink] = field(default_factory=dict)
    clients: dict[str, CloudClient] = field(default_factory=dict)
    probe_results: queue.SimpleQueue[ProbeResult] = field(default_factory=queue.SimpleQueue)
    objects: queue.SimpleQueue[tuple[list[Object], float]] = field(
        default_factory=queue.SimpleQueue)
    destinations: queue.SimpleQueue[Place] = field(default_factory=queue.SimpleQueue)
    command_sub: zenoh.Subscriber | None = None
    prober: Prober | None = None
    autoware_session: zenoh.Session | None = None
    bridge: AutowareBridge | None = None
    inputs: AutowareInputs | None = None
    routing: RoutingClient | None = None
    sink: RouteSink = None  # type: ignore[assignment]
    vehicle: CanVehicle | None = None
    route: RouteService = None  # type: ignore[assignment]
    destination: Place | None = None
    initial: DrivenRoute | None = None

    def close(self) -> None:
        for closer in (self.prober and self.prober.stop, self.route and self.route.stop,
                       self.command_sub and self.command_sub.undeclare,
                       self.inputs and self.inputs.close, self.routing and self.routing.close,
                       self.bridge and self.bridge.close, self.vehicle and self.vehicle.close,
                       self.autoware_session and self.autoware_session.close):
            if closer:
                try:
                    closer()
                except Exception:  # closing must reach every part
                    log.exception("closing a part failed")
        for ep in self.endpoints.values():
            ep.close()
        for client in self.clients.values():
            client.close()
        self.queue.close()


def _autoware(parts: Parts) -> None:
    aw = parts.cav.autoware.zenoh
    if resolve_mapping(aw.mapping) != "rclpy":
        parts.autoware_session = open_session(ZenohConfig(
            mode="peer", connect=list(aw.connect) or [DEFAULT_ROUTER]))
    parts.bridge = open_bridge(aw, session=parts.autoware_session,
                               node_name=f"smdt_{parts.cav.id.replace('-', '_')}")
    if parts.cav.autoware.flavour == "universe":
        parts.routing = RoutingClient(parts.bridge)
        parts.sink = UniverseRouteSink(parts.bridge, parts.routing, parts.cav.id)
    else:
        if parts.autoware_session is None:
            raise ValueError("Autoware.AI's loader trigger needs a zenoh mapping, not rclpy")
        assert parts.cav.autoware.waypoint_dir is not None
        parts.sink = AiWaypointSink(Path(parts.cav.autoware.waypoint_dir),
                                    ZenohLoaderTrigger(parts.autoware_session, aw.namespace))
    parts.inputs = AutowareInputs(parts.bridge, lambda objs, t: parts.objects.put((objs, t)))
    if parts.autoware_session is not None:
        parts.command_sub = subscribe_destination(parts.autoware_session, aw.namespace,
                                                  parts.destinations.put)


def open_parts(dep: Deployment, cav_id: str, destination: Place | None = None) -> Parts:
    cav = dep.cav(cav_id)
    state_dir = Path(cav.standalone.queue_dir) if cav.standalone.queue_dir else None
    if state_dir is None:
        log.warning("no standalone.queue_dir: the offline queue and route live in memory only")
    vehicle = CanVehicle.open(cav.can) if cav.can is not None else None  # fails before files
    try:
        queue_ = DiskQueue(state_dir / "outbox.sqlite" if state_dir else None,
                           cav.standalone.queue_max)
    except BaseException:
        if vehicle is not None:
            vehicle.close()
        raise
    parts = Parts(dep, cav, CavMetrics(cav.id), queue_, RouteMemory(state_dir), vehicle=vehicle)
    try:
        parts.net = load_roadnet(dep.network.net)
        parts.destination = destination or (Place(edge=cav.destination.edge,
                                                  pos=cav.destination.pos)
                                            if cav.destination else None)
        gap = max_gap_m(dep)
        parts.initial = parts.memory.load(parts.net, gap) or default_route(dep, cav, parts.net,
                                                                          gap)
        _autoware(parts)
        if parts.vehicle is not None:
            parts.vehicle.start()
        v = cav.v_max_mps
        parts.metrics.budget.set(service_budget_s(v) * 1e3)
        parts.route = RouteService(
            cav_id=cav.id, sink=parts.sink, clients=parts.clients, active_link=lambda: None,
            destination=lambda: parts.destination, next_seq=parts.queue.next_seq,
            net=parts.net, s_thre_m=s_thre(v), budget_ms=service_budget_s(v) * 1e3,
            max_gap_m=gap, memory=parts.memory, metrics=parts.metrics)
        route_key = keys.cav_route(dep.site, cav.id)
        throttle = EveryMinute()

        def bad_push(key: str, _data: bytes, err: MessageError) -> None:
            parts.metrics.bad_input.labels("push").inc()
            if throttle.allow(key):
                log.warning("bad route push on %s: %s", key, err)

        token = cav.token.get_secret_value()
        for link in cav.links:
            parts.clients[link.name] = CloudClient(link, cav.id, token)
            if link.zenoh:
                parts.endpoints[link.name] = ZenohLink(
                    link.name, link.zenoh, route_key, on_route=parts.route.on_push,
                    on_bad=bad_push,
                    uplink_keys=(keys.cav_state(dep.site, cav.id),
                                 keys.cav_objects(dep.site, cav.id))).start()
        parts.prober = Prober(list(cav.links), parts.probe_results)
    except BaseException:
        parts.close()
        raise
    return parts
