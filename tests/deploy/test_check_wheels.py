"""deploy/check_wheels.sh against PyPI: every edge role installs from wheels alone on the
devices' platforms (JetPack 6 Jetsons and Humble PCs: Python 3.10; Jazzy PCs: 3.12)."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

pytestmark = pytest.mark.timeout(300)


@pytest.mark.parametrize(("role", "python", "arch"), [
    ("rsu", "3.10", "aarch64"), ("cav", "3.10", "aarch64"), ("cav", "3.12", "x86_64"),
    ("cloud", "3.13", "x86_64")])
def test_the_role_resolves_to_wheels_on_the_device(repo_root: Path, role: str, python: str,
                                                   arch: str) -> None:
    done = subprocess.run([str(repo_root / "deploy/check_wheels.sh"), role, python, arch],
                          env={**os.environ, "PYTHON": sys.executable},
                          capture_output=True, text=True, timeout=240, check=False)
    assert done.returncode == 0, done.stderr[-2000:]
    assert f"{role} on Python {python} / {arch}" in done.stdout
    listed = {line.split()[0].lower() for line in done.stdout.splitlines()[1:]}
    assert "eclipse-zenoh" in listed
    assert not listed & {"eclipse-sumo", "libsumo", "matplotlib"}  # no SUMO on a device


def test_an_unknown_role_is_named(repo_root: Path) -> None:
    done = subprocess.run([str(repo_root / "deploy/check_wheels.sh"), "tram"],
                          env={**os.environ, "PYTHON": sys.executable},
                          capture_output=True, text=True, timeout=60, check=False)
    assert done.returncode != 0
    assert "no role 'tram'" in done.stderr
