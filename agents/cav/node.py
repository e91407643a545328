"""The CAV agent: wires links, uplink, route service, Autoware and CAN, and runs one loop step.

Each `step` (10 Hz): fold probe results into the link trackers and confirm what they carried;
let the policy pick the link; standalone in or out; read the pose and speed; publish CavState
and the ObjectLists perception produced (seq per stream) through the uplink; flush the queue;
write the CAN mode frame; refresh metrics. Everything slow (HTTP, Autoware services) runs on the
route service's worker or on zenoh's threads.
"""

from __future__ import annotations

import dataclasses
import logging
import queue
import time
from collections.abc import Callable

import zenoh

from smdt import keys
from smdt.agents.cav.links.policy import choose
from smdt.agents.cav.links.probe import ProbeResult
from smdt.agents.cav.links.quality import LinkStatus, LinkThresholds, LinkTracker
from smdt.agents.cav.links.standalone import StandaloneTracker
from smdt.agents.cav.parts import Parts
from smdt.agents.cav.routing.service import VehiclePose
from smdt.agents.cav.uplink.uplink import Uplink
from smdt.errors import SmdtError
from smdt.messages import CavState, Mode, ObjectList, Place, encode

log = logging.getLogger("smdt.cav")
STATE_RATE_HZ = 10.0


