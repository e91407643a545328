"""Vehicles followed along links: one car at speed keeps its track at 1 s steps (the fused
objects would give it a new id each step), a missed detection coasts, a car gone is lost where
it was last seen, and a car appearing is found."""

from __future__ import annotations

import numpy as np

from smdt.cloud.events.link_tracks import LinkTracks, Sightings


def step(tracks: LinkTracks, now: float, *rows: tuple[int, float, float]
         ) -> tuple[Sightings, Sightings]:
    link = np.array([r[0] for r in rows], np.int64)
    offset = np.array([r[1] for r in rows], np.float64)
    speed = np.array([r[2] for r in rows], np.float64)
    return tracks.step(now, link, offset, speed)


def test_a_car_at_speed_is_one_track_and_is_lost_where_last_seen() -> None:
    tracks = LinkTracks(coast_s=2.0)
    lost, found = step(tracks, 0.0, (3, 5.0, 11.0))
    assert found.offset.tolist() == [5.0]
    assert lost.link.size == 0
    for k in range(1, 4):
        lost, found = step(tracks, float(k), (3, 5.0 + 11.0 * k, 11.0))
        assert found.link.size == 0
        assert lost.link.size == 0
    # out of view: coasts for 2 s, then is lost at its last sighting
    assert step(tracks, 4.0)[0].link.size == 0
    assert step(tracks, 5.0)[0].link.size == 0
    lost, _ = step(tracks, 6.0)
    assert lost.link.tolist() == [3]
    assert lost.offset.tolist() == [38.0]
    assert lost.t.tolist() == [3.0]


def test_a_missed_detection_coasts_and_two_cars_stay_two() -> None:
    tracks = LinkTracks()
    step(tracks, 0.0, (1, 10.0, 10.0), (1, 40.0, 0.0))
    step(tracks, 1.0, (1, 40.0, 0.0))  # the moving car is missed once
    lost, found = step(tracks, 2.0, (1, 30.5, 10.0), (1, 40.0, 0.0))
    assert lost.link.size == 0
    assert found.link.size == 0


def test_a_car_on_another_link_is_a_new_one() -> None:
    tracks = LinkTracks()
    step(tracks, 0.0, (1, 10.0, 10.0))
    _, found = step(tracks, 1.0, (2, 20.0, 10.0))
    assert found.link.tolist() == [2]
    assert step(tracks, 1.0)[0].link.size == 0  # link 1's car still coasts
    # off-network rows (-1) are ignored
    _, found = step(tracks, 2.0, (-1, 0.0, 3.0))
    assert found.link.size == 0
