"""systemd units (systemd-analyze verify and the directives the field needs) and install.sh."""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
UNITS = ROOT / "systemd"
INSTALL = ROOT / "deploy" / "install.sh"
UNIT_FILES = ["smdt-cloud.service", "smdt-rsu@.service", "smdt-cav@.service"]


def directives(unit: Path) -> dict[str, str]:
    found: dict[str, str] = {}
    for line in unit.read_text().splitlines():
        if "=" in line and not line.startswith(("#", ";")):
            key, value = line.split("=", 1)
            found[key.strip()] = value.strip()
    return found


@pytest.mark.parametrize("name", UNIT_FILES)
def test_unit_has_the_field_directives(name: str) -> None:
    d = directives(UNITS / name)
    assert d["Type"] == "notify"
    assert int(d["WatchdogSec"]) > 0
    assert d["Restart"] == "on-failure"
    assert d["User"] == "smdt"
    assert d["StateDirectory"].startswith("smdt/")
    assert d["ProtectSystem"] == "strict"
    assert d["NoNewPrivileges"] == "true"
    # the CAV binds each radio link to its interface (SO_BINDTODEVICE): CAP_NET_RAW, no more
    assert d["CapabilityBoundingSet"] == ("CAP_NET_RAW" if name.startswith("smdt-cav") else "")
    assert "--config /etc/smdt/deployment.yaml" in d["ExecStart"]
    if "@" in name:
        assert d["ExecStart"].endswith("--id %i")
    assert d["UMask"] == "0077"
    assert d["MemoryMax"].endswith("G")
    assert int(d["TasksMax"]) > 0
    assert d["ProtectProc"] == "invisible"
    assert d["ProcSubset"] == "pid"
    assert d["SystemCallFilter"] == "~@privileged @resources"  # after @system-service


def _tool() -> str:
    tool = shutil.which("systemd-analyze")
    if tool is None:
        if os.environ.get("CI"):
            pytest.fail("systemd-analyze missing in CI: .ci/run must install Debian's systemd")
        pytest.skip("systemd-analyze is not installed on this machine")
    return tool


# what `systemd-analyze security` listed as open before issue 13; none may be open now
CLOSED = ("SystemCallFilter=~@resources", "SystemCallFilter=~@privileged", "ProtectProc=",
          "ProcSubset=", "UMask=", "RemoveIPC=", "PrivateMounts=")


@pytest.mark.parametrize("name", UNIT_FILES)
def test_systemd_analyze_security_lists_none_of_the_closed_items(tmp_path: Path,
                                                                 name: str) -> None:
    tool = _tool()
    venv = Path(sys.executable).parent.parent
    target = tmp_path / name.replace("@.", "@dev-1.")
    text = (UNITS / name).read_text().replace("/opt/smdt/venv", str(venv))
    if "cav" in name:  # with the drop-in install.sh writes from the field deployment
        drop = subprocess.run([sys.executable, "-m", "smdt.cli", "ip-allow", "--config",
                               str(ROOT / "deploy" / "field.yaml"), "cav", "cav-1"],
                              capture_output=True, text=True, check=True).stdout
        text = text.replace("\n[Install]", "".join(
            line + "\n" for line in drop.splitlines() if line.startswith("IPAddress")
        ) + "\n[Install]")
    target.write_text(text)
    done = subprocess.run([tool, "security", "--offline=yes", str(target)],
                          capture_output=True, text=True, check=False)
    assert "Overall exposure level" in done.stdout, done.stdout + done.stderr
    still_open = [line.split()[1] for line in done.stdout.splitlines()
                  if line.startswith("✗")]
    assert not [item for item in still_open if item.startswith(CLOSED)], still_open
    if "cav" in name:  # systemd-analyze still charges 0.1 for any allow-list; it has one
        assert "defines IP address allow list" in done.stdout


def test_systemd_analyze_verify(tmp_path: Path) -> None:
    tool = _tool()
    # The units name the installed venv; point them at this test's venv so the binary exists.
    venv = Path(sys.executable).parent.parent
    checked = []
    for name in UNIT_FILES:
        text = (UNITS / name).read_text().replace("/opt/smdt/venv", str(venv))
        target = tmp_path / name.replace("@.", "@dev-1.")
        target.write_text(text)
        checked.append(str(target))
    done = subprocess.run([tool, "verify", *checked], capture_output=True, text=True, check=False)
    assert done.returncode == 0, done.stdout + done.stderr
    assert done.stderr.strip() == "", done.stderr


