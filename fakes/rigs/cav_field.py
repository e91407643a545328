"""The parts of the CAV rig that are plain data: the field it runs on, its options, what the
test subscriber on the cloud's router saw, and the deployment YAML it writes."""

from __future__ import annotations

import datetime as dt
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from smdt.messages import CavState, ObjectList
from smdt.route_signature import key_file
from smdt.security import pki

ROOT = Path(__file__).resolve().parents[2]
NET = ROOT / "deploy" / "field.net.xml"
DBC = ROOT / "deploy" / "field_vehicle.dbc"
# the field DBC's frames each carry a 4-bit rolling counter (as deploy/field.yaml declares)
FIELD_DBC_COUNTERS = {frame: {"counter": "counter"} for frame in (
    "VEHICLE_SPEED", "GEAR_STATE", "AUTONOMY_STATE", "SMDT_MODE_CMD")}
SITE = "rig"
CAV = "cav-1"
TOKEN = "rig-token-cav-1-0123456789"
READER = "rig-read-token-operator-0123"  # an operator's token for the cloud's /metrics
LINKS = (("wimax", "wimax"), ("wifi", "wifi"), ("mmwave", "mmwave"))
ROUTES = [{"id": "route-1", "edges": ["O2A", "A2B", "B2C", "C2E"], "default": True},
          {"id": "route-2", "edges": ["O2A", "A2D", "D2C", "C2E"]}]


@dataclass
class Arrival:
    received: float
    seq: int
    stamp: float = 0.0
    mode: str = ""
    active_link: str = ""
    route_id: str = ""
    route_version: int = 0
    x: float = 0.0
    y: float = 0.0


@dataclass
class Observer:
    """What reached the cloud's router on the CAV's keys (a test subscriber)."""

    states: list[Arrival] = field(default_factory=list)
    objects: list[Arrival] = field(default_factory=list)
    changed: threading.Condition = field(default_factory=threading.Condition)

    def on_state(self, _key: str, m: CavState) -> None:
        with self.changed:
            self.states.append(Arrival(time.time(), m.seq, m.stamp, m.mode.value,
                                       m.active_link, m.route_id, m.route_version, m.x, m.y))
            self.changed.notify_all()

    def on_objects(self, _key: str, m: ObjectList) -> None:
        with self.changed:
            self.objects.append(Arrival(time.time(), m.seq, m.stamp))
            self.changed.notify_all()

    def wait(self, pred: Callable[[Observer], bool], timeout: float) -> bool:
        with self.changed:
            return self.changed.wait_for(lambda: pred(self), timeout)


@dataclass
class RigOptions:
    flavour: str = "ai"
    engage: bool = False  # Universe: autoware.engage
    probe_interval_s: float = 0.1
    probe_timeout_s: float = 0.3
    down_count: int = 3
    up_count: int = 5
    after_s: float = 1.0
    queue_max: int = 10_000
    can: bool = True
    load_delay_s: float = 0.0
    objects: bool = False  # onboard perception: one pedestrian beside the road, every 2nd pose
    speed_mps: float = 20 / 3.6
    start_s: float = 2.0  # where on the default route the vehicle starts
    thresholds: dict[str, Any] = field(default_factory=dict)
    # Real networks instead of loopback radios (network namespaces): the cloud listens on
    # `cloud_host`, each link dials the cloud at its own address, Autoware is at
    # `autoware_host`, and the CAV process is started through `cav_wrapper`
    # (e.g. ["ip", "netns", "exec", "vehicle"]).
    notify: bool = False  # give the CAV a NOTIFY_SOCKET (and a 2 s watchdog), record what it says
    link_hosts: dict[str, str] | None = None
    link_interfaces: dict[str, str] | None = None  # each link's own interface (netns test)
    frame: dict[str, Any] | None = None  # the CAV's map frame in the net's (its `frame`)
    cloud_host: str = "127.0.0.1"
    autoware_host: str = "127.0.0.1"
    cav_wrapper: tuple[str, ...] = ()
    # mutual TLS + the generated access control on zenoh, HTTPS to the cloud, with a CA made
    # in the rig's folder (as on the field); False only for a test of what a device checks
    # itself once the transport's protection is gone (a lab's `insecure: true`)
    tls: bool = True


