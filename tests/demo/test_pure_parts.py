"""The demo's pure parts: its copy of the field deployment, path -> edges, the cloud's
Prometheus text -> Table VII terms, route names, and the report's arithmetic."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from smdt.agents.cav.routing.confirmed import default_route
from smdt.config import Deployment, load_deployment
from smdt.demo.collect import latency_terms, route_name
from smdt.demo.report import summary, text_tables
from smdt.demo.run import RunOptions
from smdt.demo.setup import Ports, can_group, write_run
from smdt.demo.vehicles import centre_pose, path_edges
from smdt.roadnet.mapmatch import MapMatcher
from smdt.roadnet.net import RoadNet


def test_the_run_copy_of_the_field_is_valid_and_uses_its_own_ports(tmp_path: Path) -> None:
    ports = Ports()  # nothing bound yet: every listener is asked to bind port 0
    dep = load_deployment(write_run(tmp_path, ports, rsu_rate_hz=5.0))
    assert [r.rate_hz for r in dep.rsus] == [5.0, 5.0, 5.0]
    assert dep.transport.cloud.listen == ["tls/127.0.0.1:0"]  # TLS unless --insecure
    assert dep.cloud.http.port == 0
    assert {(r.lidar.msop_port, r.lidar.difop_port) for r in dep.rsus} == {(0, 0)}
    assert {c.metrics_port for c in dep.cavs} == {0}
    # what the processes reported goes into the next copy
    ports.zenoh, ports.http = 40001, 40002
    ports.lidar["rsu-3"] = (40003, 40004)
    ports.links["cav-1"] = {"wimax": (40005, 40006)}
    ports.autoware["cav-2"] = 40007
    dep = load_deployment(write_run(tmp_path, ports, rsu_rate_hz=5.0))
    assert dep.transport.edge.connect == ["tls/127.0.0.1:40001"]
    assert dep.cloud.http.port == 40002
    assert (dep.rsu("rsu-3").lidar.msop_port, dep.rsu("rsu-3").lidar.difop_port) == (40003, 40004)
    wimax = dep.cav("cav-1").links[0]
    assert (wimax.name, wimax.http, wimax.zenoh) == ("wimax", "https://127.0.0.1:40005",
                                                     "tls/127.0.0.1:40006")
    assert dep.cav("cav-2").autoware.zenoh.connect == ["tcp/127.0.0.1:40007"]
    assert not list(tmp_path.glob(".field-*"))  # replaced atomically, no temp file left
    cav1, cav2 = dep.cav("cav-1"), dep.cav("cav-2")
    assert cav1.autoware.zenoh.namespace != cav2.autoware.zenoh.namespace
    assert cav1.can is not None
    assert cav2.can is not None
    assert cav1.can.interface == "udp_multicast"
    assert cav1.can.channel != cav2.can.channel
    assert cav1.autoware.waypoint_dir is not None
    assert cav1.autoware.waypoint_dir.is_relative_to(tmp_path)


def test_the_field_listens_on_the_real_network_and_the_demo_on_loopback(
        tmp_path: Path, field_deployment: Deployment) -> None:  # fmt: skip
    """deploy/field.yaml: each RSU binds its LiDAR-side address and hears only its unit;
    the demo's copy moves both onto loopback (the fake units send from 127.0.0.1)."""
    for rsu in field_deployment.rsus:
        assert (rsu.lidar.host, rsu.lidar.sensor_host) == ("192.168.1.102", "192.168.1.200")
        assert (rsu.lidar.msop_port, rsu.lidar.difop_port) == (6699, 7788)
    demo = load_deployment(write_run(tmp_path, Ports(), rsu_rate_hz=5.0))
    assert {(r.lidar.host, r.lidar.sensor_host) for r in demo.rsus} == {("127.0.0.1",
                                                                          "127.0.0.1")}


def test_can_groups_differ_per_run_and_cav() -> None:
    groups = {can_group(pid, i) for pid in (1, 2, 4_194_303, 12345) for i in range(4)}
    assert len(groups) == 16
    assert all(g.startswith("239.") for g in groups)


