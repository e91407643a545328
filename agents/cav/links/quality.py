"""Quality of one radio link from its probe results, mwan3-style: RTT, loss window, up/down counts.

Pure: `LinkTracker.record` takes the probe's send time, its RTT (None = lost) and the time now.
- UP -> DOWN after `down_count` consecutive bad probes; a probe is bad when it was lost, or the
  window's mean RTT exceeds `failure_latency_ms`, or the window's loss exceeds `failure_loss_pct`.
- DOWN -> UP after `up_count` consecutive good probes (answered within `recovery_latency_ms`);
  the window then restarts from those probes, so the outage's losses do not pull it down again
  (the same when a new link comes up).
- *clean* (what the policy needs before it moves traffic onto a link): UP and, for `up_count`
  consecutive probes, mean RTT <= `recovery_latency_ms` and loss <= `recovery_loss_pct`.
  *degraded*: for `down_count` consecutive probes, one of those two limits was exceeded.
A new tracker knows nothing: its first good probe brings it up, `down_count` losses take it down.
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass

from smdt.config import LinkConfig


@dataclass(frozen=True)
class LinkThresholds:
    failure_latency_ms: float = 1000.0
    failure_loss_pct: float = 40.0
    recovery_latency_ms: float = 500.0
    recovery_loss_pct: float = 10.0
    down_count: int = 3
    up_count: int = 5
    window: int = 10

    @classmethod
    def of(cls, cfg: LinkConfig) -> LinkThresholds:
        return cls(cfg.failure_latency_ms, cfg.failure_loss_pct, cfg.recovery_latency_ms,
                   cfg.recovery_loss_pct, cfg.down_count, cfg.up_count, cfg.window)


@dataclass(frozen=True)
class LinkStatus:
    """A snapshot of one link, as the policy and the metrics see it."""

    name: str
    priority: int
    up: bool = False
    known: bool = False  # False until the first state decision
    rtt_ms: float = math.nan  # mean RTT of the answered probes in the window
    last_rtt_ms: float = math.nan
    loss_pct: float = 0.0
    probes: int = 0
    good_streak: int = 0
    bad_streak: int = 0
    clean: bool = False
    degraded: bool = False
    changed_at: float = 0.0  # when `up` last changed
    last_ok_sent_at: float = -math.inf  # send time of the newest answered probe


class LinkTracker:
    """Folds probe results into a `LinkStatus` for one link."""

    def __init__(self, name: str, priority: int, thresholds: LinkThresholds | None = None) -> None:
        self.t = thresholds or LinkThresholds()
        self._window: deque[float | None] = deque(maxlen=self.t.window)
        self._clean_streak = 0
        self._dirty_streak = 0
        self.status = LinkStatus(name=name, priority=priority)

    def record(self, sent_at: float, rtt_ms: float | None, now: float) -> LinkStatus:
        """Fold in one probe result and return the new status."""
        st, t = self.status, self.t
        ok = rtt_ms is not None and math.isfinite(rtt_ms) and rtt_ms >= 0
        self._window.append(rtt_ms if ok else None)
        rtt_avg, loss = self._stats()
        up, known, changed_at = st.up, st.known, st.changed_at
        good = ok and rtt_ms is not None and rtt_ms <= t.recovery_latency_ms
        bad = not ok or rtt_avg > t.failure_latency_ms or loss > t.failure_loss_pct
        good_streak = st.good_streak + 1 if good else 0
        bad_streak = st.bad_streak + 1 if bad else 0
        if up and bad_streak >= t.down_count:
            up, known, changed_at = False, True, now
        elif not up and (good_streak >= t.up_count or (good and not known)):
            up, known, changed_at = True, True, now
            self._restart_window(good_streak)
            rtt_avg, loss = self._stats()
            bad_streak = 0
        elif not up and bad_streak >= t.down_count:
            known = True
        within = (not math.isnan(rtt_avg) and rtt_avg <= t.recovery_latency_ms
                  and loss <= t.recovery_loss_pct)
        self._clean_streak = self._clean_streak + 1 if within and ok else 0
        self._dirty_streak = 0 if within else self._dirty_streak + 1
        self.status = LinkStatus(
            name=st.name, priority=st.priority, up=up, known=known, rtt_ms=rtt_avg,
            last_rtt_ms=rtt_ms if ok and rtt_ms is not None else math.nan, loss_pct=loss,
            probes=st.probes + 1, good_streak=good_streak, bad_streak=bad_streak,
            clean=up and self._clean_streak >= t.up_count,
            degraded=up and self._dirty_streak >= t.down_count,
            changed_at=changed_at,
            last_ok_sent_at=max(st.last_ok_sent_at, sent_at) if ok else st.last_ok_sent_at,
        )
        return self.status

    def _stats(self) -> tuple[float, float]:
        answered = [r for r in self._window if r is not None]
        rtt = sum(answered) / len(answered) if answered else math.nan
        loss = 100.0 * (len(self._window) - len(answered)) / len(self._window)
        return rtt, loss

    def _restart_window(self, keep: int) -> None:
        recent = list(self._window)[-keep:]
        self._window.clear()
        self._window.extend(recent)
