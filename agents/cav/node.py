"""`CavNode`: one CAV (links, uplink, route service, Autoware, CAN) and its 10 Hz loop step.

The constructor opens every part; `open()` starts the CAN reader, route worker and probers;
`close()` closes all, last opened first. A `step` picks the link from the probes, enters or
leaves standalone, sends CavState and ObjectLists, flushes the queue, writes the CAN mode frame;
anything slow (HTTP, Autoware services) runs on the route worker or on zenoh's threads.
"""

from __future__ import annotations

import dataclasses
import logging
import queue
import time
from collections.abc import Callable
from pathlib import Path

import numpy as np
import zenoh

from smdt import keys
from smdt.agents.cav.autoware.ai import AiWaypointSink, LoaderTrigger, ZenohLoaderTrigger
from smdt.agents.cav.autoware.framed import FramedSink
from smdt.agents.cav.autoware.lane_publisher import Ros1LaneTrigger, Ros1RestartTrigger
from smdt.agents.cav.autoware.listen import AutowareInputs
from smdt.agents.cav.autoware.local_commands import subscribe_destination
from smdt.agents.cav.autoware.sink import RouteSink
from smdt.agents.cav.autoware.universe import UniverseRouteSink
from smdt.agents.cav.links.cloud_client import CloudClient
from smdt.agents.cav.links.interface import zenoh_endpoint
from smdt.agents.cav.links.policy import choose
from smdt.agents.cav.links.probe import Prober, ProbeResult
from smdt.agents.cav.links.quality import LinkStatus, LinkThresholds, LinkTracker
from smdt.agents.cav.links.standalone import StandaloneTracker
from smdt.agents.cav.links.zenoh_sessions import ZenohLink
from smdt.agents.cav.metrics import CavMetrics
from smdt.agents.cav.routing.confirmed import RouteMemory, default_route
from smdt.agents.cav.routing.service import RouteService, VehiclePose
from smdt.agents.cav.uplink.outbox import DiskQueue
from smdt.agents.cav.uplink.uplink import Uplink
from smdt.config import Deployment, ZenohConfig, s_thre, service_budget_s
from smdt.credentials import cav_token
from smdt.drivers.autoware.backends.zenoh_common import DEFAULT_ROUTER
from smdt.drivers.autoware.bridge import AutowareBridge, open_bridge, resolve_mapping
from smdt.drivers.autoware.operation_mode import OperationModeClient
from smdt.drivers.autoware.ros1.client import (
    Ros1Adapter,
    Ros1Error,
    Ros1Settings,
    ros1_node_name,
)
from smdt.drivers.autoware.ros1.master import Ros1Master
from smdt.drivers.autoware.routing import RoutingClient
from smdt.drivers.can.vehicle import CanVehicle
from smdt.errors import MessageError, SmdtError
from smdt.frames import device_frame, objects_to_net
from smdt.lifecycle import Closers
from smdt.logs import EveryMinute
from smdt.messages import CavState, Mode, Object, ObjectList, Place, encode
from smdt.roadnet.sumo import load_roadnet
from smdt.route_signature import RouteVerifier, parse_public_key
from smdt.security.tls import device_settings, http_verify
from smdt.transport import open_session

log = logging.getLogger("smdt.cav")
STATE_RATE_HZ = 10.0


def route_verifier(dep: Deployment) -> RouteVerifier | None:
    """The check of the cloud's route signatures; None (no push is taken) without a key."""
    if dep.cloud.route_public_key is None:
        log.warning("cloud.route_public_key is not set: pushed routes are refused")
        return None
    return RouteVerifier(parse_public_key(dep.cloud.route_public_key))


def max_gap_m(dep: Deployment) -> float:
    """Largest step between waypoints the CAV accepts as a connected path."""
    return max(3.0, 3.0 * dep.cloud.waypoint_spacing_m)


