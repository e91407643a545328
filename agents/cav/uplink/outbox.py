"""The CAV's offline queue on disk (SQLite): bounded, oldest dropped first, kept across restarts.

It also keeps each stream's `seq`, so that a restarted daemon continues its counters instead
of starting again at 0 (the cloud would take the new messages for duplicates until their seq
caught up): reserved in blocks while running, the exact next value written on `close()`; after
a crash the counters skip to the next block (the cloud sees a gap, never a repeat).

A damaged queue file (not a database, or failing SQLite's `quick_check`) must not keep the
daemon from starting: it is moved aside (`<name>.corrupt-<n>`, with its -wal/-shm, for a
post-mortem), counted in `recovered`, and a fresh queue starts; the seqs then start again at 0,
which the cloud recognises as a sender restart.
"""

from __future__ import annotations

import itertools
import logging
import sqlite3
import threading
from dataclasses import dataclass
from pathlib import Path

from smdt.errors import SmdtError

log = logging.getLogger(__name__)


class OutboxError(SmdtError, OSError):
    """The queue file cannot be made or opened (names the path)."""

SEQ_BLOCK = 1000
_SCHEMA = """
CREATE TABLE IF NOT EXISTS queue (id INTEGER PRIMARY KEY AUTOINCREMENT, ord INTEGER NOT NULL,
                                  key TEXT NOT NULL, seq INTEGER NOT NULL, payload BLOB NOT NULL);
CREATE INDEX IF NOT EXISTS queue_ord ON queue(ord);
CREATE TABLE IF NOT EXISTS meta (name TEXT PRIMARY KEY, value INTEGER NOT NULL);
"""


@dataclass(frozen=True)
class Queued:
    id: int
    order: int
    key: str
    seq: int
    payload: bytes


class DiskQueue:
    """(key, seq, payload) by `order` (the uplink's send order, so a message put back after a
    failed send goes before newer ones); `path=None` keeps it in memory (lost on restart)."""

    def __init__(self, path: Path | None, max_items: int) -> None:
        self.path = path
        self.max_items = max_items
        self.recovered = 0  # damaged queue files moved aside when this queue was opened
        self._lock = threading.Lock()
        try:
            if path is not None:
                path.parent.mkdir(parents=True, exist_ok=True)
            try:
                self._open()
            except sqlite3.DatabaseError as err:
                if path is None:
                    raise
                aside = self._move_aside(path)
                log.error("standalone queue %s is damaged (%s): moved to %s, a fresh queue "
                          "starts (its messages are lost)", path, err, aside.name)
                self.recovered += 1
                self._open()
        except (OSError, sqlite3.Error) as err:
            raise OutboxError(f"standalone queue {path}: {err}") from err
        self._seq_next: dict[str, int] = {}
        self._seq_limit: dict[str, int] = {}

    def _open(self) -> None:
        self._db = sqlite3.connect(str(self.path) if self.path else ":memory:",
                                   check_same_thread=False, isolation_level=None)
        try:
            self._db.execute("PRAGMA journal_mode=WAL")
            self._db.execute("PRAGMA synchronous=NORMAL")
            self._db.executescript(_SCHEMA)
            check = self._db.execute("PRAGMA quick_check").fetchall()
            if check != [("ok",)]:
                raise sqlite3.DatabaseError(f"quick_check: {check[0][0]}")
            self._count = int(self._db.execute("SELECT COUNT(*) FROM queue").fetchone()[0])
        except BaseException:
            self._db.close()
            raise

    @staticmethod
    def _move_aside(path: Path) -> Path:
        for n in itertools.count(1):
            aside = path.with_name(f"{path.name}.corrupt-{n}")
            if not aside.exists():
                break
        path.replace(aside)
        for suffix in ("-wal", "-shm"):
            side = path.with_name(path.name + suffix)
            if side.exists():
                side.replace(aside.with_name(aside.name + suffix))
        return aside

    def _meta(self, name: str) -> int:
        row = self._db.execute("SELECT value FROM meta WHERE name = ?", (name,)).fetchone()
        return int(row[0]) if row else 0

    def _set_meta(self, name: str, value: int) -> None:
        self._db.execute("INSERT INTO meta(name, value) VALUES(?, ?) ON CONFLICT(name) "
                         "DO UPDATE SET value = excluded.value", (name, value))

    @property
    def dropped(self) -> int:
        """Messages dropped because the queue was full, since the queue file was made."""
        with self._lock:
            return self._meta("dropped")

    def __len__(self) -> int:
        return self._count

    def max_order(self) -> int:
        with self._lock:
            row = self._db.execute("SELECT MAX(ord) FROM queue").fetchone()
        return int(row[0]) if row and row[0] is not None else -1

    def push(self, order: int, key: str, seq: int, payload: bytes) -> int:
        """Insert; when full, drop the oldest. Returns how many were dropped now."""
        with self._lock:
            self._db.execute("BEGIN")
            self._db.execute("INSERT INTO queue(ord, key, seq, payload) VALUES(?, ?, ?, ?)",
                             (order, key, seq, payload))
            over = self._count + 1 - self.max_items
            if over > 0:
                self._db.execute("DELETE FROM queue WHERE id IN "
                                 "(SELECT id FROM queue ORDER BY ord LIMIT ?)", (over,))
                self._set_meta("dropped", self._meta("dropped") + over)
            self._db.execute("COMMIT")
            self._count = min(self._count + 1, self.max_items)
            return max(over, 0)

    def peek(self, n: int) -> list[Queued]:
        """The `n` oldest entries, in send order."""
        with self._lock:
            rows = self._db.execute("SELECT id, ord, key, seq, payload FROM queue ORDER BY ord "
                                    "LIMIT ?", (n,)).fetchall()
        return [Queued(int(i), int(o), str(k), int(s), bytes(p)) for i, o, k, s, p in rows]

    def remove(self, ids: list[int]) -> None:
        if not ids:
            return
        with self._lock:
            self._db.execute("BEGIN")
            self._db.executemany("DELETE FROM queue WHERE id = ?", [(i,) for i in ids])
            self._db.execute("COMMIT")
            self._count = int(self._db.execute("SELECT COUNT(*) FROM queue").fetchone()[0])

    def next_seq(self, stream: str) -> int:
        """The next seq of `stream`, never one handed out before (also across restarts)."""
        with self._lock:
            if stream not in self._seq_next:
                start = self._meta(f"seq:{stream}")
                self._seq_next[stream] = start
                self._seq_limit[stream] = start
            seq = self._seq_next[stream]
            if seq >= self._seq_limit[stream]:
                self._seq_limit[stream] = seq + SEQ_BLOCK
                self._set_meta(f"seq:{stream}", self._seq_limit[stream])
            self._seq_next[stream] = seq + 1
            return seq

    def close(self) -> None:
        with self._lock:
            for stream, seq in self._seq_next.items():
                self._set_meta(f"seq:{stream}", seq)
            self._db.close()
