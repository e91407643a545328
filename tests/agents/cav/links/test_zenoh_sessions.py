"""A CAV's radio-link zenoh session against the cloud's TLS router with the generated access
control: it connects with its own certificate, is up only once its uplink is heard, and gets
its own route pushes."""

from __future__ import annotations

import queue
import threading
from collections.abc import Callable

import zenoh

from smdt import keys
from smdt.agents.cav.links.zenoh_sessions import ZenohLink
from smdt.config import Deployment
from smdt.messages import RouteReply, encode
from smdt.security.tls import device_settings

TIMEOUT = 20.0


def test_a_tls_link_carries_the_uplink_and_the_cavs_route(
        secure_router: tuple[Deployment, zenoh.Session],
        wait_until: Callable[..., bool]) -> None:
    dep, router = secure_router  # on the port the router bound, the edge dialling it
    site = dep.site
    heard = threading.Event()
    routes: queue.SimpleQueue[RouteReply] = queue.SimpleQueue()
    subs: list[zenoh.Subscriber] = [
        router.declare_subscriber(keys.all_of(site, "cav", topic), lambda _s: heard.set())
        for topic in ("state", "objects")]
    uplink = (keys.cav_state(site, "cav-1"), keys.cav_objects(site, "cav-1"))
    link = ZenohLink("wimax", dep.transport.cloud.listen[0], keys.cav_route(site, "cav-1"),
                     on_route=lambda _name, msg: routes.put(msg), uplink_keys=uplink,
                     extra=device_settings(dep, "cav-1")).start()
    try:
        assert link.wait_open(TIMEOUT)
        assert wait_until(link.connected, TIMEOUT)
        link.put(uplink[0], b"state")
        assert heard.wait(TIMEOUT)
        push = router.declare_publisher(keys.cav_route(site, "cav-1"))
        assert wait_until(lambda: push.matching_status.matching, TIMEOUT)
        push.put(encode(RouteReply(src="cloud", seq=1, stamp=1.0, cav_id="cav-1",
                                   route_id="r-1")))
        assert routes.get(timeout=TIMEOUT).route_id == "r-1"
        push.undeclare()
    finally:
        link.close()
        for sub in subs:
            sub.undeclare()
