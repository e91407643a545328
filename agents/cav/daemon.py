"""`smdt cav --config deploy/field.yaml --id cav-1`: the CAV edge daemon on the Autoware PC.

Foreground process, JSON log lines on stdout, Prometheus metrics on `metrics_port`. READY is
sent once the daemon knows where its traffic goes (a link is up, or it went standalone);
WATCHDOG only from the main loop; SIGTERM stops the loop, closes everything, exits 0.
"""

from __future__ import annotations

import argparse
import logging
import time

from smdt.agents.cav.node import STATE_RATE_HZ, CavAgent
from smdt.agents.cav.parts import open_parts
from smdt.config import load_deployment
from smdt.errors import ConfigError
from smdt.lifecycle import Lifecycle, start_metrics
from smdt.logs import setup_logging
from smdt.messages import Place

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
    lifecycle = Lifecycle(f"cav {cav_id}")
    lifecycle.install_signal_handlers()
    parts = open_parts(dep, cav_id, destination)
    try:
        agent = CavAgent(parts)
        start_metrics(parts.cav.metrics_port, parts.metrics.registry)
        parts.route.start(parts.initial)
        assert parts.prober is not None
        parts.prober.start()

        def step(now: float) -> None:
            agent.step(now)
            if agent.decided:
                lifecycle.ready(f"{cav_id}: link {agent.uplink.active or 'none'}, "
                                f"mode {agent.mode.value}")

        log.info("cav %s: %d links, Autoware %s, CAN %s", cav_id, len(parts.cav.links),
                 parts.cav.autoware.flavour, "on" if parts.vehicle else "off")
        lifecycle.run(step, 1.0 / STATE_RATE_HZ)
    finally:
        t0 = time.monotonic()
        parts.close()
        log.info("closed in %.2f s", time.monotonic() - t0)
        lifecycle.shutdown()
    return 0


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(prog="smdt cav", description=__doc__.splitlines()[0])
    parser.add_argument("--config", required=True, help="deployment YAML")
    parser.add_argument("--id", required=True, help="CAV id in the deployment")
    parser.add_argument("--destination", help="EDGE[:POS] or X,Y (default: the config's)")
    parser.add_argument("--log-level", default="info")
    parser.add_argument("--plain-logs", action="store_true", help="text logs, not JSON lines")
    args = parser.parse_args(argv)
    setup_logging(args.log_level, json_lines=not args.plain_logs)
    dest = parse_place(args.destination) if args.destination else None
    return run(args.config, args.id, dest)
