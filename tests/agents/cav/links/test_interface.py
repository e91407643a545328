"""A link's interface and source address bind its zenoh endpoint and its HTTP sockets."""

from __future__ import annotations

import http.server
import threading

import pytest
import requests

from smdt.agents.cav.links.interface import http_session, zenoh_endpoint
from smdt.config import LinkConfig


def link(**more) -> LinkConfig:
    return LinkConfig(**{"name": "wimax", "kind": "wimax", "priority": 1,
                         "http": "http://127.0.0.1:1", "zenoh": "tcp/10.0.0.1:7447", **more})


def test_the_zenoh_endpoint_carries_the_interface_and_the_source() -> None:
    assert zenoh_endpoint(link()) == "tcp/10.0.0.1:7447"
    assert zenoh_endpoint(link(interface="wwan0")) == "tcp/10.0.0.1:7447#iface=wwan0"
    assert (zenoh_endpoint(link(interface="wwan0", source="10.1.0.2"))
            == "tcp/10.0.0.1:7447#iface=wwan0;bind=10.1.0.2:0")
    assert zenoh_endpoint(link(source="fd00::2")) == "tcp/10.0.0.1:7447#bind=[fd00::2]:0"
    tls = link(zenoh="tls/cloud:7447#root_ca_certificate=/etc/ca.pem", interface="wlan0")
    assert zenoh_endpoint(tls) == "tls/cloud:7447#root_ca_certificate=/etc/ca.pem;iface=wlan0"


def test_an_interface_name_is_validated() -> None:
    with pytest.raises(ValueError, match="interface"):
        link(interface="eth0; rm -rf /")


@pytest.fixture
def server():
    seen: list[str] = []

    class Handler(http.server.BaseHTTPRequestHandler):
        def do_GET(self) -> None:
            seen.append(self.client_address[0])
            self.send_response(200)
            self.send_header("Content-Length", "0")
            self.end_headers()

        def log_message(self, *_args) -> None:
            pass

    srv = http.server.ThreadingHTTPServer(("127.0.0.1", 0), Handler)
    thread = threading.Thread(target=srv.serve_forever, daemon=True)
    thread.start()
    yield f"http://127.0.0.1:{srv.server_address[1]}/healthz", seen
    srv.shutdown()
    srv.server_close()


def test_http_leaves_from_the_links_source_address(server) -> None:
    url, seen = server
    with http_session(link(source="127.0.0.7")) as session:
        assert session.get(url, timeout=10).status_code == 200
    assert seen == ["127.0.0.7"]


def test_http_bound_to_an_interface_reaches_only_through_it(server) -> None:
    url, seen = server
    with http_session(link(interface="lo")) as session:  # loopback: the way to 127.0.0.1
        assert session.get(url, timeout=10).status_code == 200
    with http_session(link(interface="smdt-none0")) as session, \
            pytest.raises(requests.ConnectionError, match="No such device"):
        session.get(url, timeout=10)
    assert seen == ["127.0.0.1"]
