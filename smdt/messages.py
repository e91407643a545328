"""Wire schema: msgspec Structs for every message of DESIGN.md, encoded as msgpack.

Bounds live in the type annotations, so msgspec checks them while decoding (no second pass):
non-finite numbers fail the range checks, strings and lists have maximum lengths, ids are
restricted to characters that are safe inside zenoh key expressions. `decode` turns every
failure into one `MessageError` that names the field.
"""

from __future__ import annotations

import enum
import re
from typing import Annotated, Any, Final, Literal, TypeVar

import msgspec

from smdt.errors import MessageError

SCHEMA_VERSION: Final = 1
MAX_OBJECTS: Final = 512
MAX_ROUTE_LINKS: Final = 4096

# Scalars with the bounds a field deployment can produce. Coordinates cover UTM-sized map frames.
Coord = Annotated[float, msgspec.Meta(ge=-1e7, le=1e7)]
Height = Annotated[float, msgspec.Meta(ge=-1e4, le=1e4)]
Angle = Annotated[float, msgspec.Meta(ge=-10.0, le=10.0)]  # radians; a few turns of slack
Speed = Annotated[float, msgspec.Meta(ge=-100.0, le=100.0)]  # m/s, signed velocity component
NonNegSpeed = Annotated[float, msgspec.Meta(ge=0.0, le=100.0)]
Size = Annotated[float, msgspec.Meta(ge=0.0, le=50.0)]  # m, object extent
Probability = Annotated[float, msgspec.Meta(ge=0.0, le=1.0)]
Stamp = Annotated[float, msgspec.Meta(ge=0.0, le=1e10)]  # s since epoch (or sim start)
Millis = Annotated[float, msgspec.Meta(ge=0.0, le=1e7)]
Metres = Annotated[float, msgspec.Meta(ge=0.0, le=1e8)]
Seconds = Annotated[float, msgspec.Meta(ge=0.0, le=1e8)]
Rate = Annotated[float, msgspec.Meta(ge=0.0, le=1e9)]
Seq = Annotated[int, msgspec.Meta(ge=0, le=2**63 - 1)]
Count = Annotated[int, msgspec.Meta(ge=0, le=2**63 - 1)]
Version = Annotated[int, msgspec.Meta(ge=1, le=SCHEMA_VERSION)]
# Sender/device ids end up inside key expressions and file names: no '/', '*', '$', '?', '#',
# and no leading '.' (so never '.', '..' or a hidden file).
ID_PATTERN: Final = r"^[A-Za-z0-9_\-][A-Za-z0-9_.\-]{0,63}$"
DeviceId = Annotated[str, msgspec.Meta(min_length=1, max_length=64, pattern=ID_PATTERN)]
# a route id (or none): it becomes part of a waypoint file's name on the CAV
RouteId = Annotated[str, msgspec.Meta(max_length=64,
                                      pattern=r"^([A-Za-z0-9_\-][A-Za-z0-9_.\-]*)?$")]
# SUMO edge/junction ids may start with '-' and contain '#'.
NetId = Annotated[str, msgspec.Meta(min_length=1, max_length=128, pattern=r"^[^\s/]+$")]
ShortText = Annotated[str, msgspec.Meta(max_length=256)]
Digest = Annotated[str, msgspec.Meta(pattern=r"^([0-9a-f]{64})?$")]


class Label(enum.IntEnum):
    """Autoware `ObjectClassification` labels (autoware_perception_msgs)."""

    UNKNOWN = 0
    CAR = 1
    TRUCK = 2
    BUS = 3
    TRAILER = 4
    MOTORCYCLE = 5
    BICYCLE = 6
    PEDESTRIAN = 7
    ANIMAL = 8
    HAZARD = 9
    OVER_DRIVABLE = 10
    UNDER_DRIVABLE = 11


VEHICLE_LABELS: Final = frozenset(
    {Label.CAR, Label.TRUCK, Label.BUS, Label.TRAILER, Label.MOTORCYCLE}
)


class Mode(str, enum.Enum):
    """Driving mode a CAV reports (a str enum spelled for Python 3.10: no enum.StrEnum)."""

    def __str__(self) -> str:
        return str(self.value)

    AUTONOMOUS = "autonomous"
    STANDALONE = "standalone"  # no radio link: keeps its last confirmed route
    MANUAL = "manual"


class Struct(msgspec.Struct, frozen=True, kw_only=True, omit_defaults=True):
    """Base of every wire struct: immutable, keyword-only, compact."""


