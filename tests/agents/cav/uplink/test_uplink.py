"""Uplink ordering and delivery across switches and outages; the disk queue across restarts."""

from __future__ import annotations

import itertools

from smdt.agents.cav.uplink.outbox import SEQ_BLOCK, DiskQueue
from smdt.agents.cav.uplink.uplink import Uplink


class Endpoint:
    """A link endpoint that records what it carried. `session` is what zenoh knows (connected
    to the router); `air` is whether bytes really get through (a blackhole keeps the session)."""

    def __init__(self, name: str, wire: list[tuple[str, int]]) -> None:
        self.name = name
        self.session = True
        self.air = True
        self.wire = wire

    def connected(self) -> bool:
        return self.session

    def put(self, key: str, payload: bytes) -> None:
        if self.session and self.air:
            self.wire.append((key, int(payload)))


def _setup(tmp_path, max_items: int = 1000):
    wire: list[tuple[str, int]] = []
    eps = {n: Endpoint(n, wire) for n in ("wimax", "wifi")}
    queue = DiskQueue(tmp_path / "q.sqlite", max_items)
    return Uplink(eps, queue), eps, wire


def _send(up: Uplink, seqs, now: float) -> None:
    for s in seqs:
        up.send("state", s, str(s).encode(), now)


def test_cut_link_tail_is_resent_on_the_new_link_in_order(tmp_path):
    up, eps, wire = _setup(tmp_path)
    up.switch("wimax", 0.0)
    _send(up, range(10), 1.0)
    assert up.confirm("wimax", 1.5) == 10  # a probe sent after them came back
    _send(up, range(10, 15), 2.0)
    eps["wimax"].air = False  # the radio goes: 15..19 vanish on the air
    _send(up, range(15, 20), 2.5)
    up.switch("wifi", 3.0)
    _send(up, range(20, 25), 3.5)
    seqs = [s for _, s in wire]
    delivered = sorted(set(seqs))
    assert delivered == list(range(25))  # nothing lost
    firsts = [s for i, s in enumerate(seqs) if s not in seqs[:i]]
    assert firsts == sorted(firsts)  # first arrivals in order
    assert len(seqs) - len(delivered) == 5  # 10..14 made it on wimax and were resent
    assert up.counters.resent == 10


def test_no_link_queues_on_disk_and_the_flush_keeps_order(tmp_path):
    up, eps, wire = _setup(tmp_path)
    up.switch("wimax", 0.0)
    _send(up, range(5), 1.0)
    up.confirm("wimax", 1.1)
    eps["wimax"].air = False
    _send(up, range(5, 8), 1.2)  # unconfirmed, lost on the air
    up.switch(None, 1.5)
    assert up.counters.requeued == 3
    _send(up, range(8, 20), 2.0)
    assert len(up.queue) == 15
    up.switch("wifi", 5.0)
    _send(up, range(20, 22), 5.0)  # the queue is not empty: these join its tail
    while up.flush(5.1, batch=4):
        pass
    _send(up, range(22, 25), 5.2)
    seqs = [s for _, s in wire]
    assert seqs == list(range(25))  # 5..7 were unconfirmed: resent from the queue, once


def test_queue_is_bounded_oldest_dropped_first_with_a_counter(tmp_path):
    up, _, wire = _setup(tmp_path, max_items=10)
    up.switch(None, 0.0)
    _send(up, range(25), 1.0)
    assert len(up.queue) == 10
    assert up.queue.dropped == 15
    assert up.counters.dropped == 15
    up.switch("wifi", 2.0)
    up.flush(2.0)
    assert [s for _, s in wire] == list(range(15, 25))


def test_queue_and_seq_survive_a_restart(tmp_path):
    path = tmp_path / "q.sqlite"
    q = DiskQueue(path, 100)
    seqs = [q.next_seq("cav/state") for _ in range(3)]
    for i, s in enumerate(seqs):
        q.push(i, "state", s, b"x")
    q.close()
    q2 = DiskQueue(path, 100)
    assert len(q2) == 3
    assert [e.seq for e in q2.peek(10)] == [0, 1, 2]
    assert q2.next_seq("cav/state") == 3  # a clean stop kept the exact counter
    assert q2.next_seq("cav/objects") == 0
    assert q2.max_order() == 2
    q2._db.close()  # a crash: no clean close
    q3 = DiskQueue(path, 100)
    assert q3.next_seq("cav/state") == 3 + SEQ_BLOCK  # skips ahead, never reuses a seq
    q3.close()


def test_confirm_only_drops_what_was_sent_before_the_probe(tmp_path):
    up, _, _ = _setup(tmp_path)
    up.switch("wimax", 0.0)
    for t, s in zip(itertools.count(1.0, 0.1), range(10), strict=False):
        up.send("state", s, b"1", t)
    assert up.confirm("wimax", 1.45) == 5
    assert up.in_flight("wimax") == 5


def test_a_planned_switch_leaves_the_old_links_messages_to_its_probes(tmp_path):
    up, eps, wire = _setup(tmp_path)
    up.switch("wifi", 0.0)
    _send(up, range(5), 1.0)
    up.switch("wimax", 1.1, old_still_up=True)  # wimax is back and clean: traffic returns
    _send(up, range(5, 8), 1.2)
    assert up.in_flight("wifi") == 5
    assert up.confirm("wifi", 1.05) == 5  # wifi's next probe confirms what it carried
    assert [s for _, s in wire] == list(range(8))  # nothing sent twice
    up.confirm("wimax", 1.3)
    # had the old link died before confirming, its unconfirmed messages go again on the new one
    _send(up, range(8, 10), 2.0)
    up.switch("wifi", 2.1, old_still_up=True)
    eps["wimax"].air = False
    up.link_down("wimax", 2.5)
    assert [s for _, s in wire][-2:] == [8, 9]
    assert [s for _, s in wire].count(8) == 2  # delivered before the loss, and again
    assert up.counters.resent == 2
