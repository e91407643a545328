"""TLS settings of one box from the deployment: zenoh's `transport/link/tls` keys, uvicorn's
ssl options for the cloud's HTTPS, and the CA file HTTP clients verify against.

zenoh keys (DEFAULT_CONFIG.json5 `transport.link.tls` and `transport.link.protocols`,
eclipse-zenoh/zenoh at 98fc881; checked against eclipse-zenoh 1.10.2 in tests):
`root_ca_certificate` verifies the other side, `listen_private_key`/`listen_certificate` serve,
`connect_private_key`/`connect_certificate` authenticate a dialler, `enable_mtls` makes a
listener demand a client certificate, `verify_name_on_connect` checks the dialled host against
the server certificate's names. With TLS on, `protocols: ["tls"]` keeps any other link (plain
TCP) from being opened or accepted. uvicorn: `ssl_certfile`, `ssl_keyfile`, `ssl_ca_certs`
(uvicorn.Config).
"""

from __future__ import annotations

import logging
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from smdt.config import Deployment, TlsConfig
from smdt.errors import ConfigError
from smdt.security.acl import access_control
from smdt.security.pki import CLOUD_ID, device_files

log = logging.getLogger(__name__)


def zenoh_tls(tls: TlsConfig, device: str) -> dict[str, Any]:
    """zenoh config paths -> values for `device`'s session: mTLS both ways, TLS links only."""
    files = device_files(tls.dir, device)
    cert, key, ca = str(files.cert), str(files.key), str(tls.ca)
    return {
        "transport/link/protocols": ["tls"],
        "transport/link/tls/root_ca_certificate": ca,
        "transport/link/tls/listen_certificate": cert,
        "transport/link/tls/listen_private_key": key,
        "transport/link/tls/connect_certificate": cert,
        "transport/link/tls/connect_private_key": key,
        "transport/link/tls/enable_mtls": True,
        "transport/link/tls/verify_name_on_connect": True,
        "transport/link/tls/close_link_on_expiration": True,
    }


def device_settings(dep: Deployment, device: str) -> dict[str, Any]:
    """Extra zenoh settings of `device`'s field sessions: TLS, or nothing when insecure.

    The files must exist: a box without its certificate fails here, naming the file, rather
    than inside zenoh."""
    tls = dep.transport.tls
    if tls is None:
        return {}
    files = device_files(tls.dir, device)
    missing = [("transport.tls", f"no such file: {p} (`smdt pki issue {device}`)")
               for p in (tls.ca, files.cert, files.key) if not p.is_file()]
    if missing:
        raise ConfigError("deployment", missing)
    return zenoh_tls(tls, device)


def cloud_settings(dep: Deployment) -> dict[str, Any]:
    """The cloud router's extra zenoh settings: TLS plus the deployment's access control."""
    settings = device_settings(dep, CLOUD_ID)
    if settings:
        settings["access_control"] = access_control(dep)
    return settings


def warn_if_insecure(dep: Deployment, daemon: str) -> bool:
    """Log a warning when the deployment runs plain TCP/HTTP; True when it does."""
    if dep.transport.insecure:
        log.warning("%s: transport.insecure is true: zenoh and HTTP run WITHOUT TLS or access "
                    "control; anyone on the network can read and inject data (a lab only)",
                    daemon)
        return True
    return False


def http_server_files(dep: Deployment) -> tuple[Path, Path] | None:
    """(certificate, key) the cloud serves HTTPS with, or None for plain HTTP."""
    http, tls = dep.cloud.http, dep.transport.tls
    if http.cert is not None and http.key is not None:
        return http.cert, http.key
    if tls is not None:
        files = device_files(tls.dir, CLOUD_ID)
        return files.cert, files.key
    return None


def uvicorn_ssl(dep: Deployment) -> Mapping[str, str]:
    """uvicorn.Config keyword arguments for HTTPS (empty for plain HTTP)."""
    files = http_server_files(dep)
    if files is None:
        return {}
    for path in files:
        if not path.is_file():
            raise ConfigError("deployment", [("cloud.http", f"no such file: {path}")])
    return {"ssl_certfile": str(files[0]), "ssl_keyfile": str(files[1])}


def http_verify(dep: Deployment) -> str | bool:
    """What an HTTP client of the cloud passes as requests' `verify`: the field's CA file with
    TLS, else True (the system's roots, for an https URL of a lab)."""
    tls = dep.transport.tls
    return str(tls.ca) if tls is not None else True
