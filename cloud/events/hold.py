"""Events stay open while nobody can see their place: absence of evidence is not evidence of
absence.

An event clears once its condition has been absent for event_clear_s. On a link or junction
that no RSU and no reporting CAV observes, nothing is seen at all, so the condition reads as
absent and an accident a passing CAV reported would clear as soon as that CAV drove on. With
`hold_s` > 0, an active event's condition is held true while its place is unobserved, for at
most `hold_s` since the place was last observed; observed places clear as before. hold_s = 0
keeps the plain hysteresis.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from smdt.cloud.events.book import Conditions, EventBook
from smdt.cloud.monitoring.observation import Observed
from smdt.cloud.twin_config import EngineConfig
from smdt.roadnet.net import RoadNet


class EventHold:
    """Remembers when each link and junction was last observed; holds unobserved events."""

    def __init__(self, net: RoadNet, config: EngineConfig) -> None:
        self.net, self.hold_s = net, config.event_hold_s
        self.link_seen = np.full(net.n_links, -np.inf)
        self.node_seen = np.full(net.n_nodes, -np.inf)

    def apply(self, cond: Conditions, book: EventBook, now: float,
              observed: Observed) -> Conditions:
        """`cond` with the condition of every held event set (a no-op for hold_s = 0)."""
        link_observed, node_observed = observed.links, observed.nodes
        self.link_seen[link_observed] = now
        self.node_seen[node_observed] = now
        if self.hold_s <= 0 or not book.active():
            return cond
        gathering, slow_link, slow_node = (cond.gathering.copy(), cond.slow_link.copy(),
                                           cond.slow_node.copy())
        held_rules = np.zeros(self.net.n_links, dtype=bool)
        for ev in book.active():
            node = ev.where == "node"
            i = self.net.node(ev.element) if node else self.net.link(ev.element)
            seen, last = ((node_observed[i], self.node_seen[i]) if node
                          else (link_observed[i], self.link_seen[i]))
            if seen or now - last > self.hold_s:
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
