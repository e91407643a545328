"""`smdt token new FILE` / `smdt token hash FILE`: make a bearer token, or print a token file's
sha256 — the value a deployment carries as `token_sha256` (the token itself stays on its device).

`new` writes a fresh token (`secrets.token_urlsafe`, 256 bits) to FILE, created 0600 and never
over an existing file, and prints only its sha256; neither command prints a token.
"""

from __future__ import annotations

import argparse
import os
import secrets
from pathlib import Path

from smdt.credentials import read_secret_file, token_sha256
from smdt.errors import ConfigError


def new(path: Path) -> str:
    """Write a fresh token to `path` (0600, exclusive); return its sha256."""
    token = secrets.token_urlsafe(32)
    try:
        fd = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_EXCL | os.O_NOFOLLOW, 0o600)
    except OSError as err:
        raise ConfigError(str(path), [("", f"cannot create: {err.strerror or err}")]) from None
    with os.fdopen(fd, "w", encoding="utf-8") as out:
        out.write(token + "\n")
    return token_sha256(token)


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(prog="smdt token", description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="what", required=True)
    sub.add_parser("new", help="write a new token to FILE (0600), print its sha256").add_argument(
        "file", type=Path)
    sub.add_parser("hash", help="print the sha256 of the token in FILE").add_argument(
        "file", type=Path)
    args = parser.parse_args(argv)
    if args.what == "new":
        print(new(args.file))
    else:
        print(token_sha256(read_secret_file(args.file, "token")))
    return 0
