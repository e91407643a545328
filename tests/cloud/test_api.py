"""Every endpoint of the cloud's HTTP API, with good and bad input (in-process, httpx)."""

from __future__ import annotations

import hashlib
import json

import pytest
from fastapi.testclient import TestClient
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from smdt.cloud.api import create_app
from smdt.cloud.service import CloudService
from smdt.config import Deployment
from smdt.waypoints import parse_waypoints

T1 = {"Authorization": "Bearer demo-token-cav-1-robocar"}
T2 = {"Authorization": "Bearer demo-token-cav-2-minivan"}
R = {"Authorization": "Bearer demo-read-token-operator"}
GOOD = {"src": "cav-1", "seq": 1, "stamp": 1.0, "x": -1.6, "y": -15.0, "yaw": 1.5708,
        "speed": 5.0, "destination": {"edge": "C2E", "pos": 30}}


def with_http(dep: Deployment, **changes: object) -> Deployment:
    """`dep` with cloud.http changed (the models are frozen)."""
    http = dep.cloud.http.model_copy(update=changes)
    return dep.model_copy(update={"cloud": dep.cloud.model_copy(update={"http": http})})


@pytest.fixture(scope="module")
def service(field_deployment: Deployment) -> CloudService:
    # the fuzz tests below send hundreds of requests from one address: no rate limit here
    svc = CloudService(with_http(field_deployment, rate_per_client_hz=1e5, rate_burst=100_000))
    svc.ready = True
    return svc


@pytest.fixture(scope="module")
def client(service: CloudService) -> TestClient:
    return TestClient(create_app(service))


def post(client: TestClient, body: object, headers: dict[str, str] = T1, cav: str = "cav-1"):
    data = body if isinstance(body, bytes | str) else json.dumps(body)
    return client.post(f"/v1/cavs/{cav}/route", content=data, headers=headers)


def test_route_request_and_its_waypoint_file(client: TestClient) -> None:
    r = post(client, GOOD)
    assert r.status_code == 200
    reply = r.json()
    assert reply["status"] == "ok"
    assert reply["links"] == ["O2A", "A2B", "B2C", "C2E"]
    assert reply["nodes"] == ["O", "A", "B", "C", "E"]
    assert reply["route_id"].startswith("cav-1-")
    assert reply["length_m"] > 150
    assert reply["eta_s"] > 0
    path = reply["waypoints_url"].split("8080", 1)[1]
    csv = client.get(path, headers=T1)
    assert csv.status_code == 200
    assert csv.headers["content-type"].startswith("text/csv")
    assert hashlib.sha256(csv.content).hexdigest() == reply["sha256"]
    rows = parse_waypoints(csv.content).rows
    assert rows[0, :2].tolist() == pytest.approx([-1.6, -15.0], abs=0.01)  # starts at the CAV
    # the same trip asked again: same route id, next version
    again = post(client, GOOD).json()
    assert again["route_id"] == reply["route_id"]
    assert again["version"] == reply["version"] + 1


@pytest.mark.parametrize(("headers", "code"), [
    ({}, 401), ({"Authorization": "Bearer nope-nope-nope-nope"}, 401),
    ({"Authorization": "Basic demo-token-cav-1-robocar"}, 401), ({"Authorization": "Bearer "}, 401),
    (T2, 403),
])
def test_route_request_auth(client: TestClient, headers: dict[str, str], code: int) -> None:
    r = post(client, GOOD, headers)
    assert r.status_code == code
    assert r.json()["detail"]["field"] in {"authorization", "cav_id"}
    assert "cav-2" not in r.text  # a 403 does not name the token's owner
    if code == 401:
        assert r.headers["WWW-Authenticate"] == "Bearer"


