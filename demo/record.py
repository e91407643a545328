"""What the demo world saw happen in one case, written as JSON for the report: each CAV's
track, the paths its Autoware loaded, where it stopped, when it left and arrived."""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import Any

TRACK_EVERY_S = 0.25


@dataclass
class WorldRecord:
    case: int
    tracks: dict[str, list[list[float | str]]] = field(default_factory=dict)
    loads: dict[str, list[dict[str, Any]]] = field(default_factory=dict)
    driven: dict[str, list[str]] = field(default_factory=dict)
    stops: dict[str, dict[str, float]] = field(default_factory=dict)
    departed: dict[str, float] = field(default_factory=dict)
    arrived: dict[str, float] = field(default_factory=dict)
    pedestrians: list[list[float]] = field(default_factory=list)
    parked: list[list[float]] = field(default_factory=list)
    lidars: dict[str, dict[str, float]] = field(default_factory=dict)
    overruns: int = 0
    timeout: bool = False

    def track(self, vid: str, t: float, xy: tuple[float, float], road: str, speed: float) -> None:
        rows = self.tracks.setdefault(vid, [])
        if not rows or t - float(rows[-1][0]) >= TRACK_EVERY_S:
            rows.append([round(t, 2), round(xy[0], 2), round(xy[1], 2), road, round(speed, 2)])
        if not road.startswith(":"):
            seq = self.driven.setdefault(vid, [])
            if not seq or seq[-1] != road:
                seq.append(road)

    def load(self, vid: str, t: float | None, edges: list[str]) -> None:
        self.loads.setdefault(vid, []).append({"t": None if t is None else round(t, 2),
                                               "wall": time.time(), "edges": edges})

    def as_dict(self) -> dict[str, Any]:
        return dict(vars(self))
