"""The cloud's state files (route, event and seq journals in cloud.state_dir or
$STATE_DIRECTORY): SQLite in WAL mode with synchronous=NORMAL, so a commit is cheap and what was
committed survives the process being killed; a damaged file is moved aside and a fresh one
started, so the cloud comes up with empty state rather than not at all."""

from __future__ import annotations

import logging
import sqlite3
import time
from pathlib import Path

log = logging.getLogger(__name__)


def open_state_db(path: Path, schema: str, probe_table: str, what: str
                  ) -> tuple[sqlite3.Connection, bool]:
    """The database at `path` with `schema` applied, and whether a damaged file had to be moved
    aside first (`what` names it in the log line). Reading `probe_table` is what fails on a
    damaged file."""
    path.parent.mkdir(parents=True, exist_ok=True)
    try:
        return _open(path, schema, probe_table), False
    except sqlite3.DatabaseError as err:
        aside = path.with_name(f"{path.name}.damaged-{int(time.time())}")
        path.rename(aside)
        log.error("%s %s is damaged (%s): moved to %s, starting empty", what, path, err, aside)
        return _open(path, schema, probe_table), True


def _open(path: Path, schema: str, probe_table: str) -> sqlite3.Connection:
    db = sqlite3.connect(str(path), check_same_thread=False, isolation_level=None)
    db.execute("PRAGMA journal_mode=WAL")
    db.execute("PRAGMA synchronous=NORMAL")
    db.executescript(schema)
    db.execute(f"SELECT count(*) FROM {probe_table}").fetchone()
    return db
