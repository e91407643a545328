"""The cloud node on a secure deployment: its router demands device certificates and applies
the generated access control; its HTTP API is HTTPS that clients verify with the field's CA."""

from __future__ import annotations

import time
from collections.abc import Callable, Iterator

import pytest
import requests

from smdt import keys
from smdt.agents.cav.links.probe import http_probe
from smdt.cloud.node import Arrival, CloudNode
from smdt.cloud.service import CloudService
from smdt.config import Deployment, ZenohConfig
from smdt.messages import ObjectList, encode
from smdt.security.tls import device_settings, http_verify
from smdt.transport import asks_kernel_port, open_session

TIMEOUT = 20.0


@pytest.fixture
def secure_node(secure_field: Callable[..., Deployment]) -> Iterator[CloudNode]:
    """The cloud node on the secure field, its router and HTTP on port 0: it binds both and
    says what it got (`zenoh_locators()`, `http_port`), as the daemon reports them."""
    dep = secure_field()
    http = dep.cloud.http.model_copy(update={"port": 0})
    dep = dep.model_copy(update={"cloud": dep.cloud.model_copy(update={"http": http})})
    node = CloudNode(CloudService(dep))
    try:
        node.open()
        node.service.ready = True
        yield node
    finally:
        node.close()


def test_http_is_tls_verified_with_the_field_ca(secure_node: CloudNode) -> None:
    port = secure_node.http_port
    assert port != 0
    assert secure_node.service.base_url == f"https://127.0.0.1:{port}"
    url = f"https://127.0.0.1:{port}/healthz"
    verify = http_verify(secure_node.dep)
    assert requests.get(url, verify=verify, timeout=TIMEOUT).status_code == 200
    rtt, why = http_probe(url, TIMEOUT, requests.Session(), verify=verify)
    assert rtt is not None, why
    with pytest.raises(requests.exceptions.SSLError):
        requests.get(url, timeout=TIMEOUT)  # the system's roots do not know the field's CA
    with pytest.raises(requests.exceptions.ConnectionError):
        requests.get(f"http://127.0.0.1:{port}/healthz", timeout=TIMEOUT)


def arrivals(node: CloudNode, until: Callable[[Arrival], bool]) -> list[Arrival]:
    got: list[Arrival] = []
    deadline = time.monotonic() + TIMEOUT
    while time.monotonic() < deadline:
        got += node.inbox.drain()
        if any(until(a) for a in got):
            return got
        time.sleep(0.05)
    raise AssertionError(f"no expected arrival within {TIMEOUT} s: {got}")


def test_a_spoofed_rsu_never_reaches_the_cloud(secure_node: CloudNode, wait_until) -> None:
    dep = secure_node.dep
    locators = secure_node.zenoh_locators()  # the router's, as bound
    assert locators
    assert not any(asks_kernel_port(loc) for loc in locators)
    rsu2 = open_session(ZenohConfig(mode="client", connect=locators),
                        device_settings(dep, "rsu-2"))
    try:
        spoof = rsu2.declare_publisher(keys.rsu_objects(dep.site, "rsu-1"), express=True)
        own = rsu2.declare_publisher(keys.rsu_objects(dep.site, "rsu-2"), express=True)
        assert wait_until(lambda: own.matching_status.matching, TIMEOUT)
        assert wait_until(lambda: spoof.matching_status.matching, TIMEOUT)
        now = time.time()
        spoof.put(encode(ObjectList(src="rsu-1", seq=0, stamp=now)))
        own.put(encode(ObjectList(src="rsu-2", seq=0, stamp=now)))
        got = arrivals(secure_node, lambda a: a.device == "rsu-2")
        assert [a.device for a in got] == ["rsu-2"]
    finally:
        rsu2.close()


def test_an_idle_connection_stays_open_for_keep_alive_s(secure_field) -> None:
    """`cloud.http.keep_alive_s` is uvicorn's timeout_keep_alive: a CAV's next request reuses
    its connection (no TLS handshake by radio) until the connection was idle that long."""
    import http.client
    import ssl

    dep = secure_field()  # port 0 for the router and HTTP: the node says what it bound
    http_cfg = dep.cloud.http.model_copy(update={"port": 0, "keep_alive_s": 1})
    dep = dep.model_copy(update={"cloud": dep.cloud.model_copy(update={"http": http_cfg})})
    node = CloudNode(CloudService(dep))
    try:
        node.open()
        ctx = ssl.create_default_context(cafile=str(http_verify(dep)))
        conn = http.client.HTTPSConnection("127.0.0.1", node.http_port, context=ctx,
                                           timeout=TIMEOUT)
        conn.request("GET", "/healthz")
        conn.getresponse().read()
        conn.request("GET", "/healthz")  # the same connection, kept alive
        conn.getresponse().read()
        assert conn.sock is not None
        # the server closes it once idle for keep_alive_s (the socket's timeout is TIMEOUT)
        assert conn.sock.recv(1) == b""
        conn.close()
    finally:
        node.close()
