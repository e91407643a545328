"""`smdt cav --config deploy/field.yaml --id cav-1`: the CAV edge daemon on the Autoware PC.

The shell around `node.CavNode`: options, signals, sd_notify, Prometheus metrics on
`metrics_port`, JSON log lines on stdout (or text). READY once the node knows where its traffic
goes (a link is up, or it went standalone); WATCHDOG only from the main loop; SIGTERM stops the
loop, closes everything, exits 0.
"""

from __future__ import annotations

import argparse
import logging
import time

from smdt.agents.cav.node import STATE_RATE_HZ, CavNode
from smdt.config import load_deployment
from smdt.errors import ConfigError
from smdt.lifecycle import Lifecycle, start_metrics
from smdt.logs import add_log_arguments, setup_logging_from
from smdt.messages import Place
from smdt.security.tls import warn_if_insecure

log = logging.getLogger("smdt.cav")


def parse_place(text: str) -> Place:
    """EDGE[:POS] or X,Y."""
    if "," in text:
        x, _, y = text.partition(",")
        try:
            return Place(x=float(x), y=float(y))
        except ValueError:
            pass
    else:
        edge, _, pos = text.partition(":")
        try:
            return Place(edge=edge, pos=float(pos) if pos else 0.0)
        except ValueError:
            pass
    raise ConfigError("--destination", [("", f"{text!r} is neither EDGE[:POS] nor X,Y")])


def run(config: str, cav_id: str, destination: Place | None = None) -> int:
    dep = load_deployment(config)
    warn_if_insecure(dep, f"cav {cav_id}")
    lifecycle = Lifecycle(f"cav {cav_id}")
    lifecycle.install_signal_handlers()
    node = CavNode(dep, cav_id, destination)
    try:
        metrics = start_metrics(node.cav.metrics_port, node.metrics.registry)
        node.open()
        lifecycle.bound({"metrics": metrics} if metrics is not None else {})

        def step(now: float) -> None:
            node.step(now)
            if node.decided:
                lifecycle.ready(f"{cav_id}: link {node.uplink.active or 'none'}, "
                                f"mode {node.mode.value}")

        log.info("cav %s: %d links, Autoware %s, CAN %s", cav_id, len(node.cav.links),
                 node.cav.autoware.flavour, "on" if node.vehicle else "off")
        lifecycle.run(step, 1.0 / STATE_RATE_HZ)
    finally:
        t0 = time.monotonic()
        node.close()
        log.info("closed in %.2f s", time.monotonic() - t0)
        lifecycle.shutdown()
    return 0


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(prog="smdt cav", description=__doc__.splitlines()[0])
    parser.add_argument("--config", required=True, help="deployment YAML")
    parser.add_argument("--id", required=True, help="CAV id in the deployment")
    parser.add_argument("--destination", help="EDGE[:POS] or X,Y (default: the config's)")
    add_log_arguments(parser)
    args = parser.parse_args(argv)
    setup_logging_from(args)
    dest = parse_place(args.destination) if args.destination else None
    return run(args.config, args.id, dest)
