"""The `smdt` command: a lazy table of sub-commands, each a module with `main(argv) -> int`.

Sub-command modules are imported only when picked (as python-can picks interfaces), so
`smdt validate` starts fast and a missing optional dependency fails only its own command.
"""

from __future__ import annotations

import importlib
import sys
from collections.abc import Sequence

from smdt import __version__
from smdt.errors import SmdtError

# name -> (module, one-line help). A module's `main(argv)` gets the arguments after the name.
COMMANDS: dict[str, tuple[str, str]] = {
    "validate": ("smdt.validate", "check a deployment YAML and print every error with its path"),
    "token": ("smdt.token_cli", "make a bearer token file (`token new`), print its sha256"),
    "cloud": ("smdt.cloud.daemon", "run the cloud DT engine and navigation service"),
    "rsu": ("smdt.agents.rsu.daemon", "run an RSU edge daemon (or `rsu replay BAG`)"),
    "cav": ("smdt.agents.cav.daemon", "run a CAV edge daemon"),
    "route-key": ("smdt.route_signature",
                  "make the cloud's route signing key; prints cloud.route_public_key"),
    "ip-allow": ("smdt.ip_allow", "print an edge unit's IPAddressAllow drop-in from a deployment"),
    "route": ("smdt.cloud.routing.cli", "print the fastest route between two edges of a network"),
    "lidar": ("smdt.drivers.robosense.cli",
              "decode RoboSense captures (`lidar decode`, `lidar info`)"),
    "sim": ("smdt.sim.cli", "large-scale SUMO evaluation (`sim run`, `sim sweep`)"),
    "demo": ("smdt.demo.cli", "run the field proof-of-concept demo on this machine"),
    "bench": ("smdt.bench.cli", "benchmarks that print a figure beside its baseline"),
    "pki": ("smdt.security.pki_cli", "make the field's CA and device certificates (init|issue)"),
    "acl": ("smdt.security.acl_cli", "print the cloud router's zenoh config with access control"),
}


def _usage() -> str:
    width = max(len(name) for name in COMMANDS)
    rows = "\n".join(f"  {name:<{width}}  {text}" for name, (_, text) in COMMANDS.items())
    return f"usage: smdt [--version] COMMAND [ARGS...]\n\ncommands:\n{rows}\n"


def main(argv: Sequence[str] | None = None) -> int:
    args = list(sys.argv[1:] if argv is None else argv)
    if not args or args[0] in {"-h", "--help", "help"}:
        sys.stdout.write(_usage())
        return 0 if args else 2
    if args[0] == "--version":
        print(f"smdt {__version__}")
        return 0
    name, rest = args[0], args[1:]
    if name not in COMMANDS:
        sys.stderr.write(f"smdt: unknown command {name!r}\n\n{_usage()}")
        return 2
    module_name, _ = COMMANDS[name]
    try:
        module = importlib.import_module(module_name)
    except ModuleNotFoundError as err:
        if err.name and module_name.startswith(err.name):
            sys.stderr.write(f"smdt: command {name!r} is not available in this build\n")
            return 2
        raise
    try:
        return int(module.main(rest) or 0)
    except SmdtError as err:
        sys.stderr.write(f"smdt {name}: error: {err}\n")
        return 2
    except KeyboardInterrupt:
        return 130


if __name__ == "__main__":
    sys.exit(main())
