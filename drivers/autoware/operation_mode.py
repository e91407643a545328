"""AD API operation mode client for Autoware Universe: follow the mode, engage when Autoware can.

`/api/operation_mode/state` (OperationModeState, transient local) says the mode (STOP,
AUTONOMOUS, LOCAL, REMOTE), whether Autoware controls the vehicle, whether a transition is
under way and which modes are available now. `/api/operation_mode/change_to_autonomous`
(ChangeOperationMode, empty request) engages. As autoware_default_adapi's operation_mode.cpp
and autoware_operation_mode_transition_manager's node.cpp/state.cpp answer it: a mode that is
not available is ERROR_NOT_AVAILABLE, a request during a transition ERROR_IN_TRANSITION, the
current mode again NO_EFFECT (a success). Autonomous becomes available once planning has a
trajectory (a route is set) and, with the default `enable_engage_on_driving: false`, while
the vehicle stands still; the routing node (routing.cpp) changes to STOP on ARRIVED, so every
new route must be engaged again. Messages: autowarefoundation/autoware_adapi_msgs
`operation_mode/msg/OperationModeState.msg`, `operation_mode/srv/ChangeOperationMode.srv`.
"""

from __future__ import annotations

import enum
import logging
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from smdt.drivers.autoware import messages as msgs
from smdt.drivers.autoware.bridge import LATCHED_QOS, AutowareBridge
from smdt.drivers.autoware.errors import BridgeTimeoutError, CdrError, ServiceUnavailableError
from smdt.drivers.autoware.routing import RouteCode

log = logging.getLogger(__name__)


class OperationMode(enum.IntEnum):
    """OperationModeState.mode."""

    UNKNOWN = 0
    STOP = 1
    AUTONOMOUS = 2
    LOCAL = 3
    REMOTE = 4


class ModeCode(enum.IntEnum):
    """ChangeOperationMode response codes (plus ResponseStatus' generic ones in RouteCode)."""

    SUCCESS = 0
    ERROR_NOT_AVAILABLE = 1
    ERROR_IN_TRANSITION = 2
    NO_EFFECT = 60001


@dataclass(frozen=True)
class ModeState:
    """One OperationModeState, as plain values."""

    mode: OperationMode
    control: bool = False  # is_autoware_control_enabled
    in_transition: bool = False
    stop_available: bool = False
    autonomous_available: bool = False

    @property
    def autonomous(self) -> bool:
        """Autoware drives: AUTONOMOUS with Autoware control on, the transition over."""
        return self.mode is OperationMode.AUTONOMOUS and self.control and not self.in_transition

    @classmethod
    def of(cls, msg: Any) -> ModeState:
        return cls(OperationMode(msg.mode), bool(msg.is_autoware_control_enabled),
                   bool(msg.is_in_transition), bool(msg.is_stop_mode_available),
                   bool(msg.is_autonomous_mode_available))


UNKNOWN_STATE = ModeState(OperationMode.UNKNOWN)


@dataclass(frozen=True)
class EngageResult:
    success: bool
    code: int
    message: str
    state_before: ModeState
    elapsed_s: float


class OperationModeClient:
    """Tracks /api/operation_mode/state and engages autonomous mode over a bridge."""

    def __init__(self, bridge: AutowareBridge, *, call_timeout_s: float = 3.0) -> None:
        self.bridge = bridge
        self.call_timeout_s = call_timeout_s
        self._cond = threading.Condition()
        self._state = UNKNOWN_STATE
        self._sub = bridge.subscribe(msgs.OPERATION_MODE_TOPIC, msgs.OPERATION_MODE_STATE,
                                     self._on_state, qos=LATCHED_QOS)

    @property
    def state(self) -> ModeState:
        with self._cond:
            return self._state

    def _on_state(self, msg: Any, _stamp: float) -> None:
        try:
            state = ModeState.of(msg)
        except ValueError:
            log.warning("ignoring unknown operation mode %s", msg.mode)
            return
        with self._cond:
            before, self._state = self._state, state
            self._cond.notify_all()
        if (before.mode, before.autonomous) != (state.mode, state.autonomous):
            log.info("Autoware operation mode %s -> %s%s", before.mode.name, state.mode.name,
                     " (Autoware drives)" if state.autonomous else "")

    def wait_for(self, predicate: Callable[[ModeState], bool], timeout: float) -> ModeState:
        """The state once `predicate` holds for it, or the last state seen when time runs out."""
        with self._cond:
            self._cond.wait_for(lambda: predicate(self._state), timeout)
            return self._state

    def engage(self, timeout: float) -> EngageResult:
        """change_to_autonomous once Autoware says autonomous is available (within `timeout`),
        never before; already autonomous is a success without a call."""
        started = time.monotonic()
        state = self.wait_for(lambda s: s.mode is OperationMode.AUTONOMOUS
                              or (s.autonomous_available and not s.in_transition), timeout)
        before = state
        if state.mode is OperationMode.AUTONOMOUS:
            return EngageResult(True, ModeCode.NO_EFFECT, "already autonomous", before,
                                time.monotonic() - started)
        if state.mode is OperationMode.UNKNOWN:
            return EngageResult(False, RouteCode.SERVICE_UNREADY,
                                f"no {msgs.OPERATION_MODE_TOPIC} within {timeout:g} s", before,
                                time.monotonic() - started)
        if not state.autonomous_available or state.in_transition:
            why = "in transition" if state.in_transition else "not available"
            return EngageResult(False, ModeCode.ERROR_NOT_AVAILABLE,
                                f"autonomous mode {why} within {timeout:g} s "
                                f"(mode {state.mode.name})", before, time.monotonic() - started)
        try:
            response = self.bridge.call(msgs.CHANGE_TO_AUTONOMOUS, msgs.CHANGE_OPERATION_MODE_SRV,
                                        msgs.change_operation_mode_request(),
                                        timeout=self.call_timeout_s)
        except BridgeTimeoutError as err:
            code, message = int(RouteCode.SERVICE_TIMEOUT), str(err)
        except ServiceUnavailableError as err:
            code, message = int(RouteCode.SERVICE_UNREADY), str(err)
        except CdrError as err:
            code, message = int(RouteCode.UNKNOWN), str(err)
        else:
            status = response.status
            return EngageResult(bool(status.success), int(status.code), status.message, before,
                                time.monotonic() - started)
        return EngageResult(False, code, message, before, time.monotonic() - started)

    def close(self) -> None:
        self._sub.close()