class CavAgent:
    def __init__(self, parts: Parts, *, clock: Callable[[], float] = time.time) -> None:
        self.p = parts
        self.cav, self.site = parts.cav, parts.dep.site
        self.clock = clock
        self.trackers = {link.name: LinkTracker(link.name, link.priority, LinkThresholds.of(link))
                         for link in self.cav.links}
        self.uplink = Uplink(dict(parts.endpoints), parts.queue)
        self._lag = {link.name: link.probe_interval_s for link in self.cav.links}
        self.standalone = StandaloneTracker(self.cav.standalone.after_s, time.monotonic())
        self.mode = Mode.AUTONOMOUS
        self.destination: Place | None = parts.destination
        self.decided = False  # a link is up, or standalone was entered: READY
        self._resync: tuple[float, int] | None = None
        self._state_key = keys.cav_state(self.site, self.cav.id)
        self._objects_key = keys.cav_objects(self.site, self.cav.id)
        parts.route.active_link = lambda: self.uplink.active
        parts.route.destination = lambda: self.destination

    # -- links -------------------------------------------------------------------------------
    def _statuses(self) -> list[LinkStatus]:
        out = []
        for name, tracker in self.trackers.items():
            st, ep = tracker.status, self.p.endpoints.get(name)
            out.append(st if ep is None or ep.connected() else dataclasses.replace(st, up=False))
        return out

    def _links(self, now: float) -> None:
        while True:
            try:
                r: ProbeResult = self.p.probe_results.get_nowait()
            except queue.Empty:
                break
            st = self.trackers[r.link].record(r.sent_at, r.rtt_ms, now)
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
            self.p.metrics.switches.labels(old or "none", choice.active or "none").inc()
            self.uplink.switch(choice.active, now, old_still_up=old in up)
        for st in statuses:
            if st.name not in up:
                self.uplink.link_down(st.name, now)
        self.p.metrics.links(statuses, self.uplink.active)

    # -- standalone --------------------------------------------------------------------------
    def _mode(self, now: float) -> None:
        change = self.standalone.update(self.uplink.active is not None, now)
        if change == "enter":
            self.p.route.online = False
            self.p.metrics.standalone_entered.inc()
            keep = self.p.route.current.route_id if self.p.route.current else "no route"
            log.warning("standalone: no link up for %.1f s, keeping %s",
                        self.cav.standalone.after_s, keep)
            self._tell_autoware("standalone", f"no radio link; keeping {keep}")
        elif change == "leave":
            self.p.route.online = True
            log.info("link %s back: resynchronising (%d queued)", self.uplink.active,
                     len(self.p.queue))
            self._resync = (now, self.p.route.rounds)
            self.p.route.request("resync")
            self._tell_autoware("autonomous", f"cloud reachable via {self.uplink.active}")
        elif self.uplink.active is not None and not self.decided:
            self.p.route.online = True
        self.decided = self.decided or self.uplink.active is not None or self.standalone.standalone
        vehicle = self.p.vehicle.status() if self.p.vehicle else None
        manual = vehicle is not None and (vehicle.autonomy == "MANUAL" or vehicle.driver_override)
        self.mode = (Mode.MANUAL if manual else Mode.STANDALONE if self.standalone.standalone
                     else Mode.AUTONOMOUS)
        self.p.metrics.set_mode(self.mode.value)

    def _tell_autoware(self, mode: str, reason: str) -> None:
        try:
            self.p.sink.tell_mode(mode, reason)
        except (SmdtError, OSError, zenoh.ZError) as err:
            log.warning("could not tell Autoware the mode %s: %s", mode, err)

    # -- uplink ------------------------------------------------------------------------------
    def _speed(self, pose_speed: float | None, now: float) -> float:
        vehicle = self.p.vehicle
        if vehicle is not None:
            st = vehicle.status()
            if st.speed_fresh(now):
                return st.speed_mps
        speed = self.p.inputs.speed() if self.p.inputs else None
        return max(0.0, speed if speed is not None else pose_speed or 0.0)

    def _send(self, key: str, stream: str, build: Callable[[int], CavState | ObjectList],
              now: float) -> None:
        msg = build(self.p.queue.next_seq(stream))
        self.uplink.send(key, msg.seq, encode(msg), now)

    def _uplink(self, now: float) -> None:
        pose = self.p.inputs.pose() if self.p.inputs else None
        if pose is not None:
            speed = self._speed(pose.speed, now)
            local_ms = max(0.0, (pose.received - pose.stamp) * 1e3)
            self.p.route.track(VehiclePose(pose.x, pose.y, pose.yaw, speed, local_ms))
            cur = self.p.route.current
            self._send(self._state_key, "cav/state", lambda seq: CavState(
                src=self.cav.id, seq=seq, stamp=self.clock(), x=pose.x, y=pose.y, z=pose.z,
                yaw=pose.yaw, speed=min(speed, 100.0), destination=self.destination,
                mode=self.mode, active_link=self.uplink.active or "",
                route_id=cur.route_id if cur else "", route_version=cur.version if cur else 0,
                localization_ms=min(local_ms, 1e7)), now)
        while True:
            try:
                objects, sensed_at = self.p.objects.get_nowait()
            except queue.Empty:
                break
            self._send(self._objects_key, "cav/objects", lambda seq, o=objects, t=sensed_at:
                       ObjectList(src=self.cav.id, seq=seq, stamp=self.clock(),
                                  sensed_at=max(t, 0.0), objects=o), now)
        self.uplink.flush(now)
        self.p.metrics.uplink_counters(self.uplink.counters)
        self.p.metrics.queue_len.set(len(self.p.queue))
        self.p.metrics.queue_dropped.set(self.p.queue.dropped)
        if self._resync is not None and not len(self.p.queue) \
                and self.p.route.rounds > self._resync[1]:
            took = now - self._resync[0]
            self.p.metrics.resync_s.set(took)
            log.info("resynchronised in %.3f s", took, extra={"resync_s": took})
            self._resync = None

    # -- vehicle -----------------------------------------------------------------------------
    def _can(self) -> None:
        vehicle = self.p.vehicle
        if vehicle is None:
            return
        cur = self.p.route.current
        try:
            vehicle.send_mode(self.mode.value, standalone=self.mode is Mode.STANDALONE,
                              link_up=self.uplink.active is not None,
                              route_version=cur.version if cur else 0)
        except SmdtError as err:
            log.warning("%s", err)
        self.p.metrics.can_frames.set(vehicle.frames)
        self.p.metrics.can_bad.set(vehicle.bad_frames)

    def _commands(self) -> None:
        while True:
            try:
                place = self.p.destinations.get_nowait()
            except queue.Empty:
                return
            log.info("new destination from the vehicle: %s", place)
            self.destination = place
            self.p.route.request("manual")

    def step(self, now: float) -> None:
        self._commands()
        self._links(now)
        self._mode(now)
        self._uplink(now)
        self._can()