def test_a_waypoint_path_becomes_the_route_it_follows(field_deployment: Deployment,
                                                     field_net: RoadNet) -> None:
    dep, net = field_deployment, field_net
    matcher = MapMatcher(net)
    for route in dep.routes:  # the waypoint file a CAV would load for each route
        cav = dep.cav("cav-1").model_copy(update={"default_route": route.id})
        driven = default_route(dep, cav, net, 3.0)
        assert driven is not None
        c = driven.waypoints.columns
        edges = path_edges(net, matcher, np.column_stack([c["x"], c["y"], c["yaw"]]))
        assert edges == route.edges
        assert route_name(dep.routes, edges[1:]) == route.id  # a route given mid-way
    pose = centre_pose((-1.6, 10.0), np.pi / 2, 4.5)  # heading north, front bumper given
    assert (pose.x, pose.y, pose.yaw) == pytest.approx((-1.6, 7.75, np.pi / 2))


PROM = """# TYPE smdt_latency_seconds histogram
smdt_latency_seconds_bucket{term="i2c",le="+Inf"} 4.0
smdt_latency_seconds_count{term="i2c"} 4.0
smdt_latency_seconds_sum{term="i2c"} 0.006
# TYPE smdt_latency_max_seconds gauge
smdt_latency_max_seconds{term="i2c"} 0.003
# TYPE smdt_latency_min_seconds gauge
smdt_latency_min_seconds{term="i2c"} 0.001
"""


def test_table_vii_from_the_clouds_metrics_and_the_cavs_rounds() -> None:
    terms = latency_terms(PROM)
    assert terms["i2c"] == pytest.approx({"count": 4, "sum": 6.0, "max": 3.0, "min": 1.0})
    round_ = {"reason": "initial", "outcome": "applied", "route_id": "r1", "load_ms": 12.0,
              "t_svc_ms": 300.0, "local_ms": 5.0, "exe_ms": 20.0, "cloud_ms": 10.0,
              "v2c_ms": 40.0}
    case = {"case": 1, "title": "t", "event": {"kind": "accident", "element": "A2D"},
            "detected_by": ["rsu-3"], "route_given": "route-1", "driven_route": "route-1",
            "expected": {"route": "route-1", "source": "rsu-3"}, "pass": True, "checks": {},
            "wall_s": 1.0, "startup_s": 1.0, "request": round_, "cpu_s": {"cloud": 1.0},
            "latency": {"i2c": terms["i2c"],
                        "rsu_compute": {"count": 1, "sum": 120.0, "max": 120.0, "min": 120.0}},
            "timings": {"cav-1": [round_]}, "t_rsu_max_ms": [30.0]}
    report = summary([case, {**case, "case": 2}], wall_s=10.0, options=RunOptions())
    rows = {r["stage"]: r for r in report["latency"]}
    assert rows["I2C comm."]["mean_ms"] == pytest.approx(1.5)
    assert rows["Route loading"]["max_ms"] == 12.0
    assert report["t_dt_max_ms"] == pytest.approx(123.0)
    assert report["t_svc_eq8_ms"] == pytest.approx(5 + 20 + 10 + 80)
    assert report["pass"]
    assert "route-1" in text_tables(report)


def test_view_option_gives_every_case_one_view_port_and_token(tmp_path: Path) -> None:
    from fastapi.testclient import TestClient

    from smdt.cloud.api import create_app
    from smdt.cloud.service import CloudService
    from smdt.demo.run import view_url

    # case 1's cloud binds port 0 and reports what it got; case 2's is given that port (the
    # number here is only written into the config: nothing binds it in this test)
    port, token = 18299, "view-token-of-this-demo-run"
    first = load_deployment(write_run(tmp_path / "case-1", Ports(http=0), rsu_rate_hz=5.0,
                                      readers=[token]))
    assert first.cloud.http.port == 0
    deps = [first, load_deployment(write_run(tmp_path / "case-2", Ports(http=port),
                                             rsu_rate_hz=5.0, readers=[token]))]
    assert deps[1].cloud.http.port == port  # the page reconnects to case 2 on the same port
    assert all([r.token.get_secret_value() for r in d.cloud.http.readers
                if r.name.startswith("view")] == [token] for d in deps)
    client = TestClient(create_app(CloudService(deps[1])))
    url = view_url(port, token)
    assert url.startswith(f"https://127.0.0.1:{port}/view?token=")
    assert view_url(port, token, tls=False).startswith(f"http://127.0.0.1:{port}/view?token=")
    assert client.get(url.partition(str(port))[2]).status_code == 200
    assert client.get("/view?token=not-the-token-of-this-run").status_code == 401
    # without --view the demo's cloud has only the field's operator (demo collect reads with it)
    plain = load_deployment(write_run(tmp_path / "plain", Ports(), rsu_rate_hz=5.0))
    assert [r.name for r in plain.cloud.http.readers] == ["operator"]


