"""A CAV's radios on loopback: one `Radio` per link, proxying the cloud's HTTP and zenoh ports.

`python -m smdt.fakes.radio.cav_radios --config deploy/field.yaml --id cav-1 --control
127.0.0.1:9100` listens on every link's `http` and `zenoh` port of that CAV (port 0: the kernel
picks; every bound port goes to $RUNTIME_DIRECTORY/ports.json as `control`, `<link>.http`,
`<link>.zenoh`) and forwards to the cloud's HTTP port and zenoh listener; faults are set over
a small HTTP control API:
`POST /radios/{name}` with {"delay_ms": [20, 42], "bandwidth_bps": 2e6, "drop_conn_pct": 5,
"loss_pct": 5, "reorder_pct": 5, "outage": "blackhole" | "refuse" | null}; `GET /radios`
lists faults and counters.
"""

from __future__ import annotations

import argparse
import dataclasses
import signal
import threading
from collections.abc import Sequence
from typing import Annotated, Any, Literal
from urllib.parse import urlsplit

from fastapi import FastAPI, HTTPException
from pydantic import BaseModel, ConfigDict, Field

from smdt.bound_ports import report_ports
from smdt.config import Deployment, load_deployment
from smdt.fakes.radio.proxy import Faults, Outage, RadioProxy
from smdt.fakes.rigs.ports import HttpThread
from smdt.sdnotify import Notifier

Kind = Literal["http", "zenoh"]


def host_port(text: str) -> tuple[str, int]:
    """'tcp/127.0.0.1:7447', 'http://h:8080' or 'h:8080' -> ('h', port)."""
    if "://" in text:
        parts = urlsplit(text)
        return parts.hostname or "127.0.0.1", 80 if parts.port is None else parts.port
    text = text.split("/", 1)[1] if "/" in text else text
    host, _, port = text.rpartition(":")
    return host.strip("[]") or "127.0.0.1", int(port)


class Radio:
    """One radio link: a proxy per cloud port, all with the same faults."""

    def __init__(self, name: str, targets: dict[Kind, tuple[str, int]],
                 ports: dict[Kind, int] | None = None, seed: int | None = None) -> None:
        self.name = name
        self.proxies = {kind: RadioProxy(f"{name}-{kind}", target, port=(ports or {}).get(kind, 0),
                                         seed=seed)
                        for kind, target in targets.items()}

    def start(self) -> Radio:
        for proxy in self.proxies.values():
            proxy.start()
        return self

    def port(self, kind: Kind) -> int:
        return self.proxies[kind].port

    @property
    def http_url(self) -> str:
        return f"http://127.0.0.1:{self.port('http')}"

    @property
    def zenoh_locator(self) -> str:
        return f"tcp/127.0.0.1:{self.port('zenoh')}"

    @property
    def faults(self) -> Faults:
        return next(iter(self.proxies.values())).faults

    @property
    def cut_at(self) -> float | None:
        return next(iter(self.proxies.values())).cut_at

    def set(self, **changes: Any) -> None:
        for proxy in self.proxies.values():
            proxy.set(**changes)

    def cut(self, mode: Outage = "blackhole") -> None:
        for proxy in self.proxies.values():
            proxy.cut(mode)

    def restore(self) -> None:
        for proxy in self.proxies.values():
            proxy.restore()

    def outage_in(self, start_s: float, duration_s: float, mode: Outage = "blackhole") -> None:
        for proxy in self.proxies.values():
            proxy.outage_in(start_s, duration_s, mode)

    def describe(self) -> dict[str, Any]:
        return {"faults": dataclasses.asdict(self.faults),
                "ports": {k: p.port for k, p in self.proxies.items()},
                "stats": {k: dataclasses.asdict(p.stats) for k, p in self.proxies.items()}}

    def stop(self) -> None:
        for proxy in self.proxies.values():
            proxy.stop()


def radios_for(dep: Deployment, cav_id: str) -> dict[str, Radio]:
    """Radios listening on a CAV's configured link ports, forwarding to the cloud of `dep`."""
    cloud_http = (dep.cloud.http.host, dep.cloud.http.port)
    cloud_zenoh = host_port(dep.transport.cloud.listen[0]) if dep.transport.cloud.listen else None
    radios = {}
    for link in dep.cav(cav_id).links:
        targets: dict[Kind, tuple[str, int]] = {"http": cloud_http}
        ports: dict[Kind, int] = {"http": host_port(link.http)[1]}
        if link.zenoh and cloud_zenoh:
            targets["zenoh"] = cloud_zenoh
            ports["zenoh"] = host_port(link.zenoh)[1]
        radios[link.name] = Radio(link.name, targets, ports)
    return radios


class FaultsBody(BaseModel):
    model_config = ConfigDict(extra="forbid")
    delay_ms: tuple[float, float] | None = None
    bandwidth_bps: float | None = None
    drop_conn_pct: Annotated[float, Field(ge=0, le=100)] | None = None
    loss_pct: Annotated[float, Field(ge=0, le=100)] | None = None
    reorder_pct: Annotated[float, Field(ge=0, le=100)] | None = None
    outage: Outage | None = None


def control_app(radios: dict[str, Radio]) -> FastAPI:
    app = FastAPI(title="SMDT fake radios")

    @app.get("/radios")
    def list_radios() -> dict[str, Any]:
        return {name: radio.describe() for name, radio in radios.items()}

    @app.post("/radios/{name}")
    def set_faults(name: str, body: FaultsBody) -> dict[str, Any]:
        radio = radios.get(name)
        if radio is None:
            raise HTTPException(404, f"no radio {name!r}; have {sorted(radios)}")
        changes = body.model_dump(exclude_unset=True)
        outage = changes.pop("outage", "keep")
        if changes:
            radio.set(**changes)
        if outage is None:
            radio.restore()
        elif outage != "keep":
            radio.cut(outage)
        return radio.describe()

    return app


def main(argv: Sequence[str]) -> int:
    parser = argparse.ArgumentParser(prog="python -m smdt.fakes.radio.cav_radios",
                                     description=__doc__)
    parser.add_argument("--config", required=True)
    parser.add_argument("--id", required=True, help="CAV id whose links to serve")
    parser.add_argument("--control", default="127.0.0.1:9100",
                        help="host:port of the control API (port 0: the kernel picks)")
    args = parser.parse_args(argv)
    radios = radios_for(load_deployment(args.config), args.id)
    for radio in radios.values():
        radio.start()
    host, port = host_port(args.control)
    # uvicorn re-raises a SIGTERM it caught in the main thread once it has shut down (exit
    # 143): serve from a thread and stop it on our own signal handler, so SIGTERM exits 0.
    stop = threading.Event()
    signal.signal(signal.SIGTERM, lambda *_: stop.set())
    signal.signal(signal.SIGINT, lambda *_: stop.set())
    control = HttpThread(control_app(radios), host, port, name="radio-control").start()
    bound: dict[str, int | str] = {"control": control.port}
    for name, radio in radios.items():
        bound.update({f"{name}.{kind}": proxy.port for kind, proxy in radio.proxies.items()})
    report_ports(bound, Notifier())
    try:
        while not stop.wait(0.5) and control.alive:
            pass
    finally:
        control.stop()
        for radio in radios.values():
            radio.stop()
    return 0


if __name__ == "__main__":
    import sys

    sys.exit(main(sys.argv[1:]))
