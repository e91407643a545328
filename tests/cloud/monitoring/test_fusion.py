"""Fusion: sources merge into one object that expires when silent, a CAV's own state is not
counted twice, and one thing is never split into two (two lists of one source in a DT step,
another source's track that closes on a CAV)."""

from __future__ import annotations

import numpy as np
import pytest

from smdt.cloud.monitoring.fusion import Fusion, Reports
from smdt.messages import Label


def reports(src: int, t: float, xy: list[tuple[float, float]], *, label: int = Label.CAR,
            own: int = -1, v: tuple[float, float] = (0.0, 0.0)) -> Reports:
    n = len(xy)
    vals = np.column_stack([np.array(xy, float), np.zeros(n), np.tile(v, (n, 1)),
                            np.full(n, 4.5), np.full(n, 1.8)])
    return Reports(np.full(n, src), np.full(n, t), vals, np.full(n, int(label)),
                   np.full(n, own))


def test_two_lists_of_one_source_in_a_step_update_one_object() -> None:
    f = Fusion(gate_m=2.0, window_s=0.5, ttl_s=2.0)
    f.step(reports(3, 0.0, [(0, 0)]), 0.0)
    # a CAV's lists come at 10 Hz, the DT steps at 10 Hz: with jitter a step holds two of them
    f.step(Reports.concat([reports(3, 0.04, [(0.1, 0)]), reports(3, 0.09, [(0.2, 0)])]), 0.1)
    assert len(f.objects) == 1
    # two things in ONE list, both near the object, are still two things
    f.step(reports(3, 0.2, [(0.2, 0), (1.2, 0)]), 0.2)
    assert len(f.objects) == 2


def test_a_stranger_track_that_closes_on_a_cav_merges_into_it() -> None:
    f = Fusion(gate_m=2.0, window_s=0.5, ttl_s=2.0)
    # an RSU (source 0) first places the CAV (source 5) 2.5 m off: beyond the gate, a stranger
    f.step(Reports.concat([reports(5, 0.0, [(10.0, 0)], own=5), reports(0, 0.0, [(12.5, 0)])]),
           0.0)
    assert len(f.objects) == 2
    # its next estimate is better: the track it keeps now lies within the gate of the CAV
    f.step(Reports.concat([reports(5, 0.1, [(10.0, 0)], own=5), reports(0, 0.1, [(11.4, 0)])]),
           0.1)
    assert len(f.objects) == 1
    assert f.objects.own.tolist() == [5]
    assert sorted(f.sources_of()[int(f.objects.dt_id[0])]) == [0, 5]
    # a pedestrian beside the car is not the car
    f.step(Reports.concat([reports(5, 0.2, [(10.0, 0)], own=5),
                           reports(0, 0.2, [(10.0, 1.5)], label=Label.PEDESTRIAN)]), 0.2)
    assert sorted(f.objects.label.tolist()) == [Label.CAR, Label.PEDESTRIAN]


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
