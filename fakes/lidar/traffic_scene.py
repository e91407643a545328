"""A busy four-arm intersection for the point-cloud stand-in: moving cars, a queue at the red
light, a bus, cyclists, pedestrians on crosswalks and sidewalks, buildings, poles, bushes."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from smdt.agents.rsu.detector.detections import Label
from smdt.agents.rsu.detector.pose import SensorPose
from smdt.fakes.lidar.point_cloud import SceneObject

LANE = 3.5
ROAD_HALF = 2 * LANE  # two lanes each way
WALL = ROAD_HALF + 4.5  # building faces, behind a 4.5 m sidewalk


@dataclass(frozen=True, slots=True)
class Intersection:
    """Moving and parked road users (labels CAR, BUS, BICYCLE, PEDESTRIAN), static
    structure (label UNKNOWN), and the RSU pole on the south-east corner."""

    pose: SensorPose
    users: list[SceneObject]
    structure: list[SceneObject]

    def objects(self) -> list[SceneObject]:
        return self.users + self.structure


def _car(rng: np.random.Generator, x: float, y: float, yaw: float, speed: float) -> SceneObject:
    return SceneObject(
        int(Label.CAR), x, y, yaw, rng.uniform(4.0, 4.9), rng.uniform(1.7, 1.95),
        rng.uniform(1.4, 1.7), speed * math.cos(yaw), speed * math.sin(yaw),
    )  # fmt: skip


def _walker(rng: np.random.Generator, x: float, y: float, yaw: float) -> SceneObject:
    speed = rng.uniform(0.9, 1.6)
    return SceneObject(
        int(Label.PEDESTRIAN), x, y, yaw, rng.uniform(0.45, 0.6), rng.uniform(0.4, 0.55),
        rng.uniform(1.55, 1.85), speed * math.cos(yaw), speed * math.sin(yaw),
    )  # fmt: skip


def _cyclist(rng: np.random.Generator, x: float, y: float, yaw: float) -> SceneObject:
    speed = 4.5
    return SceneObject(
        int(Label.BICYCLE), x, y, yaw, rng.uniform(1.7, 1.9), rng.uniform(0.55, 0.7),
        rng.uniform(1.6, 1.8), speed * math.cos(yaw), speed * math.sin(yaw),
    )  # fmt: skip


def _users(rng: np.random.Generator) -> list[SceneObject]:
    j = rng.uniform
    east, west, north, south = 0.0, math.pi, math.pi / 2, -math.pi / 2
    users: list[SceneObject] = []
    # East-west traffic has the green: inner lanes at one speed per lane, so gaps hold.
    users += [_car(rng, x + j(-2, 2), -LANE / 2, east, 11.0) for x in (-70, -48, -26, -4, 18, 40)]
    users += [_car(rng, x + j(-2, 2), LANE / 2, west, 10.0) for x in (-50, -28, -6, 16, 38, 60)]
    # Outer lanes: cyclists eastbound, a bus and cyclists westbound.
    users += [_cyclist(rng, x + j(-1, 1), -1.6 * LANE, east) for x in (-62, -40, -12, 22)]
    users.append(SceneObject(int(Label.BUS), 45.0, 1.5 * LANE, west, 12.0, 2.5, 3.2, -4.5, 0.0))
    users.append(_cyclist(rng, 20.0 + j(-1, 1), 1.6 * LANE, west))
    # North-south traffic waits at the stop lines; two cars leave northwards.
    stop = ROAD_HALF + 4.0
    for y in (stop + 3.0, stop + 9.8, stop + 16.6):
        users.append(_car(rng, -LANE / 2, y + j(0, 0.8), south, 0.0))
    for y in (-stop - 3.0, -stop - 9.8, -stop - 16.6):
        users.append(_car(rng, LANE / 2, y - j(0, 0.8), north, 0.0))
    users += [_car(rng, LANE / 2, y + j(-2, 2), north, 8.0) for y in (30.0, 52.0)]
    # Pedestrians cross the north-south arms (their walk signal) and walk the sidewalks.
    for k, x in enumerate((-6.0, -3.0, 0.5, 4.0)):
        users.append(_walker(rng, x + j(-0.3, 0.3), ROAD_HALF + 1.2 + 1.2 * (k % 2), east))
    for k, x in enumerate((5.5, 2.5, -1.0, -4.5)):
        users.append(_walker(rng, x + j(-0.3, 0.3), -ROAD_HALF - 1.2 - 1.2 * (k % 2), west))
    side = ROAD_HALF + 2.0
    for x in (-35.0, -22.0, 15.0, 30.0):
        users.append(_walker(rng, x + j(-1, 1), side, east if x < 0 else west))
    for y in (-30.0, -18.0, 24.0):
        users.append(_walker(rng, side + j(-0.3, 0.3), y + j(-1, 1), north))
    # ... and a few far down the arms.
    for x in (-52.0, -60.0):
        users.append(_walker(rng, x + j(-1, 1), side, east))
    users.append(_walker(rng, -side + j(-0.3, 0.3), 48.0 + j(-1, 1), north))
    return users


def _structure(rng: np.random.Generator) -> list[SceneObject]:
    unknown = int(Label.UNKNOWN)
    size = 40.0
    centre = WALL + size / 2
    out = [
        SceneObject(unknown, sx * centre, sy * centre, 0.0, size, size, 12.0)
        for sx in (-1, 1)
        for sy in (-1, 1)
    ]
    for x in (-45.0, -25.0, 25.0, 45.0):  # light poles on the sidewalk edge
        out.append(SceneObject(unknown, x, ROAD_HALF + 0.6, 0.0, 0.3, 0.3, 7.0))
    for y in (-40.0, 40.0):
        out.append(SceneObject(unknown, -ROAD_HALF - 0.6, y, 0.0, 0.3, 0.3, 7.0))
    for x in (-30.0, 35.0):  # low bushes by the walls
        out.append(SceneObject(unknown, x + rng.uniform(-1, 1), -WALL + 0.8, 0.0, 1.2, 1.0, 0.7))
    return out


def intersection(seed: int = 0, origin: tuple[float, float] = (1000.0, 2000.0)) -> Intersection:
    """The scene at t = 0 around `origin` (map frame), the RSU on a 4.5 m pole on the
    south-east corner looking at the centre, pitched 3 deg down."""
    rng = np.random.default_rng(seed)
    ox, oy = origin
    shift = [
        SceneObject(o.label, o.x + ox, o.y + oy, o.yaw, o.length, o.width, o.height, o.vx, o.vy)
        for o in _users(rng)
    ]
    structure = [
        SceneObject(o.label, o.x + ox, o.y + oy, o.yaw, o.length, o.width, o.height)
        for o in _structure(rng)
    ]
    corner = ROAD_HALF + 1.0
    pose = SensorPose(ox + corner, oy - corner, 4.5, yaw_deg=135.0, pitch_deg=3.0, roll_deg=0.5)
    return Intersection(pose, shift, structure)
