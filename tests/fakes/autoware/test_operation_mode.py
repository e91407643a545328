"""The fake's operation mode machine and the mission planner's mode rules, as pure objects: the
answers autoware_operation_mode_transition_manager (node.cpp, state.cpp), autoware_default_adapi
(operation_mode.cpp) and the mission planner (mission_planner.cpp) give."""

from __future__ import annotations

from smdt.drivers.autoware.messages import MapPose
from smdt.drivers.autoware.operation_mode import ModeCode, ModeState, OperationMode
from smdt.drivers.autoware.routing import RouteCode, RouteState
from smdt.fakes.autoware.mission import MissionPlanner, VehicleState
from smdt.fakes.autoware.operation_mode import OperationModeMachine

STRAIGHT = (MapPose(200.0, 0.0), (MapPose(100.0, 0.0),))
TURN = (MapPose(100.0, 200.0), (MapPose(100.0, 0.0), MapPose(100.0, 100.0)))


def machine(**kw: object) -> tuple[OperationModeMachine, list[ModeState]]:
    published: list[ModeState] = []
    m = OperationModeMachine(on_state=lambda s, _t: published.append(s), **kw)  # type: ignore[arg-type]
    return m, published


def test_autonomous_needs_a_trajectory_and_a_standing_vehicle() -> None:
    m, published = machine()
    assert m.state().mode is OperationMode.STOP
    assert not m.autonomous_available()  # no odometry, no trajectory
    m.update(0.0, speed=0.0)
    refused = m.change(OperationMode.AUTONOMOUS, 0.0)
    assert (refused.success, refused.code) == (False, ModeCode.ERROR_NOT_AVAILABLE)
    assert refused.message == "The mode change condition is not satisfied."
    m.update(1.0, trajectory=True, speed=2.0)  # rolling: enable_engage_on_driving is false
    assert not m.autonomous_available()
    m.update(2.0, speed=0.0)
    assert m.autonomous_available()
    assert m.change(OperationMode.AUTONOMOUS, 2.0).success
    assert m.autonomous
    # standing: the transition ends at once (allow_autonomous_in_stopped)
    assert [(s.mode, s.in_transition) for s in published[-2:]] == [
        (OperationMode.AUTONOMOUS, True), (OperationMode.AUTONOMOUS, False)]
    same = m.change(OperationMode.AUTONOMOUS, 3.0)
    assert (same.success, same.code) == (True, ModeCode.NO_EFFECT)


def test_a_transition_blocks_other_modes_but_not_stop() -> None:
    m, _ = machine(enable_engage_on_driving=True, stable_duration_s=1.0)
    m.update(0.0, trajectory=True, speed=3.0)
    assert m.change(OperationMode.AUTONOMOUS, 0.0).success
    assert m.state().in_transition
    blocked = m.change(OperationMode.LOCAL, 0.5)
    assert (blocked.success, blocked.code) == (False, ModeCode.ERROR_IN_TRANSITION)
    m.update(0.5, speed=3.0)
    assert m.state().in_transition
    m.update(1.2, speed=3.0)  # stable long enough
    assert not m.state().in_transition
    assert m.change(OperationMode.STOP, 2.0).success
    assert m.state().mode is OperationMode.STOP


def test_diagnostics_can_forbid_autonomous() -> None:
    m, _ = machine()
    m.update(0.0, trajectory=True, speed=0.0, system_allows_autonomous=False)
    refused = m.change(OperationMode.AUTONOMOUS, 0.0)
    assert (refused.success, refused.code) == (False, ModeCode.ERROR_NOT_AVAILABLE)
    assert "Please check the diagnostics" in refused.message


def test_the_mission_planner_checks_reroutes_only_in_autonomous_mode() -> None:
    mode: dict[str, bool | None] = {"autonomous": None}
    planner = MissionPlanner(operation_mode=lambda: mode["autonomous"])
    planner.update_vehicle(VehicleState(MapPose(0.0, 0.0), 0.0, 0.0))
    assert planner.set_route(*STRAIGHT, now=0.0).success  # a set needs no mode state
    planner.update_vehicle(VehicleState(MapPose(90.0, 0.0), 5.0, 1.0))
    unready = planner.begin_change(1.0)
    assert unready is not None
    assert (unready.code, unready.message) == (RouteCode.ERROR_PLANNER_UNREADY,
                                               "Operation mode state is not received.")
    mode["autonomous"] = True
    planner.reroute_available = False
    busy = planner.begin_change(1.0)
    assert busy is not None
    assert busy.code == RouteCode.ERROR_INVALID_STATE
    assert planner.state is RouteState.SET  # refused before REROUTING
    planner.reroute_available = True
    assert planner.begin_change(1.0) is None
    unsafe = planner.finish_change(*TURN, now=1.0)  # 10 m before the turn at 5 m/s
    assert unsafe.code == RouteCode.ERROR_REROUTE_FAILED
    mode["autonomous"] = False
    assert planner.begin_change(2.0) is None
    assert planner.finish_change(*TURN, now=2.0).success  # not checked in STOP
