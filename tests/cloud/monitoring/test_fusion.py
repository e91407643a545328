"""Fusion never splits one thing into two: two lists of one source in a DT step, and another
source's track that closes on a CAV, both end in the one object they are."""

from __future__ import annotations

import numpy as np

from smdt.cloud.monitoring.fusion import Fusion, Reports
from smdt.messages import Label


def reports(src: int, t: float, xy: list[tuple[float, float]], *, own: int = -1,
            label: int = Label.CAR) -> Reports:
    n = len(xy)
    values = np.zeros((n, 7))
    values[:, :2] = xy
    values[:, 5:7] = (4.5, 1.8)
    return Reports(np.full(n, src, np.int64), np.full(n, t), values,
                   np.full(n, label, np.int64), np.full(n, own, np.int64))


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
