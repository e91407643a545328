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


def test_systemd_analyze_verify(tmp_path: Path) -> None:
    tool = shutil.which("systemd-analyze")
    if tool is None:
        if os.environ.get("CI"):
            pytest.fail("systemd-analyze missing in CI: .ci/run must install Debian's systemd")
        pytest.skip("systemd-analyze is not installed on this machine")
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
    done = install("--dry-run", "--prefix", str(prefix), "cav", "cav-1")
    assert done.returncode == 0, done.stderr
    out = done.stdout
    assert re.search(r"would run: useradd .*smdt$", out, re.M) or "unchanged: user smdt" in out
    assert f"would run: python3 -m venv {prefix}/venv" in out
    assert re.search(r"would run: \S+/venv/bin/python -m pip install .*\[cav\]$", out, re.M), out
    assert "/etc/smdt/deployment.yaml" in out
    assert "would run: systemctl enable --now smdt-cav@cav-1.service" in out
    assert not prefix.exists()


@pytest.mark.parametrize(("role", "unit"), [(["cloud"], "smdt-cloud.service"),
                                            (["rsu", "rsu-3"], "smdt-rsu@rsu-3.service")])
def test_install_into_a_root_is_idempotent(tmp_path: Path, role: list[str], unit: str) -> None:
    first = install("--root", str(tmp_path), "--skip-venv", *role)
    assert first.returncode == 0, first.stderr
    assert f"done: {unit}" in first.stdout
    etc = tmp_path / "etc" / "smdt"
    assert (etc / "deployment.yaml").read_text() == (ROOT / "deploy/field.yaml").read_text()
    for name in UNIT_FILES:
        assert (tmp_path / "etc/systemd/system" / name).is_file()
    second = install("--root", str(tmp_path), "--skip-venv", *role)
    assert second.returncode == 0
    changed = [line for line in second.stdout.splitlines() if line.startswith("run:")]
    assert changed == [], changed
    assert not list(etc.glob("*.bak"))


@pytest.mark.parametrize("args", [[], ["rsu"], ["cloud", "x"], ["cav", "a/b"], ["tram", "t1"]])
def test_install_rejects_bad_roles(args: list[str]) -> None:
    done = install("--dry-run", *args)
    assert done.returncode == 2
    assert "Traceback" not in done.stderr


def test_install_writes_the_vehicle_can_bitrate_for_systemd_networkd(tmp_path: Path) -> None:
    env = {**os.environ, "PYTHON": sys.executable}
    done = subprocess.run(["bash", str(INSTALL), "--root", str(tmp_path), "--skip-venv", "cav",
                           "cav-1"], capture_output=True, text=True, check=False, timeout=120,
                          env=env)
    assert done.returncode == 0, done.stderr
    network = (tmp_path / "etc/systemd/network/80-smdt-can0.network").read_text()
    assert "[Match]\nName=can0\n" in network
    assert "[CAN]\nBitRate=500000\n" in network  # deploy/field.yaml cavs[0].can.bitrate
