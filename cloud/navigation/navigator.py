"""The navigation service of Algorithm 1: initial routes for new users, event-triggered re-plans.

A route request plans from the user's position at once (new users, and CAVs asking at S_thre:
the answer may change the turn at the next junction, which is what the request distance is
for). An event-triggered re-plan starts from the user's current position too, except that a
user already closer than S_thre = v²/(2 a_comfy) to the end of its link (v = min(v_free,
v_max)) keeps its next link: it could not comfortably take another turn any more.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from smdt.cloud.events.book import EventBook
from smdt.cloud.navigation.journal import RouteJournal, SavedRoute
from smdt.cloud.navigation.route_store import Facts, RouteStore, RouteVersion, User
from smdt.cloud.routing import (
    DEGRADED,
    OK,
    STATUS,
    UNREACHABLE,
    Landmarks,
    LinkGraph,
    Load,
    Tuning,
    plan_routes,
)
from smdt.cloud.routing import csr as rc
from smdt.config import s_thre
from smdt.messages import Event
from smdt.roadnet.net import RoadNet
from smdt.waypoints import Waypoints, build_waypoints


@dataclass(frozen=True)
class Trip:
    """Where a user is and where it goes, as link indices and offsets (m)."""

    link: int
    offset: float
    dest_link: int
    dest_offset: float


class Navigator:
    """Plans and re-plans users' routes on the current journey times and blocked links."""

    def __init__(self, net: RoadNet, graph: LinkGraph, v_free: np.ndarray, spacing_m: float,
                 a_comfy: float, *, tuning: Tuning = Tuning(),
                 journal: RouteJournal | None = None) -> None:
        self.net, self.graph, self.v_free = net, graph, v_free
        self.spacing_m, self.a_comfy, self.tuning = spacing_m, a_comfy, tuning
        self.store = RouteStore(tuning.keep_versions, journal)
        self.t_free = np.divide(net.link_length, v_free)
        self.restored = self.store.restore(self._restored)
        # bounds for the goal-directed planner, from the network's own speed limits: they stay
        # lower bounds under any cap of v_free
        self.landmarks = Landmarks.build(graph, net.link_length / net.link_v_free, tuning=tuning)

    # ---- helpers -------------------------------------------------------------------------
    def eta(self, links: np.ndarray, start: float, end: float, t: np.ndarray) -> float:
        """Seconds from `start` on the first link to `end` on the last at journey times t."""
        first, last = int(links[0]), int(links[-1])
        s_first, s_last = self.net.link_length[first], self.net.link_length[last]
        head = t[first] * (s_first - start) / s_first if s_first > 0 else 0.0
        tail = t[last] * (s_last - end) / s_last if s_last > 0 else 0.0
        return float(head + self.graph.path_cost(links, t) - tail)

    def _waypoints(self, route: RouteVersion) -> Waypoints:
        user = self.store.users.get(route.user_id)
        v_max_kmh = (user.v_max if user else float(self.v_free.max())) * 3.6
        return build_waypoints(self.net, route.links, start_offset=route.start_offset,
                               end_offset=route.end_offset, spacing_m=self.spacing_m,
                               v_max_kmh=v_max_kmh, v_free=self.v_free)

    def _restored(self, saved: SavedRoute) -> RouteVersion:
        """A version from the journal; its facts are worked out again at free flow."""
        def facts(r: RouteVersion) -> Facts:
            if not r.links.size:
                return Facts("", [], 0.0, 0.0)
            return Facts("", [], float(self.net.route_length(r.links, r.start_offset,
                                                             r.end_offset)),
                         self.eta(r.links, r.start_offset, r.end_offset, self.t_free))

        return RouteVersion(route_id=saved.route_id, version=saved.version,
                            user_id=saved.user_id, links=saved.links,
                            start_offset=saved.start_offset, end_offset=saved.end_offset,
                            status=saved.status, planner_ms=saved.planner_ms,
                            created_at=saved.created_at, explain=facts,
                            make_waypoints=self._waypoints)

    def _event_links(self, event: Event) -> np.ndarray:
        if event.where == "link":
            return np.array([self.net.link(event.element)])
        return np.flatnonzero(self.graph.link_to == self.net.node(event.element))

    def event_index(self, events: EventBook) -> Callable[[], dict[int, list[str]]]:
        """link -> ids of the active events that block it; built once, when first needed."""
        active = events.active()
        table: dict[int, list[str]] = {}
        built = False

        def get() -> dict[int, list[str]]:
            nonlocal built
            if not built:
                for e in active:
                    for link in self._event_links(e).tolist():
                        table.setdefault(int(link), []).append(e.event_id)
                built = True
            return table

        return get

    @staticmethod
    def _events_on(links: np.ndarray, index: dict[int, list[str]]) -> list[str]:
        found: list[str] = []
        for link in links.tolist():
            for e in index.get(link, ()):
                if e not in found:
                    found.append(e)
        return found

    def _facts(self, route: RouteVersion, trip: Trip, *, t: np.ndarray, blocked: np.ndarray,
               index: Callable[[], dict[int, list[str]]], before: np.ndarray | None) -> Facts:
        links, status = route.links, STATUS.index(route.status)
        if status == UNREACHABLE or not links.size:
            a, b = self.net.link_ids[trip.link], self.net.link_ids[trip.dest_link]
            return Facts(f"no route from {a} to {b} on this network", [], 0.0, 0.0)
        reason = ""
        if status == DEGRADED:
            where = [w for w, hit in (("the current link", blocked[links[0]]),
                                      ("the destination", blocked[links[-1]])) if hit]
            place = f" at {' and '.join(where)}" if where else " with no way around"
            hit = self._events_on(links, index())
            reason = f"route crosses event(s){place}: {', '.join(hit)}"[:256]
        avoided: list[str] = []
        if before is not None and blocked.any():
            on_now = set(self._events_on(links, index()))
            avoided = [e for e in self._events_on(before, index()) if e not in on_now]
        return Facts(reason, avoided,
                     float(self.net.route_length(links, route.start_offset, route.end_offset)),
                     self.eta(links, route.start_offset, route.end_offset, t))

    def _version(self, user: User, trip: Trip, *, route_id: str, version: int,
                 links: np.ndarray, status: int, planner_ms: float, now: float, t: np.ndarray,
                 blocked: np.ndarray, index: Callable[[], dict[int, list[str]]],
                 before: np.ndarray | None) -> RouteVersion:
        start = trip.offset
        return RouteVersion(
            route_id=route_id, version=version, user_id=user.user_id, links=links,
            start_offset=start, end_offset=user.dest_offset, status=STATUS[status],
            planner_ms=planner_ms, created_at=now,
            explain=lambda r: self._facts(r, trip, t=t, blocked=blocked, index=index,
                                          before=before),
            make_waypoints=self._waypoints,
        )

    # ---- the service ---------------------------------------------------------------------
    def request(self, user_id: str, trip: Trip, now: float, *, v_max: float, speed: float,
                t: np.ndarray, blocked: np.ndarray, events: EventBook) -> RouteVersion:
        """Plan from the user's position (a new user, or a CAV asking at S_thre)."""
        t0 = time.perf_counter()
        loop = trip.link == trip.dest_link and trip.dest_offset < trip.offset
        res = plan_routes(self.graph, [trip.link], [trip.dest_link], t, blocked=blocked,
                          loop=[loop], landmarks=self.landmarks, t_free=self.t_free,
                          tuning=self.tuning)
        links, status = res.route(0), int(res.status[0])
        free = None
        if blocked.any() and status != UNREACHABLE:
            # what the user would drive knowing nothing: the free-flow route (for "avoided")
            free = plan_routes(self.graph, [trip.link], [trip.dest_link], self.t_free,
                               loop=[loop], tuning=self.tuning).route(0)
        planner_ms = (time.perf_counter() - t0) * 1e3
        old = self.store.users.get(user_id)
        same_trip = (old is not None and old.current is not None
                     and (old.dest_link, old.dest_offset) == (trip.dest_link, trip.dest_offset))
        route_id = old.current.route_id if same_trip else self.store.new_route_id(user_id)
        version = old.current.version + 1 if same_trip else 1
        user = User(user_id, trip.dest_link, trip.dest_offset, v_max, trip.link, trip.offset,
                    speed=speed, updated_at=now)
        route = self._version(user, trip, route_id=route_id, version=version, links=links,
                              status=status, planner_ms=planner_ms, now=now, t=t,
                              blocked=blocked, index=self.event_index(events), before=free)
        if status != UNREACHABLE:
            self.store.put(user, route)
        return route

    def keep(self, user_id: str, driven: RouteVersion, now: float, *, t: np.ndarray,
             blocked: np.ndarray, events: EventBook) -> RouteVersion | None:
        """The vehicle refused a reroute (Autoware's REROUTE_FAILED) and drives `driven` still:
        make that path the user's current route again, as a new version from where it is, so
        the store says what the vehicle does. None when the user or its place on it is gone."""
        user = self.store.users.get(user_id)
        if user is None or user.current is None:
            return None
        here = np.flatnonzero(driven.links == user.link) if user.link >= 0 else np.zeros(0)
        if not here.size:
            return None
        links = driven.links[int(here[0]):].copy()
        status = DEGRADED if blocked[links].any() else OK
        trip = Trip(user.link, user.offset, user.dest_link, user.dest_offset)
        route = self._version(user, trip, route_id=user.current.route_id,
                              version=user.current.version + 1, links=links, status=status,
                              planner_ms=0.0, now=now, t=t, blocked=blocked,
                              index=self.event_index(events), before=None)
        self.store.put(user, route)
        return route

    def algorithm1(self, now: float, *, t: np.ndarray, before: np.ndarray, blocked: np.ndarray,
                   events: EventBook, load: Load | None = None) -> list[RouteVersion]:
        """Algorithm 1's event-triggered part: when links became blocked (`before` -> `blocked`),
        re-plan every user whose remaining route touches a blocked link. When links were freed,
        users left on a flagged (degraded) route are re-planned too: they may do better now.
        With `load` (the traffic state) and `tuning.assign_slices` > 1 the users are spread,
        not herded (routing.assign)."""
        store = self.store
        todo: list[str] = store.touching(blocked) if (blocked & ~before).any() else []
        if (before & ~blocked).any():
            todo += [u for u, user in store.users.items()
                     if user.current is not None and user.current.status != "ok"]
        if not todo:
            return []
        return self.replan(sorted(set(todo)), now, t=t, blocked=blocked, events=events,
                           load=load)

    def request_many(self, user_ids: list[str], trips: list[Trip], now: float, *,
                     v_max: float, t: np.ndarray, blocked: np.ndarray,
                     events: EventBook) -> list[RouteVersion]:
        """Initial routes for many new users in one batch (a simulation's U_new)."""
        t0 = time.perf_counter()
        origin = np.array([tr.link for tr in trips], dtype=np.int64)
        dest = np.array([tr.dest_link for tr in trips], dtype=np.int64)
        loop = np.array([tr.link == tr.dest_link and tr.dest_offset < tr.offset for tr in trips])
        res = plan_routes(self.graph, origin, dest, t, blocked=blocked, loop=loop,
                          landmarks=self.landmarks, t_free=self.t_free, tuning=self.tuning)
        planner_ms = (time.perf_counter() - t0) * 1e3
        index = self.event_index(events)
        out = []
        for i, (user_id, trip) in enumerate(zip(user_ids, trips, strict=True)):
            status, links = int(res.status[i]), res.route(i)
            user = User(user_id, trip.dest_link, trip.dest_offset, v_max, trip.link,
                        trip.offset, updated_at=now)
            route = self._version(user, trip, route_id=self.store.new_route_id(user_id),
                                  version=1, links=links, status=status,
                                  planner_ms=planner_ms, now=now, t=t, blocked=blocked,
                                  index=index, before=None)
            if status != UNREACHABLE:
                self.store.put(user, route)
            out.append(route)
        return out

    def replan(self, user_ids: list[str], now: float, *, t: np.ndarray, blocked: np.ndarray,
               events: EventBook, load: Load | None = None) -> list[RouteVersion]:
        """Algorithm 1's re-plan of `user_ids` in one batch (spread over the network with
        `load`); returns the routes that changed."""
        t0 = time.perf_counter()
        users = [self.store.users[u] for u in user_ids if self.store.users[u].current]
        if not users:
            return []
        batch = _Batch.of(users)
        keep, origin, loop = self._origins(batch)
        res = plan_routes(self.graph, origin, batch.dest, t, blocked=blocked, loop=loop,
                          landmarks=self.landmarks, hint=lambda: self._hint(batch, keep, t),
                          load=load, t_free=self.t_free, tuning=self.tuning)
        planner_ms = (time.perf_counter() - t0) * 1e3
        # the new routes with the kept link in front, against the remaining old ones
        new_ptr, new_links = rc.concat([
            (np.concatenate(([0], np.cumsum(keep))), batch.here[keep]), (res.ptr, res.links)])
        same = _same_routes(new_ptr, new_links, batch.rest_ptr, batch.rest)
        flagged = np.bincount(np.repeat(np.arange(len(users)), np.diff(new_ptr)),
                              weights=blocked[new_links], minlength=len(users)) > 0
        status = np.where((res.status == OK) & flagged, DEGRADED, res.status)
        index = self.event_index(events)
        changed = []
        for i in np.flatnonzero(~same & (res.status != UNREACHABLE)).tolist():
            links = new_links[new_ptr[i] : new_ptr[i + 1]]
            changed.append(self._install(batch, i, links, int(status[i]), planner_ms=planner_ms,
                                         now=now, t=t, blocked=blocked, index=index))
        return changed

    def _origins(self, batch: _Batch) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Where each re-plan starts: (keep, origin, loop). Closer than S_thre to the end of
        its link, a user keeps its next link (`keep`) and is planned from there; `loop`: the
        destination lies behind the user on its own link."""
        here, rest, rest_ptr = batch.here, batch.rest, batch.rest_ptr
        rest_len = np.diff(rest_ptr)
        lock = s_thre(np.minimum(self.v_free[here], batch.v_max), self.a_comfy)
        second = rest[np.minimum(rest_ptr[:-1] + 1, rest.size - 1)]
        keep = ((self.net.link_length[here] - batch.offset < lock) & (rest_len > 1)
                & (rest[rest_ptr[:-1]] == here))
        origin = np.where(keep, second, here)
        loop = (origin == batch.dest) & ~keep & (batch.dest_offset < batch.offset)
        return keep, origin, loop

    def _hint(self, batch: _Batch, keep: np.ndarray, t: np.ndarray) -> np.ndarray:
        """The old route's time from the new origin on: where the new one should be."""
        rest_len = np.diff(batch.rest_ptr) - keep
        start = batch.rest_ptr[:-1] + keep
        return rc.route_weights(self.graph, self.graph.weights(t),
                                np.concatenate(([0], np.cumsum(rest_len))),
                                batch.rest[rc.ranges(start, rest_len)])

    def _install(self, batch: _Batch, i: int, links: np.ndarray, status: int, *,
                 planner_ms: float, now: float, t: np.ndarray, blocked: np.ndarray,
                 index: Callable[[], dict[int, list[str]]]) -> RouteVersion:
        """User i's new route as the next version of its route; the user is on its first link."""
        u = batch.users[i]
        old = u.current
        assert old is not None
        trip = Trip(int(links[0]), float(batch.offset[i]), u.dest_link, u.dest_offset)
        route = self._version(u, trip, route_id=old.route_id, version=old.version + 1,
                              links=links, status=status, planner_ms=planner_ms, now=now, t=t,
                              blocked=blocked, index=index,
                              before=batch.rest[batch.rest_ptr[i] : batch.rest_ptr[i + 1]])
        self.store.put(u, route)
        u.link = int(links[0])
        return route