def test_reader_token_and_failed_authentications(client: TestClient, service: CloudService,
                                                 caplog: pytest.LogCaptureFixture) -> None:
    def failures(reason: str) -> float:
        value = service.metrics.registry.get_sample_value(
            "smdt_http_auth_failures_total", {"reason": reason})
        return value or 0.0

    before = {r: failures(r) for r in ("missing", "unknown", "forbidden")}
    for path in ("/metrics", "/v1/dt", "/v1/events", "/v1/latency"):
        assert client.get(path).status_code == 401
        assert client.get(path, headers=T1).status_code == 403  # a CAV reads no DT views
        assert client.get(path, headers={"Authorization": "Bearer x" * 3}).status_code == 401
        assert client.get(path, headers=R).status_code == 200
    assert post(client, GOOD, R).status_code == 401  # a read token asks for no route
    with caplog.at_level("WARNING", logger="smdt.cloud.http"):
        for _ in range(3):
            post(client, GOOD, {"Authorization": "Bearer wrong-token-0123456789"})
    assert failures("missing") == before["missing"] + 4
    assert failures("unknown") == before["unknown"] + 4 + 1 + 3
    assert failures("forbidden") == before["forbidden"] + 4
    lines = [r.getMessage() for r in caplog.records if r.name == "smdt.cloud.http"]
    # throttled: at most one line per reason in this minute, for 23 failures
    for reason in ("missing", "unknown", "forbidden"):
        assert sum(f"({reason})" in line for line in lines) <= 1, lines
    assert not any("wrong-token" in line or "robocar" in line for line in lines)
    assert "smdt_http_auth_failures_total" in client.get("/metrics", headers=R).text


def test_failed_authentication_log_is_throttled_and_holds_no_token(
        caplog: pytest.LogCaptureFixture) -> None:
    from smdt.cloud.http_guard import AuthFailures
    record = AuthFailures(period_s=60.0)
    with caplog.at_level("WARNING", logger="smdt.cloud.http"):
        for i in range(5):
            record.record("unknown", "192.0.2.7", "/v1/dt", now=100.0 + i)
        record.record("unknown", "192.0.2.7", "/v1/dt", now=161.0)
    lines = [r.getMessage() for r in caplog.records if r.name == "smdt.cloud.http"]
    assert len(lines) == 2
    assert "192.0.2.7" in lines[0]
    assert "5 such" in lines[1]  # the four held back and this one


@pytest.mark.parametrize(("body", "field"), [
    (b"", ""), (b"{", ""), (b"[]", ""), ("null", ""),
    ({**GOOD, "x": "a"}, "x"), ({**GOOD, "y": 1e30}, "y"), ({**GOOD, "speed": -1}, "speed"),
    ({k: v for k, v in GOOD.items() if k != "destination"}, ""),
    ({**GOOD, "destination": {}}, "destination"),
    ({**GOOD, "destination": {"x": 1}}, "destination"),
    ({**GOOD, "destination": {"edge": "NOPE"}}, "destination.edge"),
    ({**GOOD, "destination": {"edge": "a b"}}, "destination.edge"),
    ({**GOOD, "destination": {"x": 500.0, "y": 500.0}}, "destination.x"),
    ({**GOOD, "x": 300.0, "y": 300.0}, "x"), ({**GOOD, "src": "cav-2"}, "src"),
    ({**GOOD, "src": "cav/1"}, "src"), ({**GOOD, "v": 7}, "v"),
    ({**GOOD, "reason": "why"}, "reason"),
])
def test_bad_route_requests_name_the_field(client: TestClient, body: object, field: str) -> None:
    r = post(client, body)
    assert r.status_code == 422, r.text
    detail = r.json()["detail"]
    assert detail["field"] == field
    assert detail["message"]


