"""The ingest's seq state on disk: every stream's counters, highest seq and stamp and its open
holes in SQLite, beside the route and event journals, so a cloud that is killed and restarted
still knows what it took in. A CAV's uplink is at least once (agents.cav.uplink): when its link
goes, what was in flight is sent again; without this a restarted cloud would take all of it
into the DT a second time. It also keeps a sender's delivery ratio over the whole run.

Saved at the start of every DT step, before the step fuses what was accepted (only the streams
that changed): a message is saved and fused or neither, so none reaches the DT twice. WAL with
synchronous=NORMAL; a damaged file is moved aside and the ingest starts empty.
"""

from __future__ import annotations

import dataclasses
import json
import logging
from pathlib import Path

from smdt.cloud.monitoring.seq_stats import IngestStats, StreamStats
from smdt.cloud.state_db import open_state_db

log = logging.getLogger(__name__)

SCHEMA = """
CREATE TABLE IF NOT EXISTS streams (topic TEXT, source TEXT, state TEXT,
    PRIMARY KEY (topic, source));
"""
_SKIP = ("topic", "source", "holes", "before_jump")


def _row(s: StreamStats) -> str:
    d = {f.name: getattr(s, f.name) for f in dataclasses.fields(s) if f.name not in _SKIP}
    d["holes"] = sorted(s.holes)
    return json.dumps(d)


class SeqJournal:
    """SQLite file of an `IngestStats`."""

    def __init__(self, path: Path) -> None:
        self.path = path
        self._saved: dict[tuple[str, str], str] = {}
        self._db, _ = open_state_db(path, SCHEMA, "streams", "seq journal")


    def restore(self, stats: IngestStats) -> int:
        """Put the saved streams into `stats`; how many."""
        n = 0
        names = {f.name for f in dataclasses.fields(StreamStats)} - set(_SKIP)
        for topic, source, text in self._db.execute("SELECT topic, source, state FROM streams"):
            try:
                state = json.loads(text)
                s = stats.stream(topic, source)
                for name in names & state.keys():
                    setattr(s, name, type(getattr(s, name))(state[name])
                            if getattr(s, name) is not None else state[name])
                s.holes = {int(h) for h in state.get("holes", [])}
            except (ValueError, TypeError) as err:
                log.error("seq journal %s: dropping stream %s/%s (%s)", self.path, topic,
                          source, err)
                stats.streams.pop((topic, source), None)
                continue
            self._saved[(topic, source)] = text
            n += 1
        return n

    def save(self, stats: IngestStats) -> int:
        """Write the streams that changed since the last save; how many."""
        rows = []
        for key, s in list(stats.streams.items()):
            text = _row(s)
            if self._saved.get(key) != text:
                rows.append((key[0], key[1], text))
                self._saved[key] = text
        if rows:
            with self._db:
                self._db.executemany("INSERT OR REPLACE INTO streams VALUES (?,?,?)", rows)
        return len(rows)

    def close(self) -> None:
        self._db.close()
