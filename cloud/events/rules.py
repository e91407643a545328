"""Detection rules beyond the paper's two criteria, from what the field already reports: flows
through RSU zones, tracked vehicles standing on a link, CAV users' own trajectories, and the
stationary objects in CAVs' onboard lists. Pure functions of that evidence and the time; each
finding names the rule, the link, its evidence and a confidence in [0, 1].

What must not fire is built in: a vehicle stopped at the end of its link (a yield line) or in a
chain of stopped vehicles that reaches it (a queue) is explained (`queued`); a CAV user at its
destination, or one that has not yet moved since it entered, is not a probe.
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass

import numpy as np

from smdt.config import Thresholds

STOPPED, FLOW, PROBE, ONBOARD = "stopped_vehicle", "flow_conservation", "cav_probe", "onboard"


@dataclass(frozen=True)
class RuleTuning:
    """The rules' parameters (defaults tuned on nothing but the physics of a street)."""

    v_stop_mps: float = 0.5  # below this a vehicle stands (the paper's v_thre)
    persist_s: float = 10.0  # standing this long counts (the accident rule's persistence)
    stop_zone_m: float = 20.0  # standing this close to the link's end is waiting to enter
    queue_gap_m: float = 15.0  # standing this close behind a queued vehicle is queueing too
    crawl_share: float = 0.2  # a CAV slower than this share of v_free crawls
    dest_zone_m: float = 25.0  # a CAV this close before its destination is arriving
    flow_speed_share: float = 0.4  # slowest plausible crossing of an unobserved stretch
    flow_slack_s: float = 10.0  # plus this, before a vehicle that went in is overdue
    spot_gate_m: float = 3.0  # two sightings of a standing object this close are one spot
    spot_max_age_s: float = 120.0  # a spot not seen again for this long is forgotten
    # a CAV driving past a standing car sees it for about 2 x range / speed (9 s at 40 km/h
    # and 50 m): seen standing this long, unqueued, it counts, with half the confidence
    glimpse_s: float = 5.0

    @staticmethod
    def from_thresholds(th: Thresholds) -> RuleTuning:
        """The paper's v_thre and persistence, the rest as defaults."""
        return RuleTuning(v_stop_mps=th.v_thre_mps, persist_s=th.accident_persist_s)


@dataclass(frozen=True)
class Finding:
    """An accident on link `index` that rule `rule` infers now."""

    rule: str
    index: int
    confidence: float
    value: float  # the rule's measure: seconds stood, or seconds overdue
    objects: tuple[int, ...] = ()  # DT object ids behind it
    sources: tuple[str, ...] = ()  # devices whose reports are its evidence


def _grow(age_s: float, persist_s: float, low: float = 0.5, high: float = 0.95) -> float:
    """Confidence from how long a condition has held beyond its persistence: low at the
    persistence, high at three times it."""
    share = np.clip((age_s - persist_s) / max(2 * persist_s, 1e-9), 0.0, 1.0)
    return float(low + (high - low) * share)


def queued(link: np.ndarray, offset: np.ndarray, slow: np.ndarray, length: np.ndarray,
           tuning: RuleTuning) -> np.ndarray:
    """Per vehicle: standing in a queue that reaches its link's end (a yield line, a junction
    that is full): slow, and within stop_zone_m of the end or within queue_gap_m behind a
    queued vehicle. A standing vehicle with free road ahead breaks the chain: the ones
    behind it queue behind *it*."""
    out = np.zeros(link.size, dtype=bool)
    rows = np.flatnonzero(slow & (link >= 0))
    if not rows.size:
        return out
    rows = rows[np.lexsort((-offset[rows], link[rows]))]
    current, frontier = -1, 0.0
    for r in rows.tolist():
        li = int(link[r])
        if li != current:
            current, frontier = li, float(length[li]) - tuning.stop_zone_m
        if offset[r] >= frontier:
            out[r] = True
            frontier = float(offset[r]) - tuning.queue_gap_m
        else:
            frontier = np.inf
    return out


def _per_link(rule: str, link: np.ndarray, rows: np.ndarray, age: np.ndarray, *,
              dt_id: np.ndarray, tuning: RuleTuning, scale: float = 1.0) -> list[Finding]:
    out = []
    for li in np.unique(link[rows]).tolist():
        mine = rows[link[rows] == li]
        value = float(age[mine].max())
        out.append(Finding(rule, int(li), scale * _grow(value, tuning.persist_s), value,
                           tuple(int(i) for i in dt_id[mine])))
    return out


def stopped_vehicles(*, link: np.ndarray, offset: np.ndarray, speed: np.ndarray,
                     stopped_for: np.ndarray, own: np.ndarray, dt_id: np.ndarray,
                     length: np.ndarray, tuning: RuleTuning) -> list[Finding]:
    """Speed collapse on observed links: a tracked vehicle (not a CAV's own pose) standing on a
    link for persist_s, not explained by a queue reaching the link's end. This sees the one
    standing car that others drive around (the mean speed of the link does not collapse) and
    the head of a queue behind an obstacle that no sensor sees."""
    slow = speed < tuning.v_stop_mps
    explained = queued(link, offset, slow, length, tuning)
    rows = np.flatnonzero(slow & ~explained & ~own & (link >= 0)
                          & (stopped_for >= tuning.persist_s))
    return _per_link(STOPPED, link, rows, stopped_for, dt_id=dt_id, tuning=tuning)