def test_waypoints_endpoint_errors(client: TestClient) -> None:
    reply = post(client, GOOD).json()
    base = f"/v1/routes/{reply['route_id']}/waypoints.csv"
    assert client.get(base).status_code == 401
    # another CAV's route and a route that does not exist answer alike: no ids leak
    theirs = client.get(base, headers=T2)
    nothing = client.get("/v1/routes/cav-1-999/waypoints.csv", headers=T2)
    assert theirs.status_code == nothing.status_code == 404
    assert theirs.json() == nothing.json()
    assert client.get("/v1/routes/nope/waypoints.csv", headers=T1).status_code == 404
    assert client.get(f"{base}?version=999", headers=T1).status_code == 404
    bad = client.get(f"{base}?version=abc", headers=T1)
    assert bad.status_code == 422
    assert bad.json()["detail"]["field"] == "version"
    assert client.get(f"{base}?version={reply['version']}", headers=T1).status_code == 200


def test_dt_events_health_metrics_openapi(client: TestClient, service: CloudService) -> None:
    assert client.get("/v1/dt").status_code == 401
    assert client.get("/v1/events").status_code == 401
    snap = client.get("/v1/dt", headers=R).json()
    assert {ln["link"] for ln in snap["links"]} >= {"O2A", "A2B", "C2E"}
    ev = client.get("/v1/events", headers=R).json()
    assert ev == {"active": [], "cleared": []}
    health = client.get("/healthz")
    assert health.status_code == 200
    assert health.json()["ready"] is True
    service.ready = False
    assert client.get("/healthz").status_code == 503
    service.ready = True
    metrics = client.get("/metrics", headers=R).text
    assert "smdt_dt_objects" in metrics
    assert "smdt_http_client_errors_total" in metrics
    spec = client.get("/openapi.json").json()
    body = spec["paths"]["/v1/cavs/{cav_id}/route"]["post"]["requestBody"]
    assert body["content"]["application/json"]["schema"]["$ref"].endswith("/RouteRequest")
    assert {"RouteRequest", "RouteReply", "Snapshot", "Event", "Place"} <= set(
        spec["components"]["schemas"])
    assert set(spec["paths"]) == {"/healthz", "/metrics", "/v1/cavs/{cav_id}/route",
                                  "/v1/routes/{route_id}/waypoints.csv", "/v1/dt", "/v1/events",
                                  "/v1/latency", "/v1/cavs/{cav_id}/routes"}
    # the answers the API gives, with its own error body, not FastAPI's validation list
    route = spec["paths"]["/v1/cavs/{cav_id}/route"]["post"]["responses"]
    assert {"200", "401", "403", "413", "422", "429", "503"} <= set(route)
    assert route["422"]["content"]["application/json"]["schema"]["$ref"].endswith("/Error")
    assert spec["components"]["schemas"]["Error"]["properties"]["detail"]["required"] == [
        "field", "message"]
    assert "HTTPValidationError" not in spec["components"]["schemas"]
    assert "404" in spec["paths"]["/v1/routes/{route_id}/waypoints.csv"]["get"]["responses"]
    scrape = spec["paths"]["/metrics"]["get"]
    assert scrape["security"] == [{"reader": []}]
    assert list(scrape["responses"]["200"]["content"]) == [metrics_type(client)]
    wrong = client.post("/v1/cavs/cav-1/route", content=b"{}", headers=T1)
    assert set(wrong.json()["detail"]) == {"field", "message"}
    missing = client.get("/v1/nothing-here")
    assert missing.status_code == 404
    assert set(missing.json()["detail"]) == {"field", "message"}


def metrics_type(client: TestClient) -> str:
    return client.get("/metrics", headers=R).headers["content-type"]


def test_events_on_the_route_are_flagged(client: TestClient, service: CloudService) -> None:
    engine = service.engine
    with service.lock:
        ev = engine.open_event("accident", "link", "C2E", 1.0, ["operator"])
        engine.step(1.0)
    try:
        reply = post(client, GOOD).json()
        assert reply["status"] == "degraded"
        assert "destination" in reply["reason"]
        assert ev.event_id in reply["reason"]
        assert reply["links"][-1] == "C2E"  # the best route that still exists
        events = client.get("/v1/events", headers=R).json()
        assert [e["event_id"] for e in events["active"]] == [ev.event_id]
    finally:
        with service.lock:
            engine.clear_event(ev.event_id, 2.0)
            engine.step(2.0)
    assert post(client, GOOD).json()["status"] == "ok"


