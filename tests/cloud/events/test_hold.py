"""The event hold on the field network: an event whose place nobody observes stays open, up
to hold_s; a glimpse of the place without the event (shorter than event_clear_s) ends the
hold, so the event clears instead of being renewed by every pass."""

from __future__ import annotations

import dataclasses

import numpy as np

from smdt.cloud.events.book import Conditions, EventBook
from smdt.cloud.events.hold import EventHold
from smdt.cloud.events.rules import STOPPED, Finding
from smdt.cloud.monitoring.observation import Observed
from smdt.cloud.twin_config import EngineConfig
from smdt.config import Thresholds
from smdt.roadnet.net import RoadNet

TH = Thresholds(event_open_s=1.0, event_clear_s=10.0)


def crowd_at(net: RoadNet, node: int, present: bool) -> Conditions:
    gathering = np.zeros(net.n_nodes, dtype=bool)
    gathering[node] = present
    zn, zl = np.zeros(net.n_nodes), np.zeros(net.n_links)
    return Conditions(gathering=gathering, ped_density=zn, slow_link=np.zeros(net.n_links, bool),
                      link_speed=zl, slow_node=np.zeros(net.n_nodes, bool), node_speed=zn)


def view(net: RoadNet, node: int, seen: bool) -> Observed:
    nodes = np.zeros(net.n_nodes, dtype=bool)
    nodes[node] = seen
    return Observed(np.zeros(net.n_links, dtype=bool), nodes)


class Rig:
    def __init__(self, net: RoadNet, hold_s: float = 300.0) -> None:
        self.net = net
        self.book = EventBook(net.node_ids, net.link_ids, net.node_xy,
                              np.zeros((net.n_links, 2)), TH)
        self.hold = EventHold(net, EngineConfig(thresholds=TH, event_hold_s=hold_s))
        self.node = net.node("B")
        self.cleared_at: float | None = None

    def step(self, now: float, *, seen: bool, present: bool) -> None:
        cond = self.hold.apply(crowd_at(self.net, self.node, present and seen), self.book, now,
                               view(self.net, self.node, seen))
        _, cleared = self.book.update(cond, now, lambda *_: ["cav-1"])
        if cleared:
            self.cleared_at = now

    def open_now(self) -> bool:
        return bool(self.book.active())


def seen_then_unobserved(rig: Rig) -> None:
    for t in range(3):  # a CAV passes and sees the crowd: the event opens
        rig.step(float(t), seen=True, present=True)
    assert rig.open_now()
    for t in range(3, 100):
        rig.step(float(t), seen=False, present=False)


def test_an_unobserved_event_is_held_until_hold_s(field_net: RoadNet) -> None:
    rig = Rig(field_net, hold_s=150.0)
    seen_then_unobserved(rig)
    assert rig.open_now()
    for t in range(100, 170):
        rig.step(float(t), seen=False, present=False)
    # last observed at 2 s: held to 152 s, then absent for event_clear_s
    assert rig.cleared_at == 163.0


def test_a_short_glimpse_without_the_crowd_ends_the_hold(field_net: RoadNet) -> None:
    rig = Rig(field_net)
    seen_then_unobserved(rig)
    for t in range(100, 104):  # another CAV passes: 4 s of the junction, nobody there
        rig.step(float(t), seen=True, present=False)
    for t in range(104, 130):
        rig.step(float(t), seen=False, present=False)
    assert rig.cleared_at == 110.0  # absent since 100, for event_clear_s


def test_a_glimpse_with_the_crowd_renews_the_hold(field_net: RoadNet) -> None:
    rig = Rig(field_net)
    seen_then_unobserved(rig)
    for t in range(100, 104):
        rig.step(float(t), seen=True, present=True)
    for t in range(104, 200):
        rig.step(float(t), seen=False, present=False)
    assert rig.open_now()


def test_a_rule_event_on_a_link_is_held_and_released_the_same_way(field_net: RoadNet) -> None:
    net = field_net
    link = net.link("A2B")
    book = EventBook(net.node_ids, net.link_ids, net.node_xy, np.zeros((net.n_links, 2)), TH)
    hold = EventHold(net, EngineConfig(thresholds=TH, event_hold_s=300.0))
    none = np.zeros(net.n_nodes, bool)

    def step(now: float, *, seen: bool, standing: bool) -> tuple[list, list]:
        links = np.zeros(net.n_links, bool)
        links[link] = seen
        found = (Finding(STOPPED, link, 0.7, 12.0, (5,), ("cav-1",)),) if standing else ()
        cond = dataclasses.replace(crowd_at(net, 0, False), findings=found)
        cond = hold.apply(cond, book, now, Observed(links, none))
        return book.update(cond, now, lambda *_: [])

    opened, _ = step(0.0, seen=True, standing=True)
    assert opened == []  # rules events open after event_open_s
    opened, _ = step(1.0, seen=True, standing=True)
    (event,) = opened
    assert (event.rule, event.confidence, event.evidence) == (STOPPED, 0.7, ["cav-1"])
    for t in range(2, 60):  # the CAV drove on: held
        assert step(float(t), seen=False, standing=False)[1] == []
    step(60.0, seen=True, standing=False)  # a glimpse: nothing stands there
    cleared_at = None
    for t in range(61, 80):
        if step(float(t), seen=False, standing=False)[1]:
            cleared_at = t
    assert cleared_at == 70


def test_a_weak_finding_is_held_for_less(field_net: RoadNet) -> None:
    net = field_net
    link = net.link("A2B")
    none = np.zeros(net.n_nodes, bool)

    def cleared_after(confidence: float) -> float | None:
        book = EventBook(net.node_ids, net.link_ids, net.node_xy, np.zeros((net.n_links, 2)),
                         TH)
        hold = EventHold(net, EngineConfig(thresholds=TH, event_hold_s=200.0))
        for t in range(400):
            seen = t < 2
            links = np.zeros(net.n_links, bool)
            links[link] = seen
            found = (Finding(STOPPED, link, confidence, 6.0, (5,), ("cav-1",)),) if seen else ()
            cond = dataclasses.replace(crowd_at(net, 0, False), findings=found)
            cond = hold.apply(cond, book, float(t), Observed(links, none))
            if book.update(cond, float(t), lambda *_: [])[1]:
                return float(t)
        return None

    # last observed at 1 s; held for 200 s x confidence, then absent for event_clear_s
    assert cleared_after(1.0) == 212.0
    assert cleared_after(0.25) == 62.0
    assert cleared_after(0.1) == 62.0  # never less than a quarter of hold_s
