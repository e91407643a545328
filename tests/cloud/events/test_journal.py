"""The event book on disk: a cloud built again on the same state folder (as after SIGKILL and a
restart) has the events it had open, avoids them at once, clears them by the same hysteresis,
and numbers new events on; a damaged file is moved aside."""

from __future__ import annotations

import numpy as np

from smdt.cloud.events.journal import EventJournal
from smdt.cloud.navigation.route_store import RouteVersion
from smdt.cloud.twin import DigitalTwin
from smdt.config import Deployment
from smdt.messages import Label, Object, ObjectList, Place

DEST = Place(edge="C2E", pos=30)
CROWD = [Object(track_id=i, label=Label.PEDESTRIAN, x=-2.0 + i, y=70.0 + i) for i in range(4)]


def _gathering(dt: DigitalTwin, t0: float, steps: int = 40, seq0: int = 0) -> float:
    now = t0
    for k in range(steps):
        now = t0 + 0.1 * k
        dt.ingest_objects(ObjectList(src="cav-2", seq=seq0 + k, stamp=now, objects=CROWD), now,
                          "cav")
        dt.step(now)
        if dt.events.active():
            break
    return now


def test_open_events_and_their_numbers_survive_a_restart(field_deployment: Deployment,
                                                        tmp_path) -> None:
    dt = DigitalTwin.from_deployment(field_deployment, tmp_path)
    _gathering(dt, 1.0)
    (event,) = dt.events.active()
    assert event.event_id.startswith("E1-")
    del dt  # no close, no flush: what was committed is what a SIGKILL leaves

    again = DigitalTwin.from_deployment(field_deployment, tmp_path)
    assert again.events.restored == 1
    assert [e.event_id for e in again.events.active()] == [event.event_id]
    assert again.events.event_nodes().tolist() == event_nodes(again, event.element)
    route = again.request_route("cav-1", 10.0, x=-1.6, y=-15, yaw=np.pi / 2, destination=DEST)
    assert "B" not in route_nodes(again, route)  # avoided before anything saw the crowd again
    # nothing sees the crowd any more: it clears by the hysteresis, and the next one is E2
    now = 10.0
    while again.events.active() and now < 60.0:
        now += 0.5
        again.step(now)
    assert not again.events.active()
    assert [e.event_id for e in again.events.cleared()] == [event.event_id]
    _gathering(again, now + 1.0, seq0=1000)
    (second,) = again.events.active()
    assert second.event_id.startswith("E2-")
    assert second.seq > event.seq
    del again
    assert DigitalTwin.from_deployment(field_deployment, tmp_path).events.restored == 1


def event_nodes(dt: DigitalTwin, element: str) -> list[int]:
    return [int(np.flatnonzero(dt.net.node_ids == element)[0])]


def route_nodes(dt: DigitalTwin, route: RouteVersion) -> list[str]:
    return [str(dt.net.node_ids[dt.net.link_to[int(i)]]) for i in route.links]


def test_a_damaged_event_journal_is_moved_aside_and_the_book_starts_empty(tmp_path) -> None:
    path = tmp_path / "events.sqlite"
    path.write_bytes(b"this is not a database" * 100)
    journal = EventJournal(path)
    assert journal.load() == ([], 1, 1)
    assert list(tmp_path.glob("events.sqlite.damaged-*"))
    journal.close()
