"""A CAV's own token: from systemd's credential, $SMDT_TOKEN, a 0600 file or the inline lab value;
files others may read, short tokens and a token that is not the deployment's are refused, and
no error message carries the secret."""

from __future__ import annotations

import hashlib
import os
from pathlib import Path

import pytest

from smdt.config import Deployment
from smdt.credentials import cav_token, read_secret_file, token_sha256
from smdt.errors import ConfigError

SECRET = "a-cav-token-only-cav-1-holds"


def _cav(dep: Deployment, **changes: object):
    data = dep.cavs[0].model_dump()
    data.pop("token")
    data.update(token_sha256=token_sha256(SECRET), **changes)
    return type(dep.cavs[0]).model_validate(data)


def _file(tmp_path: Path, text: str, mode: int) -> Path:
    path = tmp_path / "cav-1.token"
    path.write_text(text + "\n")
    os.chmod(path, mode)
    return path


def test_the_sha256_is_what_a_deployment_holds() -> None:
    assert token_sha256(SECRET) == hashlib.sha256(SECRET.encode()).hexdigest()


def test_sources_in_order(field_deployment: Deployment, tmp_path: Path) -> None:
    path = _file(tmp_path, SECRET, 0o600)
    cav = _cav(field_deployment, token_file=path)
    assert cav_token(cav, env={}) == SECRET
    assert cav_token(cav, env={"SMDT_TOKEN": SECRET}) == SECRET
    creds = tmp_path / "creds"
    creds.mkdir()
    (creds / "token").write_text(SECRET)
    os.chmod(creds / "token", 0o440)  # systemd's own mode for the service's credential
    assert cav_token(cav, env={"CREDENTIALS_DIRECTORY": str(creds)}) == SECRET
    # the inline lab token of deploy/field.yaml
    lab = field_deployment.cavs[0]
    assert cav_token(lab, env={}) == lab.token.get_secret_value()


@pytest.mark.parametrize("mode", [0o644, 0o640, 0o604])
def test_a_file_others_may_read_is_refused(field_deployment: Deployment, tmp_path: Path,
                                           mode: int) -> None:
    cav = _cav(field_deployment, token_file=_file(tmp_path, SECRET, mode))
    with pytest.raises(ConfigError, match="chmod 0600") as info:
        cav_token(cav, env={})
    assert SECRET not in str(info.value)


def test_wrong_short_or_missing_tokens(field_deployment: Deployment, tmp_path: Path) -> None:
    other = "another-token-of-somebody-else"
    cav = _cav(field_deployment, token_file=_file(tmp_path, other, 0o600))
    with pytest.raises(ConfigError, match="does not match") as info:
        cav_token(cav, env={})
    assert other not in str(info.value)
    with pytest.raises(ConfigError, match="at least 16"):
        cav_token(cav, env={"SMDT_TOKEN": "short"})
    with pytest.raises(ConfigError, match="no token"):
        cav_token(_cav(field_deployment), env={})
    with pytest.raises(ConfigError, match="cannot read"):
        read_secret_file(tmp_path / "absent", "token_file")
    link = tmp_path / "link"
    link.symlink_to(tmp_path / "cav-1.token")
    with pytest.raises(ConfigError, match="cannot read"):  # O_NOFOLLOW: no symlinked secret
        read_secret_file(link, "token_file")
