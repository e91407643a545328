"""The traffic digital twin: one transport-agnostic core, fed reports and asked for routes.

Time is always an argument. The cloud daemon feeds it from zenoh and HTTP; the SUMO evaluation
feeds it in-process (`add_reports`, `update_user`) and calls `step` every sampling period.
`step(now)` runs the DT pipeline (fuse -> map-match -> link state -> journey times -> events)
and then Algorithm 1's event-triggered re-plan, and says which users got a new route.
"""

from __future__ import annotations

import dataclasses
import gc
import math
import time
from dataclasses import dataclass, field
from itertools import chain
from operator import attrgetter
from pathlib import Path

import numpy as np

from smdt.cloud.events.book import EventBook, Kind, Where
from smdt.cloud.events.field_rules import FieldRules
from smdt.cloud.events.hold import EventHold
from smdt.cloud.events.journal import EventJournal
from smdt.cloud.monitoring.fusion import Fusion, Reports
from smdt.cloud.monitoring.monitor import Monitor
from smdt.cloud.monitoring.seq_journal import SeqJournal
from smdt.cloud.monitoring.seq_stats import IngestStats
from smdt.cloud.navigation.journal import RouteJournal
from smdt.cloud.navigation.navigator import Navigator, Trip
from smdt.cloud.navigation.route_store import RouteVersion
from smdt.cloud.routing import LinkGraph, Load, Tuning
from smdt.cloud.twin_config import EngineConfig
from smdt.config import Deployment
from smdt.errors import SmdtError
from smdt.messages import CavState, Event, Health, Label, Object, ObjectList, Place
from smdt.roadnet.net import RoadNet
from smdt.roadnet.sumo import load_roadnet

# The ingest's seqs are saved at the start of every step, before the step fuses what they
# accepted: a message is either saved and fused, or neither (a crash in between loses it from
# the DT, never fuses it twice), so a CAV's resend after a cloud crash reaches the DT once.
SEQ_SAVE_S = 0.0
_ROW_FIELDS = ("x", "y", "yaw", "vx", "vy", "length", "width", "label")
_ROW = attrgetter(*_ROW_FIELDS)

CAV_SIZE = (4.5, 1.8)  # m, length and width given to a CAV's own DT object


def _midpoint(shape: np.ndarray) -> np.ndarray:
    cum = np.concatenate(([0.0], np.cumsum(np.hypot(*np.diff(shape, axis=0).T))))
    half = cum[-1] / 2
    return np.array([np.interp(half, cum, shape[:, 0]), np.interp(half, cum, shape[:, 1])])


class PlaceError(SmdtError, ValueError):
    """A position or destination the network cannot use; `field` names which."""

    def __init__(self, field: str, reason: str) -> None:
        self.field, self.reason = field, reason
        super().__init__(f"{field}: {reason}")


@dataclass(frozen=True)
class StepResult:
    """What one engine step did."""

    now: float
    replanned: list[RouteVersion]  # users whose route changed (Algorithm 1), new version each
    opened: list[Event]
    cleared: list[Event]
    monitoring_ms: float  # fuse, match, link state, events
    planning_ms: float  # Algorithm 1 re-plan
    n_objects: int
    replanned_users: list[str] = field(default_factory=list)


