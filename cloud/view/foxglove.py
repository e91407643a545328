"""The DT as a Foxglove live source: a foxglove-sdk WebSocket server (opt-in, cloud.foxglove).

Built from the live view's own messages (stream.py), so Foxglove and the page show the same DT:
- `/smdt/dt/scene` (foxglove.SceneUpdate, protobuf): each update first deletes every entity
  (SceneEntityDeletion All), then sends them all again in frame `map` — objects as cubes
  (`object/<dt_id>`), links as line strips coloured by t_jry / t_free (`link/<id>`), events as
  red cylinders with a text (`event/<id>`), CAVs as arrows with their routes as line strips
  (`cav/<id>`, `route/<id>`).
- `/smdt/dt/table_vii` (JSON): the Table VII terms (last / max / mean ms, count) and the
  per-source packet delivery ratio.
API as foxglove-sdk's Python package (0.30) declares it (`foxglove.start_server`,
`foxglove.Context`, `foxglove.channels.SceneUpdateChannel`, `foxglove.Channel`,
`foxglove.messages.*`); the wire is the Foxglove WebSocket protocol (foxglove/ws-protocol
docs/spec.md; subprotocol foxglove.sdk.v1).
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import Any

import foxglove
from foxglove.channels import SceneUpdateChannel
from foxglove.messages import (
    ArrowPrimitive,
    Color,
    CubePrimitive,
    CylinderPrimitive,
    LinePrimitive,
    Point3,
    Pose,
    Quaternion,
    SceneEntity,
    SceneEntityDeletion,
    SceneEntityDeletionType,
    SceneUpdate,
    TextPrimitive,
    Timestamp,
    Vector3,
)

from smdt.config import FoxgloveConfig

SCENE_TOPIC = "/smdt/dt/scene"
TABLE_TOPIC = "/smdt/dt/table_vii"
FRAME_ID = "map"
# class sizes (m) for the cubes: the frame carries positions, not boxes
SIZE = {7: (0.6, 0.6, 1.7), 6: (1.8, 0.6, 1.5), 2: (8.0, 2.5, 3.0), 3: (11.0, 2.5, 3.2)}
CAR = (4.5, 1.8, 1.5)


def _rgba(hex_colour: str, a: float = 1.0) -> Color:
    v = int(hex_colour.lstrip("#"), 16)
    return Color(r=(v >> 16 & 255) / 255, g=(v >> 8 & 255) / 255, b=(v & 255) / 255, a=a)


CLASS_COLOUR = ["#9e9e9e", "#1e88e5", "#5e35b1", "#3949ab", "#6d4c41", "#00897b", "#43a047",
                "#e53935", "#8d6e63", "#f4511e", "#bdbdbd", "#bdbdbd"]


def _ratio_colour(ratio: float | None) -> Color:
    if ratio is None:
        return _rgba("#b0b0b0", 0.6)  # unobserved
    if ratio >= 1e5:
        return _rgba("#6a1b9a")  # blocked
    for limit, colour in ((1.25, "#43a047"), (2.0, "#c0ca33"), (4.0, "#fb8c00")):
        if ratio < limit:
            return _rgba(colour)
    return _rgba("#e53935")


def _yaw(yaw: float) -> Quaternion:
    return Quaternion(x=0.0, y=0.0, z=math.sin(yaw / 2), w=math.cos(yaw / 2))


def _pose(x: float, y: float, z: float = 0.0, yaw: float = 0.0) -> Pose:
    return Pose(position=Vector3(x=x, y=y, z=z), orientation=_yaw(yaw))


def _strip(flat: Sequence[float], colour: Color, thickness: float, z: float = 0.0
           ) -> LinePrimitive:
    points = [Point3(x=flat[k], y=flat[k + 1], z=z) for k in range(0, len(flat) - 1, 2)]
    return LinePrimitive(pose=_pose(0.0, 0.0), thickness=thickness, scale_invariant=True,
                         points=points, color=colour)


def scene_update(net: Mapping[str, Any], frame: Mapping[str, Any]) -> SceneUpdate:
    """The SceneUpdate of one view frame (a pure function of the `net` and `frame` messages)."""
    stamp = Timestamp.from_epoch_secs(float(frame["stamp"]))
    ids, shapes = net["links"]["ids"], net["links"]["shapes"]

    def entity(eid: str, **parts: Any) -> SceneEntity:
        return SceneEntity(timestamp=stamp, frame_id=FRAME_ID, id=eid, **parts)

    ents: list[SceneEntity] = []
    links = frame["links"]
    ratio: dict[int, float | None] = {
        i: (r if obs or r >= 1e5 else None)
        for i, r, obs in zip(links["i"], links["ratio"], links["observed"], strict=True)}
    ents += [entity(f"link/{lid}", lines=[_strip(shapes[i], _ratio_colour(ratio.get(i)), 3.0)])
             for i, lid in enumerate(ids)]
    o = frame["objects"]
    for k, dt_id in enumerate(o["id"]):
        label = o["label"][k]
        size = SIZE.get(label, CAR)
        ents.append(entity(f"object/{dt_id}", cubes=[CubePrimitive(
            pose=_pose(o["x"][k], o["y"][k], size[2] / 2, o["yaw"][k]),
            size=Vector3(x=size[0], y=size[1], z=size[2]),
            color=_rgba(CLASS_COLOUR[label] if 0 <= label < len(CLASS_COLOUR) else "#9e9e9e"))]))
    for c in frame["cavs"]:
        colour = _rgba("#fb8c00" if c["mode"] == "standalone" else "#00acc1")
        ents.append(entity(f"cav/{c['id']}", arrows=[ArrowPrimitive(
            pose=_pose(c["x"], c["y"], 1.0, c["yaw"]), shaft_length=3.0, shaft_diameter=0.6,
            head_length=1.5, head_diameter=1.6, color=colour)], texts=[TextPrimitive(
                pose=_pose(c["x"], c["y"], 3.0), billboard=True, font_size=14.0,
                scale_invariant=True, color=colour, text=f"{c['id']} {c['radio'] or c['mode']}")]))
        if c["route"]:
            flat = [v for i in c["route"] for v in shapes[i]]
            ents.append(entity(f"route/{c['id']}",
                               lines=[_strip(flat, _rgba("#00acc1", 0.6), 9.0, 0.2)]))
    for e in frame["events"]:
        ents.append(entity(f"event/{e['id']}", cylinders=[CylinderPrimitive(
            pose=_pose(e["x"], e["y"], 1.0), size=Vector3(x=6.0, y=6.0, z=2.0),
            bottom_scale=1.0, top_scale=1.0, color=_rgba("#d50000", 0.5))], texts=[TextPrimitive(
                pose=_pose(e["x"], e["y"], 4.0), billboard=True, font_size=14.0,
                scale_invariant=True, color=_rgba("#d50000"),
                text=f"{e['kind']} {e['element']} ({', '.join(e['evidence']) or 'operator'})")]))
    return SceneUpdate(deletions=[SceneEntityDeletion(timestamp=stamp,
                                                      type=SceneEntityDeletionType.All)],
                       entities=ents)


TABLE_SCHEMA = {"title": "smdt.TableVII", "type": "object", "properties": {
    "stamp": {"type": "number"},
    "latency_ms": {"type": "object", "additionalProperties": {"type": "object", "properties": {
        "last_ms": {"type": "number"}, "max_ms": {"type": "number"},
        "mean_ms": {"type": "number"}, "count": {"type": "integer"}}}},
    "pdr": {"type": "array", "items": {"type": "object"}}}}


def table_vii(frame: Mapping[str, Any]) -> dict[str, Any]:
    """The JSON message of the Table VII channel."""
    return {"stamp": frame["stamp"], "latency_ms": frame["latency"], "pdr": frame["pdr"]}


class FoxgloveLive:
    """The Foxglove WebSocket server of the cloud and its two channels (own SDK context)."""

    def __init__(self, config: FoxgloveConfig, name: str) -> None:
        self.context = foxglove.Context()
        tls: dict[str, bytes] = {}
        if config.tls_cert is not None and config.tls_key is not None:
            tls = {"tls_cert": config.tls_cert.read_bytes(),
                   "tls_key": config.tls_key.read_bytes()}
        self.server = foxglove.start_server(name=name, host=config.host, port=config.port,
                                            context=self.context, **tls)
        self.scene = SceneUpdateChannel(SCENE_TOPIC, context=self.context)
        self.table = foxglove.Channel(TABLE_TOPIC, schema=TABLE_SCHEMA, context=self.context)

    @property
    def port(self) -> int:
        return int(self.server.port)

    def publish(self, net: Mapping[str, Any], frame: Mapping[str, Any]) -> None:
        log_time = int(float(frame["stamp"]) * 1e9)
        self.scene.log(scene_update(net, frame), log_time=log_time)
        self.table.log(table_vii(frame), log_time=log_time)

    def close(self) -> None:
        self.server.stop()