class Object(Struct, kw_only=True, gc=False):
    """One perceived object in the map frame (ETSI CPM's object record, trimmed).

    Scalars only, so not tracked by the garbage collector (gc=False): the cloud holds tens of
    thousands of them between two DT steps, and GC passes over them cost more than decoding."""

    track_id: Count  # the source's own track id; unique per source only
    label: Label = Label.UNKNOWN
    x: Coord
    y: Coord
    z: Height = 0.0
    yaw: Angle = 0.0
    vx: Speed = 0.0
    vy: Speed = 0.0
    length: Size = 0.0
    width: Size = 0.0
    height: Size = 0.0
    existence: Probability = 1.0


class Header(Struct, kw_only=True):
    """Fields every uplink message carries."""

    v: Version = SCHEMA_VERSION
    src: DeviceId
    seq: Seq
    stamp: Stamp


class ObjectList(Header, kw_only=True):
    """Objects one RSU or CAV perceived in one sensor frame, in the map frame."""

    frame: Literal["map"] = "map"
    sensed_at: Stamp = 0.0  # when the sensor frame was captured; stamp - sensed_at = T_RSU
    objects: Annotated[list[Object], msgspec.Meta(max_length=MAX_OBJECTS)] = []


class Place(Struct, kw_only=True):
    """A destination: an edge id (with optional offset), or a map position, or both."""

    edge: NetId | None = None
    pos: Metres = 0.0
    x: Coord | None = None
    y: Coord | None = None

    def __post_init__(self) -> None:
        if self.edge is None and (self.x is None or self.y is None):
            raise ValueError("a place needs an edge id or both x and y")


class CavState(Header, kw_only=True):
    """A CAV's pose, speed and service state."""

    x: Coord
    y: Coord
    z: Height = 0.0
    yaw: Angle = 0.0
    speed: NonNegSpeed = 0.0
    destination: Place | None = None
    mode: Mode = Mode.AUTONOMOUS
    active_link: Annotated[str, msgspec.Meta(max_length=32)] = ""
    route_id: RouteId = ""
    route_version: Count = 0
    localization_ms: Millis = 0.0  # T_local of the pose this state carries


class RouteRequest(Header, kw_only=True):
    """A CAV asks for a route: where it is, where it goes, which route it drives now."""

    x: Coord
    y: Coord
    yaw: Angle = 0.0
    speed: NonNegSpeed = 0.0
    destination: Place
    current_route_id: RouteId = ""
    reason: Literal["s_thre", "initial", "resync", "reroute_failed", "manual"] = "s_thre"


class RouteReply(Header, kw_only=True):
    """The cloud's answer (and what it pushes on `cav/<id>/route` when a re-plan changes it)."""

    cav_id: DeviceId
    status: Literal["ok", "degraded", "unreachable"] = "ok"  # degraded: crosses an event
    reason: ShortText = ""
    route_id: RouteId = ""
    version: Count = 0
    links: Annotated[list[NetId], msgspec.Meta(max_length=MAX_ROUTE_LINKS)] = []
    nodes: Annotated[list[NetId], msgspec.Meta(max_length=MAX_ROUTE_LINKS + 1)] = []
    length_m: Metres = 0.0
    eta_s: Seconds = 0.0
    avoided_events: Annotated[list[ShortText], msgspec.Meta(max_length=256)] = []
    waypoints_url: Annotated[str, msgspec.Meta(max_length=512)] = ""
    sha256: Digest = ""
    planner_ms: Millis = 0.0
    # Ed25519 over smdt.route_signature.signed_bytes (everything above), hex; a CAV installs
    # no route whose signature it cannot verify with the cloud's public key
    signature: Annotated[str, msgspec.Meta(pattern=r"^([0-9a-f]{128})?$")] = ""


class Event(Header, kw_only=True):
    """A traffic event the cloud detected (pedestrian gathering or accident)."""

    event_id: Annotated[str, msgspec.Meta(min_length=1, max_length=64)]
    kind: Literal["pedestrian_gathering", "accident"]
    where: Literal["node", "link"]
    element: NetId  # junction id or edge id
    x: Coord
    y: Coord
    state: Literal["open", "cleared"] = "open"
    opened_at: Stamp
    cleared_at: Stamp | None = None
    value: Annotated[float, msgspec.Meta(ge=-1e9, le=1e9)] = 0.0  # density or mean speed
    evidence: Annotated[list[DeviceId], msgspec.Meta(max_length=64)] = []
    # which detection rule opened it (cloud/events/rules.py; "" for the paper's criteria and
    # by hand) and how sure it was then
    rule: Annotated[str, msgspec.Meta(max_length=32)] = ""
    confidence: Annotated[float, msgspec.Meta(ge=0.0, le=1.0)] = 1.0


Celsius = Annotated[float, msgspec.Meta(ge=-256.0, le=256.0)]


