"""Pure parts of the cloud core: Greenshields, hysteresis, ingest counters."""

from __future__ import annotations

import numpy as np
import pytest

from smdt.cloud.events.book import Hysteresis
from smdt.cloud.monitoring.seq_stats import IngestStats
from smdt.cloud.monitoring.traffic import TrafficState, journey_time


def test_greenshields_edge_cases() -> None:
    s, v, k_max = np.array([100.0] * 5), np.array([10.0] * 5), np.array([0.1] * 5)
    k = np.array([0.0, 0.05, 0.1, 0.5, 0.099])
    t = journey_time(s, v, k, k_max, floor_speed=0.5)
    assert t[0] == pytest.approx(10.0)  # empty road: free flow
    assert t[1] == pytest.approx(20.0)  # half of jam density: half speed
    assert t[2] == pytest.approx(200.0)  # jammed: the floor speed, finite
    assert t[3] == pytest.approx(200.0)  # beyond jam density: still the floor
    assert t[4] == pytest.approx(200.0)  # v_free (1 - k/k_max) = 0.1 < floor
    # a link slower than the floor at free flow keeps its free-flow time; zero length is zero
    t = journey_time(np.array([10.0, 0.0]), np.array([0.2, 5.0]), np.array([0.0, 0.05]),
                     np.array([0.1, 0.1]), floor_speed=0.5)
    assert t.tolist() == pytest.approx([50.0, 0.0])
    # k_max 0 (no lanes): treated as uncongestible rather than dividing by zero
    assert journey_time(np.array([10.0]), np.array([5.0]), np.array([1.0]), np.array([0.0]),
                        0.5)[0] == pytest.approx(2.0)


def test_unobserved_links_decay_to_free_flow() -> None:
    tr = TrafficState(np.array([100.0, 100.0]), np.array([10.0, 10.0]), np.array([0.2, 0.2]),
                      floor_speed=0.5, observed_ttl_s=5.0)
    tr.update(0.0, np.array([0] * 10), np.zeros(10), np.array([True, True]))
    assert tr.density[0] == pytest.approx(0.1)
    assert tr.t_jry[0] == pytest.approx(20.0)
    tr.update(5.0, np.zeros(0, int), np.zeros(0), np.array([False, True]))
    assert tr.density[0] == pytest.approx(0.1 * np.exp(-1))  # last estimate, decaying
    assert tr.density[1] == 0.0  # observed and empty
    tr.update(100.0, np.zeros(0, int), np.zeros(0), np.array([False, False]))
    assert tr.t_jry[0] == pytest.approx(10.0, rel=1e-6)
    # vehicles seen on an unobserved link still count
    tr.update(101.0, np.array([1, 1]), np.array([3.0, 5.0]), np.array([False, False]))
    assert tr.count[1] == 2
    assert tr.mean_speed[1] == pytest.approx(4.0)
    assert tr.density[1] == pytest.approx(0.02)


def test_hysteresis_opens_and_clears_only_after_holding() -> None:
    h = Hysteresis(2, open_after_s=1.0, clear_after_s=3.0)
    on, off = np.array([True, False]), np.array([False, False])
    assert h.update(on, 0.0)[0].tolist() == []
    assert h.update(on, 0.5)[0].tolist() == []
    assert h.update(off, 0.6)[0].tolist() == []  # interrupted: starts over
    assert h.update(on, 1.0)[0].tolist() == []
    assert h.update(on, 2.0)[0].tolist() == [0]
    assert h.active.tolist() == [True, False]
    assert h.update(off, 2.5)[1].tolist() == []
    assert h.update(on, 3.0)[1].tolist() == []  # back again: the clear timer restarts
    assert h.update(off, 4.0)[1].tolist() == []
    assert h.update(off, 6.9)[1].tolist() == []
    assert h.update(off, 7.0)[1].tolist() == [0]
    assert not h.active.any()


def test_ingest_counts_gaps_duplicates_late_and_restarts() -> None:
    st = IngestStats()
    assert st.accept("rsu/objects", "rsu-1", 0, 1.0, 1.0)
    assert st.accept("rsu/objects", "rsu-1", 1, 1.1, 1.1)
    assert st.accept("rsu/objects", "rsu-1", 5, 1.5, 1.5)  # 2, 3, 4 missing
    s = st.stream("rsu/objects", "rsu-1")
    assert (s.gaps, s.missing, s.messages) == (1, 3, 3)
    assert s.pdr == pytest.approx(3 / 6)
    assert st.accept("rsu/objects", "rsu-1", 3, 1.3, 1.6)  # late, not a duplicate
    assert (s.missing, s.late) == (2, 1)
    assert not st.accept("rsu/objects", "rsu-1", 3, 1.3, 1.7)  # resent: duplicate
    assert not st.accept("rsu/objects", "rsu-1", 5, 1.5, 1.7)
    assert s.duplicates == 2
    assert st.accept("rsu/objects", "rsu-1", 0, 9.0, 9.0)  # low seq, newer stamp: restart
    assert s.restarts == 1
    st.reject("rsu/objects", "rsu-1")
    assert s.bad == 1
    assert s.staleness(10.0) == pytest.approx(1.0)


def test_delivery_per_source_over_the_run_adds_up_every_topic() -> None:
    st = IngestStats()
    for seq in (0, 1, 2, 5):  # 3, 4 missing on objects
        st.accept("cav/objects", "cav-1", seq, 1.0 + seq, 1.0)
    for seq in range(6):  # state complete
        st.accept("cav/state", "cav-1", seq, 1.0 + seq, 1.0)
    st.accept("rsu/objects", "rsu-1", 0, 1.0, 1.0)
    by = st.by_source()
    assert (by["cav-1"].messages, by["cav-1"].missing) == (10, 2)
    assert by["cav-1"].pdr == pytest.approx(10 / 12)
    assert by["rsu-1"].pdr == 1.0
    st.accept("cav/objects", "cav-1", 3, 4.0, 2.0)  # a late one is delivered after all
    assert st.by_source()["cav-1"].pdr == pytest.approx(11 / 12)


def test_source_pdr_is_in_the_metrics() -> None:
    from prometheus_client import generate_latest

    from smdt.cloud.metrics import CloudMetrics

    st = IngestStats()
    for seq in (0, 1, 3):
        st.accept("rsu/objects", "rsu-2", seq, 1.0 + seq, 1.0)
    text = generate_latest(CloudMetrics(st, lambda: 10.0).registry).decode()
    assert 'smdt_source_pdr{source="rsu-2"} 0.75' in text
    assert 'smdt_source_expected_messages{source="rsu-2"} 4.0' in text
