"""Prometheus metrics of the CAV daemon: links, mode, uplink and queue, route service timing."""

from __future__ import annotations

from prometheus_client import CollectorRegistry, Counter, Gauge, Histogram

from smdt.agents.cav.links.quality import LinkStatus
from smdt.agents.cav.routing.timing import ServiceTiming

MS_BUCKETS = (5, 10, 20, 50, 100, 200, 300, 500, 700, 911, 1200, 2000, 5000)
MODES = ("autonomous", "standalone", "manual")


class CavMetrics:
    def __init__(self, cav_id: str) -> None:
        r = self.registry = CollectorRegistry()
        self.cav_id = cav_id
        self.link_up = Gauge("smdt_cav_link_up", "1 while the link is up", ["link"], registry=r)
        self.link_clean = Gauge("smdt_cav_link_clean", "1 while within the recovery limits",
                                ["link"], registry=r)
        self.link_rtt = Gauge("smdt_cav_link_rtt_ms", "mean probe RTT over the window", ["link"],
                              registry=r)
        self.link_loss = Gauge("smdt_cav_link_loss_pct", "probe loss over the window", ["link"],
                               registry=r)
        self.active = Gauge("smdt_cav_active_link", "1 on the link carrying traffic", ["link"],
                            registry=r)
        self.handshakes = Counter("smdt_cav_link_handshakes", "connections the probes opened "
                                  "(TCP and TLS; resumed: the TLS session was resumed)",
                                  ["link", "resumed"], registry=r)
        self.handshake_ms = Gauge("smdt_cav_link_handshake_ms", "the probes' last connection "
                                  "opening (kept apart from the probe RTT)", ["link"], registry=r)
        self.switches = Counter("smdt_cav_link_switches", "traffic moved between links",
                                ["from_link", "to_link"], registry=r)
        self.mode = Gauge("smdt_cav_mode", "1 on the current mode", ["mode"], registry=r)
        self.standalone_entered = Counter("smdt_cav_standalone_entered",
                                          "times no link was up for standalone.after_s",
                                          registry=r)
        self.resync_s = Gauge("smdt_cav_last_resync_seconds",
                              "link back -> queue flushed and route fetched", registry=r)
        self.queue_corrupt = Counter("smdt_cav_queue_corrupt", "damaged queue files moved "
                                     "aside (a fresh queue started)", registry=r)
        self.queue_len = Gauge("smdt_cav_queue_length", "messages waiting on disk", registry=r)
        self.queue_dropped = Gauge("smdt_cav_queue_dropped", "dropped from the full queue "
                                   "(oldest first), since the queue file was made", registry=r)
        self.uplink = Gauge("smdt_cav_uplink_messages", "uplink messages since start: sent, "
                            "resent (in flight on a link that went), queued, flushed, requeued "
                            "(in flight when no link was left), dropped (full queue)", ["what"],
                            registry=r)
        self.route_requests = Counter("smdt_cav_route_requests", "route service rounds",
                                      ["reason", "outcome"], registry=r)
        self.bad_input = Counter("smdt_cav_bad_input", "refused cloud input, by kind",
                                 ["kind"], registry=r)
        self.t_svc = Histogram("smdt_cav_t_svc_ms", "trigger -> route confirmed, plus T_local",
                               buckets=MS_BUCKETS, registry=r)
        self.term = Gauge("smdt_cav_t_svc_term_ms", "terms of the last route service round",
                          ["term"], registry=r)
        self.budget = Gauge("smdt_cav_t_svc_budget_ms", "S_thre / v_free", registry=r)
        self.can_frames = Gauge("smdt_cav_can_frames", "vehicle CAN frames decoded", registry=r)
        self.can_bad = Gauge("smdt_cav_can_bad_frames", "vehicle CAN frames refused", registry=r)

    def links(self, statuses: list[LinkStatus], active: str | None) -> None:
        for st in statuses:
            self.link_up.labels(st.name).set(float(st.up))
            self.link_clean.labels(st.name).set(float(st.clean))
            self.link_rtt.labels(st.name).set(st.rtt_ms)
            self.link_loss.labels(st.name).set(st.loss_pct)
            self.active.labels(st.name).set(float(st.name == active))

    def handshake(self, link: str, ms: float, resumed: bool) -> None:
        self.handshakes.labels(link, str(resumed).lower()).inc()
        self.handshake_ms.labels(link).set(ms)

    def uplink_counters(self, counters: object) -> None:
        for what, value in vars(counters).items():
            self.uplink.labels(what).set(value)

    def set_mode(self, mode: str) -> None:
        for m in MODES:
            self.mode.labels(m).set(float(m == mode))

    def timing(self, t: ServiceTiming) -> None:
        self.route_requests.labels(t.reason, t.outcome).inc()
        if t.outcome not in ("applied", "same"):
            return
        self.t_svc.observe(t.t_svc_ms)
        for term, value in (("local", t.local_ms), ("request", t.request_ms),
                            ("cloud", t.cloud_ms), ("comm", t.comm_ms), ("v2c", t.v2c_ms),
                            ("download", t.download_ms), ("exe", t.exe_ms),
                            ("load", t.load_ms), ("t_svc", t.t_svc_ms)):
            self.term.labels(term).set(value)
