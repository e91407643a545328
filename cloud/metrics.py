"""Prometheus metrics of the cloud: per-source ingest counters and the paper's Table VII terms.

Latency terms (seconds): i2c (receive - stamp of RSU object lists), rsu_compute (stamp -
sensed_at, T_RSU), v2c (receive - stamp of CAV messages, one way), cloud_monitoring (one engine
step: fuse, match, link state, events), cloud_planning (route planning), localization
(CavState.localization_ms), dt_age (stamp of an object list -> taken into the DT, the age the
twin's view has when it is built). Each is a histogram plus min/max gauges, as Table VII
reports them, and the recent samples are kept (bounded) so `window(since)` can give max /
min / mean / p50 / p99 of any recent period, e.g. one test drive (`GET /v1/latency?since=`).
"""

from __future__ import annotations

import math
from collections import deque
from collections.abc import Callable, Iterator

from prometheus_client import CollectorRegistry, Counter, Gauge, Histogram
from prometheus_client.core import CounterMetricFamily, GaugeMetricFamily, Metric
from prometheus_client.registry import Collector

from smdt.cloud.monitoring.seq_stats import IngestStats

TERMS = ("i2c", "rsu_compute", "v2c", "cloud_monitoring", "cloud_planning", "localization",
         "dt_age")
RECENT_SAMPLES = 100_000  # per term: minutes of samples at the field's rates
BUCKETS = (0.0005, 0.001, 0.002, 0.005, 0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1.0, 2.0, 5.0)


class IngestCollector(Collector):
    """Reads the engine's per-stream counters at scrape time."""

    def __init__(self, stats: IngestStats, clock: Callable[[], float]) -> None:
        self.stats, self.clock = stats, clock

    def collect(self) -> Iterator[Metric]:
        labels = ["topic", "source"]
        fams = {
            "messages": CounterMetricFamily("smdt_ingest_messages", "accepted messages",
                                            labels=labels),
            "bad": CounterMetricFamily("smdt_ingest_bad_messages", "messages failing validation",
                                       labels=labels),
            "duplicates": CounterMetricFamily("smdt_ingest_duplicates", "duplicate seqs dropped",
                                              labels=labels),
            "gaps": CounterMetricFamily("smdt_ingest_gaps", "times the seq skipped ahead",
                                        labels=labels),
            "restarts": CounterMetricFamily("smdt_ingest_restarts", "sender restarts",
                                            labels=labels),
            "future": CounterMetricFamily("smdt_ingest_future_stamps",
                                          "stamps too far ahead of the cloud's clock, dropped",
                                          labels=labels),
            "jumps": CounterMetricFamily("smdt_ingest_seq_jumps",
                                         "seqs far ahead of the stream (a new epoch)",
                                         labels=labels),
        }
        missing = GaugeMetricFamily("smdt_ingest_missing", "seqs not (yet) received", labels=labels)
        pdr = GaugeMetricFamily("smdt_ingest_pdr", "packet delivery ratio", labels=labels)
        stale = GaugeMetricFamily("smdt_ingest_staleness_seconds", "time since the last message",
                                  labels=labels)
        now = self.clock()
        for (topic, source), s in list(self.stats.streams.items()):
            key = [topic, source]
            for name, fam in fams.items():
                fam.add_metric(key, getattr(s, name))
            missing.add_metric(key, s.missing)
            pdr.add_metric(key, s.pdr)
            stale.add_metric(key, s.staleness(now) if s.last_rx is not None else float("nan"))
        yield from fams.values()
        yield from (missing, pdr, stale)
        by_source = GaugeMetricFamily(
            "smdt_source_pdr", "packet delivery ratio of a sender over the run (all its topics)",
            labels=["source"])
        expected = GaugeMetricFamily(
            "smdt_source_expected_messages", "messages a sender's seqs say it sent (accepted + "
            "missing)", labels=["source"])
        for source, d in sorted(self.stats.by_source().items()):
            by_source.add_metric([source], d.pdr)
            expected.add_metric([source], d.messages + d.missing)
        yield from (by_source, expected)


