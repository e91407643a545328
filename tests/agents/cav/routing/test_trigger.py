"""Distance to the next junction on the field's routes, the S_thre trigger, and push decisions."""

from __future__ import annotations

import numpy as np
import pytest

from smdt.agents.cav.routing.geometry import build_geometry
from smdt.agents.cav.routing.trigger import RequestTrigger, judge
from smdt.config import s_thre
from smdt.waypoints import build_waypoints

ROUTE_1 = ["O2A", "A2B", "B2C", "C2E"]
ROUTE_2 = ["O2A", "A2D", "D2C", "C2E"]
S_THRE = s_thre(20 / 3.6)


def geometry(net, links, route_id="r", version=1):
    idx = np.array([net.link(e) for e in links])
    rows = build_waypoints(net, idx, start_offset=0.0, end_offset=float(net.link_length[idx[-1]]),
                           spacing_m=1.0, v_max_kmh=20.0).rows
    return build_geometry(net, route_id, version, links, rows[:, :2])


def test_distance_to_the_next_junction_along_route_1(field_net):
    g = geometry(field_net, ROUTE_1)
    assert g.junctions == ("A", "B", "C")
    o2a = field_net.link_shape(field_net.link("O2A"))
    start = g.locate(*o2a[0])
    assert start.link_index == 0
    assert start.junction == "A"
    assert start.to_junction_m == pytest.approx(field_net.link_length[field_net.link("O2A")],
                                                abs=1.0)
    p = o2a[-1] + np.array([0.0, -10.0])  # 10 m before the end of O2A
    near = g.locate(*p, s_hint=start.s)
    assert near.to_junction_m == pytest.approx(10.0, abs=0.2)
    assert near.lateral_m < 0.1
    a2b = field_net.link_shape(field_net.link("A2B"))
    on_a2b = g.locate(*(a2b[0] + (a2b[-1] - a2b[0]) * 0.5), s_hint=near.s)
    assert on_a2b.link_index == 1
    assert on_a2b.junction == "B"
    last = g.locate(*field_net.link_shape(field_net.link("C2E"))[-1])
    assert last.junction is None
    assert last.to_junction_m == np.inf


def test_the_hint_keeps_progress_from_jumping_to_another_part_of_the_route(field_net):
    g = geometry(field_net, ["O2A", "A2B", "B2A", "A2O"])  # out and back on the same road
    out = g.locate(-1.6, 40.0, s_hint=60.0)
    back = g.locate(1.6, 40.0, s_hint=g.length_m - 75.0)
    assert out.link_index == 1
    assert back.link_index == 2


def test_s_thre_fires_once_per_junction_within_the_distance(field_net):
    g = geometry(field_net, ROUTE_1)
    trigger = RequestTrigger(S_THRE)
    fired = []
    for s in np.arange(0.0, g.length_m, 0.25):  # driving along at 0.25 m per tick
        junction = trigger.check(g.progress(float(s)))
        if junction is not None:
            fired.append((junction, float(g.progress(float(s)).to_junction_m)))
    assert [j for j, _ in fired] == ["A", "B", "C"]
    assert all(S_THRE - 0.25 < d <= S_THRE for _, d in fired)
    assert pytest.approx(5.06, abs=0.01) == S_THRE


def test_a_pushed_route_applies_only_before_s_thre_of_where_it_diverges(field_net):
    g = geometry(field_net, ROUTE_1)
    a = g.junction_s[0]
    early = judge(g, g.progress(a - 20.0), ROUTE_2, S_THRE)
    assert early.apply
    assert early.junction == "A"
    late = judge(g, g.progress(a - 3.0), ROUTE_2, S_THRE)
    assert not late.apply
    assert "too late" in late.reason
    assert late.distance_m == pytest.approx(3.0, abs=1e-6)
    # the reply to the CAV's own S_thre request only has to come before the junction
    assert judge(g, g.progress(a - 3.0), ROUTE_2, 0.0).apply
    assert not judge(g, g.progress(a + 1.0), ROUTE_2, 0.0).apply


def test_push_decisions_for_same_extended_and_foreign_routes(field_net):
    g = geometry(field_net, ROUTE_1)
    p = g.progress(10.0)
    assert judge(g, p, ROUTE_1, S_THRE).reason == "same links as the current route"
    on_b2c = g.progress(float(g.junction_s[1]) + 5.0)
    later = judge(g, on_b2c, ["A2B", "B2C", "C2D", "D2A"], S_THRE)
    assert later.apply
    assert later.junction == "C"
    foreign = judge(g, on_b2c, ["A2D", "D2C", "C2E"], S_THRE)
    assert not foreign.apply
    assert "does not contain 'B2C'" in foreign.reason
    assert judge(None, None, ROUTE_2, S_THRE).apply
