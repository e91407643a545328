"""Traffic events (paper Section II-B2): pedestrian gatherings at nodes, accidents on links and
nodes, each opened and cleared with hysteresis and carrying its evidence (which sources saw it).

Conditions are evaluated per element every engine step (`conditions` below); an event opens
once its condition has held for `open_after_s` and clears once it has been absent for
`clear_after_s`. Accidents open after max(accident_persist_s, event_open_s): "vehicles there
below v_thre for accident_persist_s" is already the debounce. Events can also be opened by an
operator or a simulation (`EventBook.inject`); those stay until `EventBook.clear`.

With a journal (events.journal) the open events and the counters survive a restart: a restored
event is active again at once (its detector too, so it clears by the same hysteresis when its
condition stays absent), and new events are numbered on.
"""

from __future__ import annotations

from collections import deque
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Literal

import msgspec
import numpy as np
from scipy.spatial import cKDTree

from smdt.cloud.events.journal import EventJournal, SavedEvent
from smdt.cloud.events.rules import Finding
from smdt.config import Thresholds
from smdt.messages import Event

Kind = Literal["pedestrian_gathering", "accident"]
Where = Literal["node", "link"]
Evidence = Callable[[Kind, Where, int], list[str]]


class Hysteresis:
    """Vectorized open/clear state machine over n elements."""

    def __init__(self, n: int, open_after_s: float, clear_after_s: float) -> None:
        self.open_after_s, self.clear_after_s = open_after_s, clear_after_s
        self.active = np.zeros(n, dtype=bool)
        self._true_since = np.full(n, np.nan)
        self._false_since = np.full(n, np.nan)

    def update(self, cond: np.ndarray, now: float) -> tuple[np.ndarray, np.ndarray]:
        """Feed this step's condition; returns (indices that opened, indices that cleared)."""
        cond = np.asarray(cond, dtype=bool)
        self._true_since = np.where(cond, np.where(np.isnan(self._true_since), now,
                                                   self._true_since), np.nan)
        self._false_since = np.where(cond, np.nan, np.where(np.isnan(self._false_since), now,
                                                            self._false_since))
        opening = ~self.active & cond & (now - self._true_since >= self.open_after_s)
        clearing = self.active & ~cond & (now - self._false_since >= self.clear_after_s)
        self.active = (self.active | opening) & ~clearing
        return np.flatnonzero(opening), np.flatnonzero(clearing)


@dataclass(frozen=True)
class Conditions:
    """Per-element event conditions of one step, with the measured value behind each."""

    gathering: np.ndarray  # (n_nodes,) bool
    ped_density: np.ndarray  # (n_nodes,) pedestrians per m² within the gathering radius
    slow_link: np.ndarray  # (n_links,) bool
    link_speed: np.ndarray  # (n_links,) mean speed of vehicles on the link
    slow_node: np.ndarray  # (n_nodes,) bool
    node_speed: np.ndarray  # (n_nodes,) mean speed of vehicles inside the junction
    findings: tuple[Finding, ...] = ()  # the field rules' accidents on links
    held_rules: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=bool))  # (n_links,)

    def rule_links(self, n_links: int) -> np.ndarray:
        """(n_links,) bool: links with a finding, or a rules event held open."""
        flag = np.zeros(n_links, dtype=bool)
        flag[[f.index for f in self.findings]] = True
        if self.held_rules.size:
            flag |= self.held_rules
        return flag

    def best_findings(self) -> dict[int, Finding]:
        """Per link, the most confident finding."""
        best: dict[int, Finding] = {}
        for f in self.findings:
            if f.index not in best or f.confidence > best[f.index].confidence:
                best[f.index] = f
        return best


def mean_by(index: np.ndarray, values: np.ndarray, n: int) -> tuple[np.ndarray, np.ndarray]:
    """(count, mean of values) per element for items with index >= 0."""
    on = index >= 0
    count = np.bincount(index[on], minlength=n)
    total = np.bincount(index[on], weights=values[on], minlength=n)
    return count, np.divide(total, count, out=np.zeros(n), where=count > 0)


