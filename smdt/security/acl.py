"""The cloud router's zenoh `access_control` block, generated from the deployment.

Vocabulary of zenoh 1.x (DEFAULT_CONFIG.json5 `access_control`, eclipse-zenoh/zenoh at 98fc881;
zenoh.io/docs/manual/access-control): `rules` (id, messages, flows, permission, key_exprs),
`subjects` (id, `cert_common_names`: the common name of the remote's TLS certificate),
`policies` (rules x subjects), `default_permission`. Flows are seen from the router: `ingress`
is what a device sends it, `egress` what it forwards to that device.

Who may do what (DESIGN.md "Trust and frames"):
- an RSU puts only on `smdt/<site>/rsu/<id>/*`, a CAV only on `smdt/<site>/cav/<id>/state` and
  `.../objects`; each is told of the cloud's subscriptions to its role's uplink keys (egress
  `declare_subscriber`: a zenoh client drops puts nobody it knows of subscribes to);
- a CAV subscribes to, and is sent, only its own `cav/<id>/route`;
- every device may read `dt/**`; nobody but the cloud publishes there or on a route: the
  cloud's daemon is the router itself, so its own puts pass no ingress filter, and a `cloud`
  certificate (a router of a mesh, or the cloud on another box) gets the whole site;
- everything else, and every connection whose certificate names no device, is denied.
"""

from __future__ import annotations

from typing import Any

from smdt import keys
from smdt.config import Deployment
from smdt.security.pki import CLOUD_ID

PUB = ["put", "delete"]


def _rule(rule_id: str, messages: list[str], flow: str, key_exprs: list[str]) -> dict[str, Any]:
    return {"id": rule_id, "messages": messages, "flows": [flow], "permission": "allow",
            "key_exprs": key_exprs}


def _device_rules(device: str, publishes: list[str], uplinks: list[str],
                  reads: list[str]) -> list[dict[str, Any]]:
    """A device puts on `publishes`, learns of subscriptions within `uplinks` (its role's
    uplink keys: the cloud subscribes with a wildcard, and a declaration passes a rule only
    when the rule's key expressions include it), and reads `reads`."""
    return [
        _rule(f"{device} publishes", PUB, "ingress", publishes),
        _rule(f"{device} sees subscriptions to its uplink", ["declare_subscriber"], "egress",
              uplinks),
        _rule(f"{device} subscribes", ["declare_subscriber"], "ingress", reads),
        _rule(f"{device} receives", PUB, "egress", reads),
    ]


def access_control(dep: Deployment) -> dict[str, Any]:
    """The `access_control` block for the deployment's router (deny unless listed)."""
    site = dep.site
    dt_all = f"{keys.ROOT}/{site}/dt/**"
    devices: list[tuple[str, list[dict[str, Any]]]] = []
    for rsu in dep.rsus:
        rsu_keys = [f"{keys.ROOT}/{site}/rsu/{rsu.id}/*"]
        rsu_uplinks = [f"{keys.ROOT}/{site}/rsu/*/*"]
        devices.append((rsu.id, _device_rules(rsu.id, rsu_keys, rsu_uplinks, [dt_all])))
    for cav in dep.cavs:
        uplink = [keys.cav_state(site, cav.id), keys.cav_objects(site, cav.id)]
        reads = [keys.cav_route(site, cav.id), dt_all]
        cav_uplinks = [keys.all_of(site, "cav", "state"), keys.all_of(site, "cav", "objects")]
        devices.append((cav.id, _device_rules(cav.id, uplink, cav_uplinks, reads)))
    site_all = [f"{keys.ROOT}/{site}/**"]
    everything = [*PUB, "declare_subscriber", "query", "reply", "declare_queryable",
                  "liveliness_token", "liveliness_query", "declare_liveliness_subscriber"]
    devices.append((CLOUD_ID, [_rule(f"{CLOUD_ID} {flow}", everything, flow, site_all)
                               for flow in ("ingress", "egress")]))
    rules = [rule for _, device_rules in devices for rule in device_rules]
    subjects = [{"id": device, "cert_common_names": [device]} for device, _ in devices]
    policies = [{"id": f"{device} policy", "rules": [r["id"] for r in device_rules],
                 "subjects": [device]} for device, device_rules in devices]
    return {"enabled": True, "default_permission": "deny", "rules": rules,
            "subjects": subjects, "policies": policies}
