"""Per-source ingest counters: messages, bad messages, gaps and duplicates from `seq`, packet
delivery ratio and staleness, for each stream (sender, topic), and delivery per sender.

A stream is one sender's messages on one topic (e.g. rsu-1 objects); `seq` is expected to grow
by one per message on it. A seq already seen is a duplicate (a CAV flushing its offline queue
may resend) and is dropped; a seq that skips ahead opens a gap whose seqs count as missing until
they arrive late. A seq below everything seen, not a hole, but with a newer stamp than any seen,
is a sender restart: the stream starts over (counted in `restarts`).

One bad message must not silence a stream: a stamp more than `max_ahead_s` ahead of the
cloud's clock is rejected before it touches the stream (`future`), and a seq that jumps more
than `HOLE_WINDOW` ahead is a new epoch (`jumps`), not thousands of missing seqs; when the
sender's previous numbering continues after such a jump, the jump was not its stream and the
state from before it is restored (so a poisoned `seq` 2^63-1 costs one message, not the stream).
"""

from __future__ import annotations

from dataclasses import dataclass, field

HOLE_WINDOW = 4096  # late seqs older than this many behind the newest are not remembered


@dataclass
class StreamStats:
    """Counters of one (sender, topic) stream."""

    topic: str
    source: str
    messages: int = 0  # accepted (valid, not duplicate)
    bad: int = 0  # failed validation
    duplicates: int = 0
    gaps: int = 0  # times the seq skipped ahead
    missing: int = 0  # seqs never received (so far)
    late: int = 0  # seqs received after their gap was counted
    restarts: int = 0
    future: int = 0  # stamps too far ahead of the cloud's clock, rejected
    jumps: int = 0  # seqs more than HOLE_WINDOW ahead: a new epoch, not missing messages
    max_seq: int = -1
    max_stamp: float = 0.0
    last_rx: float | None = None
    holes: set[int] = field(default_factory=set)
    # (max_seq, max_stamp, holes) before the last jump, until the stream proves which is real
    before_jump: tuple[int, float, set[int]] | None = None

    @property
    def pdr(self) -> float:
        """Packet delivery ratio: accepted / (accepted + still missing)."""
        expected = self.messages + self.missing
        return self.messages / expected if expected else 1.0

    def staleness(self, now: float) -> float:
        return now - self.last_rx if self.last_rx is not None else float("inf")


@dataclass
class SourceDelivery:
    """One sender's messages over the run, all its topics: the paper's per-device PDR
    (Tables V/VII; > 95 % required). Losses after a sender's last message cannot be seen from
    seq and are not counted."""

    source: str
    messages: int = 0
    missing: int = 0

    @property
    def pdr(self) -> float:
        expected = self.messages + self.missing
        return self.messages / expected if expected else 1.0


class IngestStats:
    """All streams the cloud has heard from, keyed by (topic, source)."""

    def __init__(self, max_ahead_s: float | None = None) -> None:
        self.streams: dict[tuple[str, str], StreamStats] = {}
        self.max_ahead_s = max_ahead_s  # None: stamps are not checked against the clock

    def stream(self, topic: str, source: str) -> StreamStats:
        key = (topic, source)
        stats = self.streams.get(key)
        if stats is None:
            stats = self.streams[key] = StreamStats(topic, source)
        return stats

    def accept(self, topic: str, source: str, seq: int, stamp: float, now: float) -> bool:
        """Count one valid message; False when it is a duplicate or stamped too far ahead of
        `now` and must be dropped."""
        s = self.stream(topic, source)
        if self.max_ahead_s is not None and stamp > now + self.max_ahead_s:
            s.future += 1
            return False
        if (s.before_jump is not None and seq <= s.max_seq
                and s.before_jump[0] < seq <= s.before_jump[0] + HOLE_WINDOW):
            # the numbering from before the jump goes on: that is the sender's stream
            s.max_seq, s.max_stamp, s.holes = s.before_jump
            s.before_jump = None
        if seq > s.max_seq:
            if s.max_seq >= 0 and seq > s.max_seq + HOLE_WINDOW:
                s.jumps += 1
                s.before_jump = (s.max_seq, s.max_stamp, s.holes)
                s.holes = set()
            elif s.max_seq >= 0 and seq > s.max_seq + 1:
                s.gaps += 1
                s.missing += seq - s.max_seq - 1
                s.holes.update(range(max(s.max_seq + 1, seq - HOLE_WINDOW), seq))
            s.max_seq = seq
            if len(s.holes) > HOLE_WINDOW:
                s.holes = {h for h in s.holes if h > seq - HOLE_WINDOW}
        elif seq in s.holes:
            s.holes.discard(seq)
            s.missing -= 1
            s.late += 1
        elif stamp > s.max_stamp:
            s.restarts += 1
            s.max_seq, s.holes, s.before_jump = seq, set(), None
        else:
            s.duplicates += 1
            return False
        s.messages += 1
        s.max_stamp = max(s.max_stamp, stamp)
        s.last_rx = now
        return True

    def by_source(self) -> dict[str, SourceDelivery]:
        """Delivery per sender over the whole run, every topic of it together."""
        out: dict[str, SourceDelivery] = {}
        for s in list(self.streams.values()):
            d = out.setdefault(s.source, SourceDelivery(s.source))
            d.messages += s.messages
            d.missing += s.missing
        return out

    def reject(self, topic: str, source: str) -> None:
        """Count a message that failed validation."""
        self.stream(topic, source).bad += 1
