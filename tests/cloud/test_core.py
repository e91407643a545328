"""Pure parts of the cloud core: Greenshields, hysteresis, ingest counters, fusion."""

from __future__ import annotations

import numpy as np
import pytest

from smdt.cloud.events.book import Hysteresis
from smdt.cloud.monitoring.fusion import Fusion, Reports
from smdt.cloud.monitoring.seq_stats import IngestStats
from smdt.cloud.monitoring.traffic import TrafficState, journey_time
from smdt.messages import Label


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


def reports(src: int, t: float, xy: list[tuple[float, float]], *, label: int = Label.CAR,
            own: int = -1, v: tuple[float, float] = (0.0, 0.0)) -> Reports:
    n = len(xy)
    vals = np.column_stack([np.array(xy, float), np.zeros(n), np.tile(v, (n, 1)),
                            np.full(n, 4.5), np.full(n, 1.8)])
    return Reports(np.full(n, src), np.full(n, t), vals, np.full(n, int(label)),
                   np.full(n, own))


def test_fusion_merges_overlapping_sources_and_expires() -> None:
    f = Fusion(gate_m=2.0, window_s=0.5, ttl_s=2.0)
    # two RSUs see the same two cars (1 m apart in their estimates) and a pedestrian
    f.step(Reports.concat([reports(0, 0.0, [(0, 0), (20, 0)]), reports(1, 0.0, [(1, 0), (20, 1)]),
                           reports(1, 0.0, [(0.5, 0.5)], label=Label.PEDESTRIAN)]), 0.0)
    objs = f.objects
    assert len(objs) == 3  # two cars, and the pedestrian is not merged into a car
    assert sorted(objs.label.tolist()) == [Label.CAR, Label.CAR, Label.PEDESTRIAN]
    assert sorted(len(v) for v in f.sources_of().values()) == [1, 2, 2]
    ids = set(objs.dt_id.tolist())
    # next frame: identities are kept, positions follow the reports
    f.step(Reports.concat([reports(0, 0.1, [(0.2, 0)]), reports(1, 0.1, [(20.2, 0)])]), 0.1)
    assert set(f.objects.dt_id.tolist()) == ids
    # reports older than the fusion window are ignored; silent objects expire after the ttl
    f.step(reports(0, 0.5, [(50, 50)]), 1.5)
    assert len(f.objects) == 3
    f.step(Reports.empty(), 2.05)
    assert len(f.objects) == 2  # the pedestrian (last seen at 0.0) expired
    f.step(Reports.empty(), 5.0)
    assert len(f.objects) == 0
    # two objects of ONE source close together stay two objects
    f.step(reports(0, 6.0, [(0, 0), (1, 0)]), 6.0)
    assert len(f.objects) == 2


def test_cav_own_state_is_not_counted_twice() -> None:
    f = Fusion(gate_m=2.0, window_s=0.5, ttl_s=2.0)
    # an RSU sees a car first; then that car's own CavState (source 5) arrives: it adopts it
    f.step(reports(0, 0.0, [(10, 0)]), 0.0)
    f.step(reports(5, 0.1, [(10.5, 0)], own=5), 0.1)
    assert len(f.objects) == 1
    assert f.objects.own.tolist() == [5]
    assert f.objects.xy[0].tolist() == pytest.approx([10.5, 0])  # the own pose is the authority
    # another CAV (source 6) reports it in its object list, and the RSU keeps seeing it
    f.step(Reports.concat([reports(6, 0.2, [(11, 0.5)]), reports(0, 0.2, [(10, 0)]),
                           reports(5, 0.2, [(10.5, 0)], own=5), reports(6, 0.2, [(30, 0)], own=6)]),
           0.2)
    assert len(f.objects) == 2  # cav-5 once, cav-6 once
    assert sorted(f.objects.own.tolist()) == [5, 6]
    mine = int(np.flatnonzero(f.objects.own == 5)[0])
    assert f.objects.xy[mine][0] == pytest.approx(10.5, abs=0.01)
    assert sorted(f.sources_of()[int(f.objects.dt_id[mine])]) == [0, 5, 6]


def test_fusion_moves_reports_with_their_velocity() -> None:
    f = Fusion(gate_m=2.0, window_s=0.5, ttl_s=2.0)
    f.step(reports(0, 0.0, [(0, 0)], v=(10.0, 0.0)), 0.0)
    # 0.3 s later the car is 3 m on: beyond the gate from where it was, but it is predicted
    f.step(reports(1, 0.3, [(3.1, 0)], v=(10.0, 0.0)), 0.3)
    assert len(f.objects) == 1


def test_fusion_batch_with_nothing_inside_the_gate() -> None:
    """A CAV reports an object far from everything the DT holds: it starts a new object."""
    f = Fusion(gate_m=2.0, window_s=0.5, ttl_s=2.0)
    f.step(reports(0, 0.0, [(0, 0)], own=0), 0.0)  # the CAV's own body, the only DT object
    f.step(reports(0, 0.1, [(30, 0)], label=Label.PEDESTRIAN), 0.1)
    assert len(f.objects) == 2
