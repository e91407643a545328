"""The event book on disk: the open events and the id and seq counters in SQLite, beside the
route journal (cloud.state_dir or $STATE_DIRECTORY), so a cloud that is killed and restarted
still avoids what it had found open (until its hysteresis clears it) and numbers new events on
from where it stopped (no E1 of a new accident where a route said it avoided the old E1).

Like the route journal (navigation.journal): WAL with synchronous=NORMAL, every method commits
before it returns, a damaged file is moved aside and the book starts empty.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass
from pathlib import Path

from smdt.cloud.state_db import open_state_db
from smdt.errors import MessageError
from smdt.messages import Event, decode, encode

log = logging.getLogger(__name__)

SCHEMA = """
CREATE TABLE IF NOT EXISTS open_events (kind TEXT, place TEXT, idx INTEGER, event BLOB,
    injected INTEGER, PRIMARY KEY (kind, place, idx));
CREATE TABLE IF NOT EXISTS meta (key TEXT PRIMARY KEY, value INTEGER);
"""


@dataclass(frozen=True)
class SavedEvent:
    kind: str
    where: str
    index: int
    event: Event
    injected: bool


class EventJournal:
    """SQLite file of the event book's open events and counters."""

    def __init__(self, path: Path) -> None:
        self.path = path
        self._db, _ = open_state_db(path, SCHEMA, "open_events", "event journal")


    def opened(self, saved: SavedEvent, next_id: int, next_seq: int) -> None:
        with self._db:
            self._db.execute("BEGIN")
            self._db.execute("INSERT OR REPLACE INTO open_events VALUES (?,?,?,?,?)",
                             (saved.kind, saved.where, saved.index, encode(saved.event),
                              int(saved.injected)))
            self._counters(next_id, next_seq)

    def closed(self, kind: str, where: str, index: int, next_id: int, next_seq: int) -> None:
        with self._db:
            self._db.execute("BEGIN")
            self._db.execute("DELETE FROM open_events WHERE kind = ? AND place = ? AND idx = ?",
                             (kind, where, index))
            self._counters(next_id, next_seq)

    def _counters(self, next_id: int, next_seq: int) -> None:
        self._db.executemany("INSERT OR REPLACE INTO meta VALUES (?, ?)",
                             [("next_id", next_id), ("next_seq", next_seq)])

    def load(self) -> tuple[list[SavedEvent], int, int]:
        """(the open events, the next event number, the next seq); a row that no longer
        decodes is dropped with a log line (its event is detected again if it still holds)."""
        events = []
        for kind, where, index, blob, injected in self._db.execute(
                "SELECT kind, place, idx, event, injected FROM open_events"):
            try:
                events.append(SavedEvent(kind, where, int(index), decode(blob, Event),
                                         bool(injected)))
            except MessageError as err:
                log.error("event journal %s: dropping an unreadable event (%s)", self.path, err)
        meta = dict(self._db.execute("SELECT key, value FROM meta").fetchall())
        return events, int(meta.get("next_id", 1)), int(meta.get("next_seq", 1))

    def close(self) -> None:
        self._db.close()
