"""Secure by default: the deployment needs TLS unless `insecure: true`; each box's TLS settings;
`smdt acl` prints the router's config."""

from __future__ import annotations

import copy
import json
import logging
from collections.abc import Callable
from pathlib import Path
from typing import Any

import pytest
import yaml

from smdt.cli import main as smdt
from smdt.config import Deployment, parse_deployment
from smdt.errors import ConfigError
from smdt.security import tls


def field_data(deploy_dir: Path) -> dict[str, Any]:
    return yaml.safe_load((deploy_dir / "field.yaml").read_text(encoding="utf-8"))


def problems(data: dict[str, Any], deploy_dir: Path) -> list[tuple[str, str]]:
    with pytest.raises(ConfigError) as err:
        parse_deployment(data, "field.yaml", deploy_dir)
    return err.value.problems


def secure_data(dep: Deployment) -> dict[str, Any]:
    data = dep.model_dump(mode="json")  # secrets come out masked: give each its own again
    for i, cav in enumerate(data["cavs"]):
        cav["token"] = f"a-token-of-16-chars-{i}"
    for i, reader in enumerate(data["cloud"]["http"]["readers"]):
        reader["token"] = f"a-reader-token-of-16-{i}"
    return data


def test_without_tls_or_insecure_the_deployment_is_refused(deploy_dir: Path) -> None:
    data = field_data(deploy_dir)
    del data["transport"]["insecure"]
    [(where, msg)] = problems(data, deploy_dir)
    assert where == "transport.tls"
    assert "insecure: true" in msg


def test_with_tls_every_link_must_be_tls(secure_field: Callable[[int], Deployment],
                                         deploy_dir: Path) -> None:
    secure = secure_data(secure_field(7447))
    data = copy.deepcopy(secure)
    data["cavs"][1]["links"][0]["zenoh"] = "tcp/127.0.0.1:17491"
    assert problems(data, deploy_dir)[0][0] == "cavs[1].links[0].zenoh"
    data = copy.deepcopy(secure)
    data["cavs"][0]["links"][2]["http"] = "http://127.0.0.1:18083"
    assert problems(data, deploy_dir)[0][0] == "cavs[0].links[2].http"
    data = copy.deepcopy(secure)
    data["transport"]["insecure"] = True
    assert problems(data, deploy_dir)[0][0] == "transport.insecure"
    data = copy.deepcopy(secure)
    data["cavs"][0]["id"] = "rsu-1"
    assert "RSU and CAV ids must differ" in problems(data, deploy_dir)[0][1]
    data = copy.deepcopy(secure)
    data["rsus"][2]["perception"] = {"source": "autoware", "autoware": {"mapping": "rmw_zenoh"}}
    assert problems(data, deploy_dir)[0][0] == "rsus[2].perception.autoware.connect"
    data["rsus"][2]["perception"]["autoware"]["connect"] = ["tcp/127.0.0.1:7448"]
    parse_deployment(data, "field.yaml", deploy_dir)


def test_a_box_without_its_certificate_is_told_which_file(secure_field, tmp_path) -> None:
    dep = secure_field(7447)
    assert tls.device_settings(dep, "rsu-1")["transport/link/tls/enable_mtls"] is True
    (tmp_path / "pki" / "rsu-1.key").unlink()
    with pytest.raises(ConfigError, match=r"rsu-1\.key"):
        tls.device_settings(dep, "rsu-1")


def test_insecure_logs_a_warning(field_deployment: Deployment,
                                 caplog: pytest.LogCaptureFixture) -> None:
    with caplog.at_level(logging.WARNING):
        assert tls.warn_if_insecure(field_deployment, "cloud")
    assert "WITHOUT TLS" in caplog.text
    assert tls.device_settings(field_deployment, "rsu-1") == {}
    assert tls.uvicorn_ssl(field_deployment) == {}


def test_http_serves_the_cloud_certificate_and_clients_verify_with_the_ca(secure_field):
    dep = secure_field(7447)
    assert dep.transport.tls is not None
    ssl = tls.uvicorn_ssl(dep)
    assert Path(ssl["ssl_certfile"]).name == "cloud.crt"
    assert Path(ssl["ssl_keyfile"]).name == "cloud.key"
    assert tls.http_verify(dep) == str(dep.transport.tls.ca)


def test_acl_cli_prints_the_router_config(secure_field, tmp_path: Path,
                                          capsys: pytest.CaptureFixture[str]) -> None:
    config = tmp_path / "secure.yaml"
    config.write_text(yaml.safe_dump(secure_data(secure_field(7447))), encoding="utf-8")
    assert smdt(["acl", "--config", str(config)]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["mode"] == "router"
    assert out["listen"]["endpoints"] == ["tls/127.0.0.1:7447"]
    assert out["transport"]["link"]["protocols"] == ["tls"]
    assert out["transport"]["link"]["tls"]["enable_mtls"] is True
    assert out["transport"]["link"]["tls"]["listen_certificate"].endswith("cloud.crt")
    assert out["access_control"]["enabled"] is True
    assert {s["id"] for s in out["access_control"]["subjects"]} == {
        "rsu-1", "rsu-2", "rsu-3", "cav-1", "cav-2", "cloud"}


def test_validate_names_a_missing_ca(secure_field, tmp_path: Path,
                                     capsys: pytest.CaptureFixture[str]) -> None:
    config = tmp_path / "secure.yaml"
    config.write_text(yaml.safe_dump(secure_data(secure_field(7447))), encoding="utf-8")
    assert smdt(["validate", str(config)]) == 0
    (tmp_path / "pki" / "ca.crt").unlink()
    assert smdt(["validate", str(config)]) == 1
    assert "transport.tls.ca: no such file" in capsys.readouterr().out
