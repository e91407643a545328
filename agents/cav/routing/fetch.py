"""The network half of a route round: ask the cloud over the active link, fetch and check the file.

Failures end the round with `RoundOver` (outcome and the reason, for the log and metrics); the
route being driven is never touched here.
"""

from __future__ import annotations

import time
from collections.abc import Callable

from smdt.agents.cav.links.cloud_client import CloudClient, CloudRequestError
from smdt.messages import RouteReply, RouteRequest
from smdt.waypoints import WaypointError, Waypoints, parse_waypoints

Count = Callable[[str], None]  # bad-input kind -> count it


class RoundOver(Exception):  # noqa: N818 (an outcome, not an error)
    def __init__(self, outcome: str, detail: str) -> None:
        self.outcome, self.detail = outcome, detail
        super().__init__(f"{outcome}: {detail}")


def ask(client_of: Callable[[], CloudClient | None], build: Callable[[], RouteRequest],
        count: Count) -> tuple[CloudClient, RouteReply, float]:
    """(client, reply, round trip ms). A timeout or a lost connection is tried once more if
    the traffic has moved to another link meanwhile; any other failure ends the round."""
    tried: dict[str, str] = {}
    while True:
        client = client_of()
        if client is None:
            raise RoundOver("failed", "no link up")
        if client.link in tried:
            raise RoundOver("failed", tried[client.link])
        try:
            reply, ms = client.route(build())
        except CloudRequestError as err:
            count(f"route_{err.kind}")
            if err.kind not in ("timeout", "connection"):
                raise RoundOver("failed", str(err)) from err
            tried[client.link] = str(err)
            continue
        return client, reply, ms


def fetch(client: CloudClient | None, reply: RouteReply, max_gap_m: float,
          count: Count) -> tuple[bytes, Waypoints, float, float]:
    """(file, waypoints, download ms, check ms) of the reply's waypoint file."""
    if client is None:
        raise RoundOver("failed", "no link up for the download")
    if not reply.sha256:  # the file is only as trustworthy as the digest the reply names
        count("sha256")
        raise RoundOver("failed", f"{reply.route_id} v{reply.version}: the reply has no sha256")
    try:
        data, download_ms = client.waypoints(reply.waypoints_url)
    except CloudRequestError as err:
        count(f"download_{err.kind}")
        raise RoundOver("failed", str(err)) from err
    t0 = time.perf_counter()
    try:
        wp = parse_waypoints(data, f"{reply.route_id} v{reply.version}", max_gap_m=max_gap_m,
                             expected_sha256=reply.sha256)
    except WaypointError as err:
        count("sha256" if "sha256" in err.reason else "waypoints")
        raise RoundOver("failed", str(err)) from err
    return data, wp, download_ms, (time.perf_counter() - t0) * 1e3
