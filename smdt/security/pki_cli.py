"""`smdt pki init|issue DEVICE`: make the field's CA, and a key and certificate per device."""

from __future__ import annotations

import argparse
import datetime as dt
from collections.abc import Sequence
from pathlib import Path

from smdt.security import pki


def main(argv: Sequence[str]) -> int:
    parser = argparse.ArgumentParser(prog="smdt pki", description=__doc__)
    sub = parser.add_subparsers(dest="cmd", required=True)
    init = sub.add_parser("init", help="make a CA (ca.crt, ca.key) in --dir")
    init.add_argument("--dir", type=Path, required=True, help="the PKI folder (made 0700)")
    init.add_argument("--name", default="SMDT field CA", help="the CA's common name")
    init.add_argument("--force", action="store_true", help="replace an existing CA")
    issue = sub.add_parser("issue", help="issue DEVICE.crt and DEVICE.key (0600) with the CA")
    issue.add_argument("device", help="device id as in the deployment (rsu-1, cav-1, cloud)")
    issue.add_argument("--dir", type=Path, required=True, help="the PKI folder of `init`")
    issue.add_argument("--host", action="append", default=[],
                       help="a DNS name or IP address the device is reached at (repeatable; "
                            "the cloud's must name every host devices dial)")
    args = parser.parse_args(argv)
    now = dt.datetime.now(dt.timezone.utc)
    if args.cmd == "init":
        cert = pki.init_folder(args.dir, now, name=args.name, force=args.force)
        print(f"CA certificate {cert} (its key {args.dir / pki.CA_KEY} stays with the operator)")
        return 0
    files = pki.issue_into(args.dir, args.device, args.host, now)
    print(f"{args.device}: certificate {files.cert}, key {files.key} (install both and "
          f"{files.ca} on that device only)")
    return 0