def install(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run(["bash", str(INSTALL), *args], capture_output=True, text=True,
                          check=False, timeout=120)


def test_install_dry_run_prints_and_changes_nothing(tmp_path: Path) -> None:
    prefix = tmp_path / "opt"
    token = tmp_path / "cav-1.token"
    token.write_text("demo-token-cav-1-robocar\n")
    done = install("--dry-run", "--lab", "--token", str(token), "--prefix", str(prefix), "cav",
                   "cav-1")
    assert done.returncode == 0, done.stderr
    out = done.stdout
    assert re.search(r"would run: useradd .*smdt$", out, re.M) or "unchanged: user smdt" in out
    assert f"would run: python3 -m venv {prefix}/venv" in out
    assert re.search(r"would run: \S+/venv/bin/python -m pip install .*\[cav\]$", out, re.M), out
    assert "/etc/smdt/deployment.yaml" in out
    assert "would run: systemctl enable --now smdt-cav@cav-1.service" in out
    assert re.search(r"would run: install -m 0600 .*cav-1.token /etc/smdt/secrets/cav-1.token$",
                     out, re.M)
    assert "demo-token-cav-1-robocar" not in out  # the secret's path is printed, never its value
    assert not prefix.exists()


@pytest.mark.parametrize(("role", "unit"), [(["cloud"], "smdt-cloud.service"),
                                            (["rsu", "rsu-3"], "smdt-rsu@rsu-3.service")])
def test_install_into_a_root_is_idempotent(tmp_path: Path, role: list[str], unit: str) -> None:
    first = install("--root", str(tmp_path), "--skip-venv", "--lab", *role)
    assert first.returncode == 0, first.stderr
    assert f"done: {unit}" in first.stdout
    etc = tmp_path / "etc" / "smdt"
    assert (etc / "deployment.yaml").read_text() == (ROOT / "deploy/field.yaml").read_text()
    assert etc.stat().st_mode & 0o777 == 0o750
    for path in etc.iterdir():
        assert path.stat().st_mode & 0o777 == 0o640, path
    for name in UNIT_FILES:
        assert (tmp_path / "etc/systemd/system" / name).is_file()
    second = install("--root", str(tmp_path), "--skip-venv", "--lab", *role)
    assert second.returncode == 0
    changed = [line for line in second.stdout.splitlines() if line.startswith("run:")]
    assert changed == [], changed
    assert not list(etc.glob("*.bak"))


def test_install_keeps_secrets_to_their_device(tmp_path: Path) -> None:
    # the lab file has every CAV's token inline: refused without --lab
    refused = install("--root", str(tmp_path), "--skip-venv", "rsu", "rsu-1")
    assert refused.returncode == 2
    assert "inline token" in refused.stderr
    # a CAV needs its own token file, installed 0600 in a 0700 folder
    assert install("--root", str(tmp_path), "--skip-venv", "--lab", "cav", "cav-1").returncode == 2
    token = tmp_path / "given.token"
    token.write_text("demo-token-cav-1-robocar\n")
    done = install("--root", str(tmp_path), "--skip-venv", "--lab", "--token", str(token), "cav",
                   "cav-1")
    assert done.returncode == 0, done.stderr
    secrets = tmp_path / "etc/smdt/secrets"
    assert secrets.stat().st_mode & 0o777 == 0o700
    assert (secrets / "cav-1.token").stat().st_mode & 0o777 == 0o600
    assert (secrets / "cav-1.token").read_text() == token.read_text()
    assert list(secrets.iterdir()) == [secrets / "cav-1.token"]  # no other CAV's token
    unit = directives(tmp_path / "etc/systemd/system/smdt-cav@.service")
    assert unit["LoadCredential"] == "token:/etc/smdt/secrets/%i.token"


@pytest.mark.parametrize("args", [[], ["rsu"], ["cloud", "x"], ["cav", "a/b"], ["tram", "t1"]])
def test_install_rejects_bad_roles(args: list[str]) -> None:
    done = install("--dry-run", *args)
    assert done.returncode == 2
    assert "Traceback" not in done.stderr


def test_install_writes_the_vehicle_can_bitrate_for_systemd_networkd(tmp_path: Path) -> None:
    env = {**os.environ, "PYTHON": sys.executable}
    token = tmp_path / "cav-1.token"
    token.write_text("demo-token-cav-1-robocar\n")
    done = subprocess.run(["bash", str(INSTALL), "--root", str(tmp_path), "--skip-venv", "--lab",
                           "--token", str(token), "cav", "cav-1"], capture_output=True,
                          text=True, check=False, timeout=120, env=env)
    assert done.returncode == 0, done.stderr
    network = (tmp_path / "etc/systemd/network/80-smdt-can0.network").read_text()
    assert "[Match]\nName=can0\n" in network
    assert "[CAN]\nBitRate=500000\n" in network  # deploy/field.yaml cavs[0].can.bitrate
