"""Attacks on a real `smdt cloud` process over loopback zenoh, from a session that is no device
of the deployment (what TLS and the router's access control stop first; the cloud's own checks
are the second line tested here): a spoofed rsu-9, another device's id on rsu-1's key, a ghost
CAV flood, a poisoned seq on rsu-2. Each is dropped, counted, and leaves the DT unchanged."""

from __future__ import annotations

import re
import time
from pathlib import Path

import pytest
import requests
import yaml
import zenoh

from smdt import keys
from smdt.config import ZenohConfig
from smdt.messages import CavState, Label, Object, ObjectList, Place, encode
from smdt.transport import open_session

ROOT = Path(__file__).resolve().parents[2]
SITE = "tokyotech"
GHOSTS = 2000
pytestmark = pytest.mark.timeout(120)
AUTH = {"Authorization": "Bearer demo-read-token-operator"}  # cloud.http.readers: DT views


@pytest.fixture
def cloud(tmp_path: Path, start_daemon):
    data = yaml.safe_load((ROOT / "deploy" / "field.yaml").read_text())
    data["network"]["net"] = str(ROOT / "deploy" / "field.net.xml")
    # port 0 for zenoh and HTTP: the daemon binds them and reports them in its ports.json
    data["transport"]["cloud"]["listen"] = ["tcp/127.0.0.1:0"]
    data["cloud"]["http"]["port"] = 0
    data["cloud"]["http"]["rate_per_client_hz"] = 100_000  # the test polls the DT in a loop
    data["cloud"]["http"]["rate_burst"] = 100_000
    # the attacks burst rsu-2's stream faster than the DT steps: keep every list (this is the
    # seq guard's test; shedding has its own, tests/cloud/test_ingest_queue.py)
    data["cloud"]["ingest_per_source"] = 100
    for cav in data["cavs"]:
        cav["can"]["dbc"] = str(ROOT / "deploy" / "field_vehicle.dbc")
    path = tmp_path / "field.yaml"
    path.write_text(yaml.safe_dump(data))
    daemon = start_daemon("cloud", ["smdt.cli", "cloud", "--config", str(path)],
                          need=("zenoh", "http"))
    return {"zenoh": str(daemon.ports["zenoh"]),
            "http": f"http://127.0.0.1:{int(daemon.ports['http'])}",
            "log": daemon.log}


def _sample(text: str, name: str, **labels: str) -> float:
    """One sample of a Prometheus text page (0 when absent)."""
    want = ",".join(f'{k}="{v}"' for k, v in sorted(labels.items()))
    match = re.search(rf"^{re.escape(name)}{{{re.escape(want)}}} (\S+)$", text, re.M)
    return float(match.group(1)) if match else 0.0


def test_spoofed_devices_ghosts_and_a_poisoned_seq_leave_the_dt_unchanged(cloud, wait_until
                                                                          ) -> None:
    http = cloud["http"]
    attacker = open_session(ZenohConfig(mode="client", connect=[cloud["zenoh"]]))
    block = zenoh.CongestionControl.BLOCK

    def put(key: str, msg: object) -> None:
        attacker.put(key, encode(msg), congestion_control=block)  # type: ignore[arg-type]

    try:
        crowd = [Object(track_id=i, label=Label.PEDESTRIAN, x=-1.6 + 0.5 * i, y=30.0)
                 for i in range(6)]
        now = time.time()
        # rsu-9 is no RSU of the deployment; rsu-9 on rsu-1's key is not rsu-1
        put(keys.rsu_objects(SITE, "rsu-9"), ObjectList(src="rsu-9", seq=0, stamp=now,
                                                        objects=crowd))
        put(keys.rsu_objects(SITE, "rsu-1"), ObjectList(src="rsu-9", seq=0, stamp=now,
                                                        objects=crowd))
        put(keys.cav_objects(SITE, "ghost"), ObjectList(src="ghost", seq=0, stamp=now,
                                                        objects=crowd))
        for i in range(GHOSTS):  # invented CAVs asking for routes with their states
            put(keys.cav_state(SITE, f"ghost-{i}"),
                CavState(src=f"ghost-{i}", seq=0, stamp=now, x=-1.6, y=-15.0, yaw=1.5708,
                         destination=Place(edge="C2E")))
        # rsu-2's stream, poisoned in its middle
        rsu2 = keys.rsu_objects(SITE, "rsu-2")
        car = [Object(track_id=1, label=Label.CAR, x=-1.6, y=-20.0, length=4.5, width=1.8)]
        for seq in range(3):
            put(rsu2, ObjectList(src="rsu-2", seq=seq, stamp=time.time()))
        put(rsu2, ObjectList(src="rsu-2", seq=2**63 - 1, stamp=time.time() + 1e6))
        put(rsu2, ObjectList(src="rsu-2", seq=2**63 - 1, stamp=time.time()))
        seq = 3
        deadline = time.monotonic() + 60
        snapshot: dict = {}
        while time.monotonic() < deadline:  # the real rsu-2 goes on and is heard at once
            put(rsu2, ObjectList(src="rsu-2", seq=seq, stamp=time.time(), objects=car))
            seq += 1
            snapshot = requests.get(f"{http}/v1/dt", headers=AUTH, timeout=5).json()
            if snapshot.get("objects"):
                break
        objects = snapshot.get("objects", [])
        assert {s for o in objects for s in o["sources"]} == {"rsu-2"}, snapshot
        assert {o.get("label") for o in objects} == {int(Label.CAR)}  # none of the crowd
        assert snapshot.get("events", []) == []

        expected_unknown = 2 + GHOSTS

        def metrics() -> str:
            return requests.get(f"{http}/metrics", headers=AUTH, timeout=5).text

        stream = {"source": "rsu-2", "topic": "rsu/objects"}
        # the loop stops at the first snapshot with the car: its last lists may still be on
        # their way into the DT, so wait for every one (+ the jump) before reading the counters
        assert wait_until(lambda: _sample(metrics(), "smdt_ingest_foreign_total",
                                          reason="unknown_device") >= expected_unknown
                          and _sample(metrics(), "smdt_ingest_messages_total", **stream)
                          >= seq + 1, 30)
        text = metrics()
        assert _sample(text, "smdt_ingest_foreign_total", reason="unknown_device") == \
            expected_unknown
        assert _sample(text, "smdt_ingest_foreign_total", reason="src_not_key") == 1
        assert "ghost" not in text
        assert "rsu-9" not in text
        assert _sample(text, "smdt_users") == 0
        assert _sample(text, "smdt_ingest_future_stamps_total", **stream) == 1
        assert _sample(text, "smdt_ingest_seq_jumps_total", **stream) == 1
        assert _sample(text, "smdt_ingest_duplicates_total", **stream) == 0
        assert _sample(text, "smdt_ingest_messages_total", **stream) == seq + 1  # + the jump
        assert _sample(text, "smdt_ingest_pdr", **stream) == 1.0
        assert "rsu-1" not in re.findall(r'source="([^"]+)"', text)  # the spoof made no stream
        assert "Traceback" not in cloud["log"].read_text(errors="replace")
    finally:
        attacker.close()
