"""The demo's copy of the field deployment: deploy/field.yaml on loopback ports and with every
file inside the run directory, so a demo runs beside anything else on the machine.

Every port starts at 0: the process that listens binds it and reports what it got (ports.json
in its runtime folder, smdt.bound_ports); the run fills `Ports` in from those reports and writes
the deployment again before it starts a process that dials them. Each CAV gets its own radios
(a proxy per link), its own Autoware zenoh endpoint and namespace (the two vehicles' Autoware
topics never meet), its own CAN multicast group and metrics port; each RSU its own LiDAR ports
and the demo's detection rate. By default (`tls`) the
field's links are TLS with access control, as on the field: the run makes its own CA and a
certificate per device in RUN/pki (smdt.security.pki); the radios proxy the TLS bytes
unchanged. Only `smdt demo --insecure` makes the run say `insecure: true` (plain TCP/HTTP).
"""

from __future__ import annotations

import datetime as dt
import os
import tempfile
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from smdt.route_signature import key_file
from smdt.security import pki

ROOT = Path(__file__).resolve().parents[1]
FIELD = ROOT / "deploy" / "field.yaml"


@dataclass
class Ports:
    """Every loopback port of one run; 0 until the process that binds it has reported it."""

    zenoh: int = 0
    http: int = 0
    edge_zenoh: int = 0  # where the RSUs dial the cloud's router, when not `zenoh` (a proxy)
    world: int = 0  # the SUMO world's zenoh (boxes to LiDARs)
    lidar: dict[str, tuple[int, int]] = field(default_factory=dict)  # rsu -> (msop, difop)
    links: dict[str, dict[str, tuple[int, int]]] = field(default_factory=dict)  # http, zenoh
    autoware: dict[str, int] = field(default_factory=dict)
    metrics: dict[str, int] = field(default_factory=dict)
    radio_control: dict[str, int] = field(default_factory=dict)


def can_group(run_key: int, index: int) -> str:
    """An IPv4 multicast group unique to this run and CAV: `run_key` (the demo's pid: no two
    living processes share one) and the CAV's index share the group's 24 free bits."""
    bits = ((run_key & 0x3FFFFF) << 2) | (index & 0x3)
    return f"239.{bits >> 16 & 0xFF}.{bits >> 8 & 0xFF}.{bits & 0xFF}"


def make_pki(folder: Path, devices: list[str]) -> dict[str, str]:
    """A CA and every device's certificate in `folder` (kept if already there, so a rerun of
    the same run folder keeps its certificates); the deployment's `transport.tls`."""
    now = dt.datetime.now(dt.timezone.utc)
    if not (folder / pki.CA_CERT).is_file():
        pki.init_folder(folder, now)
    for device in [pki.CLOUD_ID, *devices]:
        if not (folder / f"{device}.crt").is_file():
            pki.issue_into(folder, device, ["127.0.0.1", "localhost"], now)
    return {"ca": str(folder / pki.CA_CERT), "dir": str(folder)}


def demo_deployment(field_yaml: Path, run: Path, ports: Ports, *, rsu_rate_hz: float,
                    readers: Sequence[str] = (), tls: bool = True,
                    run_key: int | None = None) -> dict[str, Any]:
    """The field deployment (as a dict) moved onto `ports` and into `run`; `readers` are the
    live view's operator tokens (`smdt demo --view`), `tls` makes the run's own CA."""
    run_key = os.getpid() if run_key is None else run_key
    src = field_yaml.parent
    dep = yaml.safe_load(field_yaml.read_text(encoding="utf-8"))
    dep["network"]["net"] = str((src / dep["network"]["net"]).resolve())
    proto, http_scheme = ("tls", "https") if tls else ("tcp", "http")
    router = f"{proto}/127.0.0.1:{ports.zenoh}"
    edge = f"{proto}/127.0.0.1:{ports.edge_zenoh}" if ports.edge_zenoh else router
    dep["transport"] = {"cloud": {"mode": "router", "listen": [router]},
                        "edge": {"mode": "client", "connect": [edge]}}
    if tls:
        dep["transport"]["tls"] = make_pki(run / "pki", [r["id"] for r in dep["rsus"]] +
                                           [c["id"] for c in dep["cavs"]])
    else:
        dep["transport"]["insecure"] = True
    dep["cloud"]["http"] = {**dep["cloud"].get("http", {}), "host": "127.0.0.1",
                            "port": ports.http}
    signing_key = run / "route_signing.pem"  # the run's own route key: pushes are signed
    dep["cloud"].update(route_signing_key=str(signing_key),
                        route_public_key=key_file(signing_key))
    if readers:  # the live view's tokens, beside the field's operator (demo collect reads)
        dep["cloud"]["http"]["readers"] = [*dep["cloud"]["http"].get("readers", []), *(
            {"name": f"view-{i}", "token": token} for i, token in enumerate(readers))]
    for rsu in dep["rsus"]:
        msop, difop = ports.lidar.get(rsu["id"], (0, 0))
        # the fake units send from loopback: bind it and take packets only from it
        rsu["lidar"].update(host="127.0.0.1", sensor_host="127.0.0.1", msop_port=msop,
                            difop_port=difop)
        rsu["rate_hz"] = rsu_rate_hz
    for index, cav in enumerate(dep["cavs"]):
        cid = cav["id"]
        state = run / cid
        ns = cid.replace("-", "")
        aw = ports.autoware.get(cid, 0)
        cav["autoware"]["zenoh"] = {"mapping": "ros2dds", "connect": [f"tcp/127.0.0.1:{aw}"],
                                    "namespace": ns}
        if cav["autoware"]["flavour"] == "ai":
            cav["autoware"]["waypoint_dir"] = str(state / "waypoints")
        cav["metrics_port"] = ports.metrics.get(cid, 0)
        cav["can"] = {**cav["can"], "interface": "udp_multicast",
                      "channel": can_group(run_key, index),
                      "dbc": str((src / cav["can"]["dbc"]).resolve())}  # signals, counters kept
        cav["standalone"]["queue_dir"] = str(state / "queue")
        links = ports.links.get(cid, {})
        for link in cav["links"]:
            http, zen = links.get(link["name"], (0, 0))
            link["http"] = f"{http_scheme}://127.0.0.1:{http}"
            link["zenoh"] = f"{proto}/127.0.0.1:{zen}"
            for real in ("interface", "source"):  # the field's radios; here loopback proxies
                link.pop(real, None)
    return dep


def write_run(run: Path, ports: Ports, *, rsu_rate_hz: float,
              field_yaml: Path = FIELD, readers: Sequence[str] = (),
              tls: bool = True) -> Path:
    """Write the run's deployment (run/field.yaml, replaced atomically: a process starting
    meanwhile reads the old or the new one whole) and make its folders; returns the path."""
    run.mkdir(parents=True, exist_ok=True)
    dep = demo_deployment(field_yaml, run, ports, rsu_rate_hz=rsu_rate_hz, readers=readers,
                          tls=tls)
    for cav in dep["cavs"]:
        (run / cav["id"]).mkdir(exist_ok=True)
    path = run / "field.yaml"
    fd, tmp = tempfile.mkstemp(prefix=".field-", suffix=".yaml", dir=run)
    with os.fdopen(fd, "w", encoding="utf-8") as out:
        out.write(yaml.safe_dump(dep, sort_keys=False))
    os.replace(tmp, path)
    return path
