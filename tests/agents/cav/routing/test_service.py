"""The route service against the real `smdt cloud` through a tampering proxy: bad input of every
kind keeps the last good route and says why; pushes apply only before S_thre of the junction."""

from __future__ import annotations

import itertools
import math

import pytest
import requests

from smdt.agents.cav.autoware.ai import AiWaypointSink, ZenohLoaderTrigger
from smdt.agents.cav.links.cloud_client import CloudClient
from smdt.agents.cav.metrics import CavMetrics
from smdt.agents.cav.node import route_verifier
from smdt.agents.cav.routing.confirmed import RouteMemory
from smdt.agents.cav.routing.service import RouteService, VehiclePose
from smdt.config import LinkConfig, ZenohConfig, s_thre, service_budget_s
from smdt.fakes.autoware.ai import FakeWaypointLoader
from smdt.fakes.radio.tamper import TamperServer
from smdt.fakes.rigs.cav import CavRig
from smdt.fakes.rigs.cav_field import CAV, TOKEN, RigOptions
from smdt.fakes.rigs.ports import listening_session
from smdt.messages import Place, RouteReply, decode_json
from smdt.route_signature import RouteSigner
from smdt.transport import open_session

pytestmark = pytest.mark.timeout(90)
A_ENTRY_Y = -7.37  # O2A ends here (x = -1.6), where junction A begins
V = 20 / 3.6


@pytest.fixture(scope="module")
def world(tmp_path_factory, field_net):
    tmp = tmp_path_factory.mktemp("svc")
    # plain: the tamper server is an HTTP middlebox between the route service and the cloud;
    # what is tested is what the CAV checks itself (signature, sha256, sizes, ids)
    rig = CavRig(tmp, RigOptions(can=False, tls=False)).start_cloud()
    signer = RouteSigner.from_file(rig.dep.cloud.route_signing_key)
    tamper = TamperServer(rig.cloud_url, signer=signer).start()
    autoware, locator = listening_session("peer")
    agent = open_session(ZenohConfig(mode="peer", connect=[locator]))
    loader = FakeWaypointLoader(autoware)
    sink = AiWaypointSink(tmp / "waypoints", ZenohLoaderTrigger(agent), load_timeout_s=2.0)
    link = LinkConfig(name="wimax", kind="wimax", priority=1, http=tamper.url)
    client = CloudClient(link, CAV, TOKEN, request_timeout_s=0.5, download_timeout_s=0.5)
    seq = itertools.count()
    metrics = CavMetrics(CAV)
    service = RouteService(
        cav_id=CAV, sink=sink, clients={"wimax": client}, active_link=lambda: "wimax",
        destination=lambda: Place(edge="C2E", pos=30), next_seq=lambda _s: next(seq),
        net=field_net, s_thre_m=s_thre(V), budget_ms=service_budget_s(V) * 1e3,
        max_gap_m=3.0, memory=RouteMemory(tmp / "state"), metrics=metrics,
        verifier=route_verifier(rig.dep))
    service.start(None)
    yield {"rig": rig, "tamper": tamper, "loader": loader, "sink": sink, "service": service,
           "metrics": metrics, "client": client}
    service.stop()
    loader.close()
    agent.close()
    autoware.close()
    tamper.stop()
    rig.stop()


def one_round(service: RouteService, reason: str = "manual"):
    n = service.rounds
    service.request(reason)
    assert service.wait_rounds(n + 1, 10), "the route round did not finish"
    return service.timings[-1]


def drive_to(service: RouteService, y: float) -> None:
    service.track(VehiclePose(-1.6, y, yaw=math.pi / 2, speed=V, local_ms=3.0))


def counter(metrics: CavMetrics, kind: str) -> float:
    return metrics.registry.get_sample_value("smdt_cav_bad_input_total", {"kind": kind}) or 0.0


