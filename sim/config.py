"""Simulation setup YAML (deploy/sim/*.yaml): pydantic models for the large-scale SUMO evaluation.

Unknown keys are errors, relative paths resolve against the YAML's folder, and every problem is
reported with its path (``events.duration_s: ...``), as for deployments (smdt.config).
"""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Literal

from pydantic import Field, model_validator
from typing_extensions import Self

from smdt.config import (
    Model,
    NetId,
    NonNeg,
    Positive,
    RelPath,
    Thresholds,
    load_model,
    parse_model,
)
from smdt.errors import ConfigError

Count = Annotated[int, Field(ge=0, le=100_000)]
Share = Annotated[float, Field(ge=0, le=1)]
Mode = Literal["dt", "static", "rerouting"]
Sensing = Literal["rsu+cav", "full"]


def _ordered(pair: tuple[float, float], what: str) -> None:
    if pair[0] > pair[1]:
        raise ValueError(f"{what}: the range [{pair[0]}, {pair[1]}] is reversed")


class NetworkSpec(Model):
    net: RelPath
    jam_density_per_lane: Annotated[float, Field(gt=0, le=1)] = 1 / 7.5  # veh/m per lane


class DemandSpec(Model):
    """Random OD trips: departures uniform over [0, duration_s), origins and destinations on
    drivable edges with a route between them at least min_trip_m long."""

    vehicles: Count = 300
    duration_s: Positive = 600.0
    min_trip_m: NonNeg = 300.0
    end_s: Positive = 1800.0  # the run stops here; vehicles still driving count as unfinished

    @model_validator(mode="after")
    def _end_after_duration(self) -> Self:
        if self.end_s < self.duration_s:
            raise ValueError("end_s: must not be before duration_s")
        return self


class GatheringSpec(Model):
    pedestrians: Annotated[int, Field(ge=1, le=500)] = 12
    radius_m: Positive = 8.0  # pedestrians stand within this radius of the junction centre
    walking_pace_mps: Positive = 1.4  # vehicles cross the junction at this speed meanwhile
    drift_mps: NonNeg = 0.3  # pedestrians mill about at up to this speed
    min_legs: Annotated[int, Field(ge=1, le=16)] = 3  # only junctions with this many roads


class AccidentSpec(Model):
    min_link_m: Positive = 40.0  # links shorter than this get no accident
    position: tuple[Share, Share] = (0.3, 0.7)  # where along the link, as shares of its length

    @model_validator(mode="after")
    def _range(self) -> Self:
        _ordered(self.position, "position")
        return self


class EventSpec(Model):
    """Events at random places and times. `placement: traffic` draws a place with chance in
    proportion to how many free-flow routes of random OD pairs use it (events happen where
    people and vehicles are); `uniform` gives every eligible link or junction the same chance."""

    count: Annotated[int, Field(ge=0, le=1000)] = 5
    placement: Literal["traffic", "uniform"] = "traffic"
    accident_share: Share = 0.5  # the rest are pedestrian gatherings
    start_s: tuple[NonNeg, NonNeg] = (30.0, 450.0)
    duration_s: tuple[Positive, Positive] = (120.0, 300.0)
    gathering: GatheringSpec = GatheringSpec()
    accident: AccidentSpec = AccidentSpec()

    @model_validator(mode="after")
    def _ranges(self) -> Self:
        _ordered(self.start_s, "start_s")
        _ordered(self.duration_s, "duration_s")
        return self


class SensingSpec(Model):
    """What the cloud sees: RSUs at intersections and CAV users' onboard sensors, or the truth."""

    mode: Sensing = "rsu+cav"
    rsu_nodes: list[NetId] | None = None  # explicit RSU junctions, else the busiest share
    rsu_share: Share = 0.2
    rsu_range_m: Positive = 50.0
    cav_range_m: Positive = 50.0
    noise_m: NonNeg = 0.3  # standard deviation of each reported coordinate
    dropout: Annotated[float, Field(ge=0, lt=1)] = 0.05  # chance that a detection is missed


