"""The ingest queue: sheds a source's oldest arrivals first, counts them, stays bounded."""

from __future__ import annotations

import threading
import tracemalloc
from dataclasses import dataclass

import pytest

from smdt.cloud.ingest_queue import IngestQueue


@dataclass(frozen=True)
class Arr:
    role: str
    topic: str
    device: str
    seq: int


def test_a_source_keeps_its_newest_and_the_rest_is_shed_and_counted() -> None:
    q: IngestQueue[Arr] = IngestQueue(per_source=3, summarize=lambda a: a.seq)
    for seq in range(10):
        q.put(Arr("rsu", "objects", "rsu-1", seq))
    q.put(Arr("cav", "state", "cav-1", 0))
    assert len(q) == 4
    out = q.drain()
    assert [a.seq for a in out if a.device == "rsu-1"] == [7, 8, 9]  # newest, in order
    assert [a.device for a in out].count("cav-1") == 1  # one source never sheds another's
    assert q.shed == {"rsu/objects": 7}
    assert q.take_shed() == list(range(7))  # their records, to count them as delivered
    assert q.take_shed() == []
    assert len(q) == 0
    assert q.drain() == []


def test_a_cavs_flushed_offline_states_are_all_kept() -> None:
    q: IngestQueue[Arr] = IngestQueue(per_source=3, backlog=5000)
    for seq in range(2000):  # back from standalone: the outbox arrives at once
        q.put(Arr("cav", "state", "cav-1", seq))
    assert [a.seq for a in q.drain()] == list(range(2000))
    assert q.shed == {}
    for seq in range(6000):
        q.put(Arr("cav", "state", "cav-1", seq))
    assert len(q) == 5000  # still bounded
    assert q.shed == {"cav/state": 1000}


def test_invented_sources_cannot_grow_it() -> None:
    q: IngestQueue[Arr] = IngestQueue(per_source=2, max_sources=100)
    for i in range(10_000):
        q.put(Arr("rsu", "objects", f"ghost-{i}", 0))
    assert len(q) == 100
    assert q.shed["overflow"] == 9_900


def test_memory_is_bounded_however_far_the_engine_falls_behind() -> None:
    q: IngestQueue[Arr] = IngestQueue(per_source=4)
    payload = [Arr("rsu", "objects", f"rsu-{i % 50}", i) for i in range(200)]
    for a in payload:
        q.put(a)
    tracemalloc.start()
    base, _ = tracemalloc.get_traced_memory()
    for _ in range(200):  # 40,000 more arrivals, never drained
        for a in payload:
            q.put(a)
    grown, _ = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    assert len(q) == 200
    assert grown - base < 64 * 1024  # nothing accumulates (the arrivals themselves are shared)


def test_puts_from_many_threads_lose_nothing_but_what_is_shed() -> None:
    q: IngestQueue[Arr] = IngestQueue(per_source=1000)

    def feed(t: int) -> None:
        for seq in range(500):
            q.put(Arr("rsu", "objects", f"rsu-{t}", seq))

    threads = [threading.Thread(target=feed, args=(t,)) for t in range(8)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    out = q.drain()
    assert len(out) == 8 * 500
    for t in range(8):
        assert [a.seq for a in out if a.device == f"rsu-{t}"] == list(range(500))


def test_bounds_are_checked() -> None:
    with pytest.raises(ValueError, match="at least 1"):
        IngestQueue(per_source=0)
    assert IngestQueue().empty()