def test_a_good_round_is_timed_and_loaded(world):
    service, loader = world["service"], world["loader"]
    service.online = False  # requests only when the test asks
    drive_to(service, -36.0)
    t = one_round(service)
    assert t.outcome == "applied", t.detail
    assert service.current is not None
    assert service.current.source == "cloud"
    assert service.current.links[0] == "O2A"
    assert loader.lanes[-1].format == "ver3"
    assert t.request_ms > 0
    assert t.download_ms > 0
    assert t.load_ms > 0
    assert t.local_ms == 3.0
    assert t.t_svc_ms == pytest.approx(t.local_ms + t.total_ms)
    assert t.budget_ms == pytest.approx(911.3, abs=0.5)


BAD = [
    ("5xx", "pass", "HTTP 503", "route_http"),
    ("timeout", "pass", "no answer within 0.5 s", "route_timeout"),
    ("garbage", "pass", "route reply", "route_body"),
    ("bad_sha", "pass", "sha256 mismatch", "sha256"),
    ("forge", "pass", "not the cloud's: bad signature", "route_signature"),
    ("pass", "5xx", "HTTP 500", "download_http"),
    ("pass", "timeout", "no answer within 0.5 s", "download_timeout"),
    ("pass", "corrupt", "column 'y': not finite", "waypoints"),
    ("pass", "gap", "path not connected", "waypoints"),
    ("pass", "garbage", "not UTF-8", "waypoints"),
]


@pytest.mark.parametrize(("route_mode", "csv_mode", "says", "kind"), BAD)
def test_bad_input_keeps_the_last_good_route_and_says_why(world, route_mode, csv_mode, says,
                                                          kind):
    service, loader, sink, modes = (world["service"], world["loader"], world["sink"],
                                    world["tamper"].modes)
    service.online = False
    if service.current is None or service.current.source != "cloud":
        drive_to(service, -36.0)
        assert one_round(service).outcome == "applied"
    good, lanes, installed = service.current, len(loader.lanes), sink.current.read_bytes()
    before = counter(world["metrics"], kind)
    drive_to(service, -30.0 + 0.5 * BAD.index((route_mode, csv_mode, says, kind)))
    modes.route, modes.csv, modes.delay_s = route_mode, csv_mode, 1.0
    try:
        t = one_round(service)
    finally:
        modes.route, modes.csv = "pass", "pass"
    assert t.outcome == "failed"
    assert says in t.detail
    assert says in service.last_refusal
    assert service.current is good
    assert len(loader.lanes) == lanes
    assert sink.current.read_bytes() == installed
    assert counter(world["metrics"], kind) == before + 1
    assert one_round(service).outcome == "applied"  # and the next good answer is taken


def test_a_push_applies_only_before_s_thre_of_the_junction_where_it_diverges(world):
    service, client = world["service"], world["client"]
    service.online = False
    drive_to(service, -36.0)
    assert one_round(service).outcome == "applied"
    assert service.current.links[:2] == ("O2A", "A2B")

    def diverging(y: float) -> RouteReply:  # what the cloud would push: a turn at A
        body = {"src": CAV, "seq": 1, "stamp": 1.0, "x": -1.6, "y": y, "yaw": math.pi / 2,
                "speed": V, "destination": {"edge": "D2C", "pos": 30}}
        r = requests.post(f"{world['rig'].cloud_url}/v1/cavs/{CAV}/route", json=body,
                          headers={"Authorization": f"Bearer {TOKEN}"}, timeout=5)
        return decode_json(r.content, RouteReply)

    late = diverging(A_ENTRY_Y - 3.0)
    assert late.links[:2] == ["O2A", "A2D"]
    drive_to(service, A_ENTRY_Y - 3.0)
    n = service.rounds
    service.on_push("wifi", late)
    service.on_push("wimax", late)  # the same push on another link is dropped
    assert service.wait_rounds(n + 1, 10)
    t = service.timings[-1]
    assert t.outcome == "rejected"
    assert "too late" in t.detail
    assert "at A in 3.0 m" in t.detail
    assert service.current.links[1] == "A2B"
    early = diverging(A_ENTRY_Y - 20.0)
    drive_to(service, A_ENTRY_Y - 20.0)
    service.on_push("wimax", early)
    assert service.wait_rounds(n + 2, 10)
    assert service.rounds == n + 2
    assert service.timings[-1].outcome == "applied", service.timings[-1].detail
    assert service.current.links[1] == "A2D"
    assert client.link == "wimax"