def rig_pki(folder: Path, hosts: list[str]) -> dict[str, str]:
    """A CA with the cloud's and the CAV's certificates in `folder` (kept when there, so a
    rewrite of the rig's YAML keeps them): the deployment's `transport.tls`."""
    now = dt.datetime.now(dt.timezone.utc)
    if not (folder / pki.CA_CERT).is_file():
        pki.init_folder(folder, now)
    for device in (pki.CLOUD_ID, CAV):
        if not (folder / f"{device}.crt").is_file():
            pki.issue_into(folder, device, sorted({"127.0.0.1", "localhost", *hosts}), now)
    return {"ca": str(folder / pki.CA_CERT), "dir": str(folder)}


def secure(o: RigOptions, http: str, zenoh: str) -> tuple[str, str]:
    """A link's (http, zenoh) addresses as the rig's transport dials them: https and tls/
    with TLS on."""
    if not o.tls:
        return http, zenoh
    return http.replace("http://", "https://", 1), zenoh.replace("tcp/", "tls/", 1)



def rig_deployment(o: RigOptions, p: dict[str, int],
                   link_address: Callable[[str], tuple[str, str]],
                   workdir: Path) -> dict[str, Any]:
    """The deployment YAML (as a dict) of a rig with ports `p` and files under `workdir`; a
    port of 0 is bound by whoever listens there and read back (smdt.fakes.rigs.ports)."""
    signing_key = workdir / "route_signing.pem"
    router = f"{'tls' if o.tls else 'tcp'}/{o.cloud_host}:{p['zenoh']}"
    links = [{"name": name, "kind": kind, "priority": i + 1,
              "http": secure(o, *link_address(name))[0], "zenoh": secure(o, *link_address(name))[1],
              "probe_interval_s": o.probe_interval_s, "probe_timeout_s": o.probe_timeout_s,
              "down_count": o.down_count, "up_count": o.up_count}
             | ({"interface": o.link_interfaces[name]} if o.link_interfaces else {})
             for i, (name, kind) in enumerate(LINKS)]
    autoware: dict[str, Any] = {"flavour": o.flavour, "zenoh": {
        "mapping": "ros2dds", "connect": [f"tcp/{o.autoware_host}:{p['autoware']}"],
        "namespace": "cav1"}}
    if o.flavour == "ai":
        autoware["waypoint_dir"] = str(workdir / "waypoints")
    else:
        autoware["engage"] = o.engage
    cav: dict[str, Any] = {
        "id": CAV, "token": TOKEN, "v_max_kmh": 20, "autoware": autoware, "links": links,
        "standalone": {"after_s": o.after_s, "queue_dir": str(workdir / "state"),
                       "queue_max": o.queue_max},
        "destination": {"edge": "C2E", "pos": 30}, "default_route": "route-1",
        "metrics_port": p["metrics"]}
    if o.frame:
        cav["frame"] = o.frame
    if o.can:
        cav["can"] = {"interface": "virtual", "channel": "rig-can",  # one process's bus
                      "dbc": str(DBC), "frames": FIELD_DBC_COUNTERS}
    return {"site": SITE, "network": {"net": str(NET), "speed_limit_kmh": 20},
            "transport": {"cloud": {"mode": "router", "listen": [router]},
                          "edge": {"mode": "client", "connect": [router]},
                **({"tls": rig_pki(workdir / "pki", [o.cloud_host,
                                                    *(o.link_hosts or {}).values()])}
                   if o.tls else {"insecure": True})},
            "cloud": {"http": {"host": o.cloud_host, "port": p["http"],
                               "readers": [{"name": "rig", "token": READER}]}, "dt_rate_hz": 10,
                      "thresholds": o.thresholds, "route_signing_key": str(signing_key),
                      "route_public_key": key_file(signing_key)},
            "cavs": [cav], "routes": ROUTES}