class LidarStatus(Struct, kw_only=True):
    """What the LiDAR's DIFOP diagnosis block says (RoboSense; drivers/robosense/diagnosis.py)."""

    bottom_board_c: Celsius
    top_board_c: Celsius
    motor_rpm: Annotated[float, msgspec.Meta(ge=0.0, le=11000.0)]
    pps_lock: bool = False
    gprmc_lock: bool = False
    utc_lock: bool = False
    compensation_ok: bool = True


class Health(Header, kw_only=True):
    """Periodic health of an edge daemon: rates, counters and the edge compute time."""

    status: Literal["ok", "degraded", "down"] = "ok"
    rates: Annotated[dict[Annotated[str, msgspec.Meta(max_length=64)], Rate],
                     msgspec.Meta(max_length=64)] = {}
    counters: Annotated[dict[Annotated[str, msgspec.Meta(max_length=64)], Count],
                        msgspec.Meta(max_length=64)] = {}
    t_rsu_ms: Millis = 0.0
    # the sensor's own temperature (RoboSense: from its packets), None where it reports none
    temperature_c: Celsius | None = None
    lidar: LidarStatus | None = None  # the DIFOP's diagnosis, where the sensor sends one


class LinkState(Struct, kw_only=True):
    """Traffic state of one directed link in the DT snapshot."""

    link: NetId
    count: Count = 0
    density: Annotated[float, msgspec.Meta(ge=0.0, le=10.0)] = 0.0  # veh/m
    mean_speed: NonNegSpeed = 0.0
    observed: bool = False
    t_jry: Annotated[float, msgspec.Meta(ge=0.0, le=1e9)] = 0.0  # s; huge when blocked


class DtObject(Struct, kw_only=True):
    """A fused object of the DT with its provenance."""

    dt_id: Count
    label: Label = Label.UNKNOWN
    x: Coord
    y: Coord
    yaw: Angle = 0.0
    vx: Speed = 0.0
    vy: Speed = 0.0
    length: Size = 0.0
    width: Size = 0.0
    sources: Annotated[list[DeviceId], msgspec.Meta(max_length=64)] = []
    age_s: Seconds = 0.0


class Snapshot(Header, kw_only=True):
    """The DT at one instant: fused objects, link states and active events."""

    objects: Annotated[list[DtObject], msgspec.Meta(max_length=65536)] = []
    links: Annotated[list[LinkState], msgspec.Meta(max_length=1_000_000)] = []
    events: Annotated[list[Event], msgspec.Meta(max_length=4096)] = []


MESSAGE_TYPES: Final[tuple[type[Struct], ...]] = (
    ObjectList, CavState, RouteRequest, RouteReply, Event, Health, Snapshot,
)

M = TypeVar("M", bound=Struct)

_ENCODER = msgspec.msgpack.Encoder()
_JSON_ENCODER = msgspec.json.Encoder()
_DECODERS: dict[type[Any], msgspec.msgpack.Decoder[Any]] = {}
_JSON_DECODERS: dict[type[Any], msgspec.json.Decoder[Any]] = {}
_AT = re.compile(r"^(?P<reason>.*?)(?: - at `\$(?P<path>[^`]*)`)?$", re.DOTALL)


def encode(msg: Struct) -> bytes:
    """Encode a message as msgpack."""
    return _ENCODER.encode(msg)


def encode_json(msg: Struct) -> bytes:
    """Encode a message as JSON (the HTTP API's body format)."""
    return _JSON_ENCODER.encode(msg)


def _raise(msg_type: type[Any], err: msgspec.MsgspecError) -> MessageError:
    match = _AT.match(str(err))
    reason = match.group("reason") if match else str(err)
    path = (match.group("path") or "") if match else ""
    if reason.startswith(("Expected `float` >", "Expected `float` <")):
        reason += " (NaN, infinities and out-of-range values are rejected)"
    return MessageError(msg_type.__name__, path.lstrip("."), reason)


def decode(data: bytes | bytearray | memoryview, msg_type: type[M]) -> M:
    """Decode and validate msgpack bytes as `msg_type`; any failure is a `MessageError`."""
    decoder = _DECODERS.get(msg_type)
    if decoder is None:
        decoder = _DECODERS[msg_type] = msgspec.msgpack.Decoder(msg_type)
    try:
        return decoder.decode(data)
    except msgspec.MsgspecError as err:
        raise _raise(msg_type, err) from err


def decode_json(data: bytes | str, msg_type: type[M]) -> M:
    """Decode and validate a JSON body as `msg_type`; any failure is a `MessageError`."""
    decoder = _JSON_DECODERS.get(msg_type)
    if decoder is None:
        decoder = _JSON_DECODERS[msg_type] = msgspec.json.Decoder(msg_type)
    try:
        return decoder.decode(data)
    except msgspec.MsgspecError as err:
        raise _raise(msg_type, err) from err
