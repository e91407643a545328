"""The timing of one route service round, as the paper splits it (Section II-C, eq. 8):

    T_svc = T_local + T_exe + T_cloud + 2 T_V2C    <=    S_thre / v_free

measured from the moment the request was triggered to the moment Autoware confirmed the route.
`request_ms` is the HTTP round trip of the route request (cloud planning plus two V2C legs),
`cloud_ms` the planner's own time from the reply, `download_ms` the waypoint file's round trip.
The CAV makes two round trips (POST the request, GET the file its reply names), so its V2C
time `comm_ms` = request_ms - cloud_ms + download_ms spans four one-way legs where eq. (8)
counts two; `v2c_ms` is the one-way estimate comm_ms / 4. T_exe (`exe_ms`) is checking,
installing and loading the route on the vehicle.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass
from typing import Any


@dataclass
class ServiceTiming:
    reason: str  # s_thre, initial, resync, reroute_failed, manual, push
    link: str = ""
    junction: str = ""
    distance_m: float = math.nan  # to the junction when triggered
    triggered_at: float = 0.0  # wall clock
    local_ms: float = 0.0  # T_local: age of the pose the request carried
    request_ms: float = 0.0
    cloud_ms: float = 0.0  # T_cloud (planner time the cloud reported)
    download_ms: float = 0.0
    validate_ms: float = 0.0
    install_ms: float = 0.0
    load_ms: float = 0.0
    total_ms: float = 0.0  # trigger -> confirmed, wall clock
    budget_ms: float = math.inf
    route_id: str = ""
    version: int = 0
    outcome: str = ""  # applied, same, rejected, failed
    detail: str = ""

    @property
    def comm_ms(self) -> float:
        """Time on the radio: both round trips, without the planner's time."""
        return max(0.0, self.request_ms - self.cloud_ms) + self.download_ms

    @property
    def v2c_ms(self) -> float:
        """One-way V2C estimate (two round trips = four legs)."""
        return self.comm_ms / 4.0

    @property
    def exe_ms(self) -> float:
        return self.validate_ms + self.install_ms + self.load_ms

    @property
    def t_svc_ms(self) -> float:
        return self.local_ms + self.total_ms

    @property
    def within_budget(self) -> bool:
        return self.t_svc_ms <= self.budget_ms

    def as_dict(self) -> dict[str, Any]:
        out = asdict(self)
        out.update(comm_ms=self.comm_ms, v2c_ms=self.v2c_ms, exe_ms=self.exe_ms,
                   t_svc_ms=self.t_svc_ms,
                   within_budget=self.within_budget)
        return {k: (round(v, 3) if math.isfinite(v) else None) if isinstance(v, float) else v
                for k, v in out.items()}
