"""The IP allow-list of an edge device's systemd unit, from the deployment (`smdt ip-allow`).

systemd's `IPAddressDeny=any` + `IPAddressAllow=` (systemd.resource-control(5)) make the
kernel drop every packet of the unit's sockets to or from any other address. An edge device
talks to few, known peers: the cloud through each radio link (HTTP and zenoh), Autoware,
localhost. The list fits only when every peer is an IP literal in the deployment (a host name
needs DNS from wherever the resolver is) and, for an RSU reading a LiDAR over UDP, when the
deployment names the sensor's address; otherwise no drop-in is made and the reason is said.
The cloud gets none: RSUs and CAVs reach it from addresses no deployment lists.
"""

from __future__ import annotations

import argparse
import ipaddress
import sys
from collections.abc import Sequence
from urllib.parse import urlsplit

from smdt.config import Deployment, load_deployment

LOCAL = "localhost"  # systemd's name for 127.0.0.0/8 and ::1


class AllowListError(ValueError):
    """The deployment cannot give this device a complete allow-list (says why)."""


def _host_of_locator(locator: str) -> str | None:
    """tcp/10.0.0.1:7447 -> 10.0.0.1, tls/[::1]:7447 -> ::1; None for unix sockets."""
    proto, _, rest = locator.partition("/")
    if proto.startswith("unixsock"):
        return None
    host = rest.rsplit(":", 1)[0] if not rest.startswith("[") else rest[1:rest.index("]")]
    return host.split("#", 1)[0]


def _address(host: str, where: str) -> str:
    try:
        ip = ipaddress.ip_address(host)
    except ValueError:
        raise AllowListError(f"{where}: {host!r} is a name, not an address (needs DNS)"
                             ) from None
    if ip.is_unspecified:
        raise AllowListError(f"{where}: {host!r} is a wildcard, not a peer")
    return str(ip)


def allow_list(dep: Deployment, role: str, device_id: str) -> list[str]:
    """Every address the device's unit must reach; AllowListError when the list cannot be whole."""
    peers: list[tuple[str, str]] = []  # (host, where in the deployment)
    if role == "cav":
        cav = dep.cav(device_id)
        for i, link in enumerate(cav.links):
            peers.append((urlsplit(link.http).hostname or "", f"cavs[].links[{i}].http"))
            if link.zenoh:
                peers.append((_host_of_locator(link.zenoh) or "", f"cavs[].links[{i}].zenoh"))
        peers += [(h, "cavs[].autoware.zenoh.connect") for h in
                  map(_host_of_locator, cav.autoware.zenoh.connect) if h]
    elif role == "rsu":
        rsu = dep.rsu(device_id)
        if rsu.lidar.source == "udp":
            raise AllowListError("rsus[].lidar: the deployment does not name the sensor's address, "
                             "and its packets would be dropped")
        zen = rsu.zenoh or dep.transport.edge
        peers += [(h, "zenoh.connect") for h in map(_host_of_locator, zen.connect) if h]
        peers += [(h, "rsus[].perception.autoware.connect") for h in
                  map(_host_of_locator, rsu.perception.autoware.connect) if h]
    else:
        raise AllowListError(f"{role}: only edge devices (rsu, cav) get an allow-list")
    found = [LOCAL]
    for host, where in peers:
        address = _address(host, where)
        if not ipaddress.ip_address(address).is_loopback and address not in found:
            found.append(address)
    return found


def drop_in(addresses: list[str]) -> str:
    return ("# written by `smdt ip-allow` from the deployment: only these peers\n"
            f"[Service]\nIPAddressDeny=any\nIPAddressAllow={' '.join(addresses)}\n")


def main(argv: Sequence[str] | None = None) -> int:
    """`smdt ip-allow --config FILE ROLE ID`: the unit drop-in, or exit 1 saying why not."""
    parser = argparse.ArgumentParser(prog="smdt ip-allow", description=main.__doc__)
    parser.add_argument("--config", required=True)
    parser.add_argument("role", choices=["rsu", "cav", "cloud"])
    parser.add_argument("id", nargs="?", default="")
    args = parser.parse_args(argv)
    try:
        addresses = allow_list(load_deployment(args.config), args.role, args.id)
    except AllowListError as err:
        sys.stderr.write(f"smdt ip-allow: no allow-list for {args.role} {args.id}: {err}\n")
        return 1
    sys.stdout.write(drop_in(addresses))
    return 0
