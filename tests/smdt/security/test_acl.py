"""The cloud's router with the generated TLS + access control, against real zenoh clients on
loopback: who can connect, who can publish on which key, who is sent which route."""

from __future__ import annotations

import datetime as dt
import threading
from collections.abc import Callable
from pathlib import Path

import pytest
import zenoh

from smdt import keys
from smdt.config import Deployment, TlsConfig, ZenohConfig
from smdt.errors import TransportError
from smdt.security import pki
from smdt.security.acl import access_control
from smdt.security.tls import device_settings, zenoh_tls
from smdt.transport import open_session

TIMEOUT = 20.0


class Inbox:
    """Keys and payloads that arrived on some subscribers, with a wait for one of them."""

    def __init__(self) -> None:
        self.items: list[tuple[str, bytes]] = []
        self._cond = threading.Condition()

    def __call__(self, sample: zenoh.Sample) -> None:
        with self._cond:
            self.items.append((str(sample.key_expr), sample.payload.to_bytes()))
            self._cond.notify_all()

    def wait_for(self, key: str, payload: bytes, timeout: float = TIMEOUT) -> bool:
        with self._cond:
            return self._cond.wait_for(lambda: (key, payload) in self.items, timeout)

    def seen_keys(self) -> set[str]:
        with self._cond:
            return {k for k, _ in self.items}


@pytest.fixture
def field(secure_router: tuple[Deployment, zenoh.Session]) -> tuple[Deployment, zenoh.Session]:
    """The secure router on the port it bound, the deployment's edge dialling it."""
    return secure_router


def cloud_subscribers(router: zenoh.Session, site: str, inbox: Inbox) -> list[zenoh.Subscriber]:
    """The cloud daemon's subscriptions (one per uplink stream), and a catch-all that would
    see any put the router let in (devices are not told of it)."""
    streams = [("rsu", "objects"), ("rsu", "health"), ("cav", "state"), ("cav", "objects")]
    return [*(router.declare_subscriber(keys.all_of(site, role, topic), inbox)
              for role, topic in streams),
            router.declare_subscriber(f"{keys.ROOT}/{site}/**", inbox)]


def client(dep: Deployment, device: str) -> zenoh.Session:
    return open_session(ZenohConfig(mode="client", connect=list(dep.transport.edge.connect)),
                        device_settings(dep, device))


def publisher(session: zenoh.Session, key: str, wait_until: Callable[..., bool],
              matched: bool = True) -> zenoh.Publisher:
    pub = session.declare_publisher(key, express=True)
    if matched:
        assert wait_until(lambda: pub.matching_status.matching, TIMEOUT), f"no subscriber: {key}"
    return pub


def test_a_device_with_its_certificate_publishes_on_its_keys(field, wait_until) -> None:
    dep, router = field
    inbox = Inbox()
    subs = cloud_subscribers(router, dep.site, inbox)
    rsu = client(dep, "rsu-1")
    cav = client(dep, "cav-1")
    try:
        publisher(rsu, keys.rsu_objects(dep.site, "rsu-1"), wait_until).put(b"rsu")
        publisher(cav, keys.cav_objects(dep.site, "cav-1"), wait_until).put(b"cav")
        assert inbox.wait_for(keys.rsu_objects(dep.site, "rsu-1"), b"rsu")
        assert inbox.wait_for(keys.cav_objects(dep.site, "cav-1"), b"cav")
    finally:
        cav.close()
        rsu.close()
        for sub in subs:
            sub.undeclare()


def test_without_a_certificate_of_the_field_ca_nobody_connects(field, tmp_path: Path) -> None:
    dep, _ = field
    connect = ZenohConfig(mode="client", connect=list(dep.transport.edge.connect))
    assert dep.transport.tls is not None
    # TLS that trusts the CA but shows no client certificate: mTLS refuses it.
    no_cert = {k: v for k, v in zenoh_tls(dep.transport.tls, "rsu-1").items()
               if "connect_" not in k and "listen_" not in k}
    with pytest.raises(TransportError):
        open_session(connect, no_cert).close()
    # Plain TCP to the TLS port.
    plain = ZenohConfig(mode="client",
                        connect=[e.replace("tls/", "tcp/", 1) for e in dep.transport.edge.connect])
    with pytest.raises(TransportError):
        open_session(plain).close()
    # A certificate named rsu-1 from another CA.
    now = dt.datetime.now(dt.timezone.utc)
    rogue = tmp_path / "rogue"
    pki.init_folder(rogue, now)
    pki.issue_into(rogue, "rsu-1", ["127.0.0.1"], now)
    forged = zenoh_tls(TlsConfig(ca=dep.transport.tls.ca, dir=rogue), "rsu-1")
    with pytest.raises(TransportError):
        open_session(connect, forged).close()


