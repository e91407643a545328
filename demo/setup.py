"""The demo's copy of the field deployment: deploy/field.yaml with free loopback ports and
every file inside the run directory, so a demo runs beside anything else on the machine.

Each CAV gets its own radios (a proxy port per link), its own Autoware zenoh endpoint and
namespace (the two vehicles' Autoware topics never meet), its own CAN multicast group and
metrics port; each RSU its own LiDAR ports and the demo's detection rate. With `tls` the
field's links are TLS with access control, as on the field: the run makes its own CA and a
certificate per device in RUN/pki (smdt.security.pki); the radios proxy the TLS bytes
unchanged. Without it the run says `insecure: true` (the default until the CAV's probes, one
fresh connection each, fit a TLS handshake in their timeout behind the demo's radio delays).
"""

from __future__ import annotations

import datetime as dt
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from smdt.fakes.rigs.ports import free_port
from smdt.route_signature import key_file
from smdt.security import pki

ROOT = Path(__file__).resolve().parents[1]
FIELD = ROOT / "deploy" / "field.yaml"


@dataclass
class Ports:
    """Every loopback port of one run."""

    zenoh: int = field(default_factory=free_port)
    http: int = field(default_factory=free_port)
    world: int = field(default_factory=free_port)  # the SUMO world's zenoh (boxes to LiDARs)
    lidar: dict[str, tuple[int, int]] = field(default_factory=dict)  # rsu -> (msop, difop)
    links: dict[str, dict[str, tuple[int, int]]] = field(default_factory=dict)  # http, zenoh
    autoware: dict[str, int] = field(default_factory=dict)
    metrics: dict[str, int] = field(default_factory=dict)
    radio_control: dict[str, int] = field(default_factory=dict)


def can_group(port: int) -> str:
    """An IPv4 multicast group unique to this run (from a port only it holds)."""
    return f"239.74.{port >> 8 & 0xFF}.{port & 0xFF}"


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


def demo_deployment(field_yaml: Path, run: Path, ports: Ports, *,
                    rsu_rate_hz: float, readers: Sequence[str] = (),
                    tls: bool = False) -> dict[str, Any]:
    """The field deployment (as a dict) moved onto `ports` and into `run`; `readers` are the
    live view's operator tokens (`smdt demo --view`), `tls` makes the run's own CA."""
    src = field_yaml.parent
    dep = yaml.safe_load(field_yaml.read_text(encoding="utf-8"))
    dep["network"]["net"] = str((src / dep["network"]["net"]).resolve())
    proto, http_scheme = ("tls", "https") if tls else ("tcp", "http")
    router = f"{proto}/127.0.0.1:{ports.zenoh}"
    dep["transport"] = {"cloud": {"mode": "router", "listen": [router]},
                        "edge": {"mode": "client", "connect": [router]}}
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
        msop, difop = ports.lidar.setdefault(rsu["id"], (free_port(), free_port()))
        # the fake units send from loopback: bind it and take packets only from it
        rsu["lidar"].update(host="127.0.0.1", sensor_host="127.0.0.1", msop_port=msop,
                            difop_port=difop)
        rsu["rate_hz"] = rsu_rate_hz
    for cav in dep["cavs"]:
        cid = cav["id"]
        state = run / cid
        ns = cid.replace("-", "")
        aw = ports.autoware.setdefault(cid, free_port())
        cav["autoware"]["zenoh"] = {"mapping": "ros2dds", "connect": [f"tcp/127.0.0.1:{aw}"],
                                    "namespace": ns}
        if cav["autoware"]["flavour"] == "ai":
            cav["autoware"]["waypoint_dir"] = str(state / "waypoints")
        metrics = ports.metrics.setdefault(cid, free_port())
        cav["metrics_port"] = metrics
        cav["can"] = {**cav["can"], "interface": "udp_multicast", "channel": can_group(metrics),
                      "dbc": str((src / cav["can"]["dbc"]).resolve())}  # signals, counters kept
        cav["standalone"]["queue_dir"] = str(state / "queue")
        links = ports.links.setdefault(cid, {})
        for link in cav["links"]:
            http, zen = links.setdefault(link["name"], (free_port(), free_port()))
            link["http"] = f"{http_scheme}://127.0.0.1:{http}"
            link["zenoh"] = f"{proto}/127.0.0.1:{zen}"
            for real in ("interface", "source"):  # the field's radios; here loopback proxies
                link.pop(real, None)
        ports.radio_control.setdefault(cid, free_port())
    return dep


def write_run(run: Path, ports: Ports, *, rsu_rate_hz: float,
              field_yaml: Path = FIELD, readers: Sequence[str] = (),
              tls: bool = False) -> Path:
    """Write the run's deployment (run/field.yaml) and make its folders; returns the path."""
    run.mkdir(parents=True, exist_ok=True)
    dep = demo_deployment(field_yaml, run, ports, rsu_rate_hz=rsu_rate_hz, readers=readers,
                          tls=tls)
    for cav in dep["cavs"]:
        (run / cav["id"]).mkdir(exist_ok=True)
    path = run / "field.yaml"
    path.write_text(yaml.safe_dump(dep, sort_keys=False), encoding="utf-8")
    return path
