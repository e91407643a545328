"""`smdt token`: a new token file is 0600 and never overwrites; only sha256s are printed."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

from smdt.credentials import token_sha256


def smdt(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", "smdt.cli", *args], capture_output=True,
                          text=True, check=False, timeout=60)


def test_new_then_hash(tmp_path: Path) -> None:
    path = tmp_path / "cav-1.token"
    made = smdt("token", "new", str(path))
    assert made.returncode == 0, made.stderr
    token = path.read_text().strip()
    assert len(token) >= 40
    assert path.stat().st_mode & 0o777 == 0o600
    assert made.stdout.strip() == token_sha256(token)
    assert token not in made.stdout + made.stderr
    hashed = smdt("token", "hash", str(path))
    assert hashed.stdout.strip() == token_sha256(token)
    again = smdt("token", "new", str(path))  # never over an existing file
    assert again.returncode == 2
    assert path.read_text().strip() == token
    path.chmod(0o644)
    loose = smdt("token", "hash", str(path))
    assert loose.returncode == 2
    assert "chmod 0600" in loose.stderr
    assert token not in loose.stderr
