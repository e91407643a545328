"""The two proof-of-concept cases of the paper's Section IV as data: who stands where, who drives
when, what the field holds (a pedestrian gathering, a parked car) and what must come of it."""

from __future__ import annotations

from dataclasses import dataclass

PEDESTRIAN_SIZE = (0.5, 0.5, 1.7)  # m: length, width, height
CAR_SIZE = (4.5, 1.8, 1.5)  # m, every car of the demo (the cloud gives CAVs 4.5 x 1.8 too)


@dataclass(frozen=True)
class Start:
    """Where a vehicle waits when the case begins: an edge and the front bumper's offset (m)."""

    edge: str
    pos: float


@dataclass(frozen=True)
class CaseSpec:
    """One case. `lead` (if any) drives off at once; the `ego` vehicle drives off when the lead
    has stood still for `lead_wait_s` (or at `ego_depart_s` when there is no lead)."""

    number: int
    title: str
    starts: dict[str, Start]
    ego: str
    lead: str | None
    pedestrians: tuple[tuple[float, float], ...]  # map x, y of each standing pedestrian
    parked: tuple[Start, ...]  # cars standing on a lane, engine off
    expected_kind: str  # event the cloud must open
    expected_element: str  # junction or edge id of that event
    expected_source: str  # device that must be in the event's evidence
    expected_route: str  # route id (deployment routes) the ego must be given and drive
    ego_depart_s: float = 0.0
    lead_wait_s: float = 1.0
    timeout_s: float = 90.0
    laps: bool = False  # every CAV drives off at once and starts again where it began on arrival


# Route #1 runs A-B: five people stand on the A2B lane within 10 m of B (d > d_thre needs four
# within the gathering radius), ~75 m from rsu-1 and ~80 m from rsu-2 (range 40 m), so only a
# vehicle can see them. CAV #2 stands ahead of CAV #1 at the PoC origin.
CASE_1 = CaseSpec(
    number=1,
    title="Pedestrian gathering detected by CAV",
    starts={"cav-2": Start("O2A", 24.0), "cav-1": Start("O2A", 17.6)},
    ego="cav-1", lead="cav-2",
    pedestrians=((-1.0, 68.3), (-2.3, 69.0), (-0.6, 70.2), (-2.0, 71.0), (-1.4, 72.1)),
    parked=(),
    expected_kind="pedestrian_gathering", expected_element="B", expected_source="cav-2",
    expected_route="route-2",
)

# Route #2 runs A-D: a car stands on A2D 45 m from A, ~31 m from rsu-3 (and ~58 m from rsu-1).
# CAV #2 waits behind CAV #1 on the approach; CAV #1 drives off once the car has stood there
# long enough to be an accident (3 s below v_thre) with a few seconds to spare.
CASE_2 = CaseSpec(
    number=2,
    title="Traffic accident detected by RSU",
    starts={"cav-1": Start("O2A", 17.6), "cav-2": Start("O2A", 10.0)},
    ego="cav-1", lead=None,
    pedestrians=(),
    parked=(Start("A2D", 45.0),),
    expected_kind="accident", expected_element="A2D", expected_source="rsu-3",
    expected_route="route-1",
    ego_depart_s=8.0,
)

CASES = {1: CASE_1, 2: CASE_2}

# Not a case of the paper: the field `smdt bench faults` injects its faults into. Both CAVs
# drive laps of route #1 (start to destination, then from their start again) for as long as the
# bench runs; the car standing on A2D is an accident rsu-3 sees, so the DT always holds an open
# event and the routes avoid it.
FAULT_FIELD = CaseSpec(
    number=3,
    title="Both CAVs driving laps beside an accident (fault injection)",
    starts={"cav-2": Start("O2A", 24.0), "cav-1": Start("O2A", 14.0)},
    ego="cav-1", lead=None, pedestrians=(), parked=(Start("A2D", 45.0),),
    expected_kind="accident", expected_element="A2D", expected_source="rsu-3",
    expected_route="route-1", timeout_s=86_400.0, laps=True,
)
WORLDS = {**CASES, FAULT_FIELD.number: FAULT_FIELD}  # what `smdt.demo.world --case` can run