def conditions(
    th: Thresholds,
    node_tree: cKDTree,
    *,
    ped_xy: np.ndarray,
    veh_link: np.ndarray,
    veh_node: np.ndarray,
    veh_speed: np.ndarray,
    n_links: int,
) -> Conditions:
    """Evaluate the paper's two criteria; `veh_link`/`veh_node`: where each vehicle is (-1: not
    on a link / in a junction)."""
    n_nodes = node_tree.n
    counts = np.zeros(n_nodes, dtype=np.int64)
    if len(ped_xy):
        near = node_tree.query_ball_point(np.asarray(ped_xy).reshape(-1, 2),
                                          r=th.gathering_radius_m)
        hits = [np.asarray(h, dtype=np.int64) for h in near]
        counts = np.bincount(np.concatenate(hits), minlength=n_nodes)
    density = counts / (np.pi * th.gathering_radius_m**2)
    gathering = (density > th.d_thre_per_m2) & (counts >= th.gathering_min_pedestrians)
    n_link_veh, link_speed = mean_by(veh_link, veh_speed, n_links)
    n_node_veh, node_speed = mean_by(veh_node, veh_speed, n_nodes)
    return Conditions(
        gathering=gathering,
        ped_density=density,
        slow_link=(n_link_veh > 0) & (link_speed < th.v_thre_mps),
        link_speed=link_speed,
        slow_node=(n_node_veh > 0) & (node_speed < th.v_thre_mps),
        node_speed=node_speed,
    )