@dataclass(frozen=True)
class _Batch:
    """The users of one re-plan as arrays: where each is, where it goes, and the rest of its
    current route (from its link on; just that link when it is off its route) as CSR."""

    users: list[User]
    here: np.ndarray  # the user's link (its route's link where it is not known)
    offset: np.ndarray
    v_max: np.ndarray
    dest: np.ndarray
    dest_offset: np.ndarray
    rest_ptr: np.ndarray
    rest: np.ndarray

    @staticmethod
    def of(users: list[User]) -> _Batch:
        routes = [u.current.links for u in users]  # type: ignore[union-attr]
        at = np.array([u.index for u in users], dtype=np.int64)
        link = np.array([u.link for u in users], dtype=np.int64)
        off_route = np.array([u.off_route for u in users])
        r_ptr = np.concatenate(([0], np.cumsum([r.size for r in routes])))
        r_links = np.concatenate(routes)
        here = np.where(link >= 0, link, r_links[r_ptr[:-1] + at])
        rest_start = np.where(off_route, 0, r_ptr[:-1] + at)
        rest_len = np.where(off_route, 1, r_ptr[1:] - r_ptr[:-1] - at)
        rest = np.where(np.repeat(off_route, rest_len), np.repeat(here, rest_len),
                        r_links[rc.ranges(rest_start, rest_len)])
        return _Batch(users, here, np.array([u.offset for u in users]),
                      np.array([u.v_max for u in users]),
                      np.array([u.dest_link for u in users], dtype=np.int64),
                      np.array([u.dest_offset for u in users]),
                      np.concatenate(([0], np.cumsum(rest_len))), rest)


def _same_routes(a_ptr: np.ndarray, a: np.ndarray, b_ptr: np.ndarray, b: np.ndarray
                 ) -> np.ndarray:
    """Per user: are routes a and b the same links?"""
    la, lb = np.diff(a_ptr), np.diff(b_ptr)
    same = la == lb
    users = np.flatnonzero(same)
    seg = np.repeat(users, la[users])
    pos = rc.ranges(np.zeros(users.size, np.int64), la[users])
    differ = a[a_ptr[seg] + pos] != b[b_ptr[seg] + pos]
    same[np.unique(seg[differ])] = False
    return same
