"""The memory the detection rules need between steps (how long each track has stood, where
standing objects were reported, which vehicles went into an unobserved stretch of a link and
have not come out), kept from each step's map-matched objects; then the rules of
`cloud/events/rules.py` on it. Time is an argument; the rules stay pure.

RSU zones: the stretch of each link from its start (its end) that an RSU at that junction
covers, from the link's lane shape sampled every 2 m. A link with a start zone and an end zone
and a stretch between them is where flow conservation applies.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from smdt.cloud.events.link_tracks import LinkTracks
from smdt.cloud.events.rules import (
    Finding,
    RuleTuning,
    Spots,
    cav_probes,
    flow_conservation,
    onboard_spots,
    overdue,
    queued,
    stopped_vehicles,
)
from smdt.cloud.twin_config import RsuSite
from smdt.roadnet.net import RoadNet

SAMPLE_M = 2.0
EDGE_M = 15.0  # a track lost (found) this close to a zone's edge went into (came out of) the gap
MOVED_MPS = 2.0  # a CAV user that once drove this fast has left its start


@dataclass(frozen=True)
class Zones:
    """Per link: the RSU-covered stretch from its start [0, start_m] and to its end [end_m,
    length], and the RSUs that see each (start_m 0 / end_m = length: none)."""

    start_m: np.ndarray
    end_m: np.ndarray
    start_rsus: tuple[tuple[str, ...], ...]
    end_rsus: tuple[tuple[str, ...], ...]

    def gap(self, length: np.ndarray) -> np.ndarray:
        """Links with both zones and at least one sample unobserved between them."""
        return (self.start_m > 0) & (self.end_m < length) & (self.end_m - self.start_m
                                                             > SAMPLE_M)


def rsu_zones(net: RoadNet, rsus: tuple[RsuSite, ...]) -> Zones:
    n = net.n_links
    start_m, end_m = np.zeros(n), net.link_length.astype(np.float64).copy()
    start_rsus: list[tuple[str, ...]] = [()] * n
    end_rsus: list[tuple[str, ...]] = [()] * n
    if not rsus:
        return Zones(start_m, end_m, tuple(start_rsus), tuple(end_rsus))
    xy = np.array([(r.x, r.y) for r in rsus])
    rng = np.array([r.range_m for r in rsus])
    for li in range(n):
        shape = net.link_shape(li)
        seg = np.hypot(*np.diff(shape, axis=0).T)
        cum = np.concatenate(([0.0], np.cumsum(seg)))
        if cum[-1] <= 0:
            continue
        s = np.linspace(0.0, cum[-1], max(2, int(np.ceil(cum[-1] / SAMPLE_M)) + 1))
        pts = np.column_stack([np.interp(s, cum, shape[:, 0]), np.interp(s, cum, shape[:, 1])])
        inside = np.hypot(*(pts[:, None, :] - xy[None, :, :]).transpose(2, 0, 1)) <= rng
        covered = inside.any(axis=1)
        scale = float(net.link_length[li]) / cum[-1]  # to SUMO's lane length, as offsets are
        if covered[0]:
            first_gap = int(np.argmin(covered)) if not covered.all() else s.size - 1
            start_m[li] = s[max(first_gap - 1, 0)] * scale if not covered.all() else end_m[li]
            start_rsus[li] = tuple(rsus[k].id for k in np.flatnonzero(inside[0]))
        if covered[-1]:
            back = covered[::-1]
            last_gap = int(np.argmin(back)) if not back.all() else s.size - 1
            end_m[li] = s[s.size - last_gap] * scale if not back.all() else 0.0
            end_rsus[li] = tuple(rsus[k].id for k in np.flatnonzero(inside[-1]))
    return Zones(start_m, end_m, tuple(start_rsus), tuple(end_rsus))


@dataclass(frozen=True)
class Vehicles:
    """One step's map-matched vehicle objects (rows of the fused objects that are vehicles)."""

    dt_id: np.ndarray  # (n,) int64
    link: np.ndarray  # (n,) link, -1 inside a junction or off the network
    offset: np.ndarray  # (n,) m from the link's start
    lane: np.ndarray  # (n,) lane-table row
    speed: np.ndarray  # (n,) m/s
    own: np.ndarray  # (n,) bool: a CAV user's own pose
    fresh: np.ndarray  # (n,) bool: reported this step (not an object waiting to expire)
    owner: list[str] = field(default_factory=list)  # per row: the CAV's id for its own pose


@dataclass
class _Spot:
    """A place where onboard lists reported a standing object."""

    link: int
    lane: int
    offset: float
    first: float
    last: float
    queued: bool
    sources: set[str]

    def at(self, link: int, lane: int, offset: float, gate_m: float) -> bool:
        return self.link == link and self.lane == lane and abs(self.offset - offset) <= gate_m


