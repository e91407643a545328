"""CAV users and their routes: route ids, versions, progress along the route, waypoint files.

A route id names one trip of one user (user + destination); its version grows each time the
cloud changes the links of that trip. The last few versions are kept so that a CAV can fetch
exactly the waypoint file whose sha256 it was told. With a journal (navigation.journal) every
change is also on disk, and `restore` brings the store back after a restart.
"""

from __future__ import annotations

import itertools
from collections import OrderedDict
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from smdt.cloud.navigation.journal import RouteJournal, SavedRoute, SavedUser
from smdt.waypoints import Waypoints


@dataclass(frozen=True)
class Facts:
    """What a reply says about a route beyond its links (worked out when first asked)."""

    reason: str
    avoided: list[str]
    length_m: float
    eta_s: float


@dataclass
class RouteVersion:
    """One version of a route; its facts and waypoint file are made on first use, so a batch
    re-plan of many users only pays for the links."""

    route_id: str
    version: int
    user_id: str
    links: np.ndarray  # link indices
    start_offset: float
    end_offset: float
    status: str
    planner_ms: float
    created_at: float
    explain: Callable[[RouteVersion], Facts] = field(repr=False)
    make_waypoints: Callable[[RouteVersion], Waypoints] = field(repr=False)
    _facts: Facts | None = field(default=None, repr=False)
    _csv: bytes | None = field(default=None, repr=False)
    _sha: str = field(default="", repr=False)

    @property
    def facts(self) -> Facts:
        if self._facts is None:
            self._facts = self.explain(self)
        return self._facts

    @property
    def reason(self) -> str:
        return self.facts.reason

    @property
    def avoided(self) -> list[str]:
        return self.facts.avoided

    @property
    def length_m(self) -> float:
        return self.facts.length_m

    @property
    def eta_s(self) -> float:
        return self.facts.eta_s

    def csv(self) -> bytes:
        if self._csv is None:
            wp = self.make_waypoints(self)
            self._csv, self._sha = wp.csv(), wp.sha256()
        return self._csv

    def sha256(self) -> str:
        self.csv()
        return self._sha


@dataclass
class User:
    """A CAV user of the navigation service (U in Algorithm 1)."""

    user_id: str
    dest_link: int
    dest_offset: float
    v_max: float  # m/s
    link: int
    offset: float
    speed: float = 0.0
    index: int = 0  # position of `link` in the current route
    off_route: bool = False
    current: RouteVersion | None = None
    updated_at: float = 0.0


class RouteStore:
    """Users by id, routes by id (the last `keep_versions` versions each)."""

    def __init__(self, keep_versions: int, journal: RouteJournal | None = None) -> None:
        self.keep_versions = keep_versions
        self.journal = journal
        self.users: dict[str, User] = {}
        self._routes: dict[str, OrderedDict[int, RouteVersion]] = {}
        self._trip = itertools.count(1)
        self._csr: tuple[list[str], np.ndarray, np.ndarray] | None = None

    def new_route_id(self, user_id: str) -> str:
        trip = next(self._trip)
        if self.journal is not None:
            self.journal.set_trip(trip)
        return f"{user_id}-{trip}"[:64]

    def restore(self, make: Callable[[SavedRoute], RouteVersion]) -> int:
        """Load the journal's users and routes (MAKE rebuilds a version); how many users."""
        if self.journal is None:
            return 0
        users, routes, trip = self.journal.load()
        self._trip = itertools.count(trip + 1)
        for saved in routes:
            self._routes.setdefault(saved.route_id, OrderedDict())[saved.version] = make(saved)
        for u in users:
            current = self.route(u.route_id, u.version)
            self.users[u.user_id] = User(u.user_id, u.dest_link, u.dest_offset, u.v_max,
                                         u.link, u.offset, current=current)
        self._csr = None
        return len(users)

    def put(self, user: User, route: RouteVersion) -> None:
        """Install a route version as the user's current route."""
        versions = self._routes.setdefault(route.route_id, OrderedDict())
        versions[route.version] = route
        while len(versions) > self.keep_versions:
            versions.popitem(last=False)
        user.current = route
        user.index, user.off_route = 0, False
        self.users[user.user_id] = user
        self._csr = None
        if self.journal is not None:
            self.journal.put(
                SavedUser(user.user_id, user.dest_link, user.dest_offset, user.v_max,
                          user.link, user.offset, route.route_id, route.version),
                SavedRoute(route.route_id, route.version, route.user_id, route.links,
                           route.start_offset, route.end_offset, route.status,
                           route.planner_ms, route.created_at), self.keep_versions)

    def remove(self, user_id: str) -> None:
        if self.users.pop(user_id, None) is not None:
            self._csr = None
            if self.journal is not None:
                self.journal.remove(user_id)

    def route(self, route_id: str, version: int | None = None) -> RouteVersion | None:
        versions = self._routes.get(route_id)
        if not versions:
            return None
        if version is None:
            return next(reversed(versions.values()))
        return versions.get(version)

    def move(self, user: User, link: int, offset: float, speed: float, now: float) -> None:
        """Record a user's position; find it on its route from where it was."""
        user.link, user.offset, user.speed, user.updated_at = link, offset, speed, now
        route = user.current
        if route is None or link < 0:
            return
        ahead = np.flatnonzero(route.links[user.index :] == link)
        if ahead.size:
            user.index += int(ahead[0])
            user.off_route = False
        else:
            user.off_route = True

    def touching(self, blocked: np.ndarray) -> list[str]:
        """Users whose remaining route (from their current link on) uses a blocked link."""
        if self._csr is None:
            ids = [u for u, user in self.users.items() if user.current is not None]
            routes = [self.users[u].current.links for u in ids]  # type: ignore[union-attr]
            lengths = np.array([r.size for r in routes], dtype=np.int64)
            links = np.concatenate(routes) if routes else np.zeros(0, np.int64)
            self._csr = (ids, np.concatenate(([0], np.cumsum(lengths))), links)
        ids, ptr, links = self._csr
        if not ids:
            return []
        index = np.array([self.users[u].index for u in ids], dtype=np.int64)
        seg = np.repeat(np.arange(len(ids)), np.diff(ptr))
        remaining = np.arange(links.size) - ptr[seg] >= index[seg]
        hit = np.bincount(seg[remaining & blocked[links]], minlength=len(ids)) > 0
        return [ids[i] for i in np.flatnonzero(hit).tolist()]
