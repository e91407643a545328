"""zenoh key expressions of DESIGN.md, built in one place."""

from __future__ import annotations

import re
from typing import Final, NamedTuple

_ID = re.compile(r"^[A-Za-z0-9_\-][A-Za-z0-9_.\-]{0,63}$")  # no leading '.': never '..'
ROOT: Final = "smdt"
RIG_ROOT: Final = "fake"


def _check(kind: str, value: str) -> str:
    if not _ID.match(value):
        raise ValueError(f"{kind} {value!r} cannot be used in a key expression "
                         "(A-Z a-z 0-9 _ . -, not starting with '.')")
    return value


def _key(site: str, *parts: str) -> str:
    return "/".join((ROOT, _check("site", site), *parts))


def rsu_objects(site: str, rsu_id: str) -> str:
    return _key(site, "rsu", _check("RSU id", rsu_id), "objects")


def rsu_health(site: str, rsu_id: str) -> str:
    return _key(site, "rsu", _check("RSU id", rsu_id), "health")


def cav_state(site: str, cav_id: str) -> str:
    return _key(site, "cav", _check("CAV id", cav_id), "state")


def cav_objects(site: str, cav_id: str) -> str:
    return _key(site, "cav", _check("CAV id", cav_id), "objects")


def cav_route(site: str, cav_id: str) -> str:
    return _key(site, "cav", _check("CAV id", cav_id), "route")


def dt_events(site: str) -> str:
    return _key(site, "dt", "events")


def dt_snapshot(site: str) -> str:
    return _key(site, "dt", "snapshot")


def rig(site: str, *parts: str) -> str:
    """A key of a test rig's or the demo's control plane (fake ECU, the demo world's boxes):
    `fake/<site>/...`, never under `smdt/`, so no access rule of the field covers it."""
    return "/".join((RIG_ROOT, _check("site", site), *(_check("key part", p) for p in parts)))


def all_objects(site: str) -> str:
    """RSU and CAV object lists of a site."""
    return _key(site, "*", "*", "objects")


def all_of(site: str, role: str, topic: str) -> str:
    """e.g. all_of(site, 'cav', 'state') -> smdt/<site>/cav/*/state."""
    return _key(site, _check("role", role), "*", _check("topic", topic))


class DeviceKey(NamedTuple):
    site: str
    role: str  # "rsu" | "cav"
    device: str
    topic: str


def parse_device_key(key: str) -> DeviceKey | None:
    """smdt/<site>/<role>/<id>/<topic> -> its parts; None for any other key."""
    parts = key.split("/")
    if len(parts) != 5 or parts[0] != ROOT or parts[2] not in {"rsu", "cav"}:
        return None
    return DeviceKey(parts[1], parts[2], parts[3], parts[4])
