"""`smdt acl --config FILE`: print the zenoh config of the cloud's router (endpoints, TLS and
the access control generated from the deployment) as JSON, which zenohd reads as JSON5."""

from __future__ import annotations

import argparse
import json
from collections.abc import Sequence
from typing import Any

from smdt.config import load_deployment
from smdt.security.acl import access_control
from smdt.security.pki import CLOUD_ID
from smdt.security.tls import zenoh_tls


def _nest(flat: dict[str, Any]) -> dict[str, Any]:
    """{"a/b": 1} -> {"a": {"b": 1}}."""
    out: dict[str, Any] = {}
    for path, value in flat.items():
        *parents, leaf = path.split("/")
        node = out
        for part in parents:
            node = node.setdefault(part, {})
        node[leaf] = value
    return out


def router_config(config: str) -> dict[str, Any]:
    dep = load_deployment(config)
    z = dep.transport.cloud
    flat: dict[str, Any] = {"mode": z.mode, "scouting/multicast/enabled": z.multicast_scouting}
    if z.listen:
        flat["listen/endpoints"] = list(z.listen)
    if z.connect:
        flat["connect/endpoints"] = list(z.connect)
    if dep.transport.tls is not None:
        flat.update(zenoh_tls(dep.transport.tls, CLOUD_ID))
    out = _nest(flat)
    out["access_control"] = access_control(dep)
    if dep.transport.tls is None:
        # Subjects are certificate names: without TLS no connection matches one.
        out["access_control"]["enabled"] = False
    return out


def main(argv: Sequence[str]) -> int:
    parser = argparse.ArgumentParser(prog="smdt acl", description=__doc__)
    parser.add_argument("--config", required=True, help="deployment YAML")
    args = parser.parse_args(argv)
    print(json.dumps(router_config(args.config), indent=2))
    return 0
