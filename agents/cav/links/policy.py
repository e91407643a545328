"""Which radio carries the traffic: a pure choice by priority and quality, with hysteresis.

- No link up: none (the caller queues, and goes standalone after a while).
- The active link went down: the best-priority link that is up, clean ones first.
- The active link is up: it stays, unless a better-priority link is *clean* (good for
  `up_count` probes in a row: a link that just returned does not take the traffic back at
  once), or the active link is *degraded* (out of the recovery limits for `down_count` probes)
  and another link is clean. Both need several probes in a row, so a flapping link never
  makes the choice oscillate.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from smdt.agents.cav.links.quality import LinkStatus


@dataclass(frozen=True)
class Choice:
    active: str | None
    reason: str

    def changed(self, previous: str | None) -> bool:
        return self.active != previous


def _rank(link: LinkStatus) -> tuple[int, str]:
    return (link.priority, link.name)


def choose(links: Sequence[LinkStatus], current: str | None) -> Choice:
    """The link to use now, given every link's status and the link in use (None: none)."""
    up = sorted((link for link in links if link.up), key=_rank)
    if not up:
        return Choice(None, "no link up")
    clean = [link for link in up if link.clean]
    active = next((link for link in up if link.name == current), None)
    if active is None:
        best = clean[0] if clean else up[0]
        why = "no link was active" if current is None else f"{current} is down"
        return Choice(best.name, f"{why}; {best.name} is the best link up")
    better = [link for link in clean if _rank(link) < _rank(active)]
    if better:
        return Choice(better[0].name, f"{better[0].name} has better priority and is clean")
    if active.degraded and clean and not active.clean:
        return Choice(clean[0].name, f"{active.name} is degraded; {clean[0].name} is clean")
    return Choice(active.name, "keep")
