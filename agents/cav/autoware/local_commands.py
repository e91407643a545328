"""Local commands on the vehicle: a new destination, put on the Autoware side's zenoh.

Key `<ns>/smdt/destination` (the CAV's autoware.zenoh namespace), JSON {"edge": "C2E",
"pos": 35} or {"x": -76.0, "y": 100.0}. A body that is not a place is logged and ignored.
"""

from __future__ import annotations

import logging
from collections.abc import Callable

import zenoh

from smdt.drivers.autoware.waypoint_loader import prefixed
from smdt.errors import MessageError
from smdt.messages import Place, decode_json

log = logging.getLogger(__name__)
DESTINATION_KEY = "smdt/destination"


def subscribe_destination(session: zenoh.Session, namespace: str,
                          on_place: Callable[[Place], None]) -> zenoh.Subscriber:
    def handler(sample: zenoh.Sample) -> None:
        try:
            place = decode_json(sample.payload.to_bytes(), Place)
        except MessageError as err:
            log.warning("ignoring a destination command: %s", err)
            return
        on_place(place)

    return session.declare_subscriber(prefixed(namespace, DESTINATION_KEY), handler)
