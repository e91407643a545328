"""SUMO_HOME, binaries and tools come from the installed eclipse-sumo package."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

from smdt import sumo_home
from smdt.errors import SmdtError


def test_home_binaries_and_tools(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.delenv("SUMO_HOME", raising=False)
    home = sumo_home.sumo_home()
    assert os.environ["SUMO_HOME"] == str(home)
    assert (home / "data" / "xsd").is_dir()
    for name in ("netconvert", "netgenerate", "sumo", "duarouter"):
        path = Path(sumo_home.sumo_binary(name))
        assert path.is_file()
        assert path.is_relative_to(home)
    done = subprocess.run(
        [sumo_home.sumo_binary("netconvert"), "--version"],
        capture_output=True,
        text=True,
        check=True,
    )
    assert "netconvert" in done.stdout
    assert (sumo_home.sumo_tools_dir() / "randomTrips.py").is_file()


def test_unknown_program_is_a_clear_error() -> None:
    with pytest.raises(sumo_home.SumoNotFoundError, match="no program 'netfrobnicate'"):
        sumo_home.sumo_binary("netfrobnicate")


def test_missing_package_is_a_clear_error(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setitem(sys.modules, "sumo", None)  # makes `import sumo` fail
    with pytest.raises(SmdtError, match="eclipse-sumo package is not installed"):
        sumo_home.sumo_home()
