"""The RSU daemon's pure parts: rate gate, one-frame slot, Health periods, the detector crop."""

from __future__ import annotations

import threading

import pytest
from prometheus_client import generate_latest

from smdt.agents.rsu.gating import LatestSlot, RateGate
from smdt.agents.rsu.health import HealthTracker
from smdt.agents.rsu.metrics import RsuMetrics
from smdt.agents.rsu.perception.autoware import node_name, object_type
from smdt.agents.rsu.perception.protocol import RANGE_MARGIN_M, detector_config
from smdt.config import LidarConfig, Pose, RsuConfig
from smdt.drivers.autoware.messages import DETECTED_OBJECTS, TRACKED_OBJECTS


def admitted(gate: RateGate, times: list[float]) -> list[float]:
    return [t for t in times if gate.admit(t)]


def test_the_gate_passes_a_10_hz_sensor_with_jitter_at_10_hz() -> None:
    arrivals = [0.1 * k + (0.004 if k % 2 else -0.004) for k in range(50)]
    assert admitted(RateGate(10.0), arrivals) == arrivals


def test_the_gate_halves_a_10_hz_sensor_at_5_hz_and_caps_bursts() -> None:
    arrivals = [0.1 * k for k in range(50)]
    assert admitted(RateGate(5.0), arrivals) == arrivals[::2]
    burst = [0.001 * k for k in range(2000)]  # a capture replayed as fast as possible
    assert len(admitted(RateGate(10.0), burst)) <= 21


def test_the_gate_refuses_a_bad_rate() -> None:
    with pytest.raises(ValueError, match="rate_hz"):
        RateGate(0.0)


def test_the_slot_keeps_the_newest_and_says_what_it_replaced() -> None:
    slot: LatestSlot[int] = LatestSlot()
    assert slot.take(0.0) is None
    assert slot.put(1) is False
    assert slot.put(2) is True
    assert slot.take(0.0) == 2
    assert slot.take(0.0) is None
    got: list[int | None] = []
    waiter = threading.Thread(target=lambda: got.append(slot.take(5.0)))
    waiter.start()
    slot.put(3)
    waiter.join(5.0)
    assert got == [3]


def counters(packets: int, **extra: int) -> dict[str, int]:
    return {"packets": packets, "frames": packets // 450, "bad_magic": 0, **extra}


def test_health_rates_t_rsu_and_status() -> None:
    health = HealthTracker(now=100.0, period_s=1.0)
    assert not health.due(100.5)
    assert health.due(101.0)
    for t in (0.020, 0.030, 0.040):
        health.record(t)
    report = health.report(101.0, counters(4500), ready=True)
    assert report.status == "ok"
    assert report.rates["packets_per_s"] == 4500
    assert report.rates["frames_per_s"] == 10
    assert report.t_rsu_ms == pytest.approx(30.0)
    assert report.rates["t_rsu_max_ms"] == pytest.approx(40.0)
    assert report.counters["packets"] == 4500

    report = health.report(103.0, counters(9000, bad_magic=3), ready=True)
    assert report.status == "degraded"
    assert report.problems == {"bad_magic": 3}
    assert report.rates["packets_per_s"] == 2250
    assert report.t_rsu_ms == 0.0  # no frames this period

    assert health.report(104.0, counters(9000, bad_magic=3), ready=True).status == "down"
    assert health.report(105.0, counters(9001, bad_magic=3), ready=False).reason == \
        "not receiving yet"
    down = health.report(106.0, counters(9999, bad_magic=3), ready=True, failure="stopping")
    assert (down.status, down.reason) == ("down", "stopping")


def test_metrics_serve_the_last_report() -> None:
    metrics = RsuMetrics("rsu-3")
    health = HealthTracker(now=0.0)
    health.record(0.025)
    metrics.frame(0.025)
    metrics.health(health.report(1.0, counters(4500, bad_magic=2), ready=True))
    text = generate_latest(metrics.registry).decode()
    assert 'smdt_rsu_events_total{name="packets",rsu="rsu-3"} 4500.0' in text
    assert 'smdt_rsu_rate{name="packets_per_s",rsu="rsu-3"} 4500.0' in text
    assert 'smdt_rsu_status{rsu="rsu-3",status="degraded"} 1.0' in text
    assert 'smdt_rsu_t_rsu_seconds_count{rsu="rsu-3"} 1.0' in text


def rsu(range_m: float = 40.0, **lidar: float) -> RsuConfig:
    return RsuConfig(id="rsu-3", pose=Pose(x=0.0, y=0.0, z=4.5), range_m=range_m,
                     lidar=LidarConfig(model="RS80", **lidar))


def test_detector_crop_follows_range_and_lidar_band() -> None:
    cfg = detector_config(rsu())
    assert cfg.max_range == pytest.approx((50.0**2 + 4.5**2) ** 0.5)
    assert cfg.min_range == 1.0
    assert cfg.roi is None
    assert detector_config(rsu(range_m=200.0)).max_range == 200.0  # the LiDAR's own limit
    assert detector_config(rsu(min_range_m=2.5)).min_range == 2.5
    assert RANGE_MARGIN_M > 6.0  # half a bus


def test_autoware_names() -> None:
    assert object_type("/perception/object_recognition/tracking/objects") == TRACKED_OBJECTS
    assert object_type("/perception/object_recognition/detection/objects") == DETECTED_OBJECTS
    assert node_name("rsu-3.a") == "smdt_rsu_rsu_3_a"