def test_a_push_the_cloud_did_not_sign_is_refused_and_counted(world, tmp_path):
    import msgspec
    from cryptography.hazmat.primitives.asymmetric.ed25519 import Ed25519PrivateKey

    service, sink = world["service"], world["sink"]
    body = {"src": CAV, "seq": 1, "stamp": 1.0, "x": -1.6, "y": -40.0, "yaw": math.pi / 2,
            "speed": V, "destination": {"edge": "D2C", "pos": 30}}
    r = requests.post(f"{world['rig'].cloud_url}/v1/cavs/{CAV}/route", json=body,
                      headers={"Authorization": f"Bearer {TOKEN}"}, timeout=5)
    real = decode_json(r.content, RouteReply)
    assert real.signature  # the cloud signs what it answers
    replace = msgspec.structs.replace
    forged = [
        replace(real, signature="", version=real.version + 10),  # unsigned
        replace(real, links=["O2A", "A2B"], version=real.version + 11),  # altered after signing
        RouteSigner(Ed25519PrivateKey.generate()).sign(  # signed, by someone else
            replace(real, version=real.version + 12)),
    ]
    n, before = service.rounds, counter(world["metrics"], "push_signature")
    current = service.current
    sink.directory.mkdir(parents=True, exist_ok=True)
    files = sorted(p.name for p in sink.directory.iterdir())
    for reply in forged:
        service.on_push("wimax", reply)
    assert counter(world["metrics"], "push_signature") == before + 3
    assert service.rounds == n  # refused on arrival: no round was even queued
    assert service.current is current
    assert sorted(p.name for p in sink.directory.iterdir()) == files


@pytest.mark.parametrize("route_id", ["../../escaped", "..", ".", "a/b", ".hidden", ""])
def test_the_ai_sink_installs_nothing_outside_its_folder(world, route_id):
    from smdt.agents.cav.autoware.sink import DeliveryError

    sink = world["sink"]
    sink.directory.mkdir(parents=True, exist_ok=True)
    files = sorted(p.name for p in sink.directory.iterdir())
    with pytest.raises(DeliveryError, match="route id") as err:
        sink.deliver(route_id, 1, b"x,y,z,yaw,velocity,change_flag\n0,0,0,0,0,0\n")
    assert err.value.code == "route_id"
    assert sorted(p.name for p in sink.directory.iterdir()) == files
    assert not (sink.directory.parent.parent / "escaped_v1.csv").exists()


def test_a_replayed_signed_push_is_refused_as_stale(world):
    import msgspec

    service = world["service"]
    signer = RouteSigner.from_file(world["rig"].dep.cloud.route_signing_key)
    service.online = False
    if service.current is None or service.current.source != "cloud":
        drive_to(service, -36.0)
        assert one_round(service).outcome == "applied"
    cur = service.current
    assert cur.version >= 1  # the cloud's versions start at 1
    body = {"src": CAV, "seq": 1, "stamp": 1.0, "x": -1.6, "y": -40.0, "yaw": math.pi / 2,
            "speed": V, "destination": {"edge": "D2C", "pos": 30}}
    r = requests.post(f"{world['rig'].cloud_url}/v1/cavs/{CAV}/route", json=body,
                      headers={"Authorization": f"Bearer {TOKEN}"}, timeout=5)
    real = decode_json(r.content, RouteReply)
    old = signer.sign(msgspec.structs.replace(real, stamp=real.stamp - 3600, signature=""))
    older = signer.sign(msgspec.structs.replace(real, route_id=cur.route_id,
                                                version=cur.version - 1, signature=""))
    n, before = service.rounds, counter(world["metrics"], "push_stale")
    service.on_push("wimax", old)
    service.on_push("wimax", older)
    assert counter(world["metrics"], "push_stale") == before + 2
    assert service.rounds == n
    assert service.current is cur
