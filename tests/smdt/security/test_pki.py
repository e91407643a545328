"""The field's CA and device certificates: names, modes, refusals."""

from __future__ import annotations

import datetime as dt
import ipaddress
import stat
from pathlib import Path

import pytest
from cryptography import x509

from smdt.cli import main as smdt
from smdt.security import pki

NOW = dt.datetime(2026, 1, 1, tzinfo=dt.timezone.utc)


def test_device_certificate_is_signed_by_the_ca_and_names_the_device(tmp_path: Path) -> None:
    pki.init_folder(tmp_path, NOW)
    files = pki.issue_into(tmp_path, "cloud", ["127.0.0.1", "cloud.example.org"], NOW)
    cert = x509.load_pem_x509_certificate(files.cert.read_bytes())
    ca = x509.load_pem_x509_certificate(files.ca.read_bytes())
    cert.verify_directly_issued_by(ca)
    assert pki.common_name(files.cert.read_bytes()) == "cloud"
    san = cert.extensions.get_extension_for_class(x509.SubjectAlternativeName).value
    assert san.get_values_for_type(x509.DNSName) == ["cloud", "cloud.example.org"]
    assert san.get_values_for_type(x509.IPAddress) == [ipaddress.ip_address("127.0.0.1")]
    assert cert.extensions.get_extension_for_class(x509.BasicConstraints).value.ca is False
    assert cert.not_valid_after_utc <= ca.not_valid_after_utc


def test_keys_are_private_and_a_ca_is_not_replaced_by_accident(tmp_path: Path) -> None:
    pki.init_folder(tmp_path, NOW)
    files = pki.issue_into(tmp_path, "rsu-1", [], NOW)
    assert stat.S_IMODE((tmp_path / pki.CA_KEY).stat().st_mode) == 0o600
    assert stat.S_IMODE(files.key.stat().st_mode) == 0o600
    first = files.ca.read_bytes()
    with pytest.raises(pki.PkiError, match="already"):
        pki.init_folder(tmp_path, NOW)
    assert files.ca.read_bytes() == first
    pki.init_folder(tmp_path, NOW, force=True)
    assert files.ca.read_bytes() != first


@pytest.mark.parametrize("bad", ["../x", "a/b", ".", "..", ".hidden", "", "x" * 65])
def test_device_ids_that_could_escape_the_folder_are_refused(tmp_path: Path, bad: str) -> None:
    pki.init_folder(tmp_path, NOW)
    with pytest.raises(pki.PkiError, match="device id"):
        pki.issue_into(tmp_path, bad, [], NOW)
    assert sorted(p.name for p in tmp_path.iterdir()) == [pki.CA_CERT, pki.CA_KEY]


def test_issue_without_a_ca_says_so(tmp_path: Path) -> None:
    with pytest.raises(pki.PkiError, match="smdt pki init"):
        pki.issue_into(tmp_path, "rsu-1", [], NOW)


def test_cli_init_and_issue(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    folder = tmp_path / "pki"
    assert smdt(["pki", "init", "--dir", str(folder)]) == 0
    assert smdt(["pki", "issue", "cav-1", "--dir", str(folder), "--host", "10.0.0.5"]) == 0
    assert pki.common_name((folder / "cav-1.crt").read_bytes()) == "cav-1"
    assert smdt(["pki", "issue", "../cav", "--dir", str(folder)]) == 2
    assert "device id" in capsys.readouterr().err
