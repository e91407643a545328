"""A reply without a sha256 is refused before anything is downloaded."""

from __future__ import annotations

import pytest

from smdt.agents.cav.links.cloud_client import CloudClient
from smdt.agents.cav.routing.fetch import RoundOver, fetch
from smdt.config import LinkConfig
from smdt.messages import RouteReply


def test_a_reply_without_sha256_is_refused_and_counted() -> None:
    # port 9 (discard) on loopback: a download would fail with "connection", not "sha256"
    link = LinkConfig(name="wimax", kind="wimax", priority=1, http="http://127.0.0.1:9")
    client = CloudClient(link, "cav-1", "x" * 16)
    counted: list[str] = []
    reply = RouteReply(src="cloud", seq=1, stamp=1.0, cav_id="cav-1", route_id="cav-1-1",
                       version=1, links=["O2A"], waypoints_url="http://127.0.0.1:9/x.csv")
    try:
        with pytest.raises(RoundOver, match="the reply has no sha256") as over:
            fetch(client, reply, 3.0, counted.append)
    finally:
        client.close()
    assert over.value.outcome == "failed"
    assert counted == ["sha256"]