json_values = st.recursive(
    st.none() | st.booleans() | st.integers() | st.floats(allow_nan=False) | st.text(max_size=8),
    lambda inner: st.lists(inner, max_size=4) | st.dictionaries(st.text(max_size=8), inner,
                                                                max_size=4),
    max_leaves=12)


@settings(max_examples=150, deadline=None,
          suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(st.one_of(
    st.binary(max_size=64),
    json_values.map(json.dumps),
    st.dictionaries(st.sampled_from(sorted(GOOD)), json_values, max_size=8).map(
        lambda d: json.dumps({**GOOD, **d})),
))
def test_malformed_bodies_never_give_a_500(client: TestClient, body: str | bytes) -> None:
    r = post(client, body)
    assert r.status_code in {200, 413, 422}, r.text
    if r.status_code != 200:
        assert "field" in r.json()["detail"]


def test_latency_window(field_deployment: Deployment) -> None:
    """Table VII terms over a recent period: only the samples since `since` count."""
    clock = [1000.0]
    svc = CloudService(field_deployment, clock=lambda: clock[0])
    local = TestClient(create_app(svc))
    svc.metrics.observe("i2c", 0.050)  # before the drive: a start-up outlier
    clock[0] = 1010.0
    for seconds in (0.001, 0.002, 0.003):
        svc.metrics.observe("i2c", seconds)
    svc.metrics.observe("v2c", 0.030)
    assert local.get("/v1/latency").status_code == 401
    got = local.get("/v1/latency", params={"since": 1005}, headers=R).json()
    assert got["i2c"] == {"max_ms": pytest.approx(3.0), "min_ms": pytest.approx(1.0),
                          "mean_ms": pytest.approx(2.0), "p50_ms": pytest.approx(2.0),
                          "p99_ms": pytest.approx(3.0), "count": 3}
    assert got["v2c"]["count"] == 1
    assert local.get("/v1/latency", params={"since": 0}, headers=R).json()["i2c"]["count"] == 4
    assert local.get("/v1/latency", params={"since": "soon"}, headers=R).status_code == 422
    assert local.get("/v1/latency", params={"since": "nan"}, headers=R).status_code == 422


def test_every_route_given_is_kept_for_the_cav(client: TestClient, service: CloudService) -> None:
    before = len(client.get("/v1/cavs/cav-1/routes", headers=T1).json()["given"])
    reply = post(client, {**GOOD, "reason": "initial"}).json()
    got = client.get("/v1/cavs/cav-1/routes", headers=T1).json()
    assert got["cav_id"] == "cav-1"
    assert got["dropped"] == 0
    assert len(got["given"]) == before + 1
    last = got["given"][-1]
    assert (last["how"], last["route_id"], last["version"], last["links"]) == (
        "served", reply["route_id"], reply["version"], reply["links"])
    assert client.get("/v1/cavs/cav-1/routes", params={"since": last["at"] + 1},
                      headers=T1).json()["given"] == []
    assert client.get("/v1/cavs/cav-1/routes").status_code == 401
    assert client.get("/v1/cavs/cav-1/routes", headers=T2).status_code == 403
    assert client.get("/v1/cavs/cav-1/routes", params={"since": "nan"},
                      headers=T1).status_code == 422


def test_the_route_log_is_bounded_per_cav() -> None:
    from smdt.cloud.navigation.route_log import RouteLog
    from smdt.messages import RouteReply

    log = RouteLog(max_per_cav=3)
    for v in range(1, 6):
        log.add(RouteReply(src="cloud", seq=v, stamp=float(v), cav_id="cav-1", status="ok",
                           route_id="r", version=v, links=["O2A"]), "pushed")
    assert [g.version for g in log.of("cav-1")] == [3, 4, 5]
    assert log.dropped("cav-1") == 2
    assert log.of("cav-2") == []