def cav_probes(*, link: np.ndarray, offset: np.ndarray, speed: np.ndarray,
               stopped_for: np.ndarray, crawling_for: np.ndarray, moved: np.ndarray,
               dest_link: np.ndarray, dest_offset: np.ndarray, queued_ahead: np.ndarray,
               v_free: np.ndarray, length: np.ndarray, dt_id: np.ndarray,
               tuning: RuleTuning) -> list[Finding]:
    """CAV users' own trajectories as probes: a user standing for persist_s, or crawling below
    crawl_share of v_free for twice that, on a link where the free-flow model says it should
    drive. Not a probe: inside a junction, within stop_zone_m of the link's end (a yield line),
    queued behind standing vehicles that reach it (`queued_ahead`), within dest_zone_m before
    its destination (arriving, parked), or never moved yet (waiting at its start)."""
    on = link >= 0
    li = np.maximum(link, 0)
    free = length[li] - offset > tuning.stop_zone_m
    at_dest = (link == dest_link) & (dest_offset - offset <= tuning.dest_zone_m)
    ok = on & free & ~at_dest & moved & ~queued_ahead
    stand = ok & (speed < tuning.v_stop_mps) & (stopped_for >= tuning.persist_s)
    crawl = ok & ~stand & (speed < tuning.crawl_share * v_free[li]) & (
        crawling_for >= 2 * tuning.persist_s)
    found = _per_link(PROBE, link, np.flatnonzero(stand), stopped_for, dt_id=dt_id,
                      tuning=tuning)
    found += _per_link(PROBE, link, np.flatnonzero(crawl), crawling_for / 2, dt_id=dt_id,
                       tuning=tuning, scale=0.8)
    return found


@dataclass(frozen=True)
class Spots:
    """Places where an object was reported standing, remembered across sightings (a stopped
    car seen by one CAV passing, and again by the next one)."""

    link: np.ndarray  # (n,) int64
    offset: np.ndarray  # (n,) m
    first: np.ndarray  # (n,) first sighting standing
    last: np.ndarray  # (n,) last sighting standing
    queued: np.ndarray  # (n,) bool: explained by a queue at the last sighting
    sources: tuple[tuple[str, ...], ...]  # per spot, who reported it standing


def onboard_spots(spots: Spots, now: float, tuning: RuleTuning) -> list[Finding]:
    """Onboard object lists as they exist: a spot reported standing at sightings persist_s
    apart (by any sources, unobserved in between), not explained by a queue at its last
    sighting, and last seen within spot_max_age_s. A glimpse (standing for glimpse_s, as a CAV
    driving past sees it) counts with confidence 0.25."""
    stood = spots.last - spots.first
    rows = np.flatnonzero((stood >= min(tuning.glimpse_s, tuning.persist_s)) & ~spots.queued
                          & (now - spots.last <= tuning.spot_max_age_s))
    out = []
    for li in np.unique(spots.link[rows]).tolist():
        mine = rows[spots.link[rows] == li]
        value = float(stood[mine].max())
        age = float(now - spots.last[mine].max())
        fade = 1.0 - 0.5 * age / tuning.spot_max_age_s  # an older sighting is weaker
        sure = _grow(value, tuning.persist_s) if value >= tuning.persist_s else 0.25
        srcs = sorted({s for r in mine.tolist() for s in spots.sources[r]})
        out.append(Finding(ONBOARD, int(li), fade * sure, value, sources=tuple(srcs)))
    return out


def overdue(entries: np.ndarray, exits: np.ndarray, allow_s: float, now: float) -> np.ndarray:
    """Entry times of the vehicles that went into an unobserved stretch and are overdue at its
    far end: each exit takes the earliest vehicle still inside that went in before it (first in,
    first out; a later vehicle coming out means the earlier one did too, unseen), and a vehicle
    still inside after allow_s is overdue."""
    inside: deque[float] = deque()
    for t, is_exit in sorted([(float(e), False) for e in entries]
                             + [(float(x), True) for x in exits]):
        if not is_exit:
            inside.append(t)
        elif inside:
            inside.popleft()
    late = np.array(inside, dtype=np.float64)
    return late[now - late > allow_s]


def flow_conservation(*, entries: dict[int, np.ndarray], exits: dict[int, np.ndarray],
                      allow_s: np.ndarray, end_queued: np.ndarray, now: float,
                      sources: dict[int, tuple[str, ...]]) -> list[Finding]:
    """Flow conservation between observed junctions: vehicles tracked by an RSU into the
    unobserved middle of a link whose far end another RSU sees, and not arriving there in time
    (`overdue`). Not fired while a queue stands at the far zone's edge (`end_queued`): then the
    late ones are waiting in it. Confidence grows with the number overdue (1: 0.5, 2: 0.75)."""
    out = []
    for li, ins in entries.items():
        if end_queued[li]:
            continue
        late = overdue(ins, exits.get(li, np.zeros(0)), float(allow_s[li]), now)
        if late.size:
            out.append(Finding(FLOW, int(li), 1.0 - 0.5 ** late.size, float(now - late.min()),
                               sources=sources.get(li, ())))
    return out
