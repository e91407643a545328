"""The DT snapshot message: fused objects with provenance, link states and active events.

Networks up to ALL_LINKS links list every link; larger ones only the links that say something
(observed, with vehicles, or blocked), so a city-sized snapshot stays small at the DT rate.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from smdt.messages import DtObject, Label, LinkState, Snapshot

if TYPE_CHECKING:
    from smdt.cloud.twin import DigitalTwin

ALL_LINKS = 2000
BLOCKED_T = 1e9  # t_jry of a blocked link in the snapshot (the wire type has no infinity)
MAX_OBJECTS = 65536


def build_snapshot(engine: DigitalTwin, now: float, seq: int) -> Snapshot:
    objs, fusion = engine.fusion.objects, engine.fusion
    sources = fusion.sources_of()
    names = engine.source_names
    objects = [
        DtObject(dt_id=int(i), label=Label(int(lab)) if 0 <= lab <= 11 else Label.UNKNOWN,
                 x=float(v[0]), y=float(v[1]), yaw=float(np.clip(v[2], -10, 10)),
                 vx=float(v[3]), vy=float(v[4]), length=float(v[5]), width=float(v[6]),
                 sources=sorted(names[s] for s in sources.get(int(i), []))[:64],
                 age_s=max(now - float(seen), 0.0))
        for i, v, lab, seen in zip(objs.dt_id[:MAX_OBJECTS].tolist(),
                                   objs.values[:MAX_OBJECTS].tolist(),
                                   objs.label[:MAX_OBJECTS].tolist(),
                                   objs.last_seen[:MAX_OBJECTS].tolist(), strict=True)
    ]
    tr, blocked = engine.traffic, engine.blocked
    if tr.n_links <= ALL_LINKS:
        rows = np.arange(tr.n_links)
    else:
        rows = np.flatnonzero(tr.observed | (tr.count > 0) | blocked)
    t = np.where(blocked, BLOCKED_T, np.minimum(tr.t_jry, BLOCKED_T))
    links = [
        LinkState(link=str(engine.net.link_ids[i]), count=int(tr.count[i]),
                  density=float(min(tr.density[i], 10.0)), mean_speed=float(tr.mean_speed[i]),
                  observed=bool(tr.observed[i]), t_jry=float(t[i]))
        for i in rows.tolist()
    ]
    return Snapshot(src=engine.config.src, seq=seq, stamp=now, objects=objects, links=links,
                    events=engine.events.active())