class CavNode:
    """One CAV: built complete from the deployment, or closed again if any part fails to open."""

    # opened by _open_autoware and _open_links, from the constructor
    autoware_session: zenoh.Session | None
    bridge: AutowareBridge
    routing: RoutingClient | None
    sink: RouteSink
    inputs: AutowareInputs
    endpoints: dict[str, ZenohLink]
    prober: Prober

    def __init__(self, dep: Deployment, cav_id: str, destination: Place | None = None, *,
                 clock: Callable[[], float] = time.time) -> None:
        cav = self.cav = dep.cav(cav_id)
        self.site, self.clock = dep.site, clock
        # the CAV's own certificate for its zenoh links, the field's CA for HTTPS
        self._tls = device_settings(dep, cav.id)
        self._verify = http_verify(dep)
        self.metrics = CavMetrics(cav.id)
        self.destination: Place | None = destination or (
            Place(edge=cav.destination.edge, pos=cav.destination.pos) if cav.destination else None)
        self.probe_results: queue.SimpleQueue[ProbeResult] = queue.SimpleQueue()
        self.objects: queue.SimpleQueue[tuple[list[Object], float]] = queue.SimpleQueue()
        self.destinations: queue.SimpleQueue[Place] = queue.SimpleQueue()
        self._push_throttle = EveryMinute()  # bad pushes, from the links' zenoh threads
        self._closers = Closers(f"cav {cav_id}")
        state_dir = Path(cav.standalone.queue_dir) if cav.standalone.queue_dir else None
        if state_dir is None:
            log.warning("no standalone.queue_dir: the offline queue and route live in memory only")
        try:
            # the CAN interface first: a missing one fails before any file is created
            self.vehicle = CanVehicle.open(cav.can) if cav.can is not None else None
            if self.vehicle is not None:
                self._closers.push("CAN", self.vehicle.close)
            self.queue = DiskQueue(state_dir / "outbox.sqlite" if state_dir else None,
                                   cav.standalone.queue_max)
            self._closers.push("disk queue", self.queue.close)
            self.metrics.queue_corrupt.inc(self.queue.recovered)
            self.memory = RouteMemory(state_dir)
            self.net = load_roadnet(dep.network.net)
            # the vehicle's Autoware map frame in the net's (poses up, objects up, routes down)
            self.frame = device_frame(cav.frame, dep.network.net, f"cav {cav.id}: frame")
            gap = max_gap_m(dep)
            self.initial = self.memory.load(self.net, gap) or default_route(dep, cav, self.net, gap)
            token = cav_token(cav)  # its own only: credential, $SMDT_TOKEN or a 0600 file
            self.clients: dict[str, CloudClient] = {}
            for link in cav.links:
                client = self.clients[link.name] = CloudClient(link, cav.id, token,
                                                               verify=self._verify)
                self._closers.push(f"HTTP client {link.name}", client.close)
            self._open_autoware()
            v = cav.v_max_mps
            self.metrics.budget.set(service_budget_s(v) * 1e3)
            # active_link and destination are read by the route worker, which open() starts
            self.route = RouteService(
                cav_id=cav.id, clients=self.clients,
                sink=self.sink if self.frame.is_identity else FramedSink(self.sink, self.frame),
                active_link=self._active_link, destination=self._destination,
                next_seq=self.queue.next_seq, net=self.net, s_thre_m=s_thre(v),
                budget_ms=service_budget_s(v) * 1e3, max_gap_m=gap, memory=self.memory,
                metrics=self.metrics, verifier=route_verifier(dep))
            self._open_links()
        except BaseException:
            self._closers.close()
            raise
        self.uplink = Uplink(dict(self.endpoints), self.queue)
        self.trackers = {link.name: LinkTracker(link.name, link.priority, LinkThresholds.of(link))
                         for link in cav.links}
        self._lag = {link.name: link.probe_interval_s for link in cav.links}
        self.standalone = StandaloneTracker(cav.standalone.after_s, time.monotonic())
        self.mode = Mode.AUTONOMOUS
        self.decided = False  # a link is up, or standalone was entered: READY
        self._resync: tuple[float, int] | None = None
        self._state_key = keys.cav_state(self.site, cav.id)
        self._objects_key = keys.cav_objects(self.site, cav.id)

    def open(self) -> None:
        """Start the threads: CAN reader, route service (driving the initial route), probers."""
        if self.vehicle is not None:
            self.vehicle.start()
        self.route.start(self.initial)
        self._closers.push("route service", self.route.stop)
        self.prober.start()
        self._closers.push("probers", self.prober.stop)

    def close(self) -> None:
        """Close every part, last opened first; a part that fails to close is logged."""
        self._closers.close()

    def _open_autoware(self) -> None:
        """The bridge (with one zenoh session it shares with Autoware.AI's loader trigger), the
        route sink of the flavour, the inputs and the vehicle's destination commands."""
        cav = self.cav
        aw = cav.autoware.zenoh
        self.autoware_session = None
        if resolve_mapping(aw.mapping) != "rclpy":
            self.autoware_session = open_session(ZenohConfig(
                mode="peer", connect=list(aw.connect) or [DEFAULT_ROUTER]))
            self._closers.push("Autoware zenoh session", self.autoware_session.close)
        self.bridge = open_bridge(aw, session=self.autoware_session,
                                  node_name=f"smdt_{cav.id.replace('-', '_')}")
        self._closers.push("Autoware bridge", self.bridge.close)
        self.routing = None
        if cav.autoware.flavour == "universe":
            self.routing = RoutingClient(self.bridge)
            self._closers.push("Autoware routing client", self.routing.close)
            modes = OperationModeClient(self.bridge)
            self._closers.push("Autoware operation mode client", modes.close)
            self.sink = UniverseRouteSink(
                self.bridge, self.routing, cav.id, modes=modes, engage=cav.autoware.engage,
                engage_timeout_s=cav.autoware.engage_timeout_s,
                deadline=lambda: self.route.deadline())  # noqa: PLW0108 (self.route comes next)
        else:
            assert cav.autoware.waypoint_dir is not None
            self.sink = AiWaypointSink(Path(cav.autoware.waypoint_dir), self._ai_trigger())
        self.inputs = AutowareInputs(
            self.bridge, lambda objs, t: self.objects.put((objects_to_net(self.frame, objs), t)))
        self._closers.push("Autoware inputs", self.inputs.close)
        if self.autoware_session is not None:
            command_sub = subscribe_destination(self.autoware_session, aw.namespace,
                                                self.destinations.put)
            self._closers.push("destination commands", command_sub.undeclare)

    def _ai_trigger(self) -> LoaderTrigger:
        """Autoware.AI's loading path: the LaneArray on ROS 1, or the zenoh load query."""
        cav = self.cav
        if cav.autoware.loader == "ros1":
            r = cav.autoware.ros1
            adapter = Ros1Adapter(Ros1Settings(
                master_uri=r.master_uri, node_name=r.node_name or ros1_node_name(cav.id),
                python=r.python, ros_ip=r.ros_ip, ros_hostname=r.ros_hostname,
                log_dir=r.log_dir))
            self._closers.push("ROS 1 adapter", adapter.close)
            try:  # early, so that the first route does not wait for rospy to start
                adapter.start()
            except Ros1Error as err:  # retried at each delivery
                log.warning("ROS 1 adapter not up yet: %s", err)
            publish = Ros1LaneTrigger(adapter, lane_topic=r.lane_topic, mode_topic=r.mode_topic)
            if r.delivery == "publish":
                return publish
            return Ros1RestartTrigger(Ros1Master(r.master_uri, adapter.settings.node_name),
                                      loader_node=r.loader_node, lane_topic=r.lane_topic,
                                      mode=publish)
        if self.autoware_session is None:
            raise ValueError("Autoware.AI's zenoh loader trigger needs a zenoh mapping, not "
                             "rclpy (or autoware.loader: ros1)")
        return ZenohLoaderTrigger(self.autoware_session, cav.autoware.zenoh.namespace)

    def _open_links(self) -> None:
        """Per radio: a zenoh session (dialling in the background), and the probers."""
        cav = self.cav
        self.endpoints = {}
        for link in cav.links:
            if link.zenoh:
                ep = self.endpoints[link.name] = ZenohLink(
                    link.name, zenoh_endpoint(link), keys.cav_route(self.site, cav.id),
                    on_route=self.route.on_push, on_bad=self._bad_push,
                    uplink_keys=(keys.cav_state(self.site, cav.id),
                                 keys.cav_objects(self.site, cav.id)),
                    extra=self._tls).start()
                self._closers.push(f"link {link.name}", ep.close)
        self.prober = Prober(list(cav.links), self.probe_results, verify=self._verify)

    def _active_link(self) -> str | None:
        return self.uplink.active

    def _destination(self) -> Place | None:
        return self.destination

    def _bad_push(self, key: str, _data: bytes, err: MessageError) -> None:
        self.metrics.bad_input.labels("push").inc()
        if self._push_throttle.allow(key):
            log.warning("bad route push on %s: %s", key, err)

    # -- links -------------------------------------------------------------------------------
    def _statuses(self) -> list[LinkStatus]:
        out = []
        for name, tracker in self.trackers.items():
            st, ep = tracker.status, self.endpoints.get(name)
            out.append(st if ep is None or ep.connected() else dataclasses.replace(st, up=False))
        return out

    def _links(self, now: float) -> None:
        while True:
            try:
                r: ProbeResult = self.probe_results.get_nowait()
            except queue.Empty:
                break
            st = self.trackers[r.link].record(r.sent_at, r.rtt_ms, now)
            if r.handshake_ms is not None:
                self.metrics.handshake(r.link, r.handshake_ms, r.resumed)
            if r.rtt_ms is not None:
                # The probe and the data ride different TCP streams of the same radio: only
                # what was sent a probe interval before the probe counts as carried.
                self.uplink.confirm(r.link, st.last_ok_sent_at - self._lag[r.link])
        statuses = self._statuses()
        choice = choose(statuses, self.uplink.active)
        up = {st.name for st in statuses if st.up}
        if choice.changed(self.uplink.active):
            old = self.uplink.active
            log.info("link %s -> %s: %s", old, choice.active, choice.reason,
                     extra={"from_link": old, "to_link": choice.active})
            self.metrics.switches.labels(old or "none", choice.active or "none").inc()
            self.uplink.switch(choice.active, now, old_still_up=old in up)
        for st in statuses:
            if st.name not in up:
                self.uplink.link_down(st.name, now)
        self.metrics.links(statuses, self.uplink.active)

    # -- standalone --------------------------------------------------------------------------
    def _mode(self, now: float) -> None:
        change = self.standalone.update(self.uplink.active is not None, now)
        if change == "enter":
            self.route.online = False
            self.metrics.standalone_entered.inc()
            keep = self.route.current.route_id if self.route.current else "no route"
            log.warning("standalone: no link up for %.1f s, keeping %s",
                        self.cav.standalone.after_s, keep)
            self._tell_autoware("standalone", f"no radio link; keeping {keep}")
        elif change == "leave":
            self.route.online = True
            log.info("link %s back: resynchronising (%d queued)", self.uplink.active,
                     len(self.queue))
            self._resync = (now, self.route.rounds)
            self.route.request("resync")
            self._tell_autoware("autonomous", f"cloud reachable via {self.uplink.active}")
        elif self.uplink.active is not None and not self.decided:
            self.route.online = True
        self.decided = self.decided or self.uplink.active is not None or self.standalone.standalone
        vehicle = self.vehicle.status() if self.vehicle else None
        manual = vehicle is not None and (vehicle.autonomy == "MANUAL" or vehicle.driver_override)
        self.mode = (Mode.MANUAL if manual else Mode.STANDALONE if self.standalone.standalone
                     else Mode.AUTONOMOUS)
        self.metrics.set_mode(self.mode.value)

    def _tell_autoware(self, mode: str, reason: str) -> None:
        try:
            self.sink.tell_mode(mode, reason)
        except (SmdtError, OSError, zenoh.ZError) as err:
            log.warning("could not tell Autoware the mode %s: %s", mode, err)

    # -- uplink ------------------------------------------------------------------------------
    def _speed(self, pose_speed: float | None, now: float) -> float:
        vehicle = self.vehicle
        if vehicle is not None:
            st = vehicle.status()
            if st.speed_fresh(now):
                return st.speed_mps
        speed = self.inputs.speed() if self.inputs else None
        return max(0.0, speed if speed is not None else pose_speed or 0.0)

    def _send(self, key: str, stream: str, build: Callable[[int], CavState | ObjectList],
              now: float) -> None:
        msg = build(self.queue.next_seq(stream))
        self.uplink.send(key, msg.seq, encode(msg), now)

    def _uplink(self, now: float) -> None:
        pose = self.inputs.pose() if self.inputs else None
        if pose is not None and not self.frame.is_identity:
            xy, z, yaw = self.frame.to_net(np.array([[pose.x, pose.y]]), np.array([pose.z]),
                                           np.array([pose.yaw]))
            pose = dataclasses.replace(pose, x=float(xy[0, 0]), y=float(xy[0, 1]),
                                       z=float(z[0]), yaw=float(yaw[0]))
        if pose is not None:
            speed = self._speed(pose.speed, now)
            local_ms = max(0.0, (pose.received - pose.stamp) * 1e3)
            self.route.track(VehiclePose(pose.x, pose.y, pose.yaw, speed, local_ms))
            cur = self.route.current
            self._send(self._state_key, "cav/state", lambda seq: CavState(
                src=self.cav.id, seq=seq, stamp=self.clock(), x=pose.x, y=pose.y, z=pose.z,
                yaw=pose.yaw, speed=min(speed, 100.0), destination=self.destination,
                mode=self.mode, active_link=self.uplink.active or "",
                route_id=cur.route_id if cur else "", route_version=cur.version if cur else 0,
                localization_ms=min(local_ms, 1e7)), now)
        while True:
            try:
                objects, sensed_at = self.objects.get_nowait()
            except queue.Empty:
                break
            self._send(self._objects_key, "cav/objects", lambda seq, o=objects, t=sensed_at:
                       ObjectList(src=self.cav.id, seq=seq, stamp=self.clock(),
                                  sensed_at=max(t, 0.0), objects=o), now)
        self.uplink.flush(now)
        self.metrics.uplink_counters(self.uplink.counters)
        self.metrics.queue_len.set(len(self.queue))
        self.metrics.queue_dropped.set(self.queue.dropped)
        if self._resync is not None and not len(self.queue) \
                and self.route.rounds > self._resync[1]:
            took = now - self._resync[0]
            self.metrics.resync_s.set(took)
            log.info("resynchronised in %.3f s", took, extra={"resync_s": took})
            self._resync = None

    # -- vehicle -----------------------------------------------------------------------------
    def _can(self) -> None:
        vehicle = self.vehicle
        if vehicle is None:
            return
        cur = self.route.current
        try:
            vehicle.send_mode(self.mode.value, standalone=self.mode is Mode.STANDALONE,
                              link_up=self.uplink.active is not None,
                              route_version=cur.version if cur else 0)
        except SmdtError as err:
            log.warning("%s", err)
        self.metrics.can_frames.set(vehicle.frames)
        self.metrics.can_bad.set(vehicle.bad_frames)

    def _commands(self) -> None:
        while True:
            try:
                place = self.destinations.get_nowait()
            except queue.Empty:
                return
            log.info("new destination from the vehicle: %s", place)
            self.destination = place
            self.route.request("manual")

    def step(self, now: float) -> None:
        self._commands()
        self._links(now)
        self._mode(now)
        self._uplink(now)
        self._can()
