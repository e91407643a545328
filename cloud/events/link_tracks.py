"""Vehicles followed along links from step to step (one dimension: link and offset), for the
flow rule: where a vehicle was last seen before it left the sensors' view, and where a vehicle
was first seen.

The fused DT objects do not serve for this: a report is gated against an object moved by at
most fusion_window_s of its velocity, so at 1 s steps a car at 11 m/s gets a new id each step.
Here each vehicle of the last steps is predicted along its link (offset + speed x elapsed) and
the nearest vehicle of this step on the same link within the gate takes it; a vehicle not seen
coasts for up to `coast_s` (a missed detection) before it counts as lost.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Sightings:
    """Vehicles lost (last seen) or found (first seen) this step."""

    link: np.ndarray  # (n,) int64
    offset: np.ndarray  # (n,) m: where last (first) seen
    speed: np.ndarray  # (n,) m/s then
    t: np.ndarray  # (n,) when


def _empty() -> Sightings:
    return Sightings(np.zeros(0, np.int64), np.zeros(0), np.zeros(0), np.zeros(0))


class LinkTracks:
    """Greedy nearest-neighbour tracks along links."""

    def __init__(self, gate_m: float = 4.0, gate_share: float = 0.5, coast_s: float = 2.0
                 ) -> None:
        self.gate_m, self.gate_share, self.coast_s = gate_m, gate_share, coast_s
        self.link = np.zeros(0, np.int64)
        self.offset = np.zeros(0)
        self.speed = np.zeros(0)
        self.seen = np.zeros(0)

    def step(self, now: float, link: np.ndarray, offset: np.ndarray, speed: np.ndarray
             ) -> tuple[Sightings, Sightings]:
        """This step's vehicles on links (link >= 0); returns (lost, found)."""
        on = np.asarray(link) >= 0
        link, offset, speed = (np.asarray(link, np.int64)[on], np.asarray(offset, float)[on],
                               np.asarray(speed, float)[on])
        dt = now - self.seen
        pred = self.offset + self.speed * dt
        gate = self.gate_m + self.gate_share * self.speed * dt
        # every (track, vehicle) pair on one link within the track's gate, nearest first
        same = self.link[:, None] == link[None, :]
        dist = np.abs(pred[:, None] - offset[None, :])
        ok = same & (dist <= gate[:, None])
        tr, ve = np.nonzero(ok)
        order = np.argsort(dist[tr, ve], kind="stable")
        taken_t = np.zeros(self.link.size, bool)
        taken_v = np.zeros(link.size, bool)
        for a, b in zip(tr[order].tolist(), ve[order].tolist(), strict=True):
            if not taken_t[a] and not taken_v[b]:
                taken_t[a] = taken_v[b] = True
                self.offset[a], self.speed[a], self.seen[a] = offset[b], speed[b], now
        expired = ~taken_t & (now - self.seen > self.coast_s)
        lost = Sightings(self.link[expired], self.offset[expired], self.speed[expired],
                         self.seen[expired]) if expired.any() else _empty()
        keep = ~expired
        new = ~taken_v
        found = Sightings(link[new], offset[new], speed[new], np.full(int(new.sum()), now))
        self.link = np.concatenate([self.link[keep], link[new]])
        self.offset = np.concatenate([self.offset[keep], offset[new]])
        self.speed = np.concatenate([self.speed[keep], speed[new]])
        self.seen = np.concatenate([self.seen[keep], found.t])
        return lost, found
