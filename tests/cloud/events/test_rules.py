"""Each detection rule on hand-made evidence: what must fire, and what must not (a car waiting
at a yield line, a queue behind it, a CAV parked at its destination or waiting at its start)."""

from __future__ import annotations

import numpy as np
import pytest

from smdt.cloud.events.rules import (
    FLOW,
    ONBOARD,
    PROBE,
    STOPPED,
    RuleTuning,
    Spots,
    cav_probes,
    flow_conservation,
    onboard_spots,
    overdue,
    queued,
    stopped_vehicles,
)

T = RuleTuning(v_stop_mps=0.5, persist_s=10.0)
LENGTH = np.array([130.0, 80.0])  # link 0: 130 m, link 1: 80 m
V_FREE = np.array([11.1, 16.7])


def arr(*values: float) -> np.ndarray:
    return np.array(values, dtype=np.float64)


def ints(*values: int) -> np.ndarray:
    return np.array(values, dtype=np.int64)


def stopped(link: np.ndarray, offset: np.ndarray, speed: np.ndarray, stood: np.ndarray,
            own: np.ndarray | None = None) -> list:
    n = link.size
    return stopped_vehicles(link=link, offset=offset, speed=speed, stopped_for=stood,
                            own=np.zeros(n, bool) if own is None else own,
                            dt_id=np.arange(1, n + 1), length=LENGTH, tuning=T)


# ---- queued ---------------------------------------------------------------------------------
def test_a_chain_of_standing_cars_that_reaches_the_stop_line_is_a_queue() -> None:
    # link 0 ends at 130 m: cars at 125 (at the line), 117, 109 (queue), 60 (free road ahead)
    link, offset = ints(0, 0, 0, 0), arr(125, 117, 109, 60)
    slow = np.ones(4, bool)
    assert queued(link, offset, slow, LENGTH, T).tolist() == [True, True, True, False]


def test_a_moving_car_is_never_queued_and_a_gap_breaks_the_chain() -> None:
    link, offset = ints(0, 0, 0), arr(125, 100, 92)  # 25 m gap after the first
    slow = np.array([True, True, True])
    assert queued(link, offset, slow, LENGTH, T).tolist() == [True, False, False]
    assert not queued(ints(0), arr(125), np.array([False]), LENGTH, T).any()


# ---- stopped vehicles (speed collapse on observed links) ------------------------------------
def test_one_car_standing_mid_link_fires_even_when_others_drive_past() -> None:
    link, offset = ints(0, 0, 0), arr(60, 40, 75)
    speed, stood = arr(0.0, 11.0, 10.5), arr(12.0, 0.0, 0.0)
    (f,) = stopped(link, offset, speed, stood)
    assert (f.rule, f.index, f.objects) == (STOPPED, 0, (1,))
    assert 0.5 <= f.confidence < 0.95
    assert f.value == 12.0


def test_standing_longer_is_more_confident() -> None:
    short = stopped(ints(0), arr(60), arr(0), arr(10))[0].confidence
    long_ = stopped(ints(0), arr(60), arr(0), arr(40))[0].confidence
    assert short == pytest.approx(0.5)
    assert long_ == pytest.approx(0.95)


def test_a_car_waiting_at_a_yield_line_and_its_queue_do_not_fire() -> None:
    link, offset = ints(0, 0, 0), arr(126, 118, 110)
    assert stopped(link, offset, arr(0, 0, 0), arr(60, 60, 60)) == []


def test_not_yet_persistent_and_crawling_do_not_fire() -> None:
    assert stopped(ints(0), arr(60), arr(0.0), arr(9.0)) == []
    assert stopped(ints(0), arr(60), arr(1.0), arr(0.0)) == []


def test_a_cav_own_pose_is_not_this_rules_evidence_nor_a_car_in_a_junction() -> None:
    assert stopped(ints(0), arr(60), arr(0), arr(30), own=np.array([True])) == []
    assert stopped(ints(-1), arr(0), arr(0), arr(30)) == []


def test_the_head_of_a_queue_behind_an_unseen_obstacle_fires_on_its_link() -> None:
    # a queue standing 40-60 m before the line with free (observed) road ahead of it
    link, offset = ints(1, 1, 1), arr(40, 32, 24)
    (f,) = stopped(link, offset, arr(0, 0, 0), arr(15, 12, 11))
    assert f.index == 1
    assert set(f.objects) == {1, 2, 3}


# ---- CAV probes -----------------------------------------------------------------------------
def probes(**kw: np.ndarray) -> list:
    base = {"link": ints(0), "offset": arr(60), "speed": arr(0.0), "stopped_for": arr(15.0),
            "crawling_for": arr(15.0), "moved": np.array([True]), "dest_link": ints(1),
            "dest_offset": arr(80.0), "queued_ahead": np.array([False])}
    base.update(kw)
    return cav_probes(v_free=V_FREE, length=LENGTH, dt_id=ints(7), tuning=T, **base)


