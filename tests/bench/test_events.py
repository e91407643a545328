"""`smdt bench events`' summary over runs: every world event counts once, delays only of the
detected ones, the rule that saw each first, and per-run rates."""

from __future__ import annotations

import math

import pytest

from smdt.bench.events import summary


def body(per_event: list[tuple[bool, float, str, float]], unexplained: int,
         open_at_end: int, encounters: float) -> dict:
    return {
        "detection": {
            "world_events": len(per_event),
            "per_event": [{"detected": d, "delay_s": s, "rule": r, "in_view_after_s": v}
                          for d, s, r, v in per_event],
            "unexplained_events": unexplained, "active_at_end": open_at_end},
        "groups": {"cav": {"encounters_per_vehicle": encounters, "mean_travel_time_s": 90.0}},
    }


def test_summary_counts_events_delays_and_rules() -> None:
    runs = [body([(True, 10.0, "", 9.0), (False, math.nan, "", math.nan)], 1, 0, 0.1),
            body([(True, 30.0, "flow_conservation", math.nan), (True, 20.0, "onboard", 15.0)],
                 0, 2, 0.3)]
    out = summary(runs)
    assert out["world_events"] == 4
    assert out["detected"] == 3
    assert out["detected_share"] == pytest.approx(0.75)
    assert out["mean_delay_s"] == pytest.approx(20.0)
    assert out["in_view"] == 2
    assert out["mean_in_view_s"] == pytest.approx(12.0)
    assert out["unexplained_per_run"] == pytest.approx(0.5)
    assert out["open_at_end_per_run"] == pytest.approx(1.0)
    assert out["cav_encounters_per_vehicle"] == pytest.approx(0.2)
    assert out["first_detected_by"] == {"flow_conservation": 1, "onboard": 1, "paper": 1}
