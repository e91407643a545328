"""Runs `smdt cav` with a fake vehicle ECU on the same python-can virtual bus, in one process.

python-can's virtual bus only connects buses of one process, so the ECU lives beside the daemon:
`python -m smdt.fakes.vehicle.ecu_host --report tcp/127.0.0.1:7450 -- --config X --id cav-1`.
The ECU publishes every SMDT_MODE_CMD it decodes as JSON on `fake/<site>/cav/<id>/ecu/mode` and
takes {"speed_kph", "gear", "autonomy", "driver_override"} on `fake/<site>/cav/<id>/ecu/set`, over a
zenoh session that dials `--report`. The daemon itself is the unchanged `smdt cav` entry point.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import sys
from collections.abc import Sequence

import can
import zenoh

from smdt import keys
from smdt.agents.cav import daemon
from smdt.config import ZenohConfig, load_deployment
from smdt.drivers.can.vehicle import load_map
from smdt.fakes.vehicle.ecu import FakeEcu, ModeCommand
from smdt.transport import open_session


def mode_key(site: str, cav_id: str) -> str:
    return keys.rig(site, "cav", cav_id, "ecu", "mode")


def set_key(site: str, cav_id: str) -> str:
    return keys.rig(site, "cav", cav_id, "ecu", "set")


def main(argv: Sequence[str]) -> int:
    parser = argparse.ArgumentParser(prog="python -m smdt.fakes.vehicle.ecu_host",
                                     description=__doc__)
    parser.add_argument("--report", required=True, help="zenoh locator for reports and control")
    parser.add_argument("--speed-kph", type=float, default=18.0)
    parser.add_argument("cav_args", nargs=argparse.REMAINDER, help="-- then smdt cav arguments")
    args = parser.parse_args(argv)
    cav_args = [a for a in args.cav_args if a != "--"]
    ids = argparse.ArgumentParser(add_help=False)
    ids.add_argument("--config", required=True)
    ids.add_argument("--id", required=True)
    known, _ = ids.parse_known_args(cav_args)
    dep = load_deployment(known.config)
    cav = dep.cav(known.id)
    if cav.can is None or cav.can.interface != "virtual":
        print("ecu_host: the CAV needs can.interface 'virtual'", file=sys.stderr)
        return 2
    session = open_session(ZenohConfig(mode="peer", connect=[args.report]))
    report = session.declare_publisher(mode_key(dep.site, cav.id))

    def on_mode(cmd: ModeCommand) -> None:
        report.put(json.dumps(dataclasses.asdict(cmd)).encode())

    ecu = FakeEcu(can.Bus(interface="virtual", channel=cav.can.channel), load_map(cav.can),
                  on_mode=on_mode).start()
    ecu.speed_kph = args.speed_kph

    def on_set(sample: zenoh.Sample) -> None:
        for name, value in json.loads(sample.payload.to_bytes()).items():
            if name in ("speed_kph", "gear", "autonomy", "driver_override"):
                setattr(ecu, name, value)

    sub = session.declare_subscriber(set_key(dep.site, cav.id), on_set)
    try:
        return daemon.main(cav_args)
    finally:
        sub.undeclare()
        ecu.stop()
        session.close()


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
