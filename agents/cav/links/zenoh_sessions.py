"""One zenoh client session per radio link, each dialling the cloud's router through its radio.

All sessions stay open; the uplink publishes on the active one only, and every session
subscribes to the CAV's route key (the cloud's router delivers a push on each; the route
service drops repeats). A session is opened in the background and retried until its link
lets it through, so a radio that is down at start-up costs nothing; once open, zenoh
reconnects by itself (fast retry settings below). `connected()` is true only while the
session has its router and the router has told it about subscribers of every uplink key (a
client that just reconnected drops puts until then). Puts block on congestion rather than
drop (a burst such as a queue flush must not lose messages); only links the probes call up
are written to, so a dead radio does not hold the loop.
"""

from __future__ import annotations

import json
import logging
import threading
from collections.abc import Callable, Mapping
from typing import Any

import zenoh

from smdt.config import ZenohConfig
from smdt.errors import MessageError
from smdt.messages import RouteReply
from smdt.transport import subscribe, zenoh_config

log = logging.getLogger(__name__)

OPEN_RETRY_S = 0.2
OnRoute = Callable[[str, RouteReply], None]
OnBad = Callable[[str, bytes, MessageError], None]


def link_zenoh_config(locator: str, extra: Mapping[str, Any] | None = None) -> zenoh.Config:
    """A client session through one radio; `extra`: the CAV's TLS (smdt.security.tls)."""
    conf = zenoh_config(ZenohConfig(mode="client", connect=[locator]), extra)
    conf.insert_json5("connect/timeout_ms", json.dumps({"client": 1000}))
    conf.insert_json5("connect/retry", json.dumps(
        {"period_init_ms": 100, "period_max_ms": 500, "period_increase_factor": 1.5}))
    # A radio that died is noticed by the probes; the lease only frees the dead session.
    conf.insert_json5("transport/link/tx/lease", "3000")
    return conf


class ZenohLink:
    """The uplink endpoint of one link (see uplink.LinkEndpoint)."""

    def __init__(self, name: str, locator: str, route_key: str, *, on_route: OnRoute,
                 on_bad: OnBad | None = None, uplink_keys: tuple[str, ...] = (),
                 extra: Mapping[str, Any] | None = None) -> None:
        self.name = name
        self.extra = dict(extra or {})
        self.uplink_keys = uplink_keys
        self.locator = locator
        self.route_key = route_key
        self.on_route = on_route
        self.on_bad = on_bad
        self.session: zenoh.Session | None = None
        self.put_errors = 0
        self._pubs: dict[str, zenoh.Publisher] = {}
        self._sub: zenoh.Subscriber | None = None
        self._stop = threading.Event()
        self._opened = threading.Event()
        self._thread = threading.Thread(target=self._open_loop, name=f"zenoh-{name}", daemon=True)

    def start(self) -> ZenohLink:
        self._thread.start()
        return self

    def wait_open(self, timeout: float) -> bool:
        return self._opened.wait(timeout)

    def _open_loop(self) -> None:
        attempts = 0
        while not self._stop.is_set():
            try:
                session = zenoh.open(link_zenoh_config(self.locator, self.extra))
            except zenoh.ZError as err:
                attempts += 1
                if attempts == 1 or attempts % 50 == 0:
                    log.info("link %s: zenoh %s not reachable yet (%s)", self.name,
                             self.locator, err)
                self._stop.wait(OPEN_RETRY_S)
                continue
            if self._stop.is_set():
                session.close()
                return
            self._sub = subscribe(session, self.route_key, RouteReply,
                                  lambda _key, msg: self.on_route(self.name, msg), self.on_bad)
            for key in self.uplink_keys:
                self._pubs[key] = self._declare(session, key)
            self.session = session
            self._opened.set()
            log.info("link %s: zenoh session to %s open", self.name, self.locator)
            return

    def connected(self) -> bool:
        session = self.session
        if session is None:
            return False
        try:
            return (any(True for _ in session.info.routers_zid())
                    and all(self._pubs[k].matching_status.matching for k in self.uplink_keys))
        except zenoh.ZError:
            return False

    @staticmethod
    def _declare(session: zenoh.Session, key: str) -> zenoh.Publisher:
        return session.declare_publisher(key, express=True,
                                         congestion_control=zenoh.CongestionControl.BLOCK)

    def put(self, key: str, payload: bytes) -> None:
        session = self.session
        if session is None:
            return
        pub = self._pubs.get(key)
        try:
            if pub is None:
                pub = self._pubs[key] = self._declare(session, key)
            pub.put(payload)
        except zenoh.ZError as err:
            self.put_errors += 1
            log.warning("link %s: put on %s failed: %s", self.name, key, err)

    def close(self) -> None:
        self._stop.set()
        self._thread.join(timeout=3.0)
        session, self.session = self.session, None
        if session is not None:
            for pub in self._pubs.values():
                pub.undeclare()
            if self._sub is not None:
                self._sub.undeclare()
            session.close()
