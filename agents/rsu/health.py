"""Health of an RSU over one period: rates from counter deltas, T_RSU mean and max, a status.

Pure: the daemon passes the time and the counters; this says what to report.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

from smdt.messages import LidarStatus

Status = Literal["ok", "degraded", "down"]

# Counters whose increase makes the period "degraded", by what they mean.
BAD_INPUT = ("wrong_length", "bad_magic", "bad_block_flag", "bad_field", "out_of_order",
             "uncalibrated", "difop_invalid_angles", "malformed", "bad_attachment",
             "wrong_source", "difop_calibration_changed", "difop_rpm_changed")
OVERLOAD = ("frames_skipped_busy", "messages_skipped_busy", "frames_dropped")
FAULTS = ("detector_errors", "callback_errors", "convert_errors", "objects_invalid")
PROBLEMS = BAD_INPUT + OVERLOAD + FAULTS
# counter -> the per-second rate reported for it
RATES = {"packets": "packets_per_s", "msop": "msop_per_s", "difop": "difop_per_s",
         "frames": "frames_per_s", "points": "points_per_s", "received": "messages_per_s",
         "processed": "processed_per_s", "published": "published_per_s"}
INPUT_COUNTERS = ("packets", "received")  # LiDAR packets, or Autoware messages


@dataclass(frozen=True)
class HealthReport:
    """rates: per second over the period, plus `t_rsu_max_ms`; counters: totals since start;
    t_rsu_ms: mean T_RSU of the period; problems: PROBLEMS counters that grew, by how much;
    temperature_c: the sensor's own temperature, where it reports one; lidar: its DIFOP's
    diagnosis (board temperatures, motor speed, time lock)."""

    status: Status
    reason: str
    rates: dict[str, float]
    counters: dict[str, int]
    t_rsu_ms: float
    problems: dict[str, int]
    temperature_c: float | None = None
    lidar: LidarStatus | None = None


class HealthTracker:
    """Collects T_RSU samples between reports; `report` closes one period."""

    def __init__(self, now: float, period_s: float = 1.0) -> None:
        self.period_s = period_s
        self._start = now
        self._last: dict[str, int] = {}
        self._samples: list[float] = []

    def record(self, t_rsu_s: float) -> None:
        self._samples.append(t_rsu_s)

    def due(self, now: float) -> bool:
        return now - self._start >= self.period_s

    def report(self, now: float, counters: dict[str, int], *, ready: bool,
               failure: str | None = None, temperature_c: float | None = None,
               lidar: LidarStatus | None = None) -> HealthReport:
        elapsed = max(now - self._start, 1e-9)
        delta = {k: v - self._last.get(k, 0) for k, v in counters.items()}
        rates = {name: round(delta.get(key, 0) / elapsed, 3) for key, name in RATES.items()
                 if key in counters}
        samples = self._samples
        t_mean = 1e3 * sum(samples) / len(samples) if samples else 0.0
        rates["t_rsu_max_ms"] = round(1e3 * max(samples, default=0.0), 3)
        problems = {k: delta[k] for k in PROBLEMS if delta.get(k, 0) > 0}
        inputs = [k for k in INPUT_COUNTERS if k in counters]
        silent = bool(inputs) and all(delta.get(k, 0) <= 0 for k in inputs)
        status: Status
        if failure is not None:
            status, reason = "down", failure
        elif not ready:
            status, reason = "down", "not receiving yet"
        elif silent:
            status, reason = "down", f"no input for {elapsed:.1f} s"
        elif problems:
            status = "degraded"
            reason = ", ".join(f"{k} +{n}" for k, n in problems.items())
        else:
            status, reason = "ok", ""
        self._start, self._last, self._samples = now, dict(counters), []
        return HealthReport(status, reason, rates, dict(counters), round(t_mean, 3), problems,
                            temperature_c, lidar)