def test_the_tls_run_makes_its_own_ca_and_a_certificate_per_device(tmp_path: Path) -> None:
    from smdt.security.pki import CLOUD_ID, common_name
    from smdt.security.tls import device_settings

    dep = load_deployment(write_run(tmp_path, Ports(), rsu_rate_hz=5.0))  # the default
    assert dep.transport.tls is not None
    assert not dep.transport.insecure
    assert dep.transport.tls.dir == tmp_path / "pki"
    for device in [CLOUD_ID, *(r.id for r in dep.rsus), *(c.id for c in dep.cavs)]:
        cert = device_settings(dep, device)["transport/link/tls/connect_certificate"]
        assert common_name(Path(cert).read_bytes()) == device
    assert all(link.http.startswith("https://") for c in dep.cavs for link in c.links)
    # `smdt demo --insecure`: plain, and the deployment says so (its daemons warn)
    plain = load_deployment(write_run(tmp_path / "plain", Ports(), rsu_rate_hz=5.0, tls=False))
    assert plain.transport.insecure
    assert plain.transport.tls is None
    assert all(link.http.startswith("http://") for c in plain.cavs for link in c.links)


def test_the_route_given_is_the_last_the_cloud_gave_before_the_first_junction() -> None:
    from smdt.demo.collect import given_at_start

    r1, r2 = ["O2A", "A2B", "B2C", "C2E"], ["O2A", "A2D", "D2C", "C2E"]
    record = [{"status": "ok", "links": r1, "version": 1},  # initial, before the event
              {"status": "ok", "links": r2, "version": 2},  # at S_thre, around it
              {"status": "unreachable", "links": [], "version": 0},
              {"status": "ok", "links": r2[2:], "version": 3}]  # mid-way, past A
    assert given_at_start(record, "O2A")["version"] == 2
    assert given_at_start(record[:1], "O2A")["version"] == 1
    assert given_at_start(record[2:], "O2A") is None


def test_source_pdr_from_the_clouds_metrics() -> None:
    from smdt.demo.collect import source_pdr

    text = ('# TYPE smdt_source_pdr gauge\nsmdt_source_pdr{source="rsu-1"} 1.0\n'
            'smdt_source_pdr{source="cav-2"} 0.96\n')
    assert source_pdr(text) == {"rsu-1": 1.0, "cav-2": 0.96}


def test_a_case_that_did_not_finish_is_a_failed_row_that_says_why(tmp_path: Path) -> None:
    from smdt.demo.cases import CASES
    from smdt.demo.report import write_report
    from smdt.demo.run import failed_case

    bad = failed_case(CASES[1], RuntimeError("rsu-2 sent no READY within 120 s"), 130.0,
                      {"rsu-2": "line one\nlidar: no packets"})
    report = summary([bad], wall_s=131.0, options=RunOptions())
    assert report["pass"] is False
    (row,) = report["cases"]
    assert row["checks"] == {"the case ran to its end": False}
    text = text_tables(report)
    assert "case 1 FAILED the case ran to its end: RuntimeError: rsu-2 sent no READY" in text
    assert "rsu-2.log: lidar: no packets" in text
    write_report(tmp_path, [bad], report)  # no picture for it, but a report
    assert "the case ran to its end: NO" in (tmp_path / "report.md").read_text()
