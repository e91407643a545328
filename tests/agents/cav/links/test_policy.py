"""Link tracking and the link policy: outage, flapping, slow degradation, priority return."""

from __future__ import annotations

import itertools
import math

from hypothesis import given, settings
from hypothesis import strategies as st

from smdt.agents.cav.links.policy import choose
from smdt.agents.cav.links.quality import LinkThresholds, LinkTracker

DT = 0.1  # s between probes
T = LinkThresholds()  # mwan3-like: fail 1000 ms / 40 %, recover 500 ms / 10 %, down 3, up 5


class Field:
    """Several links probed in lock-step; the policy runs after every round."""

    def __init__(self, *names: str) -> None:
        self.trackers = {n: LinkTracker(n, priority=i + 1, thresholds=T)
                         for i, n in enumerate(names)}
        self.active: str | None = None
        self.now = 0.0
        self.switches: list[tuple[float, str | None]] = []

    def round(self, **rtts: float | None) -> str | None:
        self.now += DT
        for name, tracker in self.trackers.items():
            tracker.record(self.now - DT, rtts.get(name, 20.0), self.now)
        choice = choose([t.status for t in self.trackers.values()], self.active)
        if choice.changed(self.active):
            self.switches.append((self.now, choice.active))
        self.active = choice.active
        return self.active


def test_first_answer_brings_a_new_link_up_and_outage_takes_it_down():
    link = LinkTracker("wimax", 1, T)
    assert not link.status.known
    assert link.record(0.0, 30.0, 0.03).up
    for i in range(T.down_count - 1):
        assert link.record(0.1 * (i + 1), None, 0.1 * (i + 1) + 0.5).up
    st_down = link.record(0.4, None, 0.9)
    assert not st_down.up
    assert st_down.changed_at == 0.9
    for i in range(T.up_count - 1):
        assert not link.record(1.0 + i * DT, 30.0, 1.03 + i * DT).up
    back = link.record(2.0, 30.0, 2.03)
    assert back.up
    # The window restarted from the recovery probes: the outage's losses are forgotten.
    assert back.loss_pct == 0.0
    assert back.rtt_ms == 30.0


def test_cut_active_link_switches_to_the_next_after_down_count():
    f = Field("wimax", "wifi", "mmwave")
    for _ in range(10):
        f.round()
    assert f.active == "wimax"
    rounds = 0
    while f.round(wimax=None) == "wimax":
        rounds += 1
    assert rounds == T.down_count - 1
    assert f.active == "wifi"


def test_flapping_link_does_not_make_the_choice_oscillate():
    f = Field("wimax", "wifi")
    for _ in range(10):
        f.round()
    for i in range(200):  # wimax answers every other probe
        f.round(wimax=20.0 if i % 2 else None)
    assert f.active == "wifi"
    assert [a for _, a in f.switches] == ["wimax", "wifi"]
    assert not f.trackers["wimax"].status.up


def test_intermittent_loss_below_the_failure_limit_keeps_the_link():
    f = Field("wimax", "wifi")
    for _ in range(10):
        f.round()
    for i in range(300):  # one probe in eight lost: 12.5 % < 40 %, never 3 in a row
        f.round(wimax=None if i % 8 == 0 else 25.0)
    assert [a for _, a in f.switches] == ["wimax"]
    assert f.trackers["wimax"].status.up


def test_heavy_loss_takes_the_link_down_even_without_three_losses_in_a_row():
    f = Field("wimax", "wifi")
    for _ in range(10):
        f.round()
    for i in range(40):  # two of three lost: 67 % loss, never three in a row
        f.round(wimax=25.0 if i % 3 == 0 else None)
    assert not f.trackers["wimax"].status.up
    assert f.active == "wifi"


def test_slow_degradation_moves_traffic_before_the_link_fails():
    f = Field("wimax", "wifi")
    for _ in range(10):
        f.round()
    timeline = []
    for i in range(120):  # wimax RTT ramps from 50 ms to 1550 ms
        rtt = 50.0 + 12.5 * i
        f.round(wimax=rtt)
        st_w = f.trackers["wimax"].status
        timeline.append((rtt, st_w.up, f.active))
    switch_rtt = next(rtt for rtt, _, active in timeline if active == "wifi")
    down_rtt = next(rtt for rtt, up, _ in timeline if not up)
    assert 500.0 < switch_rtt < 1000.0  # degraded (window mean > 500 ms), not yet failed
    assert down_rtt > 1000.0
    assert [a for _, a in f.switches] == ["wimax", "wifi"]


def test_better_priority_link_returns_only_after_staying_good():
    f = Field("wimax", "wifi")
    for _ in range(10):
        f.round()
    for _ in range(20):
        f.round(wimax=None)
    assert f.active == "wifi"
    came_up = None
    for i in range(30):
        rtt = None if i == 3 else 30.0  # one loss early in the return resets the count
        f.round(wimax=rtt)
        if came_up is None and f.trackers["wimax"].status.up:
            came_up = i
        if f.active == "wimax":
            back = i
            break
    else:
        raise AssertionError("traffic never returned to wimax")
    assert came_up == 3 + T.up_count
    # Up after up_count good probes, clean only after up_count more probes within the limits.
    assert back == came_up + T.up_count - 1
    assert [a for _, a in f.switches] == ["wimax", "wifi", "wimax"]


def test_all_down_gives_no_link_and_any_returning_link_is_used_at_once():
    f = Field("wimax", "wifi")
    for _ in range(10):
        f.round()
    for _ in range(10):
        f.round(wimax=None, wifi=None)
    assert f.active is None
    for _ in range(T.up_count):
        f.round(wimax=None, wifi=30.0)
    assert f.active == "wifi"


def test_probe_results_that_are_not_finite_count_as_lost():
    link = LinkTracker("wifi", 2, T)
    link.record(0.0, 10.0, 0.01)
    for i in range(T.down_count):
        link.record(0.1 * (i + 1), math.nan if i % 2 else -1.0, 0.1 * (i + 1))
    assert not link.status.up


@settings(max_examples=200, deadline=None)
@given(st.lists(st.one_of(st.none(), st.floats(0.0, 2000.0)), min_size=1, max_size=300))
def test_state_changes_are_separated_by_at_least_the_smaller_count(results):
    link = LinkTracker("wimax", 1, T)
    changes = []
    prev = link.status.up
    for i, rtt in enumerate(results):
        st_now = link.record(i * DT, rtt, i * DT + 0.05)
        if st_now.up != prev:
            changes.append(i)
        prev = st_now.up
    gaps = [b - a for a, b in itertools.pairwise(changes)]
    assert all(g >= min(T.up_count, T.down_count) for g in gaps)
