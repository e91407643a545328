"""Map matching on the field and a real city net, against a per-point sumolib reference."""

from __future__ import annotations

import itertools
import math
from pathlib import Path

import numpy as np
import pytest
import sumolib
from sumolib import geomhelper

from smdt.errors import RoadNetError
from smdt.roadnet.mapmatch import MapMatcher
from smdt.roadnet.net import RoadNet

MAX_DIST = 5.0


@pytest.fixture(scope="module")
def city_matcher(city: RoadNet) -> MapMatcher:
    return MapMatcher(city, max_dist=MAX_DIST)


@pytest.fixture(scope="module")
def field_matcher(field_net: RoadNet) -> MapMatcher:
    return MapMatcher(field_net)


def _reference(
    net: RoadNet,
    point: tuple[float, float],
    heading: float | None,
    max_dist: float,
    max_err: float = math.pi / 2,
) -> tuple[float, int, float]:
    """Slow per-point search with sumolib's geometry: (distance, lane row, shape offset)."""
    best = (math.inf, -1, math.nan)
    lo = np.minimum.reduceat(net.lane_xy, net.lane_ptr[:-1]) - max_dist
    hi = np.maximum.reduceat(net.lane_xy, net.lane_ptr[:-1]) + max_dist
    near = np.flatnonzero(np.all((lo <= point) & (point <= hi), axis=1))
    for lane in near.tolist():
        shape = [tuple(p) for p in net.lane_shape(lane).tolist()]
        seen = 0.0
        for a, b in itertools.pairwise(shape):
            direction = math.atan2(b[1] - a[1], b[0] - a[0])
            err = (
                abs((heading - direction + math.pi) % (2 * math.pi) - math.pi)
                if heading is not None
                else 0
            )
            pos = geomhelper.lineOffsetWithMinimumDistanceToPoint(point, a, b)
            dist = geomhelper.distance(point, geomhelper.positionAtOffset(a, b, pos))
            if err <= max_err and dist <= max_dist and dist < best[0]:
                best = (dist, lane, seen + pos)
            seen += geomhelper.distance(a, b)
    return best


def _points_near_roads(net: RoadNet, n: int, spread: float, seed: int) -> np.ndarray:
    rng = np.random.default_rng(seed)
    picks = rng.integers(0, len(net.lane_xy) - 1, n)
    along = rng.random((n, 1))
    base = net.lane_xy[picks] + along * (net.lane_xy[picks + 1] - net.lane_xy[picks])
    return base + rng.normal(0.0, spread, (n, 2))


@pytest.mark.parametrize("with_heading", [False, True], ids=["distance", "heading"])
def test_many_positions_agree_with_the_per_point_reference(
    city: RoadNet, city_matcher: MapMatcher, with_heading: bool
) -> None:
    xy = _points_near_roads(city, 1000, spread=3.0, seed=1)
    heading = np.random.default_rng(2).uniform(-math.pi, math.pi, len(xy))
    heading[::5] = np.nan  # unknown headings match by distance alone
    got = city_matcher.match(xy, heading if with_heading else None, max_dist=4.0)
    unmatched = 0
    for i, point in enumerate(map(tuple, xy.tolist())):
        h = float(heading[i]) if with_heading and not np.isnan(heading[i]) else None
        dist, lane, shape_offset = _reference(city, point, h, 4.0)
        if lane < 0:
            unmatched += 1
            assert got.link[i] == -1, i
            assert np.isnan(got.offset[i])
            continue
        assert got.dist[i] == pytest.approx(dist, abs=1e-9), i
        if got.lane[i] != lane:  # only an exact tie may pick another lane
            assert _reference(city, point, h, dist + 1e-9)[0] == pytest.approx(dist, abs=1e-9)
            continue
        shape_len = float(np.hypot(*np.diff(city.lane_shape(lane), axis=0).T).sum())
        along = shape_offset * city.lane_length[lane] / shape_len
        if city.lane_conn[lane] >= 0:
            assert got.conn[i] == city.lane_conn[lane]
            assert got.link[i] == city.conn_to[got.conn[i]]
            assert got.via_offset[i] == pytest.approx(along, abs=1e-6)
        else:
            assert got.link[i] == city.lane_link[lane]
            assert got.offset[i] == pytest.approx(along, abs=1e-6)
    assert 0 < unmatched < len(xy)  # the sample holds both outcomes


def test_positions_on_lanes_match_their_edge(
    city: RoadNet, city_sumolib_lanes: list[sumolib.net.lane.Lane], city_matcher: MapMatcher
) -> None:
    rng = np.random.default_rng(3)
    lanes = [lane for lane in city_sumolib_lanes if lane.getLength() > 6.0]
    chosen = [lanes[i] for i in rng.choice(len(lanes), 400, replace=False)]
    xy, yaw, want_link, want_offset = [], [], [], []
    for lane in chosen:
        shape = lane.getShape()
        factor = lane.getLength() / geomhelper.polyLength(shape)
        s = rng.uniform(2.0, lane.getLength() - 2.0)
        xy.append(geomhelper.positionAtShapeOffset(shape, s / factor))
        yaw.append(geomhelper.rotationAtShapeOffset(shape, s / factor))
        want_link.append(city.link(lane.getEdge().getID()))
        want_offset.append(s)
    got = city_matcher.match(np.array(xy), np.array(yaw))
    assert (got.link == np.array(want_link)).all()
    assert np.abs(got.offset - np.array(want_offset)).max() < 0.5
    assert got.dist.max() < 1e-6


