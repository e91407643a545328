"""Attacks on a real `smdt cav` (with a real `smdt cloud`) over loopback: forged route pushes
from a session that is not the cloud (one with route_id "../../escaped", one unsigned, one
signed with another key) and a corrupted outbox. Each is refused or survived, counted, and
leaves the routes and the disk as they were."""

from __future__ import annotations

import time
from pathlib import Path

import pytest
import requests
import zenoh
from cryptography.hazmat.primitives.asymmetric.ed25519 import Ed25519PrivateKey

from smdt import keys
from smdt.config import ZenohConfig
from smdt.fakes.rigs.cav import CavRig
from smdt.fakes.rigs.cav_field import CAV, READER, SITE, RigOptions
from smdt.messages import RouteReply, encode
from smdt.route_signature import RouteSigner
from smdt.transport import open_session

pytestmark = pytest.mark.timeout(180)


@pytest.fixture(scope="module")
def rig(tmp_path_factory):
    # plain transport on purpose: the attacker reaches the CAV's route key, so what is tested
    # is the CAV's own defence once TLS and the router's access control are gone
    # (tests/cloud/test_node_tls.py covers that the router keeps them out)
    r = CavRig(tmp_path_factory.mktemp("attack"), RigOptions(can=False, start_s=0.0,
                                                             speed_mps=1.0, tls=False)).start()
    yield r
    r.stop()


def _csv_files(root: Path) -> set[Path]:
    return set(root.rglob("*.csv"))


def _count(rig: CavRig, kind: str) -> float:
    return rig.metrics().get(f"smdt_cav_bad_input_total{{kind={kind}}}", 0.0)


def test_forged_route_pushes_are_refused_counted_and_write_nothing(rig: CavRig,
                                                                  wait_until) -> None:
    assert rig.observer.wait(lambda o: len(o.states) >= 5 and o.states[-1].route_id != "", 30)
    root = rig.dir.parent
    before = _csv_files(root)
    attacker = open_session(ZenohConfig(mode="client",
                                        connect=[f"tcp/127.0.0.1:{rig.ports['zenoh']}"]))
    try:
        forged = RouteReply(src="cloud", seq=1, stamp=time.time(), cav_id=CAV,
                            route_id="cav-1-99", version=9, links=["O2A", "A2D", "D2C", "C2E"],
                            waypoints_url=f"{rig.cloud_url}/v1/routes/route-2/waypoints.csv",
                            sha256="ab" * 32)
        escaped = RouteReply(src="cloud", seq=2, stamp=time.time(), cav_id=CAV,
                             route_id="../../escaped", version=1, links=["O2A"],
                             waypoints_url="http://127.0.0.1:1/x.csv", sha256="cd" * 32)
        other_key = RouteSigner(Ed25519PrivateKey.generate())
        key = keys.cav_route(SITE, CAV)
        for reply in (escaped, forged, other_key.sign(forged)):
            attacker.put(key, encode(reply), congestion_control=zenoh.CongestionControl.BLOCK)
        wait_until(lambda: _count(rig, "push") >= 1 and _count(rig, "push_signature") >= 2, 20)
        assert _count(rig, "push") >= 1, rig.metrics()  # "../../escaped" does not even decode
        assert _count(rig, "push_signature") >= 2  # unsigned, and signed by someone else
    finally:
        attacker.close()
    # the cloud's own rounds may install its routes meanwhile; nothing else appears anywhere
    for new in _csv_files(root) - before:  # the cloud's routes, and the one the CAV remembers
        assert new.parent == rig.dir / "waypoints" or new == rig.dir / "state" / "route.csv", new
        assert not new.name.startswith("cav-1-99"), new
    assert not list(root.rglob("escaped*"))
    assert not list(root.parent.glob("escaped*"))
    assert "cav-1-99" not in {a.route_id for a in rig.observer.states}
    assert not rig.log_lines("cav", "cav-1-99 v9 (")  # no route round ever applied it


def test_the_same_push_signed_with_the_clouds_key_passes_the_gate(rig: CavRig) -> None:
    """The control: what stopped the forgeries above was the signature, nothing else."""
    cloud = RouteSigner.from_file(rig.dep.cloud.route_signing_key)
    reply = cloud.sign(RouteReply(src="cloud", seq=3, stamp=time.time(), cav_id=CAV,
                                  route_id="cav-1-98", version=1, links=["O2A", "A2D"],
                                  waypoints_url=f"{rig.cloud_url}/v1/routes/x/waypoints.csv",
                                  sha256="ef" * 32))
    session = open_session(ZenohConfig(mode="client",
                                       connect=[f"tcp/127.0.0.1:{rig.ports['zenoh']}"]))
    refused = _count(rig, "push_signature") + _count(rig, "push_stale")
    try:
        sent = time.time()
        session.put(keys.cav_route(SITE, CAV), encode(reply),
                    congestion_control=zenoh.CongestionControl.BLOCK)

        def judged() -> bool:  # a push round ran on it (and refused its made-up file)
            return any(line["ts"] >= sent for line in rig.log_lines("cav", "route push "))

        with rig.lines_changed:
            assert rig.lines_changed.wait_for(judged, 20)
        assert _count(rig, "push_signature") + _count(rig, "push_stale") == refused
    finally:
        session.close()


def test_a_corrupted_outbox_is_moved_aside_and_the_cav_starts(rig: CavRig, wait_until) -> None:
    assert rig.stop_cav() == 0
    outbox = rig.dir / "state" / "outbox.sqlite"
    assert outbox.is_file()
    for side in ("-wal", "-shm"):
        outbox.with_name(outbox.name + side).unlink(missing_ok=True)
    outbox.write_bytes(b"\x00garbage, not SQLite" * 512)
    stopped = time.time()
    rig.start_cav()  # returns once the daemon says ready: it did start
    assert rig.metrics()["smdt_cav_queue_corrupt_total"] == 1.0
    assert (rig.dir / "state" / "outbox.sqlite.corrupt-1").is_file()
    # the fresh queue starts its seqs at 0: the cloud takes it for a restart, not duplicates
    assert rig.observer.wait(lambda o: o.states[-1].stamp > stopped + 1.0, 20)

    def restarts() -> float:  # the cloud steps at 10 Hz: it may hear the state a step later
        text = requests.get(f"{rig.cloud_url}/metrics", timeout=5,
                            headers={"Authorization": f"Bearer {READER}"}).text
        found = [line for line in text.splitlines()
                 if line.startswith("smdt_ingest_restarts_total")
                 and 'source="cav-1"' in line and 'topic="cav/state"' in line]
        return float(found[0].split()[-1]) if found else 0.0

    assert wait_until(lambda: restarts() >= 1, 20)
