"""An edge unit's IP allow-list from the deployment: every peer an address, or no list."""

from __future__ import annotations

import pytest

from smdt.cli import main as cli
from smdt.config import Deployment
from smdt.ip_allow import AllowListError, allow_list, drop_in


def _with_links(dep: Deployment, **link: str) -> Deployment:
    cav = dep.cavs[0]
    links = [cav.links[0].model_copy(update=link), *cav.links[1:]]
    return dep.model_copy(update={"cavs": [cav.model_copy(update={"links": links}),
                                           *dep.cavs[1:]]})


def test_a_cav_reaches_the_cloud_through_its_links_only(field_deployment: Deployment) -> None:
    dep = _with_links(field_deployment, http="http://10.20.0.1:8080",
                      zenoh="tcp/[fd00::7]:7447")
    assert allow_list(dep, "cav", "cav-1") == ["localhost", "10.20.0.1", "fd00::7"]
    text = drop_in(allow_list(dep, "cav", "cav-1"))
    assert "IPAddressDeny=any\nIPAddressAllow=localhost 10.20.0.1 fd00::7\n" in text


@pytest.mark.parametrize(("update", "says"), [
    ({"http": "http://cloud.example:8080"}, "is a name"),
    ({"zenoh": "tcp/0.0.0.0:7447"}, "wildcard"),
])
def test_a_peer_that_is_not_an_address_gives_no_list(field_deployment: Deployment,
                                                     update: dict, says: str) -> None:
    with pytest.raises(AllowListError, match=says):
        allow_list(_with_links(field_deployment, **update), "cav", "cav-1")


def test_an_rsu_without_the_sensors_address_and_the_cloud_get_none(
        field_deployment: Deployment) -> None:
    with pytest.raises(AllowListError, match="sensor's address"):
        allow_list(field_deployment, "rsu", "rsu-1")
    with pytest.raises(AllowListError, match="only edge devices"):
        allow_list(field_deployment, "cloud", "")


def test_the_cli_prints_the_drop_in_or_says_why_not(deploy_dir, capsys) -> None:
    field = str(deploy_dir / "field.yaml")
    assert cli(["ip-allow", "--config", field, "cav", "cav-2"]) == 0
    assert capsys.readouterr().out.startswith("# written by `smdt ip-allow`")
    assert cli(["ip-allow", "--config", field, "rsu", "rsu-1"]) == 1
    assert "no allow-list for rsu rsu-1" in capsys.readouterr().err