class DigitalTwin:
    """The cloud's DT engine and navigation service for one road network."""

    def __init__(self, net: RoadNet, config: EngineConfig) -> None:
        self.net, self.config = net, config
        th = config.thresholds
        self.graph = LinkGraph.from_roadnet(net)
        self.v_free = np.asarray(net.link_v_free, dtype=np.float64).copy()
        if config.speed_limit_mps is not None:
            self.v_free = np.minimum(self.v_free, config.speed_limit_mps)
        self.monitor = Monitor(net, self.graph, self.v_free, config)
        self.hold = EventHold(net, config)
        self.rules = (FieldRules(net, self.v_free, config.rsus, config.rules)
                      if config.rules is not None else None)
        self.traffic, self.matcher = self.monitor.traffic, self.monitor.matcher
        self.fusion = Fusion(th.fusion_gate_m, th.fusion_window_s, th.object_ttl_s)
        link_mid = np.array([_midpoint(net.link_shape(i)) for i in range(net.n_links)])
        self.events = EventBook(net.node_ids, net.link_ids, net.node_xy, link_mid, th,
                                src=config.src, journal=(
                                    EventJournal(config.state_dir / "events.sqlite")
                                    if config.state_dir is not None else None))
        journal = (RouteJournal(config.state_dir / "routes.sqlite")
                   if config.state_dir is not None else None)
        self.nav = Navigator(net, self.graph, self.v_free, config.waypoint_spacing_m,
                             config.a_comfy, journal=journal,
                             tuning=Tuning(assign_slices=config.replan_slices,
                                           queue_fade_s=config.queue_fade_s or np.inf))
        self.ingest = IngestStats(config.max_stamp_ahead_s)
        # what the ingest took in, kept across a restart (a CAV resends what was in flight)
        self.seq_journal = (SeqJournal(config.state_dir / "ingest.sqlite")
                            if config.state_dir is not None else None)
        if self.seq_journal is not None:
            self.seq_journal.restore(self.ingest)
        self._seq_saved_at = -math.inf
        self._sources: list[str] = []
        self._source_index: dict[str, int] = {}
        self._pending: list[Reports] = []
        self._lists: list[tuple[int, float, list[Object]]] = []
        self._rsu_seen: dict[str, float] = {}
        self._cav_seen: dict[str, tuple[float, float, float]] = {}  # objects: (x, y, time)
        self._cav_pose: dict[str, tuple[float, float]] = {}
        self.cav_states: dict[str, tuple[CavState, float]] = {}  # last state, when received
        self.rsu_health: dict[str, tuple[Health, float]] = {}  # last health, when received
        self._driven: dict[str, tuple[str, int]] = {}  # route id and version each CAV drives
        # user id -> (x, y, yaw, speed, link, offset, time) of its last reported position
        self._poses: dict[str, tuple[float, float, float, float, int | None, float | None,
                                     float]] = {}
        self._new_trips: dict[str, tuple[Place, float]] = {}
        # the events restored from the journal are avoided from the first request on
        self.blocked = self.graph.blocked_links(self.events.event_nodes(),
                                                self.events.event_links())

    @staticmethod
    def from_deployment(dep: Deployment, state_dir: Path | None = None) -> DigitalTwin:
        """Load the deployment's network and build the engine with its parameters (its route
        journal in STATE_DIR, else in cloud.state_dir, else nowhere)."""
        net = load_roadnet(dep.network.net, jam_density=dep.network.jam_density_per_lane)
        # sumolib's object graph of the file is cyclic garbage by now (a million objects for a
        # city): free it at once rather than in the first DT steps' GC passes
        gc.collect()
        return DigitalTwin(net, EngineConfig.from_deployment(dep, state_dir))

    # ---- feeding -------------------------------------------------------------------------
    @property
    def rsu_seen(self) -> dict[str, float]:
        """When each RSU's objects last arrived."""
        return self._rsu_seen

    @property
    def source_names(self) -> list[str]:
        return self._sources

    def source_index(self, name: str) -> int:
        idx = self._source_index.get(name)
        if idx is None:
            idx = self._source_index[name] = len(self._sources)
            self._sources.append(name)
        return idx

    def ingest_objects(self, msg: ObjectList, now: float, role: str = "rsu") -> bool:
        """An RSU's or CAV's object list; False (dropped) for a duplicate seq."""
        if not self.ingest.accept(f"{role}/objects", msg.src, msg.seq, msg.stamp, now):
            return False
        if role == "rsu":
            self._rsu_seen[msg.src] = now
        elif msg.src in self._cav_pose:
            x, y = self._cav_pose[msg.src]
            self._cav_seen[msg.src] = (x, y, now)
        if msg.objects:  # converted to arrays for all lists at once, in step()
            self._lists.append((self.source_index(msg.src), now, msg.objects))
        return True

    def _take_lists(self) -> Reports:
        lists, self._lists = self._lists, []
        if not lists:
            return Reports.empty()
        counts = [len(objs) for _, _, objs in lists]
        n = sum(counts)
        # attrgetter and fromiter stay in C: a tuple per object built in Python costs twice
        every = chain.from_iterable(objs for _, _, objs in lists)
        rows = np.fromiter(chain.from_iterable(map(_ROW, every)), dtype=np.float64,
                           count=n * len(_ROW_FIELDS)).reshape(n, len(_ROW_FIELDS))
        return Reports(np.repeat([s for s, _, _ in lists], counts).astype(np.int64),
                       np.repeat([t for _, t, _ in lists], counts).astype(np.float64),
                       rows[:, :7], rows[:, 7].astype(np.int64), np.full(n, -1, np.int64))

    def add_reports(self, source: str, now: float, xy: np.ndarray, *,
                    label: np.ndarray | int = int(Label.CAR), yaw: np.ndarray | float = 0.0,
                    velocity: np.ndarray | None = None, size: tuple[float, float] = CAV_SIZE,
                    rsu: bool = True) -> None:
        """Batched entry for in-process feeding (simulation): n objects seen by `source`."""
        xy = np.asarray(xy, dtype=np.float64).reshape(-1, 2)
        n = xy.shape[0]
        vel = np.zeros((n, 2)) if velocity is None else np.asarray(velocity, np.float64)
        values = np.column_stack([xy, np.broadcast_to(yaw, (n,)), vel,
                                  np.full(n, size[0]), np.full(n, size[1])])
        if rsu:
            self._rsu_seen[source] = now
        self._add(self.source_index(source), now, values,
                  np.broadcast_to(np.asarray(label, np.int64), (n,)).copy())

    def _add(self, src: int, now: float, values: np.ndarray, label: np.ndarray,
             own: int = -1) -> None:
        n = values.shape[0]
        self._pending.append(Reports(np.full(n, src, np.int64), np.full(n, now), values, label,
                                     np.full(n, own, np.int64)))

    def ingest_state(self, msg: CavState, now: float) -> bool:
        """A CAV's pose: its own DT vehicle, its user position, maybe a new trip."""
        if not self.ingest.accept("cav/state", msg.src, msg.seq, msg.stamp, now):
            return False
        src = self.source_index(msg.src)
        vx, vy = msg.speed * np.cos(msg.yaw), msg.speed * np.sin(msg.yaw)
        self._add(src, now, np.array([[msg.x, msg.y, msg.yaw, vx, vy, *CAV_SIZE]]),
                  np.array([int(Label.CAR)]), own=src)
        self._cav_pose[msg.src] = (msg.x, msg.y)
        self.cav_states[msg.src] = (msg, now)
        if msg.route_id:
            self._driven[msg.src] = (msg.route_id, msg.route_version)
        self.update_user(msg.src, now, x=msg.x, y=msg.y, yaw=msg.yaw, speed=msg.speed)
        user = self.nav.store.users.get(msg.src)
        if msg.destination is not None and user is None:
            self._new_trips[msg.src] = (msg.destination, now)
        return True

    def update_user(self, user_id: str, now: float, *, x: float, y: float, yaw: float = np.nan,
                    speed: float = 0.0, link: int | None = None,
                    offset: float | None = None) -> None:
        """A user's position; `link`/`offset` (when known, e.g. from SUMO) skip map matching."""
        self._poses[user_id] = (x, y, yaw, speed, link, offset, now)

    def remove_user(self, user_id: str) -> None:
        self.nav.store.remove(user_id)
        self._poses.pop(user_id, None)

    # ---- places --------------------------------------------------------------------------
    def locate(self, x: float, y: float, yaw: float = np.nan, field: str = "x"
               ) -> tuple[int, float]:
        """(link, offset) of a map position; a PlaceError naming `field` if it is off the net."""
        res = self.matcher.match(np.array([[x, y]]), np.array([yaw]))
        if res.link[0] < 0 and np.isfinite(yaw):
            res = self.matcher.match(np.array([[x, y]]))
        if res.link[0] < 0:
            raise PlaceError(field, f"({x:.2f}, {y:.2f}) is more than "
                             f"{self.config.match_max_dist_m} m from any lane of the network")
        return int(res.link[0]), float(res.offset[0])

    def destination(self, place: Place, field: str = "destination") -> tuple[int, float]:
        if place.edge is not None:
            try:
                link = self.net.link(place.edge)
            except SmdtError:
                raise PlaceError(f"{field}.edge", f"no drivable edge {place.edge!r}") from None
            # like SUMO's arrivalPos, an offset past the end means the end of the edge
            return link, min(place.pos, float(self.net.link_length[link]))
        if place.x is None or place.y is None:  # Place's own check makes this unreachable
            raise PlaceError(field, "a place needs an edge id or both x and y")
        return self.locate(place.x, place.y, field=f"{field}.x")

    # ---- routes --------------------------------------------------------------------------
    def request_route(self, user_id: str, now: float, *, x: float, y: float,
                      destination: Place, yaw: float = np.nan, speed: float = 0.0,
                      v_max_mps: float | None = None, link: int | None = None,
                      offset: float | None = None) -> RouteVersion:
        """Plan a route now (U_new, or a CAV's request at S_thre). Raises PlaceError."""
        if link is None or offset is None:
            link, offset = self.locate(x, y, yaw)
        dest_link, dest_offset = self.destination(destination)
        v_max = v_max_mps or self.config.cav_v_max.get(user_id) or float(self.v_free.max())
        self._new_trips.pop(user_id, None)
        return self.nav.request(user_id, Trip(link, offset, dest_link, dest_offset), now,
                                v_max=v_max, speed=speed, t=self.traffic.t_jry,
                                blocked=self.blocked, events=self.events)

    def keep_driven_route(self, user_id: str, now: float) -> RouteVersion | None:
        """After a refused reroute: the route the CAV's last state says it drives becomes its
        current route again (a new version), so Algorithm 1 and the replies match the vehicle.
        None when that route is unknown here (the caller then plans as for any request)."""
        route_id, version = self._driven.get(user_id, ("", 0))
        driven = self.nav.store.route(route_id, version) if route_id else None
        if driven is None or driven.user_id != user_id:
            return None
        self._move_users()
        return self.nav.keep(user_id, driven, now, t=self.traffic.t_jry, blocked=self.blocked,
                             events=self.events)

    def request_routes(self, user_ids: list[str], now: float, *, links: np.ndarray,
                       offsets: np.ndarray, dest_links: np.ndarray, dest_offsets: np.ndarray,
                       v_max_mps: float) -> list[RouteVersion]:
        """Initial routes for many new users at once, from known links and offsets (m); the
        simulation's U_new. Unreachable users get a version with status "unreachable" and are
        not stored."""
        trips = [Trip(int(a), float(p), int(b), float(q)) for a, p, b, q in
                 zip(links, offsets, dest_links, dest_offsets, strict=True)]
        for user_id in user_ids:
            self._new_trips.pop(user_id, None)
        return self.nav.request_many(user_ids, trips, now, v_max=v_max_mps,
                                     t=self.traffic.t_jry, blocked=self.blocked,
                                     events=self.events)

    def route(self, route_id: str, version: int | None = None) -> RouteVersion | None:
        return self.nav.store.route(route_id, version)

    # ---- events by hand -----------------------------------------------------------------
    def open_event(self, kind: Kind, where: Where, element: str, now: float,
                   evidence: list[str] | None = None) -> Event:
        """Open an event on a link or node id (operator, simulation); the next step re-plans."""
        index = self.net.node(element) if where == "node" else self.net.link(element)
        return self.events.inject(kind, where, index, now, evidence=evidence)

    def clear_event(self, event_id: str, now: float) -> Event | None:
        return self.events.clear(event_id, now)

    # ---- the step ------------------------------------------------------------------------
    def step(self, now: float) -> StepResult:
        """Run the DT pipeline and Algorithm 1 at time `now` (s)."""
        t0 = time.perf_counter()
        if self.seq_journal is not None and now - self._seq_saved_at >= SEQ_SAVE_S:
            self.seq_journal.save(self.ingest)
            self._seq_saved_at = now
        self.fusion.step(Reports.concat([*self._pending, self._take_lists()]), now)
        self._pending = []
        observed = self.monitor.observed(now, self._rsu_seen, self._cav_seen)
        cond = self.monitor.update(now, self.fusion.objects, observed)
        if self.rules is not None:
            findings = self.rules.step(now, self.monitor.vehicles(self._sources),
                                       self._object_sources, self._destination)
            cond = dataclasses.replace(cond, findings=tuple(findings))
        cond = self.hold.apply(cond, self.events, now, observed)
        opened, cleared = self.events.update(cond, now, self._evidence)
        self._move_users()
        t1 = time.perf_counter()
        replanned = self._algorithm1(now)
        t2 = time.perf_counter()
        return StepResult(now, replanned, opened, cleared, (t1 - t0) * 1e3, (t2 - t1) * 1e3,
                          len(self.fusion.objects), [r.user_id for r in replanned])

    def _evidence(self, kind: Kind, where: Where, index: int) -> list[str]:
        """Sources that reported the objects behind an event that is opening."""
        rows = self.monitor.evidence_rows(kind, where, index)
        srcs = self.fusion.sources_for(self.fusion.objects.dt_id[rows])
        return sorted(self._sources[s] for s in srcs.tolist())

    def _object_sources(self, dt_id: int) -> tuple[str, ...]:
        srcs = self.fusion.sources_for(np.array([dt_id], dtype=np.int64))
        return tuple(sorted(self._sources[s] for s in srcs.tolist()))

    def _destination(self, user_id: str) -> tuple[int, float] | None:
        user = self.nav.store.users.get(user_id)
        return (user.dest_link, user.dest_offset) if user is not None else None

    def _move_users(self) -> None:
        store = self.nav.store
        todo = [(u, p) for u, p in self._poses.items() if u in store.users]
        self._poses = {u: p for u, p in self._poses.items() if u not in store.users}
        need = [(u, p) for u, p in todo if p[4] is None or p[5] is None]
        if need:
            xy = np.array([(p[0], p[1]) for _, p in need])
            res = self.matcher.match(xy, np.array([p[2] for _, p in need]))
            for i, (u, p) in enumerate(need):
                store.move(store.users[u], int(res.link[i]), float(res.offset[i]), p[3], p[6])
        for u, p in todo:
            if p[4] is not None and p[5] is not None:
                store.move(store.users[u], int(p[4]), float(p[5]), p[3], p[6])

    def _algorithm1(self, now: float) -> list[RouteVersion]:
        blocked = self.graph.blocked_links(self.events.event_nodes(), self.events.event_links())
        tr = self.traffic
        load = Load(tr.length, tr.v_free, tr.density, tr.k_max, tr.floor_speed)
        changed = self.nav.algorithm1(now, t=tr.t_jry, before=self.blocked, blocked=blocked,
                                      events=self.events, load=load)
        self.blocked = blocked
        for user_id, (place, _) in list(self._new_trips.items()):
            pose = self._poses.get(user_id) or self._last_pose(user_id)
            if pose is None:
                continue
            try:
                route = self.request_route(user_id, now, x=pose[0], y=pose[1], yaw=pose[2],
                                           speed=pose[3], destination=place)
            except PlaceError:
                self._new_trips.pop(user_id, None)
                continue
            changed.append(route)
        return changed

    def _last_pose(self, user_id: str) -> tuple[float, float, float, float] | None:
        pose = self._cav_pose.get(user_id)
        return (pose[0], pose[1], np.nan, 0.0) if pose else None
