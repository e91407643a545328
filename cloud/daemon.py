"""`smdt cloud --config deploy/field.yaml`: the cloud daemon (zenoh router + HTTP + DT engine).

The shell around `node.CloudNode`: options, signals, sd_notify, Prometheus metrics. The main
loop (Lifecycle.run at cloud.dt_rate_hz) steps the node; READY is sent once both the zenoh
session and the HTTP server are up; SIGTERM drains and exits 0.
"""

from __future__ import annotations

import argparse
import logging
import os
from pathlib import Path

from smdt.cloud.node import CloudNode
from smdt.cloud.service import CloudService
from smdt.cloud.twin import DigitalTwin
from smdt.config import load_deployment
from smdt.lifecycle import Lifecycle, start_metrics
from smdt.logs import add_log_arguments, setup_logging_from
from smdt.security.tls import warn_if_insecure

log = logging.getLogger("smdt.cloud")


def run(config_path: str) -> int:
    dep = load_deployment(config_path)
    warn_if_insecure(dep, "cloud")
    # the route journal: the config's folder, else the unit's StateDirectory= (systemd sets
    # $STATE_DIRECTORY), else memory only (route versions restart at a restart)
    state = dep.cloud.state_dir or (Path(os.environ["STATE_DIRECTORY"].split(":")[0])
                                    if os.environ.get("STATE_DIRECTORY") else None)
    if state is None:
        log.warning("no cloud.state_dir and no $STATE_DIRECTORY: the route store is in memory "
                    "only, and route versions start again after a restart")
    service = CloudService(dep, DigitalTwin.from_deployment(dep, state))
    if service.engine.nav.restored:
        log.info("route store restored from %s: %d users", state, service.engine.nav.restored)
    lifecycle = Lifecycle("cloud")
    lifecycle.install_signal_handlers()
    node: CloudNode | None = None
    try:
        node = CloudNode(service)
        node.open()
        metrics = start_metrics(dep.cloud.metrics_port, service.metrics.registry,
                                dep.cloud.metrics_host)
        locators = node.zenoh_locators()
        bound: dict[str, int | str] = {"http": node.http_port}
        bound.update({f"zenoh{i or ''}": loc for i, loc in enumerate(locators)})
        if metrics is not None:
            bound["metrics"] = metrics
        if node.foxglove is not None:
            bound["foxglove"] = node.foxglove.port
        lifecycle.bound(bound)
        service.ready = True
        lifecycle.ready(f"site {dep.site}: zenoh {locators}, "
                        f"http {dep.cloud.http.host}:{node.http_port}")
        lifecycle.run(node.step, 1.0 / dep.cloud.dt_rate_hz)
    finally:
        service.ready = False
        if node is not None:
            node.close()
        lifecycle.shutdown()
    return 0


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(prog="smdt cloud", description=__doc__.splitlines()[0])
    parser.add_argument("--config", required=True, help="deployment YAML")
    add_log_arguments(parser)
    args = parser.parse_args(argv)
    setup_logging_from(args)
    return run(args.config)
