"""The field's certificate authority: one CA, one key and certificate per device.

A PKI folder holds `ca.crt` (every box gets it), `ca.key` (stays with the operator) and, per
device, `<id>.crt` + `<id>.key`; the certificate's subject common name is the device id, which
is what the cloud's zenoh router matches in its access-control subjects (`cert_common_names`,
zenoh DEFAULT_CONFIG.json5 `access_control.subjects`, eclipse-zenoh/zenoh at 98fc881). Keys are
ECDSA P-256 in PKCS#8 PEM (what rustls, under zenoh's TLS link, loads), written 0600. Leaf
certificates carry serverAuth and clientAuth (the cloud both listens for zenoh and serves
HTTPS; devices authenticate as mTLS clients) and a subjectAltName list: rustls checks the
name a client dialled against it (`transport.link.tls.verify_name_on_connect`), so the cloud's
certificate must name the hosts and addresses it is reached at.
"""

from __future__ import annotations

import datetime as dt
import ipaddress
import os
import re
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

from cryptography import x509
from cryptography.hazmat.primitives import hashes, serialization
from cryptography.hazmat.primitives.asymmetric import ec
from cryptography.x509.oid import ExtendedKeyUsageOID, NameOID

from smdt.errors import SmdtError

CLOUD_ID = "cloud"  # the common name of the cloud's certificate
CA_CERT = "ca.crt"
CA_KEY = "ca.key"
CA_DAYS = 3650
DEVICE_DAYS = 825
# The deployment's DeviceId pattern: an id becomes a file name and a zenoh subject.
_ID = re.compile(r"^[A-Za-z0-9_\-][A-Za-z0-9_.\-]{0,63}$")


class PkiError(SmdtError, ValueError):
    """A PKI folder or request that cannot be used; the message names the file or field."""


@dataclass(frozen=True)
class DeviceFiles:
    """Where one device's credentials are."""

    ca: Path
    cert: Path
    key: Path


def check_device_id(device: str) -> str:
    """`device` if it may name a certificate and its files (no `/`, no leading `.`)."""
    if not _ID.match(device) or device in {".", ".."}:
        raise PkiError(f"device id {device!r}: use 1-64 of A-Z a-z 0-9 _ . - "
                       "(not starting with '.')")
    return device


def device_files(folder: Path, device: str) -> DeviceFiles:
    check_device_id(device)
    return DeviceFiles(folder / CA_CERT, folder / f"{device}.crt", folder / f"{device}.key")


def _new_key() -> ec.EllipticCurvePrivateKey:
    return ec.generate_private_key(ec.SECP256R1())


def _key_pem(key: ec.EllipticCurvePrivateKey) -> bytes:
    return key.private_bytes(serialization.Encoding.PEM, serialization.PrivateFormat.PKCS8,
                             serialization.NoEncryption())


def _write(path: Path, data: bytes, mode: int) -> None:
    """Write with `mode` from the first byte (a key is never briefly world-readable)."""
    tmp = path.with_name(f".{path.name}.tmp")
    fd = os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, mode)
    try:
        os.write(fd, data)
        os.fchmod(fd, mode)
    finally:
        os.close(fd)
    os.replace(tmp, path)


def make_ca(name: str, now: dt.datetime, days: int = CA_DAYS) -> tuple[bytes, bytes]:
    """A self-signed CA as (certificate PEM, key PEM)."""
    key = _new_key()
    subject = x509.Name([x509.NameAttribute(NameOID.COMMON_NAME, name)])
    cert = (
        x509.CertificateBuilder()
        .subject_name(subject).issuer_name(subject)
        .public_key(key.public_key())
        .serial_number(x509.random_serial_number())
        .not_valid_before(now - dt.timedelta(minutes=5))
        .not_valid_after(now + dt.timedelta(days=days))
        .add_extension(x509.BasicConstraints(ca=True, path_length=0), critical=True)
        .add_extension(x509.KeyUsage(digital_signature=False, content_commitment=False,
                                     key_encipherment=False, data_encipherment=False,
                                     key_agreement=False, key_cert_sign=True, crl_sign=True,
                                     encipher_only=False, decipher_only=False), critical=True)
        .add_extension(x509.SubjectKeyIdentifier.from_public_key(key.public_key()),
                       critical=False)
        .sign(key, hashes.SHA256())
    )
    return cert.public_bytes(serialization.Encoding.PEM), _key_pem(key)


