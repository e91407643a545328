"""Ed25519 signatures of the cloud's RouteReply: only the cloud steers a vehicle.

The cloud signs every reply (HTTP answer and zenoh push) with its private key
(`cloud.route_signing_key`, a PKCS#8 PEM file, mode 0600, only on the cloud); each CAV checks it
with the public key every device's deployment holds (`cloud.route_public_key`, the raw 32-byte
key in base64) and installs nothing it cannot verify. The signed bytes are the reply's msgpack
encoding without its `signature` field (msgspec encodes a Struct's fields in their declared
order and omits defaults, so a decoded reply re-encodes to the same bytes), after a domain tag
so no other SMDT message can be passed off as a route. Ed25519 and its 64-byte signatures come
from the `cryptography` package (RFC 8032).
"""

from __future__ import annotations

import argparse
import base64
import binascii
import os
from collections.abc import Sequence
from pathlib import Path

import msgspec
from cryptography.exceptions import InvalidSignature
from cryptography.hazmat.primitives import serialization
from cryptography.hazmat.primitives.asymmetric.ed25519 import Ed25519PrivateKey, Ed25519PublicKey

from smdt.errors import ConfigError
from smdt.messages import RouteReply, encode

DOMAIN = b"smdt/route-reply/v1\0"


def signed_bytes(reply: RouteReply) -> bytes:
    """What the signature covers: the domain tag and the reply without its signature."""
    return DOMAIN + encode(msgspec.structs.replace(reply, signature=""))


def public_key_text(key: Ed25519PublicKey) -> str:
    """The YAML form of a public key: its 32 raw bytes in base64."""
    raw = key.public_bytes(serialization.Encoding.Raw, serialization.PublicFormat.Raw)
    return base64.b64encode(raw).decode()


def parse_public_key(text: str, where: str = "cloud.route_public_key") -> Ed25519PublicKey:
    """A base64 raw Ed25519 public key; ValueError naming `where` when it is not one."""
    try:
        raw = base64.b64decode(text, validate=True)
    except binascii.Error:
        raise ValueError(f"{where}: not base64") from None
    if len(raw) != 32:
        raise ValueError(f"{where}: an Ed25519 public key has 32 bytes, got {len(raw)}")
    return Ed25519PublicKey.from_public_bytes(raw)


class RouteSigner:
    """The cloud's side: signs replies with the private key."""

    def __init__(self, key: Ed25519PrivateKey) -> None:
        self.key = key
        self.public_text = public_key_text(key.public_key())

    @staticmethod
    def from_file(path: Path) -> RouteSigner:
        """Load a PKCS#8 PEM Ed25519 private key; a ConfigError naming the file otherwise."""
        try:
            data = path.read_bytes()
        except OSError as err:
            raise ConfigError(str(path), [("", f"cannot read: {err.strerror or err}")]) from None
        try:
            key = serialization.load_pem_private_key(data, password=None)
        except (ValueError, TypeError) as err:
            raise ConfigError(str(path), [("", f"not a PEM private key: {err}")]) from None
        if not isinstance(key, Ed25519PrivateKey):
            raise ConfigError(str(path), [("", "the route signing key must be Ed25519")])
        return RouteSigner(key)

    def sign(self, reply: RouteReply) -> RouteReply:
        signature = self.key.sign(signed_bytes(reply)).hex()
        return msgspec.structs.replace(reply, signature=signature)


class RouteVerifier:
    """A CAV's side: is this reply the cloud's, unchanged?"""

    def __init__(self, key: Ed25519PublicKey) -> None:
        self.key = key

    def verify(self, reply: RouteReply) -> str:
        """'' when the signature is the cloud's; else why not (unsigned, forged)."""
        if not reply.signature:
            return "unsigned"
        try:
            self.key.verify(bytes.fromhex(reply.signature), signed_bytes(reply))
        except InvalidSignature:
            return "bad signature"
        return ""


def new_key_file(path: Path) -> str:
    """Write a new Ed25519 private key (PKCS#8 PEM, mode 0600, never over an existing file);
    returns its public key in the YAML form."""
    key = Ed25519PrivateKey.generate()
    pem = key.private_bytes(serialization.Encoding.PEM, serialization.PrivateFormat.PKCS8,
                            serialization.NoEncryption())
    path.parent.mkdir(parents=True, exist_ok=True)
    fd = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o600)
    with os.fdopen(fd, "wb") as out:
        out.write(pem)
    return public_key_text(key.public_key())


def key_file(path: Path) -> str:
    """The public key of the signing key in `path`, made first when there is none (rigs and
    the demo make their own key in their run folder)."""
    if not path.exists():
        return new_key_file(path)
    return RouteSigner.from_file(path).public_text


def main(argv: Sequence[str] | None = None) -> int:
    """`smdt route-key FILE`: a new signing key in FILE (0600); prints the public key line."""
    parser = argparse.ArgumentParser(prog="smdt route-key", description=main.__doc__)
    parser.add_argument("file", type=Path, help="where the private key goes (must not exist)")
    args = parser.parse_args(argv)
    try:
        public = new_key_file(args.file)
    except FileExistsError:
        raise ConfigError(str(args.file), [("", "exists: a signing key is never overwritten")]
                          ) from None
    print(f"route_signing_key: {args.file}\nroute_public_key: {public}")
    return 0
