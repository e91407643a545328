"""The route store on disk: a cloud built again on the same state folder (as after SIGKILL and
a restart) has its users, their route versions and waypoint files, and goes on numbering."""

from __future__ import annotations

import sqlite3

import numpy as np

from smdt.cloud.navigation.journal import RouteJournal
from smdt.cloud.twin import DigitalTwin
from smdt.config import Deployment
from smdt.messages import Label, Object, ObjectList, Place

DEST = Place(edge="C2E", pos=30)


def test_versions_and_trips_continue_after_a_restart(field_deployment: Deployment,
                                                     tmp_path) -> None:
    dt = DigitalTwin.from_deployment(field_deployment, tmp_path)
    first = dt.request_route("cav-1", 0.0, x=-1.6, y=-15, yaw=np.pi / 2, destination=DEST)
    crowd = [Object(track_id=i, label=Label.PEDESTRIAN, x=-2.0 + i, y=70.0 + i) for i in range(4)]
    replanned = None
    for k in range(40):  # a gathering at B re-plans cav-1: version 2
        now = 1.0 + 0.1 * k
        dt.ingest_objects(ObjectList(src="cav-2", seq=k, stamp=now, objects=crowd), now, "cav")
        res = dt.step(now)
        if res.replanned:
            replanned = res.replanned[0]
            break
    assert replanned is not None
    assert replanned.version == 2
    sha = replanned.sha256()
    other = dt.request_route("cav-2", 5.0, x=-1.6, y=-15, yaw=np.pi / 2, destination=DEST)
    del dt  # no close, no flush: what was committed is what a SIGKILL leaves

    again = DigitalTwin.from_deployment(field_deployment, tmp_path)
    assert again.nav.restored == 2
    kept = again.route(replanned.route_id, 2)
    assert kept is not None
    assert kept.sha256() == sha  # the file the CAV was told is the one it can fetch
    assert again.route(first.route_id, 1) is not None
    assert again.nav.store.users["cav-1"].current is not None
    assert again.nav.store.users["cav-1"].current.version == 2
    same_trip = again.request_route("cav-1", 10.0, x=-1.6, y=-15, yaw=np.pi / 2,
                                    destination=DEST)
    assert (same_trip.route_id, same_trip.version) == (replanned.route_id, 3)
    new_trip = again.request_route("cav-3", 10.0, x=-1.6, y=-15, destination=DEST)
    assert new_trip.route_id not in {first.route_id, other.route_id}


def test_a_damaged_journal_is_moved_aside_and_the_cloud_starts_empty(tmp_path) -> None:
    path = tmp_path / "routes.sqlite"
    path.write_bytes(b"this is not a database" * 100)
    journal = RouteJournal(path)
    assert journal.moved_aside == 1
    assert journal.load() == ([], [], 0)
    assert list(tmp_path.glob("routes.sqlite.damaged-*"))
    journal.close()
    assert sqlite3.connect(str(path)).execute("PRAGMA integrity_check").fetchone()[0] == "ok"
