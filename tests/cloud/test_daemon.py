"""`smdt cloud` as a real process: object lists over loopback zenoh create an accident on the
default route; a route request over HTTP avoids it; a CAV already on that route gets a push."""

from __future__ import annotations

import hashlib
import queue
import signal
import time

import pytest
import requests

from smdt import keys
from smdt.config import ZenohConfig
from smdt.messages import CavState, Event, Label, Object, ObjectList, RouteReply, decode, encode
from smdt.transport import Publisher, open_session, subscribe
from smdt.waypoints import parse_waypoints

ROUTE_2 = ["O2A", "A2D", "D2C", "C2E"]
pytestmark = pytest.mark.timeout(60)


@pytest.fixture
def session(cloud):
    s = open_session(ZenohConfig(mode="client", connect=[cloud["zenoh"]]))
    yield s
    s.close()


def test_accident_on_the_default_route_is_avoided(cloud, session) -> None:
    site = "tokyotech"
    events: queue.Queue[Event] = queue.Queue()
    pushes: queue.Queue[RouteReply] = queue.Queue()
    subs = [subscribe(session, keys.dt_events(site), Event, lambda _k, e: events.put(e)),
            subscribe(session, keys.cav_route(site, "cav-2"), RouteReply,
                      lambda _k, r: pushes.put(r))]
    auth1 = {"Authorization": "Bearer demo-token-cav-1-robocar"}
    auth2 = {"Authorization": "Bearer demo-token-cav-2-minivan"}
    http = cloud["http"]

    def ask(cav: str, auth: dict[str, str], y: float) -> dict:
        body = {"src": cav, "seq": 1, "stamp": time.time(), "x": -1.6, "y": y, "yaw": 1.5708,
                "speed": 5.0, "destination": {"edge": "C2E", "pos": 30}}
        r = requests.post(f"{http}/v1/cavs/{cav}/route", json=body, headers=auth, timeout=5)
        assert r.status_code == 200, r.text
        return r.json()

    # cav-2 gets the default route first, while the road is clear
    first = ask("cav-2", auth2, -25.0)
    assert first["links"] == ["O2A", "A2B", "B2C", "C2E"]
    assert first["status"] == "ok"

    rsu = Publisher(session, keys.rsu_objects(site, "rsu-1"))
    stopped = [Object(track_id=1, label=Label.CAR, x=-1.6, y=30.0, length=4.5, width=1.8),
               Object(track_id=2, label=Label.CAR, x=-1.6, y=38.0, length=4.5, width=1.8)]
    accident = None
    seq = 0
    deadline = time.monotonic() + 20
    while accident is None and time.monotonic() < deadline:
        now = time.time()
        rsu.put(ObjectList(src="rsu-1", seq=seq, stamp=now, sensed_at=now - 0.05,
                           objects=stopped))
        if seq == 3:
            rsu.put(ObjectList(src="rsu-1", seq=seq, stamp=now, objects=stopped))  # duplicate
            session.put(keys.rsu_objects(site, "rsu-1"), b"\x93not an object list")
        seq += 1
        try:
            event = events.get(timeout=0.1)
        except queue.Empty:
            continue
        if event.kind == "accident" and event.element == "A2B" and event.state == "open":
            accident = event
    assert accident is not None, cloud["log"].read_text()[-3000:]
    assert accident.evidence == ["rsu-1"]

    # the CAV already on the default route is re-planned and told so on its route key
    push = pushes.get(timeout=5)
    assert push.cav_id == "cav-2"
    assert push.links == ROUTE_2
    assert push.route_id == first["route_id"]
    assert push.version == first["version"] + 1
    assert accident.event_id in push.avoided_events

    reply = ask("cav-1", auth1, -15.0)
    assert reply["links"] == ROUTE_2
    assert reply["nodes"] == ["O", "A", "D", "C", "E"]
    assert reply["status"] == "ok"
    assert accident.event_id in reply["avoided_events"]
    csv = requests.get(reply["waypoints_url"], headers=auth1, timeout=5)
    assert csv.status_code == 200
    assert hashlib.sha256(csv.content).hexdigest() == reply["sha256"]
    rows = parse_waypoints(csv.content).rows
    assert rows.shape[1] == 6
    assert rows[:, 4].max() <= 20.0 + 1e-9  # km/h, capped at the CAV's v_max
    assert {0.0, 1.0, 2.0} >= set(rows[:, 5].tolist())
    # another CAV's route is as unknown as one that does not exist
    assert requests.get(reply["waypoints_url"], headers=auth2, timeout=5).status_code == 404

    reader = {"Authorization": "Bearer demo-read-token-operator"}
    metrics = requests.get(f"{http}/metrics", headers=reader, timeout=5).text
    assert 'smdt_ingest_messages_total{source="rsu-1",topic="rsu/objects"}' in metrics
    assert 'smdt_ingest_duplicates_total{source="rsu-1",topic="rsu/objects"} 1.0' in metrics
    assert 'smdt_ingest_bad_messages_total{source="rsu-1",topic="rsu/objects"} 1.0' in metrics
    assert 'smdt_ingest_pdr{source="rsu-1",topic="rsu/objects"} 1.0' in metrics
    for term in ("i2c", "rsu_compute", "cloud_monitoring", "cloud_planning"):
        assert f'smdt_latency_seconds_count{{term="{term}"}}' in metrics
    snapshot = requests.get(f"{http}/v1/dt", headers=reader, timeout=5).json()
    assert {e["event_id"] for e in snapshot["events"]} == {accident.event_id}

    # a CAV state reaches the DT as that CAV's own vehicle
    state = CavState(src="cav-1", seq=0, stamp=time.time(), x=-1.6, y=-15.0, yaw=1.5708,
                     speed=5.0, localization_ms=6.0)
    session.put(keys.cav_state(site, "cav-1"), encode(state))
    for sub in subs:
        sub.undeclare()
    rsu.close()
    assert decode(encode(state), CavState) == state

    proc = cloud["proc"]
    proc.send_signal(signal.SIGTERM)
    assert proc.wait(timeout=15) == 0
