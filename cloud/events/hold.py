"""Events stay open while nobody can see their place: absence of evidence is not evidence of
absence. But seeing the place without the event is.

An event clears once its condition has been absent for event_clear_s. On a link or junction
that no RSU and no reporting CAV observes, nothing is seen at all, so the condition reads as
absent and an accident a passing CAV reported would clear as soon as that CAV drove on. With
`hold_s` > 0, an active event's condition is held true while its place is unobserved, for at
most `hold_s` since the place was last observed; observed places clear as before. hold_s = 0
keeps the plain hysteresis.

Weaker evidence is held for less: an event is held for hold_s times the confidence it opened
with (at least a quarter of hold_s), so a glimpse of a standing car expires sooner than a
queue an RSU watched form.

A hold ends as soon as the place is observed *without* the event's condition (a CAV passing a
junction that has no crowd any more, an RSU seeing the link flow): from then on the event is
not held, so its absence counts across the unobserved steps that follow and it clears after
event_clear_s, even when each pass observes the place for less than that. Were the hold
renewed by every pass, an event whose place is only glimpsed would stay open for ever.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from smdt.cloud.events.book import Conditions, EventBook
from smdt.cloud.monitoring.observation import Observed
from smdt.cloud.twin_config import EngineConfig
from smdt.messages import Event
from smdt.roadnet.net import RoadNet


class EventHold:
    """Remembers when each link and junction was last observed, and whether each active event
    was present then; holds unobserved events that were."""

    def __init__(self, net: RoadNet, config: EngineConfig) -> None:
        self.net, self.hold_s = net, config.event_hold_s
        self.link_seen = np.full(net.n_links, -np.inf)
        self.node_seen = np.full(net.n_nodes, -np.inf)
        self.present: dict[str, bool] = {}  # event id -> its condition at the last observation

    @staticmethod
    def _flag(cond: Conditions, ev: Event, i: int, rules: np.ndarray) -> bool:
        if ev.kind == "pedestrian_gathering":
            return bool(cond.gathering[i])
        if ev.where == "node":
            return bool(cond.slow_node[i])
        return bool(rules[i] if ev.rule else cond.slow_link[i])

    def apply(self, cond: Conditions, book: EventBook, now: float,
              observed: Observed) -> Conditions:
        """`cond` with the condition of every held event set (a no-op for hold_s = 0)."""
        link_observed, node_observed = observed.links, observed.nodes
        self.link_seen[link_observed] = now
        self.node_seen[node_observed] = now
        active = book.active()
        alive = {ev.event_id for ev in active}
        self.present = {k: v for k, v in self.present.items() if k in alive}
        if self.hold_s <= 0 or not active:
            return cond
        rules = cond.rule_links(self.net.n_links)
        gathering, slow_link, slow_node = (cond.gathering.copy(), cond.slow_link.copy(),
                                           cond.slow_node.copy())
        held_rules = np.zeros(self.net.n_links, dtype=bool)
        for ev in active:
            node = ev.where == "node"
            i = self.net.node(ev.element) if node else self.net.link(ev.element)
            seen, last = ((node_observed[i], self.node_seen[i]) if node
                          else (link_observed[i], self.link_seen[i]))
            if seen:
                self.present[ev.event_id] = self._flag(cond, ev, i, rules)
                continue
            # weaker evidence is held for less: hold_s scaled by the confidence it opened with
            limit = self.hold_s * min(max(ev.confidence, 0.25), 1.0)
            if now - last > limit or not self.present.get(ev.event_id, True):
                continue
            if ev.kind == "pedestrian_gathering":
                gathering[i] = True
            elif node:
                slow_node[i] = True
            elif ev.rule:
                held_rules[i] = True
            else:
                slow_link[i] = True
        return dataclasses.replace(cond, gathering=gathering, slow_link=slow_link,
                                   slow_node=slow_node, held_rules=held_rules)