class CloudSpec(Model):
    thresholds: Thresholds = Thresholds()
    a_comfy_mps2: Positive = 3.048
    event_hold_s: NonNeg = 0.0  # keep events open this long while nobody observes their place
    replan_slices: Annotated[int, Field(ge=1, le=64)] = 1  # as cloud.replan_slices
    queue_fade_s: Positive | None = None  # as cloud.queue_fade_s
    field_rules: bool = True  # the detection rules of cloud/events/rules.py (off: the paper's)


class ReroutingSpec(Model):
    """SUMO's rerouting device for the baseline (--device.rerouting.*)."""

    period_s: Positive = 30.0
    adaptation_interval_s: Positive = 1.0
    adaptation_steps: Annotated[int, Field(ge=1, le=10_000)] = 30
    pre_period_s: NonNeg = 0.0


class SumoSpec(Model):
    step_s: Positive = 1.0  # Table VI's sampling time
    time_to_teleport_s: float = 600.0  # longer than any event: a queue behind an accident waits


class FullSensingPoints(Model):
    """Sweep points that also run the `full` sensing ablation."""

    cav_users: tuple[Count, ...] = (10, 50, 100)
    events: tuple[Count, ...] = (0, 5, 10)


class SweepSpec(Model):
    """Fig. 10: (a, c) CAV users at `events_at` events; (b, d) events at `users_at` CAV users."""

    cav_users: Annotated[tuple[Count, ...], Field(min_length=1)] = tuple(range(10, 101, 10))
    events_at: Count = 5
    events: Annotated[tuple[Count, ...], Field(min_length=1)] = tuple(range(11))
    users_at: Count = 50
    seeds: Annotated[int, Field(ge=1, le=1000)] = 5
    modes: Annotated[tuple[Mode, ...], Field(min_length=1)] = ("dt", "static", "rerouting")
    full_sensing: FullSensingPoints = FullSensingPoints()


class SimConfig(Model):
    name: str = "sim"
    seed: int = 0
    network: NetworkSpec
    demand: DemandSpec = DemandSpec()
    cav_users: Count = 50
    events: EventSpec = EventSpec()
    sensing: SensingSpec = SensingSpec()
    cloud: CloudSpec = CloudSpec()
    rerouting: ReroutingSpec = ReroutingSpec()
    sumo: SumoSpec = SumoSpec()
    sweep: SweepSpec = SweepSpec()

    @model_validator(mode="after")
    def _users_fit(self) -> Self:
        if self.cav_users > self.demand.vehicles:
            raise ValueError(f"cav_users: {self.cav_users} is more than the "
                             f"{self.demand.vehicles} vehicles of the demand")
        return self

    def with_run(self, *, net: Path | None = None, cav_users: int | None = None,
                 events: int | None = None, seed: int | None = None,
                 sensing: Sensing | None = None, field_rules: bool | None = None
                 ) -> SimConfig:
        """A copy for one run, with the command line's overrides applied (and re-validated)."""
        data = self.model_dump()
        if net is not None:
            data["network"]["net"] = Path(net).resolve()
        if cav_users is not None:
            data["cav_users"] = cav_users
        if events is not None:
            data["events"]["count"] = events
        if seed is not None:
            data["seed"] = seed
        if sensing is not None:
            data["sensing"]["mode"] = sensing
        if field_rules is not None:
            data["cloud"]["field_rules"] = field_rules
        return parse_sim_config(data, "<command line>")


def users_for_share(share: float, vehicles: int) -> int:
    """CAV users for a share of the vehicles (--cav-share), e.g. 0.167 of 300 -> 50."""
    if not 0 <= share <= 1:
        raise ConfigError("<command line>", [("cav_share", f"{share} is not in [0, 1]")])
    return round(share * vehicles)


def parse_sim_config(data: object, file: str = "<memory>", base_dir: Path | None = None
                     ) -> SimConfig:
    return parse_model(SimConfig, data, file, base_dir)


def load_sim_config(path: str | Path) -> SimConfig:
    """Read and validate a simulation YAML; raises ConfigError listing every problem."""
    path = Path(path)
    config = load_model(SimConfig, path)
    if not config.network.net.is_file():
        raise ConfigError(str(path), [("network.net", f"no such file: {config.network.net}")])
    return config
