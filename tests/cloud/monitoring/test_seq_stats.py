"""Per-stream seq accounting against poisoned input: far-future stamps, huge seq jumps."""

from __future__ import annotations

from smdt.cloud.monitoring.seq_stats import HOLE_WINDOW, IngestStats

SEQ_MAX = 2**63 - 1


def test_a_poisoned_seq_costs_one_message_not_the_stream() -> None:
    st = IngestStats(max_ahead_s=5.0)
    for seq in range(3):
        assert st.accept("rsu/objects", "rsu-2", seq, 100.0 + seq, 100.0 + seq)
    assert st.accept("rsu/objects", "rsu-2", SEQ_MAX, 104.0, 102.5)  # within the stamp bound
    # the real sender goes on with its own numbering: accepted at once, state from before back
    assert st.accept("rsu/objects", "rsu-2", 3, 103.0, 103.0)
    assert st.accept("rsu/objects", "rsu-2", 4, 103.1, 103.1)
    s = st.stream("rsu/objects", "rsu-2")
    assert (s.jumps, s.missing, s.duplicates, s.max_seq) == (1, 0, 0, 4)
    assert s.pdr == 1.0
    assert not st.accept("rsu/objects", "rsu-2", 4, 103.1, 103.2)  # a resend is still one


def test_a_far_future_stamp_is_rejected_before_it_touches_the_stream() -> None:
    st = IngestStats(max_ahead_s=5.0)
    assert st.accept("cav/state", "cav-1", 7, 50.0, 50.0)
    assert not st.accept("cav/state", "cav-1", SEQ_MAX, 1e9, 50.1)
    s = st.stream("cav/state", "cav-1")
    assert (s.future, s.max_seq, s.max_stamp) == (1, 7, 50.0)
    assert st.accept("cav/state", "cav-1", 8, 50.2, 50.2)


def test_without_a_bound_stamps_are_not_checked() -> None:
    st = IngestStats()
    assert st.accept("cav/state", "cav-1", 0, 1e9, 1.0)


def test_a_real_jump_stays_a_new_epoch_and_a_restart_still_restarts() -> None:
    st = IngestStats(max_ahead_s=5.0)
    assert st.accept("cav/objects", "cav-1", 10, 1.0, 1.0)
    big = 10 + HOLE_WINDOW + 100  # e.g. an outbox that dropped its oldest while offline
    assert st.accept("cav/objects", "cav-1", big, 2.0, 2.0)
    assert st.accept("cav/objects", "cav-1", big + 1, 2.1, 2.1)
    s = st.stream("cav/objects", "cav-1")
    assert (s.jumps, s.missing, s.max_seq) == (1, 0, big + 1)
    assert st.accept("cav/objects", "cav-1", 0, 9.0, 9.0)  # the sender restarted
    assert s.restarts == 1