class CloudMetrics:
    """Everything the cloud exports, in its own registry."""

    def __init__(self, stats: IngestStats, clock: Callable[[], float]) -> None:
        self.registry = CollectorRegistry()
        self.registry.register(IngestCollector(stats, clock))
        self.latency = Histogram("smdt_latency_seconds", "Table VII latency terms", ["term"],
                                 buckets=BUCKETS, registry=self.registry)
        self.latency_max = Gauge("smdt_latency_max_seconds", "largest value of a term", ["term"],
                                 registry=self.registry)
        self.latency_min = Gauge("smdt_latency_min_seconds", "smallest value of a term", ["term"],
                                 registry=self.registry)
        self._extremes: dict[str, tuple[float, float]] = {}
        self._running: dict[str, tuple[float, float, int]] = {}  # last, sum, count
        self.clock = clock
        self._recent: dict[str, deque[tuple[float, float]]] = {
            term: deque(maxlen=RECENT_SAMPLES) for term in TERMS}
        self.objects = Gauge("smdt_dt_objects", "fused DT objects", registry=self.registry)
        self.events = Gauge("smdt_events_active", "active traffic events", registry=self.registry)
        self.users = Gauge("smdt_users", "CAV users with a route", registry=self.registry)
        self.routes = Counter("smdt_routes", "route replies and pushes", ["status", "via"],
                              registry=self.registry)
        self.http_errors = Counter("smdt_http_client_errors", "4xx answers", ["endpoint", "code"],
                                   registry=self.registry)
        self.auth_failures = Counter("smdt_http_auth_failures", "failed authentications",
                                     ["reason"], registry=self.registry)
        for reason in ("missing", "unknown", "forbidden"):
            self.auth_failures.labels(reason)
        self.shed = Counter("smdt_ingest_shed", "arrivals shed by the ingest queue (the oldest "
                            "of a source, when the DT falls behind)", ["stream"],
                            registry=self.registry)
        # one bounded counter for every arrival the deployment does not allow, whatever id it
        # claims: a label per invented id would let a flood grow /metrics without bound
        self.foreign = Counter("smdt_ingest_foreign", "arrivals dropped because their device is "
                               "not in the deployment or the key is not the sender's",
                               ["reason"], registry=self.registry)
        self.rsu_reported = Gauge("smdt_rsu_reported_compute_seconds",
                                  "T_RSU an RSU reports in its health", ["rsu"],
                                  registry=self.registry)

    def observe(self, term: str, seconds: float) -> None:
        if math.isnan(seconds) or seconds < 0:  # clock skew: not a latency
            return
        self.latency.labels(term).observe(seconds)
        lo, hi = self._extremes.get(term, (seconds, seconds))
        lo, hi = min(lo, seconds), max(hi, seconds)
        self._extremes[term] = (lo, hi)
        _, total, n = self._running.get(term, (0.0, 0.0, 0))
        self._running[term] = (seconds, total + seconds, n + 1)
        self.latency_min.labels(term).set(lo)
        self.latency_max.labels(term).set(hi)
        recent = self._recent.get(term)
        if recent is not None:
            recent.append((self.clock(), seconds))

    def table(self) -> dict[str, tuple[float, float, float, int]]:
        """Table VII as the live view shows it: (last, max, mean) ms and count of each term
        since the cloud started."""
        return {term: (last * 1e3, self._extremes[term][1] * 1e3, total / n * 1e3, n)
                for term, (last, total, n) in list(self._running.items())}

    def window(self, since: float) -> dict[str, dict[str, float]]:
        """max / min / mean (ms) and count of each term's samples observed at or after `since`
        (a sample older than the kept window is not counted)."""
        out: dict[str, dict[str, float]] = {}
        for term, recent in self._recent.items():
            values = [v for t, v in list(recent) if t >= since]
            if values:
                ordered = sorted(values)
                out[term] = {"max_ms": ordered[-1] * 1e3, "min_ms": ordered[0] * 1e3,
                             "mean_ms": sum(values) / len(values) * 1e3,
                             "p50_ms": ordered[len(ordered) // 2] * 1e3,
                             "p99_ms": ordered[min(len(ordered) - 1,
                                                   int(len(ordered) * 0.99))] * 1e3,
                             "count": float(len(values))}
        return out
