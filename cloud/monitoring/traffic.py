"""Traffic state per link: count, density, mean speed, observed flag and journey time (eqs. 1-3).

Journey time follows Greenshields, t_jry = s / max(v_free (1 - k/k_max), min(floor, v_free)):
the floor keeps a jammed link finite (blocking is the planner's job, not the traffic model's).

Unobserved links (no RSU covers them and no reporting CAV is near, within observed_ttl_s) keep
their last observed density, decaying exponentially to zero (free flow) with time constant
observed_ttl_s: a jam seen a moment ago is still believed, an old one fades. Vehicles that are
seen on an unobserved link anyway (a CAV's own pose, an RSU's far detections) still count:
the estimate is the larger of the decayed density and what is seen now.
"""

from __future__ import annotations

import numpy as np


def journey_time(
    length: np.ndarray,
    v_free: np.ndarray,
    density: np.ndarray,
    k_max: np.ndarray,
    floor_speed: float,
) -> np.ndarray:
    """Greenshields journey time (s) per link; never above s / floor, never below s / v_free."""
    length = np.asarray(length, dtype=np.float64)
    v_free = np.asarray(v_free, dtype=np.float64)
    k_max = np.asarray(k_max, dtype=np.float64)
    ratio = np.divide(density, k_max, out=np.zeros(np.broadcast(density, k_max).shape),
                      where=k_max > 0)
    speed = v_free * (1.0 - np.clip(ratio, 0.0, 1.0))
    speed = np.maximum(speed, np.minimum(floor_speed, v_free))
    return np.divide(length, speed, out=np.zeros_like(speed), where=speed > 0)


class TrafficState:
    """Per-link traffic of the DT, updated once per engine step from map-matched vehicles."""

    def __init__(
        self,
        length: np.ndarray,
        v_free: np.ndarray,
        k_max: np.ndarray,
        *,
        floor_speed: float,
        observed_ttl_s: float,
    ) -> None:
        self.length = np.asarray(length, dtype=np.float64)
        self.v_free = np.asarray(v_free, dtype=np.float64)
        self.k_max = np.asarray(k_max, dtype=np.float64)
        self.floor_speed = floor_speed
        self.tau = observed_ttl_s
        n = self.length.size
        self.count = np.zeros(n, dtype=np.int64)
        self.mean_speed = np.zeros(n)
        self.density = np.zeros(n)  # the estimate used for t_jry (veh/m)
        self.observed = np.zeros(n, dtype=bool)
        self._last_density = np.zeros(n)
        self._last_seen = np.full(n, -np.inf)
        self.t_free = journey_time(self.length, self.v_free, np.zeros(n), self.k_max, floor_speed)
        self.t_jry = self.t_free.copy()

    @property
    def n_links(self) -> int:
        return self.length.size

    def update(self, now: float, link: np.ndarray, speed: np.ndarray,
               observed: np.ndarray) -> None:
        """`link`/`speed`: one entry per vehicle (link -1: off the network); `observed`: per
        link, whether a sensor covers it now."""
        link = np.asarray(link, dtype=np.int64)
        on = link >= 0
        n = self.n_links
        count = np.bincount(link[on], minlength=n)
        speed_sum = np.bincount(link[on], weights=np.asarray(speed, dtype=np.float64)[on],
                                minlength=n)
        self.count = count
        self.mean_speed = np.divide(speed_sum, count, out=np.zeros(n), where=count > 0)
        seen = np.divide(count, self.length, out=np.zeros(n), where=self.length > 0)
        self.observed = np.asarray(observed, dtype=bool)
        self._last_density = np.where(self.observed, seen, self._last_density)
        self._last_seen = np.where(self.observed, now, self._last_seen)
        age = np.maximum(now - self._last_seen, 0.0)
        decayed = self._last_density * np.exp(-age / self.tau)
        self.density = np.where(self.observed, seen, np.maximum(decayed, seen))
        self.t_jry = journey_time(self.length, self.v_free, self.density, self.k_max,
                                  self.floor_speed)