def test_a_cav_standing_mid_link_is_a_probe() -> None:
    (f,) = probes()
    assert (f.rule, f.index, f.objects) == (PROBE, 0, (7,))


def test_a_cav_crawling_for_long_is_a_weaker_probe() -> None:
    (f,) = probes(speed=arr(1.5), stopped_for=arr(0.0), crawling_for=arr(25.0))
    assert f.rule == PROBE
    assert f.confidence < probes()[0].confidence
    assert probes(speed=arr(1.5), stopped_for=arr(0.0), crawling_for=arr(15.0)) == []


def test_a_cav_at_a_yield_line_or_queued_is_no_probe() -> None:
    assert probes(offset=arr(120.0)) == []  # 10 m before the end of its link
    assert probes(queued_ahead=np.array([True])) == []


def test_a_cav_parked_at_its_destination_is_no_probe() -> None:
    assert probes(dest_link=ints(0), dest_offset=arr(70.0)) == []
    assert probes(dest_link=ints(0), dest_offset=arr(95.0), offset=arr(80.0)) == []
    # the same stop 60 m before the destination on the same link is one
    assert probes(dest_link=ints(0), dest_offset=arr(120.0), offset=arr(40.0))


def test_a_cav_waiting_at_its_start_or_driving_is_no_probe() -> None:
    assert probes(moved=np.array([False])) == []
    assert probes(speed=arr(9.0), stopped_for=arr(0.0), crawling_for=arr(0.0)) == []
    assert probes(link=ints(-1)) == []  # inside a junction


# ---- onboard spots ----------------------------------------------------------------------------
def spots(first: float, last: float, *, queued_then: bool = False,
          srcs: tuple[str, ...] = ("cav-1",)) -> Spots:
    return Spots(ints(0), arr(60), arr(first), arr(last), np.array([queued_then]), (srcs,))


def test_a_spot_two_cavs_saw_standing_far_apart_in_time_fires() -> None:
    (f,) = onboard_spots(spots(100.0, 140.0, srcs=("cav-1", "cav-2")), 141.0, T)
    assert (f.rule, f.index, f.sources) == (ONBOARD, 0, ("cav-1", "cav-2"))
    assert f.value == 40.0


def test_a_spot_seen_briefly_queued_or_long_ago_does_not_fire() -> None:
    assert onboard_spots(spots(100.0, 104.0), 105.0, T) == []
    assert onboard_spots(spots(100.0, 140.0, queued_then=True), 141.0, T) == []
    assert onboard_spots(spots(100.0, 140.0), 140.0 + T.spot_max_age_s + 1, T) == []


def test_an_older_sighting_is_less_confident() -> None:
    fresh = onboard_spots(spots(100.0, 140.0), 141.0, T)[0].confidence
    old = onboard_spots(spots(100.0, 140.0), 220.0, T)[0].confidence
    assert old < fresh


# ---- flow conservation --------------------------------------------------------------------------
def test_overdue_is_first_in_first_out() -> None:
    assert overdue(arr(10, 20), arr(15), 30.0, 100.0).tolist() == [20.0]
    assert overdue(arr(10, 20), arr(15, 40), 30.0, 100.0).tolist() == []
    # an exit before any entry (a vehicle that came from elsewhere) takes nobody
    assert overdue(arr(10), arr(5), 30.0, 100.0).tolist() == [10.0]
    # not yet overdue
    assert overdue(arr(90), arr(), 30.0, 100.0).tolist() == []


def flow(entries: dict, exits: dict, *, end_queued: bool = False, now: float = 100.0) -> list:
    return flow_conservation(entries={k: arr(*v) for k, v in entries.items()},
                             exits={k: arr(*v) for k, v in exits.items()},
                             allow_s=arr(20.0, 20.0), end_queued=np.array([end_queued, False]),
                             now=now, sources={0: ("rsu-A", "rsu-B")})


def test_vehicles_that_went_in_and_never_came_out_fire() -> None:
    (f,) = flow({0: (50, 60, 70)}, {0: (55,)})
    assert (f.rule, f.index, f.sources) == (FLOW, 0, ("rsu-A", "rsu-B"))
    assert f.confidence == pytest.approx(0.75)  # two overdue
    assert f.value == pytest.approx(40.0)  # the oldest overdue went in at 60


def test_flow_that_comes_through_in_time_or_a_queue_at_the_far_end_does_not_fire() -> None:
    assert flow({0: (50, 60)}, {0: (55, 66)}) == []
    assert flow({0: (50, 60, 70)}, {0: (55,)}, end_queued=True) == []
    assert flow({0: (90,)}, {}) == []


def test_a_glimpse_of_a_standing_car_while_driving_past_is_a_weak_finding() -> None:
    (f,) = onboard_spots(spots(100.0, 106.0), 106.0, T)
    assert f.confidence == pytest.approx(0.25)
    assert onboard_spots(spots(100.0, 106.0, queued_then=True), 106.0, T) == []