@pytest.fixture(scope="module")
def city_sumolib_lanes(city_file: Path) -> list[sumolib.net.lane.Lane]:
    net = sumolib.net.readNet(str(city_file))
    return [lane for e in net.getEdges() for lane in e.getLanes() if lane.allows("passenger")]


def test_heading_picks_the_side_of_a_two_way_street(
    city: RoadNet, city_matcher: MapMatcher
) -> None:
    by_ends = {
        (int(f), int(t)): i
        for i, (f, t) in enumerate(zip(city.link_from, city.link_to, strict=True))
    }
    long_single_lane = (city.link_length > 40) & (city.link_lanes == 1)
    pairs = [
        (i, by_ends[(t, f)])
        for (f, t), i in by_ends.items()
        if (t, f) in by_ends and f != t and long_single_lane[i]
    ]
    assert len(pairs) > 50
    xy, yaw, want, opposite = [], [], [], []
    for here, there in pairs[:80]:
        shape = [tuple(p) for p in city.link_shape(here).tolist()]
        half = geomhelper.polyLength(shape) / 2  # mid-street, away from the junctions' lanes
        centre = np.array(geomhelper.positionAtShapeOffset(shape, half))
        other = [tuple(p) for p in city.link_shape(there).tolist()]
        across = geomhelper.polygonOffsetWithMinimumDistanceToPoint(tuple(centre), other)
        near = np.array(geomhelper.positionAtShapeOffset(other, across))
        # 60 % of the way across: marginally nearer the opposite lane
        xy.append(centre + 0.6 * (near - centre))
        yaw.append(geomhelper.rotationAtShapeOffset(shape, half))
        want.append(here)
        opposite.append(there)
    xy_arr, yaw_arr = np.array(xy), np.array(yaw)
    assert (city_matcher.match(xy_arr, yaw_arr).link == np.array(want)).all()
    assert (city_matcher.match(xy_arr, yaw_arr + math.pi).link == np.array(opposite)).all()
    nearest = city_matcher.match(xy_arr).link
    assert (nearest == np.array(opposite)).mean() > 0.8  # without heading: the nearer lane


def test_field_two_way_street_and_junction(field_matcher: MapMatcher) -> None:
    net = field_matcher.net
    north, south = math.pi / 2, -math.pi / 2
    # x = 0.2: nearer B2A's lane (x = +1.6) than A2B's (x = -1.6)
    xy = np.array([[0.2, 40.0], [0.2, 40.0], [0.2, 40.0], [-1.6, 0.0], [50.0, 50.0]])
    got = field_matcher.match(xy, np.array([north, south, np.nan, north, north]))
    assert net.link_ids[got.link[:4]].tolist() == ["A2B", "B2A", "B2A", "A2B"]
    assert got.offset[0] == pytest.approx(40.0 - 7.04, abs=0.01)
    assert got.dist[0] == pytest.approx(1.8)
    assert got.xy[0] == pytest.approx([-1.6, 40.0])
    straight = int(net.connection(net.link("O2A"), net.link("A2B")))
    assert got.conn[3] == straight
    assert got.offset[3] == 0.0
    assert got.via_offset[3] == pytest.approx(7.37, abs=0.01)
    assert got.link[4] == -1
    assert got.lane[4] == -1
    assert np.isinf(got.dist[4])
    assert np.isnan(got.xy[4]).all()
    assert got.matched.tolist() == [True] * 4 + [False]


def test_match_edge_cases(field_matcher: MapMatcher) -> None:
    empty = field_matcher.match(np.empty((0, 2)))
    assert empty.link.shape == (0,)
    assert field_matcher.match(np.array([[-1.6, 30.0]]), heading=math.pi / 2).link[0] >= 0
    assert field_matcher.match(np.array([[0.0, 30.0]]), max_dist=1.0).link[0] == -1
    assert field_matcher.match(np.array([[np.nan, 30.0]])).link[0] == -1
    with pytest.raises(RoadNetError, match=r"shape \(N, 2\)"):
        field_matcher.match(np.zeros(3))
    with pytest.raises(RoadNetError, match="max_dist"):
        field_matcher.match(np.zeros((1, 2)), max_dist=50.0)
    with pytest.raises(RoadNetError, match="must be > 0"):
        MapMatcher(field_matcher.net, cell=0.0)
    no_junctions = MapMatcher(field_matcher.net, junctions=False)
    assert no_junctions.match(np.array([[-1.6, 0.0]]), math.pi / 2).conn[0] == -1
