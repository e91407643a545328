"""The navigation service of Algorithm 1: initial routes for new users, event-triggered re-plans.

A route request plans from the user's position at once (new users, and CAVs asking at S_thre:
the answer may change the turn at the next junction, which is what the request distance is
for). An event-triggered re-plan starts from the user's current position too, except that a
user already closer than S_thre = v²/(2 a_comfy) to the end of its link (v = min(v_free,
v_max)) keeps its next link: it could not comfortably take another turn any more.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np
from smdt.cloud import planner as pl
from smdt.cloud.events import EventBook
from smdt.cloud.linkgraph import LinkGraph
from smdt.cloud.routes import RouteStore, RouteVersion, User
from smdt.cloud.waypoints import Waypoints, build_waypoints

from smdt.config import s_thre
from smdt.messages import Event
from smdt.roadnet import RoadNet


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
                 a_comfy: float) -> None:
        self.net, self.graph, self.v_free = net, graph, v_free
        self.spacing_m, self.a_comfy = spacing_m, a_comfy
        self.store = RouteStore()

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
        return build_waypoints(self.net, route.links, route.start_offset, route.end_offset,
                               self.spacing_m, v_max_kmh, self.v_free)

    def _event_links(self, event: Event) -> np.ndarray:
        if event.where == "link":
            return np.array([self.net.link(event.element)])
        return np.flatnonzero(self.graph.link_to == self.net.node(event.element))

    def _describe(self, status: int, links: np.ndarray, trip: Trip, blocked: np.ndarray,
                  events: EventBook) -> str:
        if status == pl.UNREACHABLE:
            a, b = self.net.link_ids[trip.link], self.net.link_ids[trip.dest_link]
            return f"no route from {a} to {b} on this network"
        if status == pl.OK:
            return ""
        hit = [e.event_id for e in events.active()
               if np.isin(self._event_links(e), links).any()]
        where = []
        if blocked[trip.link]:
            where.append("the current link")
        if blocked[trip.dest_link]:
            where.append("the destination")
        place = f" at {' and '.join(where)}" if where else " with no way around"
        return f"route crosses event(s){place}: {', '.join(hit)}"[:256]

    def _avoided(self, before: np.ndarray, after: np.ndarray, events: EventBook) -> list[str]:
        return [e.event_id for e in events.active()
                if np.isin(self._event_links(e), before).any()
                and not np.isin(self._event_links(e), after).any()]

    def _version(self, user: User, route_id: str, version: int, links: np.ndarray,
                 start: float, status: int, reason: str, avoided: list[str], t: np.ndarray,
                 planner_ms: float, now: float) -> RouteVersion:
        ok = status != pl.UNREACHABLE and links.size
        return RouteVersion(
            route_id=route_id, version=version, user_id=user.user_id, links=links,
            start_offset=start, end_offset=user.dest_offset, status=pl.STATUS[status],
            reason=reason,
            length_m=float(self.net.route_length(links, start, user.dest_offset)) if ok else 0.0,
            eta_s=self.eta(links, start, user.dest_offset, t) if ok else 0.0,
            avoided=avoided, planner_ms=planner_ms, created_at=now,
            make_waypoints=self._waypoints,
        )

    # ---- the service ---------------------------------------------------------------------
    def request(self, user_id: str, trip: Trip, now: float, *, v_max: float, speed: float,
                t: np.ndarray, blocked: np.ndarray, events: EventBook) -> RouteVersion:
        """Plan from the user's position (a new user, or a CAV asking at S_thre)."""
        t0 = time.perf_counter()
        loop = trip.link == trip.dest_link and trip.dest_offset < trip.offset
        res = pl.plan_routes(self.graph, [trip.link], [trip.dest_link], t, blocked, [loop])
        links, status = res.route(0), int(res.status[0])
        avoided: list[str] = []
        if blocked.any() and status != pl.UNREACHABLE:
            free = pl.plan_routes(self.graph, [trip.link], [trip.dest_link], t, None, [loop])
            avoided = self._avoided(free.route(0), links, events)
        planner_ms = (time.perf_counter() - t0) * 1e3
        old = self.store.users.get(user_id)
        same_trip = (old is not None and old.current is not None
                     and (old.dest_link, old.dest_offset) == (trip.dest_link, trip.dest_offset))
        route_id = old.current.route_id if same_trip else self.store.new_route_id(user_id)
        version = old.current.version + 1 if same_trip else 1
        user = User(user_id, trip.dest_link, trip.dest_offset, v_max, trip.link, trip.offset,
                    speed=speed, updated_at=now)
        reason = self._describe(status, links, trip, blocked, events)
        route = self._version(user, route_id, version, links, trip.offset, status, reason,
                              avoided, t, planner_ms, now)
        if status != pl.UNREACHABLE:
            self.store.put(user, route)
        return route

    def replan(self, user_ids: list[str], now: float, *, t: np.ndarray, blocked: np.ndarray,
               events: EventBook) -> list[RouteVersion]:
        """Algorithm 1's re-plan of `user_ids` in one batch; returns the routes that changed."""
        t0 = time.perf_counter()
        users = [self.store.users[u] for u in user_ids if self.store.users[u].current]
        if not users:
            return []
        origin, prefix, start, remaining = [], [], [], []
        for u in users:
            links = u.current.links  # type: ignore[union-attr]
            here = u.link if u.link >= 0 else int(links[u.index])
            rest = links[u.index :] if not u.off_route else np.array([here])
            lock = s_thre(min(float(self.v_free[here]), u.v_max), self.a_comfy)
            left = float(self.net.link_length[here]) - u.offset
            if left < lock and rest.size > 1 and rest[0] == here:
                origin.append(int(rest[1]))
                prefix.append([here])
            else:
                origin.append(here)
                prefix.append([])
            start.append(u.offset)
            remaining.append(rest)
        origin_a = np.array(origin, dtype=np.int64)
        dest = np.array([u.dest_link for u in users], dtype=np.int64)
        loop = np.array([o == u.dest_link and not p and u.dest_offset < u.offset
                         for o, u, p in zip(origin, users, prefix, strict=True)])
        res = pl.plan_routes(self.graph, origin_a, dest, t, blocked, loop)
        planner_ms = (time.perf_counter() - t0) * 1e3
        changed = []
        for i, u in enumerate(users):
            status = int(res.status[i])
            if status == pl.UNREACHABLE:
                continue
            links = np.concatenate([np.array(prefix[i], dtype=np.int64), res.route(i)])
            old = u.current
            assert old is not None
            if np.array_equal(links, remaining[i]):
                continue
            if blocked[links].any() and status == pl.OK:
                status = pl.DEGRADED
            trip = Trip(int(links[0]), start[i], u.dest_link, u.dest_offset)
            reason = self._describe(status, links, trip, blocked, events)
            route = self._version(u, old.route_id, old.version + 1, links, start[i], status,
                                  reason, self._avoided(remaining[i], links, events), t,
                                  planner_ms, now)
            self.store.put(u, route)
            u.link = int(links[0])
            changed.append(route)
        return changed
