"""A device's own secret (a CAV's bearer token): where it is read from, and the checks on it.

Order: the systemd credential `token` (`LoadCredential=token:/etc/smdt/secrets/<id>.token` in the
unit; systemd copies the root-only file to `$CREDENTIALS_DIRECTORY/token`, readable only by the
service's user, https://systemd.io/CREDENTIALS/), then `$SMDT_TOKEN` (the unit's
`EnvironmentFile=`), then the device's `token_file` (a regular file of mode 0600 or stricter),
then the deployment's inline `token` (a lab). A device reads only its own entry; when the
deployment carries `token_sha256` the token read must match it, so a wrong file is found at
start, not at the first 401. No function here logs or puts a secret in an error message.
"""

from __future__ import annotations

import hashlib
import hmac
import os
import stat
from collections.abc import Mapping
from pathlib import Path

from smdt.config import CavConfig
from smdt.errors import ConfigError

CREDENTIAL = "token"
ENV_TOKEN = "SMDT_TOKEN"
MIN_LENGTH = 16
MAX_BYTES = 4096


def token_sha256(token: str) -> str:
    """The hex sha256 of a bearer token: what a deployment's `token_sha256` holds."""
    return hashlib.sha256(token.encode()).hexdigest()


def read_secret_file(path: Path, where: str, *, check_mode: bool = True) -> str:
    """The stripped text of a secret file; ConfigError (naming `where` and the file, never the
    content) if it is missing, not a regular file, readable by group or others, or empty."""
    try:
        fd = os.open(path, os.O_RDONLY | os.O_NOFOLLOW)
    except OSError as err:
        raise ConfigError(str(path), [(where, f"cannot read: {err.strerror or err}")]) from None
    try:
        info = os.fstat(fd)
        if not stat.S_ISREG(info.st_mode):
            raise ConfigError(str(path), [(where, "not a regular file")])
        if check_mode and info.st_mode & 0o077:
            raise ConfigError(str(path), [(where, f"mode {stat.S_IMODE(info.st_mode):04o} lets "
                                                  "others read it; chmod 0600")])
        data = os.read(fd, MAX_BYTES + 1)
    finally:
        os.close(fd)
    if len(data) > MAX_BYTES:
        raise ConfigError(str(path), [(where, f"larger than {MAX_BYTES} bytes")])
    try:
        text = data.decode("utf-8").strip()
    except UnicodeDecodeError:
        raise ConfigError(str(path), [(where, "not UTF-8 text")]) from None
    if len(text) < MIN_LENGTH:
        raise ConfigError(str(path), [(where, f"a token needs at least {MIN_LENGTH} characters")])
    return text


def cav_token(cav: CavConfig, env: Mapping[str, str] | None = None) -> str:
    """The CAV's own bearer token (see the module docstring for the order)."""
    env = os.environ if env is None else env
    where = f"cavs[{cav.id}].token"
    token: str | None = None
    creds = env.get("CREDENTIALS_DIRECTORY")
    if creds and (Path(creds) / CREDENTIAL).exists():
        # systemd made this file (0400 or 0440 by the service's group); its mode is systemd's
        token = read_secret_file(Path(creds) / CREDENTIAL, where, check_mode=False)
    elif env.get(ENV_TOKEN):
        token = env[ENV_TOKEN].strip()
        if len(token) < MIN_LENGTH:
            raise ConfigError(ENV_TOKEN, [(where, f"a token needs at least {MIN_LENGTH} "
                                                  "characters")])
    elif cav.token_file is not None:
        token = read_secret_file(cav.token_file, f"cavs[{cav.id}].token_file")
    elif cav.token is not None:
        token = cav.token.get_secret_value()
    if token is None:
        raise ConfigError("deployment", [(where, f"no token: give the unit the credential "
                                                 f"{CREDENTIAL!r}, set {ENV_TOKEN}, or a "
                                                 "token_file")])
    if not hmac.compare_digest(token_sha256(token), cav.token_digest()):
        raise ConfigError("deployment", [(where, "the token read does not match the "
                                                 "deployment's token_sha256 for this CAV")])
    return token
