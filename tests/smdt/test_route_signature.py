"""Route signatures: what the cloud signs survives msgpack and JSON and nothing else verifies;
keys from files and the deployment; `smdt route-key`."""

from __future__ import annotations

import stat
from pathlib import Path

import msgspec
import pytest
from cryptography.hazmat.primitives.asymmetric.ed25519 import Ed25519PrivateKey

from smdt.cli import main as cli
from smdt.cloud.service import route_signer
from smdt.config import Deployment
from smdt.errors import ConfigError, MessageError
from smdt.messages import RouteReply, decode, decode_json, encode, encode_json
from smdt.route_signature import (
    RouteSigner,
    RouteVerifier,
    key_file,
    parse_public_key,
    public_key_text,
)

REPLY = RouteReply(src="cloud", seq=7, stamp=1797000000.25, cav_id="cav-1", route_id="cav-1-3",
                   version=2, links=["O2A", "A2D"], nodes=["O", "A", "D"], length_m=61.5,
                   eta_s=11.1, waypoints_url="http://127.0.0.1:8080/v1/routes/cav-1-3/"
                   "waypoints.csv?version=2", sha256="ab" * 32, planner_ms=0.7)


@pytest.fixture
def keys() -> tuple[RouteSigner, RouteVerifier]:
    signer = RouteSigner(Ed25519PrivateKey.generate())
    return signer, RouteVerifier(parse_public_key(signer.public_text))


def test_a_signed_reply_verifies_after_msgpack_and_json(keys) -> None:
    signer, verifier = keys
    signed = signer.sign(REPLY)
    assert len(signed.signature) == 128
    assert verifier.verify(decode(encode(signed), RouteReply)) == ""
    assert verifier.verify(decode_json(encode_json(signed), RouteReply)) == ""


@pytest.mark.parametrize("change", [
    {"links": ["O2A", "A2B"]}, {"cav_id": "cav-2"}, {"version": 3}, {"sha256": "cd" * 32},
    {"waypoints_url": "http://evil/x.csv"}, {"stamp": 1797000000.5},
])
def test_any_change_after_signing_is_caught(keys, change: dict) -> None:
    signer, verifier = keys
    assert verifier.verify(msgspec.structs.replace(signer.sign(REPLY), **change)) == \
        "bad signature"


def test_unsigned_and_foreign_signatures_are_refused(keys) -> None:
    _, verifier = keys
    assert verifier.verify(REPLY) == "unsigned"
    other = RouteSigner(Ed25519PrivateKey.generate())
    assert verifier.verify(other.sign(REPLY)) == "bad signature"


def test_a_route_id_that_could_leave_a_folder_does_not_decode() -> None:
    for bad in ("../../escaped", "..", ".", "a/b", ".hidden"):
        data = encode(msgspec.structs.replace(REPLY, route_id=bad))
        with pytest.raises(MessageError) as err:
            decode(data, RouteReply)
        assert err.value.field == "route_id"


def test_key_files_are_private_and_never_overwritten(tmp_path: Path, capsys) -> None:
    path = tmp_path / "route.pem"
    assert cli(["route-key", str(path)]) == 0
    out = capsys.readouterr().out
    assert stat.S_IMODE(path.stat().st_mode) == 0o600
    public = out.split("route_public_key: ")[1].strip()
    assert RouteSigner.from_file(path).public_text == public == key_file(path)
    assert cli(["route-key", str(path)]) == 2  # exists: refused
    assert "never overwritten" in capsys.readouterr().err


def test_the_cloud_refuses_a_key_that_is_not_the_public_keys_half(
        tmp_path: Path, field_deployment: Deployment) -> None:
    path = tmp_path / "route.pem"
    key_file(path)
    other = public_key_text(Ed25519PrivateKey.generate().public_key())
    cloud = field_deployment.cloud.model_copy(update={"route_signing_key": path,
                                                      "route_public_key": other})
    with pytest.raises(ConfigError, match="not the public half"):
        route_signer(field_deployment.model_copy(update={"cloud": cloud}))
    (tmp_path / "junk.pem").write_text("junk")
    cloud = cloud.model_copy(update={"route_signing_key": tmp_path / "junk.pem"})
    with pytest.raises(ConfigError, match="not a PEM private key"):
        route_signer(field_deployment.model_copy(update={"cloud": cloud}))
