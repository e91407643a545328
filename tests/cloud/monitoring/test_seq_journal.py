"""The ingest's seqs on disk: a cloud restarted on the same state folder drops what a CAV sends
again from before the crash, still takes a late seq it was missing, tells a sender's restart
from a resend, and keeps each sender's delivery ratio over the run."""

from __future__ import annotations

import sqlite3

from smdt.cloud.monitoring.seq_journal import SeqJournal
from smdt.cloud.monitoring.seq_stats import IngestStats


def test_a_restarted_ingest_drops_resends_and_takes_late_seqs(tmp_path) -> None:
    path = tmp_path / "ingest.sqlite"
    stats, journal = IngestStats(5.0), SeqJournal(path)
    for seq in (0, 1, 2, 4, 5):  # 3 missing
        assert stats.accept("cav/state", "cav-1", seq, 100.0 + seq, 106.0)
    stats.accept("rsu/objects", "rsu-1", 0, 100.0, 100.5)
    assert journal.save(stats) == 2
    assert journal.save(stats) == 0  # nothing changed: nothing written
    del journal  # no close: a SIGKILL

    again, journal = IngestStats(5.0), SeqJournal(path)
    assert journal.restore(again) == 2
    assert not again.accept("cav/state", "cav-1", 4, 104.0, 110.0)  # resent from in flight
    assert not again.accept("cav/state", "cav-1", 5, 105.0, 110.0)
    assert again.accept("cav/state", "cav-1", 3, 103.0, 110.0)  # the hole, late: taken
    assert again.accept("cav/state", "cav-1", 6, 106.0, 110.0)
    s = again.stream("cav/state", "cav-1")
    assert (s.messages, s.missing, s.duplicates, s.late) == (7, 0, 2, 1)
    assert again.accept("rsu/objects", "rsu-1", 0, 130.0, 130.0)  # the RSU restarted too
    assert again.stream("rsu/objects", "rsu-1").restarts == 1
    assert again.by_source()["cav-1"].pdr == 1.0
    assert journal.save(again) == 2


def test_a_damaged_seq_journal_is_moved_aside_and_the_ingest_starts_empty(tmp_path) -> None:
    path = tmp_path / "ingest.sqlite"
    path.write_bytes(b"not a database" * 100)
    journal = SeqJournal(path)
    stats = IngestStats()
    assert journal.restore(stats) == 0
    assert not stats.streams
    assert list(tmp_path.glob("ingest.sqlite.damaged-*"))
    journal.close()
    assert sqlite3.connect(str(path)).execute("PRAGMA integrity_check").fetchone()[0] == "ok"
