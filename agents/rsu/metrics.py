"""Prometheus metrics of the RSU daemon: its counters and rates as last reported, and T_RSU."""

from __future__ import annotations

import threading
from collections.abc import Iterator

from prometheus_client import CollectorRegistry, Histogram
from prometheus_client.core import CounterMetricFamily, GaugeMetricFamily, Metric
from prometheus_client.registry import Collector

from smdt.agents.rsu.health import HealthReport

T_RSU_BUCKETS = (0.005, 0.01, 0.02, 0.03, 0.05, 0.07, 0.1, 0.15, 0.2, 0.5, 1.0)
STATUSES = ("ok", "degraded", "down")


class _LastReport(Collector):
    """Serves the latest HealthReport at scrape time (counters as `_total`, rates as gauges)."""

    def __init__(self, rsu_id: str) -> None:
        self.rsu_id = rsu_id
        self._lock = threading.Lock()
        self._report: HealthReport | None = None

    def set(self, report: HealthReport) -> None:
        with self._lock:
            self._report = report

    def collect(self) -> Iterator[Metric]:
        with self._lock:
            report = self._report
        if report is None:
            return
        counters = CounterMetricFamily("smdt_rsu_events", "RSU counters since start, by name",
                                       labels=["rsu", "name"])
        for name, value in sorted(report.counters.items()):
            counters.add_metric([self.rsu_id, name], value)
        yield counters
        rates = GaugeMetricFamily("smdt_rsu_rate", "per-second rates over the last health "
                                  "period (t_rsu_max_ms: the period's slowest frame)",
                                  labels=["rsu", "name"])
        for name, value in sorted(report.rates.items()):
            rates.add_metric([self.rsu_id, name], value)
        yield rates
        status = GaugeMetricFamily("smdt_rsu_status", "1 on the RSU's current status",
                                   labels=["rsu", "status"])
        for name in STATUSES:
            status.add_metric([self.rsu_id, name], float(report.status == name))
        yield status
        if report.temperature_c is not None:
            temp = GaugeMetricFamily("smdt_rsu_lidar_temperature_celsius",
                                     "the LiDAR's own temperature, from its packets",
                                     labels=["rsu"])
            temp.add_metric([self.rsu_id], report.temperature_c)
            yield temp
        if report.lidar is not None:
            lidar = report.lidar
            boards = GaugeMetricFamily("smdt_rsu_lidar_board_temperature_celsius",
                                       "the LiDAR's board temperatures, from its DIFOP",
                                       labels=["rsu", "board"])
            boards.add_metric([self.rsu_id, "bottom"], lidar.bottom_board_c)
            boards.add_metric([self.rsu_id, "top"], lidar.top_board_c)
            yield boards
            rpm = GaugeMetricFamily("smdt_rsu_lidar_motor_rpm",
                                    "the LiDAR motor's real speed, from its DIFOP", labels=["rsu"])
            rpm.add_metric([self.rsu_id], lidar.motor_rpm)
            yield rpm
            lock = GaugeMetricFamily("smdt_rsu_lidar_time_lock", "1 while the LiDAR's clock is "
                                     "locked to that GPS signal (DIFOP gps_st)",
                                     labels=["rsu", "signal"])
            for signal in ("pps", "gprmc", "utc"):
                lock.add_metric([self.rsu_id, signal], float(getattr(lidar, f"{signal}_lock")))
            yield lock


class RsuMetrics:
    def __init__(self, rsu_id: str) -> None:
        self.registry = CollectorRegistry()
        self._last = _LastReport(rsu_id)
        self.registry.register(self._last)
        self.t_rsu = Histogram("smdt_rsu_t_rsu_seconds", "edge compute time per frame (T_RSU)",
                               ["rsu"], buckets=T_RSU_BUCKETS,
                               registry=self.registry).labels(rsu_id)

    def frame(self, t_rsu_s: float) -> None:
        self.t_rsu.observe(t_rsu_s)

    def health(self, report: HealthReport) -> None:
        self._last.set(report)