Sources = Callable[[int], tuple[str, ...]]  # DT object id -> the devices that reported it
Destination = Callable[[str], tuple[int, float] | None]  # CAV id -> (link, offset) it goes to


class FieldRules:
    """Each step: update the memory from the vehicles, then every rule; findings by link."""

    def __init__(self, net: RoadNet, v_free: np.ndarray, rsus: tuple[RsuSite, ...],
                 tuning: RuleTuning) -> None:
        self.net, self.v_free, self.tuning = net, np.asarray(v_free, np.float64), tuning
        self.length = net.link_length.astype(np.float64)
        self.rsu_ids = frozenset(r.id for r in rsus)
        self.zones = rsu_zones(net, rsus)
        self.has_gap = self.zones.gap(self.length)
        gap_m = np.maximum(self.zones.end_m - self.zones.start_m, 0.0)
        self.allow_s = gap_m / np.maximum(tuning.flow_speed_share * self.v_free, 0.1) + (
            tuning.flow_slack_s)
        self._stopped: dict[int, float] = {}  # object id -> standing since
        self._crawling: dict[int, float] = {}
        self._moved: set[str] = set()
        self._tracks = LinkTracks()
        self._entries: dict[int, list[float]] = {}  # link -> times vehicles went into its gap
        self._exits: dict[int, list[float]] = {}  # link -> times vehicles came out of it
        self._spots: list[_Spot] = []

    def step(self, now: float, veh: Vehicles, sources: Sources,
             destination: Destination) -> list[Finding]:
        t = self.tuning
        slow = veh.speed < t.v_stop_mps
        stopped_for = self._since(self._stopped, veh.dt_id, slow, now)
        crawl = veh.speed < t.crawl_share * self.v_free[np.maximum(veh.link, 0)]
        crawling_for = self._since(self._crawling, veh.dt_id, crawl, now)
        is_queued = queued(veh.link, veh.offset, slow, self.length, t)
        self._flows(now, veh)
        self._remember_spots(now, veh, slow, is_queued, sources)
        found = stopped_vehicles(link=veh.link, offset=veh.offset, speed=veh.speed,
                                 stopped_for=stopped_for, own=veh.own, dt_id=veh.dt_id,
                                 length=self.length, tuning=t)
        found += self._probes(veh, stopped_for, crawling_for, is_queued=is_queued,
                              destination=destination)
        found += onboard_spots(self._spot_arrays(), now, t)
        end_queued = self._end_queued(veh, is_queued)
        found += self._gap_findings(now, end_queued)
        return [self._with_sources(f, sources) for f in found]

    # ---- memory --------------------------------------------------------------------------
    @staticmethod
    def _since(memory: dict[int, float], ids: np.ndarray, cond: np.ndarray,
               now: float) -> np.ndarray:
        """Seconds each object's condition has held (0 where it does not); forgets the rest."""
        kept = {int(i): memory.get(int(i), now) for i in ids[cond].tolist()}
        memory.clear()
        memory.update(kept)
        return np.array([now - kept[int(i)] if c else 0.0
                         for i, c in zip(ids.tolist(), cond.tolist(), strict=True)])

    def _flows(self, now: float, veh: Vehicles) -> None:
        """Vehicles lost from near a start zone's edge on went into the gap; vehicles found
        past it came out of it. Both are kept with their times; what is settled
        (older than any coasting) is matched first in, first out and dropped."""
        z = self.zones
        rows = (~veh.own & veh.fresh & (veh.link >= 0)
                & self.has_gap[np.maximum(veh.link, 0)])
        lost, found = self._tracks.step(now, veh.link[rows], veh.offset[rows], veh.speed[rows])
        # last seen within one step's travel (and a missed detection's) of the edge
        reach = np.maximum(EDGE_M, 2.0 * lost.speed)
        went_in = ((lost.speed >= self.tuning.v_stop_mps)
                   & (lost.offset >= z.start_m[lost.link] - reach)
                   & (lost.offset < z.end_m[lost.link] - SAMPLE_M))
        for li, t in zip(lost.link[went_in].tolist(), lost.t[went_in].tolist(), strict=True):
            self._entries.setdefault(li, []).append(t)
        # sensors see farther than the lane samples say: a first sighting anywhere past the
        # start zone is a vehicle that went through (or into) the stretch
        came_out = found.offset > z.start_m[found.link] + SAMPLE_M
        for li, t in zip(found.link[came_out].tolist(), found.t[came_out].tolist(),
                         strict=True):
            self._exits.setdefault(li, []).append(t)
        settled = now - 2 * self._tracks.coast_s - 1.0
        for li in list(self._entries):
            ins, outs = self._entries[li], self._exits.get(li, [])
            old_in = [t for t in ins if t < settled]
            old_out = [t for t in outs if t < settled]
            if old_out:
                inside = overdue(np.array(old_in), np.array(old_out), -np.inf, now).tolist()
                self._entries[li] = inside + [t for t in ins if t >= settled]
                self._exits[li] = [t for t in outs if t >= settled]
            self._entries[li] = self._entries[li][-64:]
        for li in [li for li in self._exits if li not in self._entries]:
            self._exits[li] = [t for t in self._exits[li] if t >= settled]

    def _gap_findings(self, now: float, end_queued: np.ndarray) -> list[Finding]:
        links = [li for li, ins in self._entries.items() if ins]
        return flow_conservation(
            entries={li: np.array(self._entries[li]) for li in links},
            exits={li: np.array(self._exits.get(li, [])) for li in links},
            allow_s=self.allow_s, end_queued=end_queued, now=now,
            sources={li: self.zones.start_rsus[li] + self.zones.end_rsus[li] for li in links})

    def _end_queued(self, veh: Vehicles, is_queued: np.ndarray) -> np.ndarray:
        """Links whose queue reaches back to the edge of their end zone (or beyond)."""
        out = np.zeros(self.net.n_links, dtype=bool)
        on = is_queued & (veh.link >= 0)
        li = veh.link[on]
        near = veh.offset[on] <= self.zones.end_m[li] + self.tuning.queue_gap_m
        out[li[near]] = True
        return out

    def _remember_spots(self, now: float, veh: Vehicles, slow: np.ndarray,
                        is_queued: np.ndarray, sources: Sources) -> None:
        t = self.tuning
        spots = [s for s in self._spots if now - s.last <= t.spot_max_age_s]
        # a vehicle driving through a spot on its lane: nothing stands there any more
        moving = (veh.speed >= MOVED_MPS) & (veh.link >= 0)
        if spots and moving.any():
            at = np.array([(s.link, s.lane, s.offset) for s in spots])
            passed = ((at[:, None, 0] == veh.link[moving]) & (at[:, None, 1] == veh.lane[moving])
                      & (np.abs(at[:, None, 2] - veh.offset[moving]) <= t.spot_gate_m)).any(axis=1)
            spots = [s for s, gone in zip(spots, passed.tolist(), strict=True) if not gone]
        for r in np.flatnonzero(slow & ~veh.own & (veh.link >= 0)).tolist():
            onboard = {s for s in sources(int(veh.dt_id[r])) if s not in self.rsu_ids}
            if not onboard:
                continue
            li, lane, off = int(veh.link[r]), int(veh.lane[r]), float(veh.offset[r])
            spot = next((s for s in spots if s.at(li, lane, off, t.spot_gate_m)), None)
            if spot is None:
                spots.append(_Spot(li, lane, off, now, now, bool(is_queued[r]), onboard))
            else:
                spot.last, spot.queued = now, bool(is_queued[r])
                spot.sources |= onboard
        self._spots = spots

    def _spot_arrays(self) -> Spots:
        s = self._spots
        return Spots(np.array([x.link for x in s], np.int64), np.array([x.offset for x in s]),
                     np.array([x.first for x in s]), np.array([x.last for x in s]),
                     np.array([x.queued for x in s], bool),
                     tuple(tuple(sorted(x.sources)) for x in s))

    def _probes(self, veh: Vehicles, stopped_for: np.ndarray, crawling_for: np.ndarray, *,
                is_queued: np.ndarray, destination: Destination) -> list[Finding]:
        rows = np.flatnonzero(veh.own)
        if not rows.size:
            return []
        owners = [veh.owner[r] for r in rows.tolist()]
        for r, name in zip(rows.tolist(), owners, strict=True):
            if veh.speed[r] >= MOVED_MPS:
                self._moved.add(name)
        dest = [destination(name) or (-1, 0.0) for name in owners]
        # standing behind a queue that reaches the link's end: the CAV queues, whatever its
        # own place in the chain says (its own row counts in the chain as well)
        ahead_queued = is_queued[rows]
        return cav_probes(link=veh.link[rows], offset=veh.offset[rows], speed=veh.speed[rows],
                          stopped_for=stopped_for[rows], crawling_for=crawling_for[rows],
                          moved=np.array([n in self._moved for n in owners], bool),
                          dest_link=np.array([d[0] for d in dest], np.int64),
                          dest_offset=np.array([d[1] for d in dest]),
                          queued_ahead=ahead_queued, v_free=self.v_free, length=self.length,
                          dt_id=veh.dt_id[rows], tuning=self.tuning)

    def _with_sources(self, f: Finding, sources: Sources) -> Finding:
        if f.sources or not f.objects:
            return f
        srcs = sorted({s for i in f.objects for s in sources(i)})
        return Finding(f.rule, f.index, f.confidence, f.value, f.objects, tuple(srcs))
