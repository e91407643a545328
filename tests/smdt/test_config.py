"""Deployment YAML: the field file loads; every bad input names its path; the CLI exits 1."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from smdt.config import Deployment, load_deployment, parse_deployment, s_thre, service_budget_s
from smdt.errors import ConfigError


@pytest.fixture
def field_data(deploy_dir: Path) -> dict:
    """deploy/field.yaml as plain data, a fresh copy for each test to change."""
    return yaml.safe_load((deploy_dir / "field.yaml").read_text())


def test_field_deployment_loads(field_deployment: Deployment, deploy_dir: Path) -> None:
    dep = field_deployment
    assert dep.site == "tokyotech"
    assert [r.id for r in dep.rsus] == ["rsu-1", "rsu-2", "rsu-3"]
    assert {r.lidar.model for r in dep.rsus} == {"RS80"}
    robocar, minivan = dep.cavs
    assert (robocar.name, robocar.autoware.flavour) == ("RoboCar", "ai")
    assert (minivan.name, minivan.autoware.flavour) == ("MiniVan", "universe")
    assert dep.default_route().name == "Route #1"
    assert dep.network.net.is_absolute()
    assert dep.network.net.parent == deploy_dir
    assert robocar.v_max_kmh == 20


def test_s_thre_and_budget_match_the_paper() -> None:
    v = 20 / 3.6
    assert s_thre(v) == pytest.approx(5.062, abs=2e-3)
    assert service_budget_s(v) * 1000 == pytest.approx(911.1, abs=0.5)  # paper rounds to 0.164


def _problems(data: dict, mutate, base: Path) -> list[tuple[str, str]]:
    mutate(data)
    with pytest.raises(ConfigError) as info:
        parse_deployment(data, "field.yaml", base)
    return info.value.problems


@pytest.mark.parametrize(
    ("mutate", "path"),
    [
        (lambda d: d["cavs"][1]["links"][0].update(priority=0), "cavs[1].links[0].priority"),
        (lambda d: d["cavs"][0].update(colour="red"), "cavs[0].colour"),
        (lambda d: d.update(extra_top=1), "extra_top"),
        (lambda d: d["rsus"][2]["lidar"].update(model="RS16"), "rsus[2].lidar.model"),
        (lambda d: d["rsus"][0]["lidar"].update(host="lidar.local"), "rsus[0].lidar.host"),
        (lambda d: d["rsus"][1]["lidar"].update(sensor_host="192.168.1"),
         "rsus[1].lidar.sensor_host"),
        (lambda d: d["rsus"][2]["lidar"].update(calendar_tz="Mars/Olympus"),
         "rsus[2].lidar.calendar_tz"),
        (lambda d: d["rsus"][0]["pose"].update(x=float("nan")), "rsus[0].pose.x"),
        (lambda d: d["cavs"][0].update(token="short"), "cavs[0].token"),
        (lambda d: d["cavs"][0].pop("token"), "cavs[0]"),
        (lambda d: d["cavs"][0].update(token_sha256="ab" * 32), "cavs[0]"),
        (lambda d: d["cavs"][0].update(token_sha256="AB" * 32), "cavs[0].token_sha256"),
        (lambda d: d["cavs"][1].update(token=d["cavs"][0]["token"]), "cavs"),
        (lambda d: d["cloud"]["http"]["readers"][0].update(token=d["cavs"][0]["token"]), "cavs"),
        (lambda d: d["cloud"]["http"]["readers"][0].update(token_sha256="00" * 32),
         "cloud.http.readers[0]"),
        (lambda d: d["cloud"]["http"].update(max_body_bytes=10), "cloud.http.max_body_bytes"),
        (lambda d: d["cloud"]["http"].update(rate_per_client_hz=0),
         "cloud.http.rate_per_client_hz"),
        (lambda d: d["cavs"][0]["links"][1].update(http="ftp://x"), "cavs[0].links[1].http"),
        (lambda d: d["cavs"][0]["links"][1].update(name="wimax"), "cavs[0]"),
        (lambda d: d["cavs"][0].update(links=[]), "cavs[0].links"),
        (lambda d: d["cavs"][0]["autoware"].pop("waypoint_dir"), "cavs[0].autoware"),
        (lambda d: d["cavs"][0]["autoware"].update(loader="ros2"), "cavs[0].autoware.loader"),
        (lambda d: d["cavs"][0]["autoware"].update(ros1={"lane_topic": "based/raw"}),
         "cavs[0].autoware.ros1.lane_topic"),
        (lambda d: d["cavs"][0]["autoware"].update(ros1={"master_uri": "localhost:11311"}),
         "cavs[0].autoware.ros1.master_uri"),
        (lambda d: d["cavs"][0]["autoware"].update(ros1={"delivery": "reload"}),
         "cavs[0].autoware.ros1.delivery"),
        (lambda d: d["cavs"][1].update(default_route="route-9"), "cavs[1].default_route"),
        (lambda d: d["rsus"][1].update(id="rsu-1"), "rsus"),
        (lambda d: d["routes"][1].update(default=True), "routes"),
        (lambda d: d["transport"]["edge"].update(connect=[]), "transport.edge"),
        (lambda d: d["transport"]["edge"].update(connect=["7447"]), "transport.edge.connect[0]"),
        (lambda d: d["cloud"]["http"].update(port=70000), "cloud.http.port"),
        (lambda d: d.pop("site"), "site"),
        (lambda d: d["rsus"][0].update(id=".."), "rsus[0].id"),
        (lambda d: d["routes"][0].update(id="../../escaped"), "routes[0].id"),
        (lambda d: d["cloud"].update(max_stamp_ahead_s=0), "cloud.max_stamp_ahead_s"),
        (lambda d: d["cloud"].update(route_public_key="not base64!"), "cloud.route_public_key"),
        (lambda d: d["cloud"].update(route_public_key="AAAA"), "cloud.route_public_key"),
        (lambda d: d["cloud"].update(route_signing_key="k.pem"), "cloud.route_public_key"),
    ],
)
def test_bad_value_is_reported_with_its_path(field_data: dict, deploy_dir: Path, mutate,
                                             path: str) -> None:
    paths = [p for p, _ in _problems(field_data, mutate, deploy_dir)]
    assert path in paths


def test_every_error_is_reported_at_once(field_data: dict, deploy_dir: Path) -> None:
    def several(d: dict) -> None:
        d["cavs"][0]["links"][0]["priority"] = 0
        d["rsus"][1]["range_m"] = -3
        d["cloud"]["thresholds"]["v_thre_mps"] = "fast"

    paths = {p for p, _ in _problems(field_data, several, deploy_dir)}
    assert {"cavs[0].links[0].priority", "rsus[1].range_m", "cloud.thresholds.v_thre_mps"} <= paths


def test_bad_yaml_syntax_names_line(tmp_path: Path) -> None:
    bad = tmp_path / "bad.yaml"
    bad.write_text("site: x\nnetwork: [1,\n")
    with pytest.raises(ConfigError, match=r"bad.yaml.*line \d+"):
        load_deployment(bad)


def test_document_must_be_a_mapping(tmp_path: Path) -> None:
    bad = tmp_path / "list.yaml"
    bad.write_text("- 1\n- 2\n")
    with pytest.raises(ConfigError, match="mapping"):
        load_deployment(bad)


def test_missing_file(tmp_path: Path) -> None:
    with pytest.raises(ConfigError, match="cannot read"):
        load_deployment(tmp_path / "nope.yaml")


def _validate(path: Path) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", "smdt.cli", "validate", str(path)],
        capture_output=True, text=True, check=False,
    )


def _validate_data(data: dict, path: Path) -> subprocess.CompletedProcess[str]:
    """`smdt validate` on DATA written to PATH."""
    path.write_text(yaml.safe_dump(data))
    return _validate(path)


def test_validate_cli_ok_and_errors(field_data: dict, tmp_path: Path) -> None:
    data = field_data
    data["cavs"][1]["links"][0]["priority"] = 0
    data["rsus"][0]["lidar"]["model"] = "HDL64"
    done = _validate_data(data, tmp_path / "bad.yaml")
    assert done.returncode == 1
    assert "cavs[1].links[0].priority:" in done.stdout
    assert "rsus[0].lidar.model:" in done.stdout
    assert "Traceback" not in done.stdout + done.stderr


def test_validate_cli_reports_missing_files(field_data: dict, tmp_path: Path) -> None:
    data = field_data
    data["network"]["net"] = "nowhere.net.xml"
    done = _validate_data(data, tmp_path / "f.yaml")
    assert done.returncode == 1
    assert "network.net: no such file" in done.stdout


def test_validate_cli_accepts_the_field(deploy_dir: Path) -> None:
    done = _validate(deploy_dir / "field.yaml")
    assert done.returncode == 0, done.stdout
    assert done.stdout.strip() == "ok"


def test_validate_cli_checks_routes_against_the_network(field_data: dict, deploy_dir: Path,
                                                        tmp_path: Path) -> None:
    data = field_data
    data["network"]["net"] = str(deploy_dir / "field.net.xml")
    data["cavs"][0]["can"]["dbc"] = str(deploy_dir / "field_vehicle.dbc")
    data["cavs"][1]["can"]["dbc"] = str(deploy_dir / "field_vehicle.dbc")
    data["routes"][0]["edges"] = ["O2A", "A2B", "C2E"]  # B2C missing: not connected
    data["routes"][1]["edges"] = ["O2A", "NOPE"]
    data["poc"]["destination"] = {"edge": "C2E", "pos": 500}
    done = _validate_data(data, tmp_path / "f.yaml")
    assert done.returncode == 1
    assert "routes[0].edges: no connection from 'A2B' to 'C2E'" in done.stdout
    assert "routes[1].edges: no edge(s) NOPE" in done.stdout
    assert "poc.destination.pos:" in done.stdout


def test_autoware_ai_over_ros1_is_chosen_by_config(field_data: dict, deploy_dir: Path) -> None:
    field_data["cavs"][0]["autoware"].update(loader="ros1", ros1={
        "master_uri": "http://192.168.1.10:11311", "ros_ip": "192.168.1.20"})
    aw = parse_deployment(field_data, "field.yaml", deploy_dir).cavs[0].autoware
    assert (aw.loader, aw.ros1.master_uri, aw.ros1.lane_topic, aw.ros1.delivery) == (
        "ros1", "http://192.168.1.10:11311", "/based/lane_waypoints_raw", "publish")