def _san(device: str, hosts: Sequence[str]) -> list[x509.GeneralName]:
    names: list[x509.GeneralName] = [x509.DNSName(device)]
    for host in hosts:
        try:
            names.append(x509.IPAddress(ipaddress.ip_address(host)))
        except ValueError:
            if not re.match(r"^[A-Za-z0-9*]([A-Za-z0-9.\-]*[A-Za-z0-9])?$", host):
                raise PkiError(f"host {host!r} is neither an IP address nor a DNS name") from None
            names.append(x509.DNSName(host))
    unique: list[x509.GeneralName] = []
    for name in names:
        if name not in unique:
            unique.append(name)
    return unique


def issue_device(ca_cert_pem: bytes, ca_key_pem: bytes, device: str, hosts: Sequence[str],
                 now: dt.datetime, *, days: int = DEVICE_DAYS) -> tuple[bytes, bytes]:
    """A certificate for `device` (CN = its id, SAN = its id and `hosts`) signed by the CA,
    as (certificate PEM, key PEM)."""
    check_device_id(device)
    ca_cert = x509.load_pem_x509_certificate(ca_cert_pem)
    ca_key = serialization.load_pem_private_key(ca_key_pem, password=None)
    if not isinstance(ca_key, ec.EllipticCurvePrivateKey):
        raise PkiError("ca.key: not an ECDSA key made by `smdt pki init`")
    key = _new_key()
    cert = (
        x509.CertificateBuilder()
        .subject_name(x509.Name([x509.NameAttribute(NameOID.COMMON_NAME, device)]))
        .issuer_name(ca_cert.subject)
        .public_key(key.public_key())
        .serial_number(x509.random_serial_number())
        .not_valid_before(now - dt.timedelta(minutes=5))
        .not_valid_after(min(now + dt.timedelta(days=days), ca_cert.not_valid_after_utc))
        .add_extension(x509.BasicConstraints(ca=False, path_length=None), critical=True)
        .add_extension(x509.KeyUsage(digital_signature=True, content_commitment=False,
                                     key_encipherment=False, data_encipherment=False,
                                     key_agreement=True, key_cert_sign=False, crl_sign=False,
                                     encipher_only=False, decipher_only=False), critical=True)
        .add_extension(x509.ExtendedKeyUsage([ExtendedKeyUsageOID.SERVER_AUTH,
                                              ExtendedKeyUsageOID.CLIENT_AUTH]), critical=False)
        .add_extension(x509.SubjectAlternativeName(_san(device, hosts)), critical=False)
        .add_extension(x509.SubjectKeyIdentifier.from_public_key(key.public_key()),
                       critical=False)
        .add_extension(x509.AuthorityKeyIdentifier.from_issuer_public_key(ca_key.public_key()),
                       critical=False)
        .sign(ca_key, hashes.SHA256())
    )
    return cert.public_bytes(serialization.Encoding.PEM), _key_pem(key)


def init_folder(folder: Path, now: dt.datetime, name: str = "SMDT field CA",
                force: bool = False) -> Path:
    """Make a CA in `folder` (created 0700); refuses to replace an existing one unless `force`."""
    folder.mkdir(mode=0o700, parents=True, exist_ok=True)
    cert_path, key_path = folder / CA_CERT, folder / CA_KEY
    if not force and (cert_path.exists() or key_path.exists()):
        raise PkiError(f"{folder}: a CA is already there ({CA_CERT}); pass --force to replace it "
                       "(every device certificate it signed stops working)")
    cert, key = make_ca(name, now)
    _write(key_path, key, 0o600)
    _write(cert_path, cert, 0o644)
    return cert_path


def issue_into(folder: Path, device: str, hosts: Sequence[str], now: dt.datetime) -> DeviceFiles:
    """Issue `device`'s key and certificate with the CA of `folder`, written beside it."""
    files = device_files(folder, device)
    try:
        ca_cert, ca_key = files.ca.read_bytes(), (folder / CA_KEY).read_bytes()
    except OSError as err:
        raise PkiError(f"{folder}: no CA to sign with ({err.strerror}); run `smdt pki init` "
                       "first") from None
    cert, key = issue_device(ca_cert, ca_key, device, hosts, now)
    _write(files.key, key, 0o600)
    _write(files.cert, cert, 0o644)
    return files


def common_name(cert_pem: bytes) -> str:
    """The subject common name of a PEM certificate."""
    cert = x509.load_pem_x509_certificate(cert_pem)
    attrs = cert.subject.get_attributes_for_oid(NameOID.COMMON_NAME)
    if not attrs:
        raise PkiError("certificate has no common name")
    value = attrs[0].value
    return value if isinstance(value, str) else value.decode()