class EventBook:
    """Active and recently cleared events; the sets N_eve and L_eve of Algorithm 1."""

    def __init__(self, node_ids: np.ndarray, link_ids: np.ndarray, node_xy: np.ndarray,
                 link_xy: np.ndarray, th: Thresholds, *, src: str = "cloud",
                 keep_cleared: int = 256, journal: EventJournal | None = None) -> None:
        self.node_ids, self.link_ids = node_ids, link_ids
        self.node_xy, self.link_xy = node_xy, link_xy
        self.src = src
        accident_open = max(th.accident_persist_s, th.event_open_s)
        n_nodes, n_links = len(node_ids), len(link_ids)
        self._detectors: dict[tuple[Kind, Where], Hysteresis] = {
            ("pedestrian_gathering", "node"): Hysteresis(n_nodes, th.event_open_s,
                                                         th.event_clear_s),
            ("accident", "link"): Hysteresis(n_links, accident_open, th.event_clear_s),
            ("accident", "node"): Hysteresis(n_nodes, accident_open, th.event_clear_s),
        }
        self._rules = Hysteresis(n_links, th.event_open_s, th.event_clear_s)
        self._holders: dict[tuple[Kind, Where, int], set[str]] = {}
        self._active: dict[tuple[Kind, Where, int], Event] = {}
        self._injected: set[str] = set()
        self._cleared: deque[Event] = deque(maxlen=keep_cleared)
        self._next_id, self._next_seq = 1, 1
        self.version = 0  # bumps whenever the set of active events changes
        self.journal = journal
        self.restored = 0  # open events taken back from the journal at start
        if journal is not None:
            self._restore(journal)

    def _restore(self, journal: EventJournal) -> None:
        saved, self._next_id, self._next_seq = journal.load()
        for row in saved:
            det = self._detectors.get((row.kind, row.where))  # type: ignore[arg-type]
            if det is None or not 0 <= row.index < len(det.active):
                continue  # another network's event
            det.active[row.index] = True
            self._active[(row.kind, row.where, row.index)] = row.event  # type: ignore[index]
            if row.injected:
                self._injected.add(row.event.event_id)
            self.restored += 1
        if self.restored:
            self.version += 1

    def _take(self, counter: Literal["id", "seq"]) -> int:
        if counter == "id":
            self._next_id += 1
            return self._next_id - 1
        self._next_seq += 1
        return self._next_seq - 1

    def _element(self, where: Where, index: int) -> tuple[str, float, float]:
        if where == "node":
            ids, xy = self.node_ids, self.node_xy
        else:
            ids, xy = self.link_ids, self.link_xy
        return str(ids[index]), float(xy[index, 0]), float(xy[index, 1])

    def _open(self, kind: Kind, where: Where, index: int, *, now: float, value: float,
              evidence: list[str], rule: str = "", confidence: float = 1.0) -> Event:
        element, x, y = self._element(where, index)
        event = Event(src=self.src, seq=self._take("seq"), stamp=now,
                      event_id=f"E{self._take('id')}-{kind}-{element}"[:64], kind=kind,
                      where=where, element=element, x=x, y=y, opened_at=now,
                      value=float(np.clip(value, -1e9, 1e9)), evidence=sorted(evidence)[:64],
                      rule=rule[:32], confidence=float(np.clip(confidence, 0.0, 1.0)))
        self._active[(kind, where, index)] = event
        self.version += 1
        if self.journal is not None:
            self.journal.opened(SavedEvent(kind, where, index, event, False), self._next_id,
                                self._next_seq)
        return event

    def _close(self, key: tuple[Kind, Where, int], now: float) -> Event:
        self._holders.pop(key, None)
        event = msgspec.structs.replace(self._active.pop(key), state="cleared", cleared_at=now,
                                        seq=self._take("seq"), stamp=now)
        self._injected.discard(event.event_id)
        self._cleared.append(event)
        self.version += 1
        if self.journal is not None:
            self.journal.closed(*key, self._next_id, self._next_seq)
        return event

    def update(self, cond: Conditions, now: float, evidence: Evidence) -> tuple[list[Event],
                                                                               list[Event]]:
        """Feed one step's conditions; returns (opened, cleared) events."""
        values = {("pedestrian_gathering", "node"): (cond.gathering, cond.ped_density),
                  ("accident", "link"): (cond.slow_link, cond.link_speed),
                  ("accident", "node"): (cond.slow_node, cond.node_speed)}
        opened: list[Event] = []
        cleared: list[Event] = []
        for (kind, where), det in self._detectors.items():
            flag, value = values[(kind, where)]
            up, down = det.update(flag, now)
            for i in up.tolist():
                event = self._hold((kind, where, i), "criterion")
                if event is None:
                    opened.append(self._open(kind, where, i, now=now, value=float(value[i]),
                                             evidence=evidence(kind, where, i)))
            cleared += self._let_go(down, kind, where, "criterion", now)
        best = cond.best_findings()
        up, down = self._rules.update(cond.rule_links(len(self.link_ids)), now)
        for i in up.tolist():
            f = best.get(i)
            if self._hold(("accident", "link", i), "rules") is None and f is not None:
                opened.append(self._open("accident", "link", i, now=now, value=f.value,
                                         evidence=list(f.sources), rule=f.rule,
                                         confidence=f.confidence))
        cleared += self._let_go(down, "accident", "link", "rules", now)
        return opened, cleared

    def _hold(self, key: tuple[Kind, Where, int], who: str) -> Event | None:
        """`who` now holds the event at `key`; the event when one is already active."""
        self._holders.setdefault(key, set()).add(who)
        return self._active.get(key)

    def _let_go(self, down: np.ndarray, kind: Kind, where: Where, who: str,
                now: float) -> list[Event]:
        out = []
        for i in down.tolist():
            key = (kind, where, i)
            holders = self._holders.get(key, set())
            holders.discard(who)
            event = self._active.get(key)
            if not holders and event is not None and event.event_id not in self._injected:
                out.append(self._close(key, now))
        return out

    def inject(self, kind: Kind, where: Where, index: int, now: float, *,
               evidence: list[str] | None = None, value: float = 0.0) -> Event:
        """Open an event by hand (operator, simulation); it stays until `clear`."""
        existing = self._active.get((kind, where, index))
        if existing is not None:
            return existing
        event = self._open(kind, where, index, now=now, value=value, evidence=evidence or [])
        self._injected.add(event.event_id)
        if self.journal is not None:
            self.journal.opened(SavedEvent(kind, where, index, event, True), self._next_id,
                                self._next_seq)
        return event

    def clear(self, event_id: str, now: float) -> Event | None:
        """Clear an active event by id; None when no such event is active."""
        for key, event in self._active.items():
            if event.event_id == event_id:
                return self._close(key, now)
        return None

    def active(self) -> list[Event]:
        return list(self._active.values())

    def cleared(self) -> list[Event]:
        return list(self._cleared)

    def event_nodes(self) -> np.ndarray:
        """N_eve: node indices with an active event."""
        return np.array(sorted({i for (_, w, i) in self._active if w == "node"}), dtype=np.int64)

    def event_links(self) -> np.ndarray:
        """L_eve: link indices with an active event."""
        return np.array(sorted({i for (_, w, i) in self._active if w == "link"}), dtype=np.int64)

    def events_on(self, where: Where, index: int) -> list[Event]:
        return [e for (_, w, i), e in self._active.items() if w == where and i == index]
