"""Errors of the Autoware bridge: one tree under SmdtError, each also the matching builtin."""

from __future__ import annotations

from smdt.errors import SmdtError


class BridgeError(SmdtError):
    """Base of every failure the Autoware bridge reports."""


class BackendUnavailableError(BridgeError, ImportError):
    """The chosen backend cannot run here (e.g. rclpy is not importable)."""


class BridgeClosedError(BridgeError, RuntimeError):
    """The bridge was used after close()."""


class BridgeTimeoutError(BridgeError, TimeoutError):
    """A service call got no reply in time."""


class ServiceUnavailableError(BridgeError, ConnectionError):
    """No server answered a service call (the query finished without a reply)."""


class CdrError(BridgeError, ValueError):
    """Bytes on a topic or service that are not valid CDR of the expected type."""

    def __init__(self, where: str, msgtype: str, reason: str) -> None:
        self.where = where
        self.msgtype = msgtype
        self.reason = reason
        super().__init__(f"{where}: not a valid {msgtype}: {reason}")


class AttachmentError(BridgeError, ValueError):
    """An rmw_zenoh sample or query without the 33-byte attachment ROS 2 requires."""

    def __init__(self, where: str, reason: str) -> None:
        self.where = where
        self.reason = reason
        super().__init__(f"{where}: rmw_zenoh attachment {reason}")


class MapFrameError(BridgeError, ValueError):
    """A message in a frame that cannot be brought into the map frame."""

    def __init__(self, frame_id: str, reason: str) -> None:
        self.frame_id = frame_id
        super().__init__(f"frame {frame_id!r}: {reason}")
