"""Where SUMO lives: SUMO_HOME, binaries and tools from the installed `eclipse-sumo` package.

Never a machine path: the package's own `sumo.SUMO_HOME` is the only source, and
``os.environ['SUMO_HOME']`` is set from it when missing so sumolib, libsumo and SUMO's tools agree.
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

from smdt.errors import SmdtError


class SumoNotFoundError(SmdtError, RuntimeError):
    """The eclipse-sumo package, or one of its programs, is not installed."""


def sumo_home() -> Path:
    """The installed eclipse-sumo's SUMO_HOME; sets the environment variable when it is unset."""
    try:
        import sumo  # noqa: PLC0415  (imported on demand: only SUMO-facing code pays for it)
    except ImportError as err:
        raise SumoNotFoundError(
            "the eclipse-sumo package is not installed (pip install eclipse-sumo)"
        ) from err
    home = Path(sumo.SUMO_HOME)
    os.environ.setdefault("SUMO_HOME", str(home))
    return home


def sumo_binary(name: str) -> str:
    """Absolute path of a SUMO program shipped with eclipse-sumo, e.g. ``netconvert``."""
    suffix = ".exe" if sys.platform == "win32" else ""
    path = sumo_home() / "bin" / f"{name}{suffix}"
    if not path.is_file():
        raise SumoNotFoundError(f"eclipse-sumo has no program {name!r} (looked for {path})")
    return str(path)


class SumoToolError(SmdtError, RuntimeError):
    """A SUMO program exited non-zero; the message carries its stderr."""


def run_sumo_program(name: str, args: list[str], cwd: Path) -> None:
    """Run a SUMO program (e.g. ``netconvert``) inside `cwd`, so that the file names it records
    stay relative; raise SumoToolError with its stderr when it fails."""
    done = subprocess.run([sumo_binary(name), *args], cwd=cwd, capture_output=True, text=True,
                          check=False)
    if done.returncode != 0:
        raise SumoToolError(f"{name} failed ({done.returncode}):\n{done.stderr}")


def sumo_tools_dir() -> Path:
    """SUMO's tools folder (randomTrips.py, the city networks under ``game/``)."""
    path = sumo_home() / "tools"
    if not path.is_dir():
        raise SumoNotFoundError(f"eclipse-sumo has no tools folder (looked for {path})")
    return path
