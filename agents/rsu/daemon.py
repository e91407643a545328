"""`smdt rsu --config deploy/field.yaml --id rsu-3`: the RSU edge daemon; `smdt rsu replay BAG`.

The shell around `node.RsuNode`: options, signals, sd_notify, Prometheus metrics on
`metrics_port`, JSON log lines on stdout (or text). READY once zenoh is up and the LiDAR is
receiving (or the Autoware subscription is declared); WATCHDOG from the main loop only;
SIGTERM drains and exits 0.
"""

from __future__ import annotations

import argparse
import logging
import os
import sys
import time

# Multithreaded BLAS stalls the 2-core RSU box (see SensorPose.columns_to_map): one thread per
# library, set before numpy is first imported; an operator's own setting wins.
for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS", "BLIS_NUM_THREADS",
             "VECLIB_MAXIMUM_THREADS", "NUMEXPR_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

from smdt.agents.rsu.bag.replay import BagReplay, bag_info, play  # noqa: E402
from smdt.agents.rsu.node import POLL_S, RsuNode  # noqa: E402
from smdt.agents.rsu.uplink import Uplink  # noqa: E402
from smdt.config import ZenohConfig, load_deployment  # noqa: E402
from smdt.errors import ConfigError  # noqa: E402
from smdt.lifecycle import Lifecycle, start_metrics  # noqa: E402
from smdt.logs import add_log_arguments, setup_logging_from  # noqa: E402
from smdt.security.tls import device_settings, warn_if_insecure  # noqa: E402
from smdt.transport import open_session  # noqa: E402

log = logging.getLogger("smdt.rsu")

DEFAULT_ROUTER = "tcp/127.0.0.1:7447"


def run(config: str, rsu_id: str) -> int:
    lifecycle = Lifecycle(f"rsu {rsu_id}")
    lifecycle.install_signal_handlers()
    dep = load_deployment(config)
    warn_if_insecure(dep, f"rsu {rsu_id}")
    node = RsuNode(dep, rsu_id)
    try:
        metrics = start_metrics(node.rsu.metrics_port, node.metrics.registry)
        node.open()
        bound: dict[str, int | str] = dict(node.perception.ports())
        if metrics is not None:
            bound["metrics"] = metrics
        lifecycle.bound(bound)  # before READY: the LiDAR must know where to send
        while not lifecycle.stop.is_set():
            node.step(POLL_S)
            if node.ready():
                lifecycle.ready(f"{rsu_id}: {node.perception.kind} perception")
            lifecycle.alive()
    finally:
        node.close()
        lifecycle.shutdown()
    return 0


def replay(args: argparse.Namespace) -> int:
    if args.speed < 0:
        raise ConfigError("--speed", [("", f"0 (as fast as possible) or more, not {args.speed}")])
    info = bag_info(args.bag)
    if args.config:
        dep = load_deployment(args.config)
        rsu_id = args.id or info.rsu_id
        if rsu_id is None:
            raise ConfigError(args.config, [("", "the bag names no RSU: give --id")])
        rsu, site, zcfg = dep.rsu(rsu_id), dep.site, dep.rsu(rsu_id).zenoh or dep.transport.edge
        warn_if_insecure(dep, f"rsu {rsu_id} replay")
        extra = device_settings(dep, rsu_id)
    else:
        rsu, site = info.rsu_config(), info.site
        if site is None:
            raise ConfigError(str(info.path), [("", "the bag names no site: give --config")])
        zcfg = ZenohConfig(mode="client", connect=[args.connect or DEFAULT_ROUTER])
        extra = {}
        log.warning("rsu replay without --config: plain zenoh to %s, no TLS (a lab only)",
                    zcfg.connect[0])
    source = BagReplay(info, rsu, use_points=not args.objects)
    lifecycle = Lifecycle(f"rsu {rsu.id} replay")
    lifecycle.install_signal_handlers()
    session = open_session(zcfg, extra)
    uplink = Uplink(session, site, rsu.id)
    try:
        # zenoh drops what no subscriber hears: give the cloud a moment to match us
        deadline = time.monotonic() + args.wait_subscribers
        while (time.monotonic() < deadline and not uplink.has_subscribers()
               and not lifecycle.stop.wait(0.02)):
            pass
        log.info("replaying %s (%s) as rsu %s at speed %s", info.path, source.source, rsu.id,
                 args.speed or "max")
        sent = play(source.results(), lambda r: uplink.send_objects(r.objects, r.sensed_at),
                    speed=args.speed, stop=lifecycle.stop)
        log.info("replayed %d object lists (%s)", sent, dict(source.counts))
    finally:
        uplink.close()
        session.close()
    return 0


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="smdt rsu", description=__doc__.splitlines()[0])
    parser.add_argument("--config", help="deployment YAML")
    parser.add_argument("--id", help="RSU id in the deployment")
    add_log_arguments(parser)
    return parser


def _replay_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="smdt rsu replay",
                                     description="publish a recorded RSU bag as ObjectLists")
    parser.add_argument("bag", help="bag directory written by `record.bag`")
    parser.add_argument("--config", help="deployment YAML (default: the bag's own metadata)")
    parser.add_argument("--id", help="RSU id to publish as (default: the recorded one)")
    parser.add_argument("--speed", type=float, default=1.0,
                        help="replay speed factor; 0 = as fast as possible")
    parser.add_argument("--objects", action="store_true",
                        help="publish the recorded object lists even when points are recorded")
    parser.add_argument("--connect", help=f"zenoh router without --config ({DEFAULT_ROUTER})")
    parser.add_argument("--wait-subscribers", type=float, default=2.0, metavar="S",
                        help="wait up to S seconds for a subscriber before replaying")
    add_log_arguments(parser, default_format="text")
    return parser


def main(argv: list[str]) -> int:
    if argv[:1] == ["replay"]:
        args = _replay_parser().parse_args(argv[1:])
        setup_logging_from(args)
        return replay(args)
    args = _parser().parse_args(argv)
    if not args.config or not args.id:
        _parser().error("--config and --id are required (or: smdt rsu replay BAG)")
    setup_logging_from(args)
    return run(args.config, args.id)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
