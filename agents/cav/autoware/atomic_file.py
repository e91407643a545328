"""Atomic file installation: a reader sees the old file or the new one, never a torn one.

Temp file in the same directory, fsync, rename over the target, fsync the directory (so the
rename itself survives a power cut).
"""

from __future__ import annotations

import contextlib
import os
import tempfile
from pathlib import Path


def install_atomically(data: bytes, target: Path) -> Path:
    """Write `data` to `target` atomically; the directory is created when missing."""
    target.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=target.parent, prefix=f".{target.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as out:
            out.write(data)
            out.flush()
            os.fsync(out.fileno())
        os.chmod(tmp, 0o644)
        os.replace(tmp, target)
    except BaseException:
        with contextlib.suppress(FileNotFoundError):
            os.unlink(tmp)
        raise
    fsync_dir(target.parent)
    return target


def fsync_dir(directory: Path) -> None:
    dfd = os.open(directory, os.O_RDONLY | os.O_DIRECTORY)
    try:
        os.fsync(dfd)
    finally:
        os.close(dfd)


def prune(directory: Path, pattern: str, keep: int, protect: set[Path]) -> list[Path]:
    """Delete all but the `keep` newest files matching `pattern` (never those in `protect`)."""
    files = sorted((p for p in directory.glob(pattern) if p not in protect),
                   key=lambda p: p.stat().st_mtime_ns, reverse=True)
    gone = files[keep:]
    for path in gone:
        with contextlib.suppress(FileNotFoundError):
            path.unlink()
    return gone
