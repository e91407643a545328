"""The route store on disk: users, their route versions and the trip counter in SQLite, so a
cloud that is killed and restarted goes on where it stopped.

After a restart the versions continue (no vehicle is handed a version it already has, or a
route id of another trip) and a CAV's fetch of the waypoint file it was told still finds it.
One row per user and per kept route version; WAL with synchronous=NORMAL, so a commit is cheap
and what was committed survives the process being killed (SIGKILL); a damaged file is moved
aside and counted, and the cloud starts with an empty store rather than not at all.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from smdt.cloud.state_db import open_state_db

log = logging.getLogger(__name__)

SCHEMA = """
CREATE TABLE IF NOT EXISTS users (user_id TEXT PRIMARY KEY, dest_link INTEGER,
    dest_offset REAL, v_max REAL, link INTEGER, offset REAL, route_id TEXT, version INTEGER);
CREATE TABLE IF NOT EXISTS routes (route_id TEXT, version INTEGER, user_id TEXT, links BLOB,
    start_offset REAL, end_offset REAL, status TEXT, planner_ms REAL, created_at REAL,
    PRIMARY KEY (route_id, version));
CREATE TABLE IF NOT EXISTS meta (key TEXT PRIMARY KEY, value INTEGER);
"""


@dataclass(frozen=True)
class SavedRoute:
    route_id: str
    version: int
    user_id: str
    links: np.ndarray
    start_offset: float
    end_offset: float
    status: str
    planner_ms: float
    created_at: float


@dataclass(frozen=True)
class SavedUser:
    user_id: str
    dest_link: int
    dest_offset: float
    v_max: float
    link: int
    offset: float
    route_id: str
    version: int


class RouteJournal:
    """SQLite file of the route store; every method commits before it returns."""

    def __init__(self, path: Path) -> None:
        self.path = path
        self._db, damaged = open_state_db(path, SCHEMA, "users", "route journal")
        self.moved_aside = int(damaged)


    def put(self, user: SavedUser, route: SavedRoute, keep_versions: int) -> None:
        with self._db:
            self._db.execute("BEGIN")
            self._db.execute("INSERT OR REPLACE INTO users VALUES (?,?,?,?,?,?,?,?)",
                             (user.user_id, user.dest_link, user.dest_offset, user.v_max,
                              user.link, user.offset, user.route_id, user.version))
            self._db.execute("INSERT OR REPLACE INTO routes VALUES (?,?,?,?,?,?,?,?,?)",
                             (route.route_id, route.version, route.user_id,
                              np.asarray(route.links, dtype="<i8").tobytes(),
                              route.start_offset, route.end_offset, route.status,
                              route.planner_ms, route.created_at))
            self._db.execute("DELETE FROM routes WHERE route_id = ? AND version <= ?",
                             (route.route_id, route.version - keep_versions))

    def remove(self, user_id: str) -> None:
        with self._db:
            self._db.execute("DELETE FROM users WHERE user_id = ?", (user_id,))

    def set_trip(self, trip: int) -> None:
        with self._db:
            self._db.execute("INSERT OR REPLACE INTO meta VALUES ('trip', ?)", (trip,))

    def load(self) -> tuple[list[SavedUser], list[SavedRoute], int]:
        """(users, every kept route version in version order, the last trip number)."""
        users = [SavedUser(*row) for row in self._db.execute(
            "SELECT user_id, dest_link, dest_offset, v_max, link, offset, route_id, version "
            "FROM users")]
        routes = [SavedRoute(r[0], r[1], r[2], np.frombuffer(r[3], dtype="<i8").astype(np.int64),
                             *r[4:]) for r in self._db.execute(
            "SELECT * FROM routes ORDER BY route_id, version")]
        row = self._db.execute("SELECT value FROM meta WHERE key = 'trip'").fetchone()
        return users, routes, int(row[0]) if row else 0

    def close(self) -> None:
        self._db.close()
