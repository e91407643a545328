"""The operation mode state machine of Autoware Universe, as a pure object for the fake.

Follows autoware_operation_mode_transition_manager (`src/node.cpp` changeOperationMode /
processTransition / publishData, `src/state.cpp` AutonomousMode) behind autoware_default_adapi
(`src/operation_mode.cpp`): the mode starts in STOP; autonomous is available only with a
trajectory to follow (a route is set) and, with `enable_engage_on_driving: false` (the
default), while the vehicle stands still; changing to a mode that is not available is
ERROR_NOT_AVAILABLE, to another mode during a transition ERROR_IN_TRANSITION, to the current
mode NO_EFFECT (a success). A transition ends when the vehicle is stopped
(`allow_autonomous_in_stopped`) or has followed the trajectory for `stable_duration_s`.
Time comes in as arguments; `on_state` is how the wiring publishes OperationModeState.
"""

from __future__ import annotations

import threading
from collections.abc import Callable
from dataclasses import dataclass

from smdt.drivers.autoware.operation_mode import ModeCode, ModeState, OperationMode
from smdt.fakes.autoware.mission import Decision

STOPPED_MPS = 0.01  # |v| below this is "stopped" (state.cpp)


@dataclass
class ModeInputs:
    """What the transition manager reads: does planning have a trajectory, the vehicle's speed,
    and whether the system (diagnostics) allows autonomous at all."""

    trajectory: bool = False
    speed: float | None = None  # None until odometry arrives
    system_allows_autonomous: bool = True


class OperationModeMachine:
    """STOP / AUTONOMOUS with Autoware control on (a drive-by-wire vehicle that accepts it)."""

    def __init__(self, *, on_state: Callable[[ModeState, float], None] | None = None,
                 enable_engage_on_driving: bool = False, stable_duration_s: float = 0.1,
                 control_enabled: bool = True) -> None:
        self.on_state = on_state
        self.enable_engage_on_driving = enable_engage_on_driving
        self.stable_duration_s = stable_duration_s
        self.control = control_enabled
        self.mode = OperationMode.STOP
        self.inputs = ModeInputs()
        self._transition_since: float | None = None
        self._published: ModeState | None = None
        self._lock = threading.RLock()

    # -- what the node publishes -----------------------------------------------------------
    def autonomous_available(self) -> bool:
        i = self.inputs
        if not i.system_allows_autonomous or not i.trajectory or i.speed is None:
            return False
        return self.enable_engage_on_driving or abs(i.speed) < STOPPED_MPS

    def state(self) -> ModeState:
        with self._lock:
            return ModeState(self.mode, self.control, self._transition_since is not None,
                             True, self.autonomous_available())

    @property
    def autonomous(self) -> bool:
        """What the mission planner checks: AUTONOMOUS with Autoware control enabled."""
        with self._lock:
            return self.mode is OperationMode.AUTONOMOUS and self.control

    def _publish(self, now: float) -> None:
        state = self.state()
        if state != self._published:  # publishData: only on a change
            self._published = state
            if self.on_state is not None:
                self.on_state(state, now)

    # -- inputs ----------------------------------------------------------------------------
    def update(self, now: float, *, trajectory: bool | None = None, speed: float | None = None,
               system_allows_autonomous: bool | None = None) -> None:
        """New inputs (the timer's tick): availability, and the end of a transition."""
        with self._lock:
            if trajectory is not None:
                self.inputs.trajectory = trajectory
            if speed is not None:
                self.inputs.speed = speed
            if system_allows_autonomous is not None:
                self.inputs.system_allows_autonomous = system_allows_autonomous
            since = self._transition_since
            if since is not None:
                stopped = self.inputs.speed is not None and abs(self.inputs.speed) < STOPPED_MPS
                if stopped or now - since >= self.stable_duration_s:
                    self._transition_since = None
            self._publish(now)

    # -- services --------------------------------------------------------------------------
    def change(self, mode: OperationMode, now: float) -> Decision:
        """change_to_<mode>: the default AD API's check, then the transition manager's."""
        with self._lock:
            if mode is OperationMode.AUTONOMOUS and not self.inputs.system_allows_autonomous:
                return Decision(False, ModeCode.ERROR_NOT_AVAILABLE,
                                "The target mode is not available. Please check the diagnostics.")
            if mode is self.mode:
                return Decision(True, ModeCode.NO_EFFECT, "The mode is the same as the current.")
            if self._transition_since is not None and mode is not OperationMode.STOP:
                return Decision(False, ModeCode.ERROR_IN_TRANSITION,
                                "The mode transition is in progress.")
            if mode is OperationMode.AUTONOMOUS:
                if not self.autonomous_available():
                    return Decision(False, ModeCode.ERROR_NOT_AVAILABLE,
                                    "The mode change condition is not satisfied.")
                self._transition_since = now
            elif mode is OperationMode.STOP:
                self._transition_since = None
            else:
                return Decision(False, ModeCode.ERROR_NOT_AVAILABLE,
                                f"The fake has no {mode.name} mode.")
            self.mode = mode
            self._publish(now)
            self.update(now)  # a stopped vehicle completes the transition at once
            return Decision(True, ModeCode.SUCCESS)
