"""The live view's messages: pure functions of the road network, a DT snapshot and the time.

Two messages go to the page (`static/view.js`) as server-sent events, JSON:
- `net`, once per connection: link ids, shapes and free-flow times, RSU places and ranges,
  the class names; the network's bounds.
- `frame`, at the DT rate: objects as columns (id, class, x, y, yaw, speed: no per-object keys,
  so 2,000 objects stay a small payload), links that say something (index into `net`'s links,
  t_jry / t_free, observed), events (type, place, age, evidence), CAVs (pose, heading, mode,
  active radio, current route as link indices), RSU health, Table VII (last / max / mean ms)
  and the per-source packet delivery ratio; in a simulation also SUMO's ground truth.
Links a frame leaves out are unobserved at free flow (the snapshot's rule for big networks).
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field

import msgspec
import numpy as np

from smdt.messages import Label, Snapshot
from smdt.roadnet.net import RoadNet

SHAPE_DECIMALS = 2  # cm: the map needs no more
BLOCKED_RATIO = 1e6  # t_jry / t_free of a blocked link (JSON has no infinity)


@dataclass(frozen=True)
class RsuView:
    """An RSU as the view draws it: place and range from the deployment, health as reported."""

    id: str
    x: float
    y: float
    range_m: float
    status: str = "unknown"  # Health.status, "silent" when it stopped reporting
    seen_at: float | None = None  # when the cloud last heard from it (objects or health)
    t_rsu_ms: float = 0.0


@dataclass(frozen=True)
class CavView:
    """A CAV's last state and the route the cloud holds for it (link indices)."""

    id: str
    x: float
    y: float
    yaw: float
    speed: float
    mode: str
    active_link: str
    seen_at: float
    route_id: str = ""
    version: int = 0
    route: tuple[int, ...] = ()


@dataclass(frozen=True)
class Term:
    """One Table VII latency term (ms)."""

    last_ms: float
    max_ms: float
    mean_ms: float
    count: int


@dataclass(frozen=True)
class SourceRate:
    """Packet delivery ratio of one (topic, source) stream."""

    topic: str
    source: str
    pdr: float
    messages: int
    missing: int


@dataclass(frozen=True)
class FrameInputs:
    """Everything one frame is made of, gathered by the shell under the engine's lock."""

    snapshot: Snapshot
    cavs: Sequence[CavView] = ()
    rsus: Sequence[RsuView] = ()
    latency: Mapping[str, Term] = field(default_factory=dict)
    rates: Sequence[SourceRate] = ()
    truth: np.ndarray | None = None  # (n, 2) ground-truth positions (simulation only)


class Layout:
    """The network's part of the view: the `net` message and link id -> index."""

    def __init__(self, net: RoadNet, v_free: np.ndarray, site: str,
                 rsus: Sequence[RsuView] = ()) -> None:
        self.index = {str(lid): i for i, lid in enumerate(net.link_ids.tolist())}
        self.t_free = np.asarray(net.link_length, np.float64) / np.maximum(v_free, 1e-3)
        shapes = [np.round(net.link_shape(i), SHAPE_DECIMALS) for i in range(net.n_links)]
        pts = np.concatenate([*shapes, np.asarray(net.node_xy).reshape(-1, 2),
                              *(np.array([[r.x, r.y]]) for r in rsus)]) \
            if shapes or rsus else np.zeros((1, 2))
        lo, hi = pts.min(axis=0), pts.max(axis=0)
        self.message: dict[str, object] = {
            "type": "net", "site": site,
            "bounds": [float(lo[0]), float(lo[1]), float(hi[0]), float(hi[1])],
            "labels": [lab.name.lower() for lab in Label],
            "links": {"ids": [str(i) for i in net.link_ids.tolist()],
                      "shapes": [s.ravel().tolist() for s in shapes],
                      "t_free": np.round(self.t_free, 3).tolist()},
            "rsus": [{"id": r.id, "x": r.x, "y": r.y, "range_m": r.range_m} for r in rsus],
        }


def _finite(value: float, default: float = 0.0) -> float:
    return value if math.isfinite(value) else default


def frame_message(layout: Layout, inputs: FrameInputs, now: float) -> dict[str, object]:
    """The `frame` message for the DT as `inputs` holds it at time `now` (s)."""
    snap = inputs.snapshot
    objs = snap.objects
    links = [(layout.index[ls.link], ls) for ls in snap.links if ls.link in layout.index]
    ratio = [min(ls.t_jry / float(layout.t_free[i]), BLOCKED_RATIO) if layout.t_free[i] > 0 else 1.0
             for i, ls in links]
    frame: dict[str, object] = {
        "type": "frame", "seq": snap.seq, "stamp": snap.stamp, "now": now,
        "objects": {
            "id": [o.dt_id for o in objs],
            "label": [int(o.label) for o in objs],
            "x": [round(o.x, 2) for o in objs],
            "y": [round(o.y, 2) for o in objs],
            "yaw": [round(o.yaw, 3) for o in objs],
            "speed": [round(math.hypot(o.vx, o.vy), 2) for o in objs],
        },
        "links": {"i": [i for i, _ in links], "ratio": [round(r, 3) for r in ratio],
                  "observed": [int(ls.observed) for _, ls in links],
                  "count": [ls.count for _, ls in links]},
        "events": [{"id": e.event_id, "kind": e.kind, "where": e.where, "element": e.element,
                    "x": e.x, "y": e.y, "age_s": round(max(now - e.opened_at, 0.0), 1),
                    "evidence": list(e.evidence)} for e in snap.events],
        "cavs": [{"id": c.id, "x": c.x, "y": c.y, "yaw": _finite(c.yaw), "speed": c.speed,
                  "mode": c.mode, "radio": c.active_link if c.mode != "standalone" else "",
                  "age_s": round(max(now - c.seen_at, 0.0), 1), "route_id": c.route_id,
                  "version": c.version, "route": list(c.route)} for c in inputs.cavs],
        "rsus": [{"id": r.id, "status": r.status, "t_rsu_ms": round(r.t_rsu_ms, 1),
                  "age_s": None if r.seen_at is None else round(max(now - r.seen_at, 0.0), 1)}
                 for r in inputs.rsus],
        "latency": {term: {"last_ms": round(t.last_ms, 2), "max_ms": round(t.max_ms, 2),
                           "mean_ms": round(t.mean_ms, 2), "count": t.count}
                    for term, t in inputs.latency.items()},
        "pdr": [{"topic": s.topic, "source": s.source, "pdr": round(s.pdr, 4),
                 "messages": s.messages, "missing": s.missing} for s in inputs.rates],
    }
    if inputs.truth is not None:
        xy = np.round(np.asarray(inputs.truth, np.float64).reshape(-1, 2), 2)
        frame["truth"] = {"x": xy[:, 0].tolist(), "y": xy[:, 1].tolist()}
    return frame


_ENCODER = msgspec.json.Encoder()


def sse(message: Mapping[str, object]) -> bytes:
    """One server-sent event: the message's type as the event name, its JSON as the data."""
    return b"event: " + str(message["type"]).encode() + b"\ndata: " + \
        _ENCODER.encode(message) + b"\n\n"
