"""One radio, one network interface: the link's traffic leaves by its own interface.

On a vehicle every radio (cellular/WiMAX, Wi-Fi, mmWave) is an interface with its own gateway
and the cloud has one address, so a "link" must choose the interface, not only a URL: without
that, all three would leave by the default route and a switch would change nothing. A link's
`interface` (and/or `source` address) binds everything it sends:

- zenoh: the endpoint's config tail `#iface=<name>` (SO_BINDTODEVICE) and `bind=<addr>:0`
  (source address), the keys `iface` and `bind` of zenoh-link-commons (io/zenoh-link-commons/
  src/lib.rs: BIND_INTERFACE, BIND_SOCKET), read by the TCP link when it connects;
- HTTP requests and probes: urllib3's `socket_options` (SO_BINDTODEVICE) and `source_address`
  on the link's own requests session (requests' HTTPAdapter.init_poolmanager).

SO_BINDTODEVICE needs CAP_NET_RAW (socket(7)); the CAV unit grants it as an ambient capability.
"""

from __future__ import annotations

import socket
from typing import Any

import requests
from requests.adapters import HTTPAdapter
from urllib3.connection import HTTPConnection

from smdt.config import LinkConfig


def zenoh_endpoint(link: LinkConfig) -> str:
    """The link's zenoh locator with its interface and source bound (zenoh endpoint config)."""
    assert link.zenoh is not None
    options = []
    if link.interface:
        options.append(f"iface={link.interface}")
    if link.source:
        host = f"[{link.source}]" if ":" in str(link.source) else str(link.source)
        options.append(f"bind={host}:0")
    if not options:
        return link.zenoh
    joiner = ";" if "#" in link.zenoh else "#"
    return link.zenoh + joiner + ";".join(options)


class InterfaceAdapter(HTTPAdapter):
    """A requests adapter whose sockets are bound to one interface and/or source address."""

    def __init__(self, interface: str | None, source: str | None, **kwargs: Any) -> None:
        self.interface = interface
        self.source = source
        super().__init__(**kwargs)

    def init_poolmanager(self, *args: Any, **kwargs: Any) -> None:
        options = list(HTTPConnection.default_socket_options)
        if self.interface:
            options.append((socket.SOL_SOCKET, socket.SO_BINDTODEVICE,
                            self.interface.encode()))
        kwargs["socket_options"] = options
        if self.source:
            kwargs["source_address"] = (self.source, 0)
        super().init_poolmanager(*args, **kwargs)


def http_session(link: LinkConfig) -> requests.Session:
    """A requests session whose connections leave by the link's interface."""
    session = requests.Session()
    if link.interface or link.source:
        adapter = InterfaceAdapter(link.interface, str(link.source) if link.source else None)
        session.mount("http://", adapter)
        session.mount("https://", adapter)
    return session
