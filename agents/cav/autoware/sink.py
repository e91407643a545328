"""What a route sink is: the Autoware flavour that takes a checked route and confirms it."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol

from smdt.errors import SmdtError
from smdt.waypoints import Waypoints


class DeliveryError(SmdtError, RuntimeError):
    """Autoware did not take the route; `code` says why (loader, reroute_failed, set:3, ...)."""

    def __init__(self, reason: str, code: str = "failed") -> None:
        self.reason, self.code = reason, code
        super().__init__(reason)


@dataclass(frozen=True)
class Delivery:
    install_ms: float  # writing the file (Autoware.AI) or building the request (Universe)
    load_ms: float  # until Autoware confirmed: loader reply, or the AD API's response
    detail: str = ""


class RouteSink(Protocol):
    flavour: str

    def deliver(self, route_id: str, version: int, data: bytes, wp: Waypoints) -> Delivery:
        """Make Autoware drive this route; DeliveryError (old route kept) when it will not."""
        ...

    def tell_mode(self, mode: str, reason: str) -> None:
        """Say on the vehicle that SMDT is autonomous (cloud-guided) or standalone."""
        ...
