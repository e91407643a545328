"""`smdt cloud --config deploy/field.yaml`: the cloud daemon (zenoh router + HTTP + DT engine).

The shell around `node.CloudNode`: options, signals, sd_notify, Prometheus metrics. The main
loop (Lifecycle.run at cloud.dt_rate_hz) steps the node; READY is sent once both the zenoh
session and the HTTP server are up; SIGTERM drains and exits 0.
"""

from __future__ import annotations

import argparse

from smdt.cloud.node import CloudNode
from smdt.cloud.service import CloudService
from smdt.config import load_deployment
from smdt.lifecycle import Lifecycle, start_metrics
from smdt.logs import add_log_arguments, setup_logging_from


def run(config_path: str) -> int:
    dep = load_deployment(config_path)
    service = CloudService(dep)
    lifecycle = Lifecycle("cloud")
    lifecycle.install_signal_handlers()
    node: CloudNode | None = None
    try:
        node = CloudNode(service)
        node.open()
        metrics = start_metrics(dep.cloud.metrics_port, service.metrics.registry,
                                dep.cloud.http.host)
        locators = node.zenoh_locators()
        bound: dict[str, int | str] = {"http": node.http_port}
        bound.update({f"zenoh{i or ''}": loc for i, loc in enumerate(locators)})
        if metrics is not None:
            bound["metrics"] = metrics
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
