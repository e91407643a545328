"""What the live view reads from an engine: RSUs, CAVs, Table VII and PDR, as `FrameInputs`.

The caller holds the engine's lock (the cloud's `service.lock`); the simulation calls it between
steps. Nothing here changes the engine.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from smdt.cloud.metrics import CloudMetrics
from smdt.cloud.twin import DigitalTwin
from smdt.cloud.view.stream import CavView, FrameInputs, Layout, RsuView, SourceRate, Term
from smdt.config import Deployment
from smdt.messages import Snapshot

SILENT_S = 3.0  # an RSU heard from longer ago than this is drawn as silent


def rsus_of(dep: Deployment) -> list[RsuView]:
    """The deployment's RSUs (place and range) before any health arrives."""
    return [RsuView(r.id, r.pose.x, r.pose.y, r.range_m) for r in dep.rsus]


class ViewSource:
    """Turns one engine's state into frames for the view."""

    def __init__(self, engine: DigitalTwin, site: str, rsus: Sequence[RsuView] = (),
                 metrics: CloudMetrics | None = None) -> None:
        self.engine, self.metrics, self.rsus = engine, metrics, list(rsus)
        self.layout = Layout(engine.net, engine.v_free, site, self.rsus)

    def inputs(self, snapshot: Snapshot, now: float,
               truth: np.ndarray | None = None) -> FrameInputs:
        engine = self.engine
        users = engine.nav.store.users
        cavs = []
        for cav_id, (state, seen) in sorted(engine.cav_states.items()):
            user = users.get(cav_id)
            route = user.current if user is not None else None
            cavs.append(CavView(
                cav_id, state.x, state.y, state.yaw, state.speed, str(state.mode),
                state.active_link, seen, route.route_id if route else "",
                route.version if route else 0,
                tuple(int(i) for i in route.links.tolist()) if route else ()))
        rsus = []
        for r in self.rsus:
            health = engine.rsu_health.get(r.id)
            seen = max(engine.rsu_seen.get(r.id, -np.inf), health[1] if health else -np.inf)
            status = health[0].status if health else ("ok" if np.isfinite(seen) else "unknown")
            if np.isfinite(seen) and now - seen > SILENT_S:
                status = "silent"
            rsus.append(RsuView(r.id, r.x, r.y, r.range_m, status,
                                float(seen) if np.isfinite(seen) else None,
                                health[0].t_rsu_ms if health else 0.0))
        latency = ({term: Term(*row) for term, row in self.metrics.table().items()}
                   if self.metrics is not None else {})
        rates = [SourceRate(s.topic, s.source, s.pdr, s.messages, s.missing)
                 for s in list(engine.ingest.streams.values())]
        return FrameInputs(snapshot, cavs, rsus, latency, rates, truth)
