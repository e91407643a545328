"""When to ask for a route and whether a route from the cloud may still be applied. Pure.

- Request at S_thre: once per junction, when the distance to its intersection area first
  drops to S_thre = v_free² / (2 a_comfy) (paper eq. 5) while still ahead of it.
- A new route can only change what happens at junctions the vehicle has not reached. It is
  judged at the junction where it leaves the current route: a route the cloud *pushes* must
  arrive at least S_thre before that junction (the vehicle needs that distance to slow down
  and turn comfortably); the reply to the CAV's own S_thre request was asked for in time and
  only needs to arrive before the junction itself (T_svc <= S_thre / v_free is the budget).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from smdt.agents.cav.routing.geometry import Progress, RouteGeometry


@dataclass(frozen=True)
class Verdict:
    apply: bool
    reason: str
    junction: str | None = None
    distance_m: float = float("inf")


class RequestTrigger:
    """Remembers which junctions it already asked about (by junction id)."""

    def __init__(self, s_thre_m: float) -> None:
        self.s_thre_m = s_thre_m
        self._asked: set[str] = set()

    def check(self, progress: Progress) -> str | None:
        """The junction to ask about now, or None."""
        j = progress.junction
        if j is None or j in self._asked:
            return None
        if 0.0 < progress.to_junction_m <= self.s_thre_m:
            self._asked.add(j)
            return j
        return None

    def passed(self, junction: str) -> None:
        """Forget a junction once behind the vehicle (a route may come back to it)."""
        self._asked.discard(junction)


def judge(current: RouteGeometry | None, progress: Progress | None, new_links: Sequence[str],
          min_distance_m: float) -> Verdict:
    """May a route with links `new_links` replace `current` at `progress`?"""
    if current is None or progress is None:
        return Verdict(True, "no route being driven")
    here = current.links[progress.link_index]
    if here not in new_links:
        return Verdict(False, f"the new route does not contain {here!r}, where the vehicle is")
    j = list(new_links).index(here)
    old_rest, new_rest = current.links[progress.link_index:], tuple(new_links[j:])
    k = next((i for i, (a, b) in enumerate(zip(old_rest, new_rest, strict=False)) if a != b),
             None)
    if k is None:
        if len(old_rest) == len(new_rest):
            return Verdict(True, "same links as the current route")
        if len(new_rest) < len(old_rest):
            return Verdict(True, "ends on a link of the current route")
        # the old route ends on its destination link: there is no junction to turn at
        return Verdict(True, "extends the current route beyond its destination")
    junction_index = progress.link_index + k - 1
    junction = current.junctions[junction_index]
    distance = float(current.junction_s[junction_index] - progress.s)
    if distance >= min_distance_m and distance > 0:
        return Verdict(True, f"leaves the current route at {junction} in {distance:.1f} m",
                       junction, distance)
    return Verdict(False, f"too late: leaves the current route at {junction} in {distance:.1f} m"
                   f" (needs {min_distance_m:.2f} m)", junction, distance)