def test_another_devices_certificate_cannot_publish_on_this_devices_key(field, wait_until):
    dep, router = field
    inbox = Inbox()
    subs = cloud_subscribers(router, dep.site, inbox)
    rsu2 = client(dep, "rsu-2")
    cav1 = client(dep, "cav-1")
    try:
        # rsu-2 is told of the cloud's rsu/*/objects subscription, so its put is sent: the
        # router's ingress filter is what drops it. The same link's next put is the marker.
        publisher(rsu2, keys.rsu_objects(dep.site, "rsu-1"), wait_until).put(b"spoof")
        publisher(rsu2, keys.rsu_objects(dep.site, "rsu-2"), wait_until).put(b"own")
        publisher(cav1, keys.cav_state(dep.site, "cav-2"), wait_until, matched=False).put(b"x")
        publisher(cav1, keys.dt_events(dep.site), wait_until, matched=False).put(b"x")
        publisher(cav1, keys.cav_state(dep.site, "cav-1"), wait_until).put(b"own")
        assert inbox.wait_for(keys.rsu_objects(dep.site, "rsu-2"), b"own")
        assert inbox.wait_for(keys.cav_state(dep.site, "cav-1"), b"own")
        assert inbox.seen_keys() == {keys.rsu_objects(dep.site, "rsu-2"),
                                keys.cav_state(dep.site, "cav-1")}
    finally:
        cav1.close()
        rsu2.close()
        for sub in subs:
            sub.undeclare()


def test_a_cav_gets_only_its_own_route_and_cannot_forge_one(field, wait_until) -> None:
    dep, router = field
    site = dep.site
    cav1, cav2 = client(dep, "cav-1"), client(dep, "cav-2")
    inbox1, inbox2 = Inbox(), Inbox()
    subs = [cav1.declare_subscriber(keys.cav_route(site, "cav-1"), inbox1),
            cav2.declare_subscriber(keys.cav_route(site, "cav-2"), inbox2),
            # cav-2 asks for cav-1's route, by name and by wildcard
            cav2.declare_subscriber(keys.cav_route(site, "cav-1"), inbox2),
            cav2.declare_subscriber(keys.all_of(site, "cav", "route"), inbox2)]
    marker = Inbox()
    subs.append(router.declare_subscriber(keys.cav_state(site, "cav-1"), marker))
    try:
        route1 = publisher(router, keys.cav_route(site, "cav-1"), wait_until)
        route2 = publisher(router, keys.cav_route(site, "cav-2"), wait_until)
        # cav-1 forges a route for cav-2; its state put after it shows the router has seen it.
        publisher(cav1, keys.cav_route(site, "cav-2"), wait_until, matched=False).put(b"forged")
        publisher(cav1, keys.cav_state(site, "cav-1"), wait_until).put(b"state")
        assert marker.wait_for(keys.cav_state(site, "cav-1"), b"state")
        route1.put(b"route for cav-1")
        route2.put(b"route for cav-2")
        assert inbox1.wait_for(keys.cav_route(site, "cav-1"), b"route for cav-1")
        assert inbox2.wait_for(keys.cav_route(site, "cav-2"), b"route for cav-2")
        assert keys.cav_route(site, "cav-1") not in inbox2.seen_keys()
        assert (keys.cav_route(site, "cav-2"), b"forged") not in inbox2.items
    finally:
        for sub in subs:
            sub.undeclare()
        cav2.close()
        cav1.close()


def test_generated_rules_name_every_device_and_deny_the_rest(secure_field) -> None:
    dep = secure_field()
    acl = access_control(dep)
    assert acl["enabled"] is True
    assert acl["default_permission"] == "deny"
    devices = [r.id for r in dep.rsus] + [c.id for c in dep.cavs] + [pki.CLOUD_ID]
    assert [s["cert_common_names"] for s in acl["subjects"]] == [[d] for d in devices]
    rules = {r["id"]: r for r in acl["rules"]}
    assert rules["rsu-1 publishes"]["key_exprs"] == [f"smdt/{dep.site}/rsu/rsu-1/*"]
    assert rules["cav-2 publishes"]["key_exprs"] == [keys.cav_state(dep.site, "cav-2"),
                                                     keys.cav_objects(dep.site, "cav-2")]
    assert rules["cav-2 subscribes"]["key_exprs"] == [keys.cav_route(dep.site, "cav-2"),
                                                      f"smdt/{dep.site}/dt/**"]
    for policy in acl["policies"]:
        assert all(rules[r]["permission"] == "allow" for r in policy["rules"])
