"""Deployment YAML: pydantic models for a whole field (site, transport, cloud, RSUs, CAVs, routes).

Unknown keys are errors. Relative paths are resolved against the YAML file's folder. Every
problem is reported with its path (``cavs[1].links[0].priority: ...``) by `load_deployment`.
"""

from __future__ import annotations

import hashlib
import ipaddress
import math
import re
import zoneinfo
from pathlib import Path
from typing import Annotated, Any, Literal, TypeVar

import yaml
from pydantic import (
    AfterValidator,
    BaseModel,
    ConfigDict,
    Field,
    IPvAnyAddress,
    SecretStr,
    ValidationError,
    ValidationInfo,
    model_validator,
)
from typing_extensions import Self

from smdt.errors import ConfigError
from smdt.route_signature import parse_public_key

A_COMFY = 3.048  # m/s², ITE comfortable deceleration (10 ft/s²), paper eq. (5)


def _resolve(value: Path, info: ValidationInfo) -> Path:
    base = (info.context or {}).get("base_dir")
    if base is not None and not value.is_absolute():
        return (Path(base) / value).resolve()
    return value


def _ed25519_public(value: str) -> str:
    parse_public_key(value, "an Ed25519 public key")
    return value


def _long_enough(value: SecretStr) -> SecretStr:
    if len(value.get_secret_value()) < 16:
        raise ValueError("a bearer token needs at least 16 characters")
    return value


def _sha256(secret: SecretStr | None) -> str:
    return hashlib.sha256((secret.get_secret_value() if secret else "").encode()).hexdigest()


RelPath = Annotated[Path, AfterValidator(_resolve)]
# ids become key expressions and file names: no '/', and no leading '.' (never '.' or '..')
DeviceId = Annotated[str, Field(min_length=1, max_length=64,
                                pattern=r"^[A-Za-z0-9_\-][A-Za-z0-9_.\-]*$")]
NetId = Annotated[str, Field(min_length=1, max_length=128, pattern=r"^[^\s/]+$")]
# zenoh locators, e.g. tcp/127.0.0.1:7447, udp/[::1]:7447, unixsock-stream//tmp/z.sock
Locator = Annotated[str, Field(pattern=r"^[a-z][a-z0-9\-]*/.+$")]
Url = Annotated[str, Field(pattern=r"^https?://[^\s/]+(/\S*)?$")]
Sha256Hex = Annotated[str, Field(pattern=r"^[0-9a-f]{64}$")]
Token = Annotated[SecretStr, AfterValidator(_long_enough)]
Port = Annotated[int, Field(ge=1, le=65535)]
# a port the daemon itself binds: 0 lets the kernel pick, and the daemon reports what it got
# (smdt.bound_ports: sd_notify STATUS= and $RUNTIME_DIRECTORY/ports.json)
BindPort = Annotated[int, Field(ge=0, le=65535)]
Positive = Annotated[float, Field(gt=0, allow_inf_nan=False)]
NonNeg = Annotated[float, Field(ge=0, allow_inf_nan=False)]
Finite = Annotated[float, Field(allow_inf_nan=False)]


class Model(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class Pose(Model):
    """Sensor pose in the map frame: position (m) and orientation (degrees)."""

    x: Finite
    y: Finite
    z: Finite = 0.0
    yaw_deg: Annotated[float, Field(ge=-360, le=360)] = 0.0
    pitch_deg: Annotated[float, Field(ge=-90, le=90)] = 0.0
    roll_deg: Annotated[float, Field(ge=-90, le=90)] = 0.0


class FrameConfig(Model):
    """How the device's own map frame (its Autoware map) lies in the net's (smdt.frames):
    rigid, net = R(yaw_deg) · device + (x, y) and z + z; or geo-referenced by the vehicle's
    Autoware map_projector_info.yaml against the SUMO net's <location> projection."""

    x: Finite = 0.0
    y: Finite = 0.0
    z: Finite = 0.0
    yaw_deg: Annotated[float, Field(ge=-360, le=360)] = 0.0
    projector: RelPath | None = None

    @model_validator(mode="after")
    def _one_kind(self) -> Self:
        if self.projector is not None and (self.x or self.y or self.yaw_deg):
            raise ValueError("a frame is either rigid (x, y, yaw_deg) or geo-referenced "
                             "(projector), not both")
        return self


class PlaceConfig(Model):
    """A configured point on the network: an edge and an offset along it (m); on the wire a
    destination is a smdt.messages.Place."""

    edge: NetId
    pos: NonNeg = 0.0


class ZenohConfig(Model):
    """How one process joins zenoh."""

    mode: Literal["peer", "client", "router"] = "peer"
    connect: list[Locator] = []
    listen: list[Locator] = []
    multicast_scouting: bool = False

    @model_validator(mode="after")
    def _client_needs_connect(self) -> Self:
        if self.mode == "client" and not self.connect:
            raise ValueError("a client session needs at least one connect endpoint")
        return self


class TlsConfig(Model):
    """Mutual TLS of the field's links (smdt.security): `ca` verifies every peer, `dir` holds
    this box's `<device id>.crt` and `.key` (the cloud's are `cloud.crt`, `cloud.key`)."""

    ca: RelPath
    dir: RelPath


class TransportConfig(Model):
    """zenoh for the cloud (usually the router) and the default for edge devices. The field's
    links are TLS with access control unless `insecure: true` (plain TCP/HTTP, a lab only)."""

    cloud: ZenohConfig = ZenohConfig(mode="router", listen=["tcp/127.0.0.1:7447"])
    edge: ZenohConfig = ZenohConfig(mode="client", connect=["tcp/127.0.0.1:7447"])
    tls: TlsConfig | None = None
    insecure: bool = False


class NetworkConfig(Model):
    """The road network the DT is built on."""

    net: RelPath
    jam_density_per_lane: Annotated[float, Field(gt=0, le=1)] = 1 / 7.5  # veh/m per lane
    speed_limit_kmh: Positive | None = None  # caps every link's v_free when set


class ReaderConfig(Model):
    """An operator (dashboard, Prometheus) that may read /metrics and the DT views: the cloud
    keeps only the sha256 of its bearer token (`token` inline is for a lab)."""

    name: DeviceId
    token: Token | None = None
    token_sha256: Sha256Hex | None = None

    @model_validator(mode="after")
    def _one_token(self) -> Self:
        if (self.token is None) == (self.token_sha256 is None):
            raise ValueError("give exactly one of token_sha256 (deployments) or token (a lab)")
        return self

    def token_digest(self) -> str:
        return self.token_sha256 or _sha256(self.token)


class HttpConfig(Model):
    host: str = "127.0.0.1"
    port: BindPort = 8080
    public_url: Url | None = None  # base of waypoints_url; defaults to http://host:port
    max_body_bytes: Annotated[int, Field(ge=1024, le=16 * 1024 * 1024)] = 64 * 1024
    # open connections + tasks before uvicorn answers 503; every radio of every CAV keeps one
    # or two probe connections and one route connection open, so this scales with the fleet
    max_concurrency: Annotated[int, Field(ge=1, le=100_000)] = 1000
    # how long an idle connection stays open (uvicorn's timeout_keep_alive): a CAV's route
    # request then reuses the connection of its last one instead of a TLS handshake by radio
    keep_alive_s: Annotated[int, Field(ge=1, le=3600)] = 60
    rate_per_client_hz: Annotated[float, Field(gt=0, le=100_000)] = 20.0  # requests/s per address
    rate_burst: Annotated[int, Field(ge=1, le=100_000)] = 40
    # GET /healthz has its own bucket: each radio of each CAV probes it every 0.1-0.2 s
    health_rate_per_client_hz: Annotated[float, Field(gt=0, le=100_000)] = 200.0
    readers: list[ReaderConfig] = []  # operator read tokens for /metrics and the DT views
    # HTTPS certificate and key; with transport.tls they default to its dir's cloud.crt/.key
    cert: RelPath | None = None
    key: RelPath | None = None


class Thresholds(Model):
    """Event detection, fusion and traffic-state parameters of the cloud."""

    d_thre_per_m2: Positive = 0.02  # pedestrian density that makes a gathering
    gathering_radius_m: Positive = 10.0
    gathering_min_pedestrians: Annotated[int, Field(ge=1)] = 3
    v_thre_mps: Positive = 0.5  # vehicles below this are "stopped"
    accident_persist_s: Positive = 5.0
    event_open_s: NonNeg = 1.0  # the condition must hold this long before an event opens
    event_clear_s: Positive = 10.0  # and be absent this long before it clears
    fusion_gate_m: Positive = 2.0
    fusion_window_s: Positive = 0.5
    object_ttl_s: Positive = 2.0
    observed_ttl_s: Positive = 5.0
    floor_speed_mps: Positive = 0.5
    cav_sensing_range_m: Positive = 50.0


class FoxgloveConfig(Model):
    """Opt-in Foxglove WebSocket server (foxglove-sdk): the DT as a Foxglove live source.
    The protocol has no client authentication, so the server binds to loopback unless TLS is
    configured (then reach it through the operator's network only)."""

    enabled: bool = False
    host: str = "127.0.0.1"
    port: BindPort = 8765  # 0: the kernel picks; the cloud reports it (ports.json "foxglove")
    tls_cert: RelPath | None = None  # PEM; both or neither
    tls_key: RelPath | None = None

    @model_validator(mode="after")
    def _loopback_or_tls(self) -> Self:
        if (self.tls_cert is None) != (self.tls_key is None):
            raise ValueError("tls_cert and tls_key go together")
        if self.tls_cert is None and self.host not in ("127.0.0.1", "::1", "localhost"):
            raise ValueError(f"host {self.host!r} is not loopback: the Foxglove protocol has no "
                             "client authentication, so set tls_cert and tls_key to serve it "
                             "beyond this machine")
        return self


class CloudConfig(Model):
    http: HttpConfig = HttpConfig()
    foxglove: FoxgloveConfig = FoxgloveConfig()
    dt_rate_hz: Annotated[float, Field(gt=0, le=100)] = 10.0
    waypoint_spacing_m: Annotated[float, Field(gt=0, le=50)] = 1.0
    a_comfy_mps2: Positive = A_COMFY
    thresholds: Thresholds = Thresholds()
    metrics_port: BindPort | None = None  # a second, token-less /metrics: bind it to an operator
    metrics_host: str = "127.0.0.1"  # address only (the API's /metrics needs a read token)
    # the route store's journal (routes.sqlite): versions continue across a restart; by default
    # systemd's $STATE_DIRECTORY (the unit's StateDirectory=), else memory only
    state_dir: RelPath | None = None
    # arrivals a source may have waiting for the DT step; beyond it the oldest are shed
    ingest_per_source: Annotated[int, Field(ge=1, le=1000)] = 4
    # uplink stamps further ahead of the cloud's clock are dropped (sender clocks are NTP-synced)
    max_stamp_ahead_s: Annotated[float, Field(gt=0, le=3600)] = 5.0
    # a re-plan's users are planned in this many slices, each on the journey times plus the
    # delay the users before it add (incremental assignment: the detour is not the next jam);
    # 1 (default): all-or-nothing, every user on today's fastest route
    replan_slices: Annotated[int, Field(ge=1, le=64)] = 1
    # routes are planned on the delay over free flow each link is expected to have when the
    # user gets there: what is seen now, fading with this time constant (s); none: as now
    queue_fade_s: Positive | None = None
    # Ed25519: the cloud signs every RouteReply with the private key (PKCS#8 PEM file, 0600,
    # on the cloud only); every CAV verifies with the public key (raw 32 bytes, base64) and
    # installs no route it cannot verify (`smdt route-key FILE` makes a pair)
    route_signing_key: RelPath | None = None
    route_public_key: Annotated[str, AfterValidator(_ed25519_public)] | None = None

    @model_validator(mode="after")
    def _signing_needs_public_key(self) -> Self:
        if self.route_signing_key is not None and self.route_public_key is None:
            raise ValueError("route_public_key: needed with route_signing_key (the CAVs' half)")
        return self


def _ipv4(value: str) -> str:
    try:
        return str(ipaddress.IPv4Address(value))
    except ValueError:
        raise ValueError(f"{value!r} is not an IPv4 address") from None


IPv4 = Annotated[str, AfterValidator(_ipv4)]


def _time_zone(value: str) -> str:
    if value.upper() == "UTC" or value.lower() == "local":
        return value
    try:
        zoneinfo.ZoneInfo(value)
    except (zoneinfo.ZoneInfoNotFoundError, ValueError):
        raise ValueError(f"unknown time zone {value!r}: use UTC, local or an IANA name") from None
    return value


TimeZone = Annotated[str, AfterValidator(_time_zone)]


class LidarConfig(Model):
    """`host`: the RSU's own address on the sensor network, which the receiver binds (the host
    IP set in the unit, RoboSense default 192.168.1.102); `sensor_host`: the unit's address
    (default 192.168.1.200): packets from any other sender are dropped and counted.
    `calendar_tz`: the zone of the RS32's calendar timestamp (UTC, local = the host's, or an
    IANA name); the RS80 sends seconds since the epoch and ignores it."""

    model: Literal["RS32", "RS80"]
    source: Literal["udp", "pcap"] = "udp"
    host: IPv4 = "0.0.0.0"
    sensor_host: IPv4 | None = None
    msop_port: BindPort = 6699
    difop_port: BindPort = 7788
    pcap: RelPath | None = None
    angles_csv: RelPath | None = None
    min_range_m: NonNeg = 0.4
    max_range_m: Positive = 200.0
    split_angle_deg: Annotated[float, Field(ge=0, lt=360)] = 0.0
    calendar_tz: TimeZone = "UTC"

    @model_validator(mode="after")
    def _pcap_source_needs_file(self) -> Self:
        if self.source == "pcap" and self.pcap is None:
            raise ValueError("source 'pcap' needs a 'pcap' file")
        if self.min_range_m >= self.max_range_m:
            raise ValueError("min_range_m must be below max_range_m")
        return self


class AutowareZenoh(Model):
    """How to reach an Autoware stack when rclpy is not importable."""

    mapping: Literal["auto", "rclpy", "ros2dds", "rmw_zenoh"] = "auto"
    connect: list[Locator] = []
    namespace: str = ""  # zenoh-bridge-ros2dds namespace prefix
    domain_id: Annotated[int, Field(ge=0, le=232)] = 0
    # rmw_zenoh only: the type-hash part of keys. humble = TypeHashNotSupported, jazzy = RIHS01
    # (Iron and later); auto = learned per endpoint from the peers' liveliness tokens
    ros_distro: Literal["auto", "humble", "jazzy"] = "auto"


class PerceptionConfig(Model):
    source: Literal["builtin", "autoware"] = "builtin"
    topic: str = "/perception/object_recognition/tracking/objects"
    autoware: AutowareZenoh = AutowareZenoh()


class RecordConfig(Model):
    bag: RelPath | None = None
    points: bool = False


class RsuConfig(Model):
    id: DeviceId
    frame: FrameConfig | None = None  # its Autoware map frame in the net's
    pose: Pose
    range_m: Positive = 40.0  # what the RSU reports and the cloud counts as observed
    rate_hz: Annotated[float, Field(gt=0, le=50)] = 10.0
    lidar: LidarConfig
    perception: PerceptionConfig = PerceptionConfig()
    record: RecordConfig = RecordConfig()
    zenoh: ZenohConfig | None = None  # defaults to transport.edge
    metrics_port: BindPort | None = None


class CanSignalRef(Model):
    """One signal of the vehicle's DBC. Its physical value (the DBC's scaling applied) times
    `scale` plus `offset` is SMDT's unit; `values` names raw codes (SMDT name -> codes)."""

    frame: Annotated[str, Field(min_length=1, max_length=128)]
    signal: Annotated[str, Field(min_length=1, max_length=128)]
    scale: Finite = 1.0
    offset: Finite = 0.0
    values: dict[str, list[int]] | None = None


class CanFrameIntegrity(Model):
    """How a frame proves it is fresh and whole, where the vendor's DBC defines it: a rolling
    counter signal (must step by one; a repeated value is a stale frame) and a checksum signal
    (one byte-aligned byte over the other bytes of the frame)."""

    counter: str | None = None
    checksum: str | None = None
    algorithm: Literal["crc8_sae_j1850", "xor8", "sum8"] = "crc8_sae_j1850"


def _field(frame: str, signal: str, **more: Any) -> CanSignalRef:
    return CanSignalRef(frame=frame, signal=signal, **more)


class CanSignals(Model):
    """SMDT's inputs (speed in m/s, gear, autonomy, driver override) and its mode output, mapped
    onto the vehicle's frames and signals. The defaults are deploy/field_vehicle.dbc's names."""

    speed: CanSignalRef = _field("VEHICLE_SPEED", "speed_kph", scale=1 / 3.6)
    speed_valid: CanSignalRef | None = _field("VEHICLE_SPEED", "speed_valid")
    gear: CanSignalRef = _field("GEAR_STATE", "gear")
    autonomy: CanSignalRef = _field("AUTONOMY_STATE", "autonomy_state")
    driver_override: CanSignalRef | None = _field("AUTONOMY_STATE", "driver_override")
    mode: CanSignalRef = _field("SMDT_MODE_CMD", "mode",
                                values={"manual": [0], "autonomous": [1], "standalone": [2]})
    standalone: CanSignalRef | None = _field("SMDT_MODE_CMD", "standalone")
    link_up: CanSignalRef | None = _field("SMDT_MODE_CMD", "link_up")
    route_version: CanSignalRef | None = _field("SMDT_MODE_CMD", "route_version")

    @model_validator(mode="after")
    def _one_output_frame(self) -> Self:
        for name in ("standalone", "link_up", "route_version"):
            ref = getattr(self, name)
            if ref is not None and ref.frame != self.mode.frame:
                raise ValueError(f"{name} is written with the mode: its frame must be "
                                 f"{self.mode.frame!r}, not {ref.frame!r}")
        modes = set(self.mode.values or {})
        if modes != {"manual", "autonomous", "standalone"}:
            raise ValueError("mode.values must give the codes of manual, autonomous and "
                             "standalone")
        return self


class CanConfig(Model):
    """python-can bus of the vehicle: socketcan on the car; `virtual` (one process) or
    `udp_multicast` (channel = an IPv4/IPv6 multicast group, one per vehicle; between
    processes of one host) where a fake ECU stands in for the car. A vendor DBC is used as it
    is: `signals` maps SMDT's inputs and output onto it, `frames` names its counters and
    checksums. The socketcan bitrate is the interface's (set by systemd-networkd or
    `ip link set can0 type can bitrate N`); the daemon refuses a bus running at another."""

    interface: Literal["socketcan", "virtual", "udp_multicast"] = "socketcan"
    channel: str = "can0"
    dbc: RelPath
    bitrate: Annotated[int, Field(ge=10_000, le=8_000_000)] = 500_000
    signals: CanSignals = CanSignals()
    frames: dict[str, CanFrameIntegrity] = {}


RosName = Annotated[str, Field(pattern=r"^/[A-Za-z][A-Za-z0-9_]*(/[A-Za-z][A-Za-z0-9_]*)*$")]


class Ros1Config(Model):
    """Autoware.AI's ROS 1 graph (`loader: ros1`), reached through the adapter process that
    runs with the Python that has rospy (drivers/autoware/ros1/adapter.py says why)."""

    # publish: the file's LaneArray latched on lane_topic; restart: set the loader's
    # multi_lane_csv and have it respawn (its launch file needs respawn="true")
    delivery: Literal["publish", "restart"] = "publish"
    loader_node: RosName = "/waypoint_loader"
    master_uri: Url = "http://localhost:11311"  # ROS_MASTER_URI
    ros_ip: str = ""  # ROS_IP: this computer's address on the ROS network ("" : rospy's default)
    ros_hostname: str = ""  # ROS_HOSTNAME, instead of ros_ip
    python: str = "/usr/bin/python3"
    node_name: RosName | None = None  # default /smdt_<cav id>
    lane_topic: RosName = "/based/lane_waypoints_raw"
    mode_topic: RosName = "/smdt/mode"  # std_msgs/String JSON {"mode", "reason"}, latched
    log_dir: RelPath | None = None  # ROS_HOME / ROS_LOG_DIR of the adapter


class AutowareConfig(Model):
    flavour: Literal["ai", "universe"]
    waypoint_dir: RelPath | None = None  # Autoware.AI: where waypoint_loader reads CSVs
    # Autoware.AI delivery: ros1 publishes the file's LaneArray latched on lane_topic, as the
    # real waypoint_loader does; zenoh is SMDT's load query, answered only by the fake loader
    loader: Literal["zenoh", "ros1"] = "zenoh"
    ros1: Ros1Config = Ros1Config()
    zenoh: AutowareZenoh = AutowareZenoh()
    # Universe: after a route is set, change_to_autonomous once Autoware says it is available
    engage: bool = False
    engage_timeout_s: Annotated[float, Field(gt=0, le=60)] = 5.0

    @model_validator(mode="after")
    def _ai_needs_waypoint_dir(self) -> Self:
        if self.flavour == "ai" and self.waypoint_dir is None:
            raise ValueError("Autoware.AI ('ai') needs a waypoint_dir")
        return self


class LinkConfig(Model):
    """One radio of a CAV with its own path to the cloud (mwan3-style thresholds)."""

    name: DeviceId
    kind: Literal["cellular", "wimax", "wifi", "mmwave", "ethernet"]
    priority: Annotated[int, Field(ge=1, le=100)]  # 1 = preferred
    http: Url
    zenoh: Locator | None = None
    # the radio's network interface (e.g. wwan0) and/or its source address: zenoh, HTTP and
    # probes of this link leave by it (agents.cav.links.interface), not by the default route
    interface: Annotated[str, Field(pattern=r"^[A-Za-z0-9_.:\-]{1,15}$")] | None = None
    source: IPvAnyAddress | None = None
    probe_interval_s: Annotated[float, Field(gt=0, le=60)] = 0.2
    probe_timeout_s: Annotated[float, Field(gt=0, le=60)] = 0.5
    failure_latency_ms: Positive = 1000.0
    failure_loss_pct: Annotated[float, Field(gt=0, le=100)] = 40.0
    recovery_latency_ms: Positive = 500.0
    recovery_loss_pct: Annotated[float, Field(ge=0, le=100)] = 10.0
    down_count: Annotated[int, Field(ge=1, le=100)] = 3
    up_count: Annotated[int, Field(ge=1, le=100)] = 5
    window: Annotated[int, Field(ge=2, le=1000)] = 10


class StandaloneConfig(Model):
    after_s: Positive = 1.0
    queue_dir: RelPath | None = None
    queue_max: Annotated[int, Field(ge=1, le=10_000_000)] = 10_000


class CavConfig(Model):
    id: DeviceId
    frame: FrameConfig | None = None  # its Autoware map frame in the net's
    name: str = ""
    # The CAV's bearer token. On the cloud only token_sha256 is needed; the CAV itself reads its
    # token from systemd's credential, $SMDT_TOKEN (the unit's environment file) or token_file
    # (mode 0600), see smdt.credentials. `token` inline is for a lab or a test.
    token: Token | None = None
    token_sha256: Sha256Hex | None = None
    token_file: RelPath | None = None
    v_max_kmh: Annotated[float, Field(gt=0, le=200)] = 20.0
    lidar_model: Literal["RS32", "RS80"] | None = None
    autoware: AutowareConfig
    can: CanConfig | None = None
    links: Annotated[list[LinkConfig], Field(min_length=1)]
    standalone: StandaloneConfig = StandaloneConfig()
    destination: PlaceConfig | None = None
    default_route: DeviceId | None = None
    sensing_range_m: Positive = 50.0
    metrics_port: BindPort | None = None

    @model_validator(mode="after")
    def _unique_links(self) -> Self:
        names = [link.name for link in self.links]
        if len(set(names)) != len(names):
            raise ValueError(f"link names must be unique, got {names}")
        if self.token is not None and self.token_sha256 is not None:
            raise ValueError("give token_sha256 or token, not both")
        if self.token is None and self.token_sha256 is None:
            raise ValueError("give token_sha256 (the sha256 of the CAV's token) or token")
        return self

    def token_digest(self) -> str:
        """The sha256 (hex) of this CAV's token: what the cloud compares against."""
        return self.token_sha256 or _sha256(self.token)

    @property
    def v_max_mps(self) -> float:
        return self.v_max_kmh / 3.6


class RouteConfig(Model):
    id: DeviceId
    name: str = ""
    edges: Annotated[list[NetId], Field(min_length=1)]
    default: bool = False


class PocConfig(Model):
    """Origin and destination of the proof-of-concept runs."""

    origin: PlaceConfig
    destination: PlaceConfig


class Deployment(Model):
    site: DeviceId
    network: NetworkConfig
    transport: TransportConfig = TransportConfig()
    cloud: CloudConfig = CloudConfig()
    rsus: list[RsuConfig] = []
    cavs: list[CavConfig] = []
    routes: list[RouteConfig] = []
    poc: PocConfig | None = None

    @model_validator(mode="after")
    def _cross_references(self) -> Self:
        for kind, items in (("rsus", self.rsus), ("cavs", self.cavs), ("routes", self.routes)):
            ids = [item.id for item in items]
            dupes = sorted({i for i in ids if ids.count(i) > 1})
            if dupes:
                raise ValueError(f"{kind}: duplicate id(s) {', '.join(dupes)}")
        digests = [c.token_digest() for c in self.cavs]
        digests += [r.token_digest() for r in self.cloud.http.readers]
        if len(set(digests)) != len(digests):
            raise ValueError("cavs: two CAVs or readers share a token; each needs its own")
        defaults = [r.id for r in self.routes if r.default]
        if len(defaults) > 1:
            raise ValueError(f"routes: only one route may be the default, got {defaults}")
        _check_security(self)
        route_ids = {r.id for r in self.routes}
        for i, cav in enumerate(self.cavs):
            if cav.default_route is not None and cav.default_route not in route_ids:
                raise ValueError(f"cavs[{i}].default_route: no route {cav.default_route!r}")
        return self

    def rsu(self, rsu_id: str) -> RsuConfig:
        for rsu in self.rsus:
            if rsu.id == rsu_id:
                return rsu
        raise ConfigError("deployment", [("rsus", f"no RSU with id {rsu_id!r}")])

    def cav(self, cav_id: str) -> CavConfig:
        for cav in self.cavs:
            if cav.id == cav_id:
                return cav
        raise ConfigError("deployment", [("cavs", f"no CAV with id {cav_id!r}")])

    def default_route(self) -> RouteConfig | None:
        return next((r for r in self.routes if r.default), self.routes[0] if self.routes else None)


def _check_security(dep: Deployment) -> None:
    """Secure by default: TLS on every field link unless `transport.insecure: true`."""
    tls, http = dep.transport.tls, dep.cloud.http
    if tls is None and not dep.transport.insecure:
        raise ValueError("transport.tls: the field's links need TLS ({ca, dir}; see "
                         "`smdt pki`); plain TCP/HTTP only with transport.insecure: true (a lab)")
    if tls is not None and dep.transport.insecure:
        raise ValueError("transport.insecure: cannot be true while transport.tls is set")
    if (http.cert is None) != (http.key is None):
        raise ValueError("cloud.http.cert: cert and key go together")
    if tls is None:
        return
    both = sorted({r.id for r in dep.rsus} & {c.id for c in dep.cavs})
    if both or "cloud" in {r.id for r in dep.rsus} | {c.id for c in dep.cavs}:
        raise ValueError("cavs: a certificate names one device: RSU and CAV ids must differ "
                         f"and none may be 'cloud' (got {', '.join(both) or 'cloud'})")
    _check_autoware_sessions(dep)
    for where, ep in _endpoints(dep):
        if not ep.startswith("tls/"):
            raise ValueError(f"{where}: {ep!r} is not TLS: with transport.tls every zenoh "
                             "endpoint is tls/HOST:PORT")
    urls = [(f"cavs[{i}].links[{j}].http", link.http)
            for i, cav in enumerate(dep.cavs) for j, link in enumerate(cav.links)]
    if http.public_url is not None:
        urls.append(("cloud.http.public_url", http.public_url))
    for where, url in urls:
        if not url.startswith("https://"):
            raise ValueError(f"{where}: {url!r} is not HTTPS: with transport.tls the cloud "
                             "serves HTTPS only")


def _check_autoware_sessions(dep: Deployment) -> None:
    """With TLS the router admits only SMDT keys: an RSU's Autoware graph needs its own session."""
    for i, rsu in enumerate(dep.rsus):
        aw = rsu.perception.autoware
        if rsu.perception.source == "autoware" and aw.mapping != "rclpy" and not aw.connect:
            raise ValueError(f"rsus[{i}].perception.autoware.connect: with transport.tls the "
                             "Autoware graph cannot share the field session (the router's "
                             "access control admits only SMDT keys): name its local endpoint")


def _endpoints(dep: Deployment) -> list[tuple[str, str]]:
    """Every zenoh endpoint of the field's links, with its path in the deployment."""
    endpoints = [(f"transport.{side}.{kind}", ep)
                 for side in ("cloud", "edge")
                 for kind in ("connect", "listen")
                 for ep in getattr(getattr(dep.transport, side), kind)]
    for i, rsu in enumerate(dep.rsus):
        if rsu.zenoh is not None:
            endpoints += [(f"rsus[{i}].zenoh.{kind}", ep) for kind in ("connect", "listen")
                          for ep in getattr(rsu.zenoh, kind)]
    for i, cav in enumerate(dep.cavs):
        endpoints += [(f"cavs[{i}].links[{j}].zenoh", link.zenoh)
                      for j, link in enumerate(cav.links) if link.zenoh is not None]
    return endpoints


def missing_files(dep: Deployment) -> list[tuple[str, str]]:
    """Files the deployment names that do not exist here, as (path, message)."""
    wanted: list[tuple[str, Path | None]] = [("network.net", dep.network.net)]
    if dep.transport.tls is not None:
        wanted.append(("transport.tls.ca", dep.transport.tls.ca))
    for i, rsu in enumerate(dep.rsus):
        wanted += [(f"rsus[{i}].lidar.pcap", rsu.lidar.pcap),
                   (f"rsus[{i}].lidar.angles_csv", rsu.lidar.angles_csv)]
    for i, cav in enumerate(dep.cavs):
        wanted.append((f"cavs[{i}].can.dbc", cav.can.dbc if cav.can else None))
    return [(where, f"no such file: {path}") for where, path in wanted
            if path is not None and not path.is_file()]


def s_thre(v_free_mps: float, a_comfy: float = A_COMFY) -> float:
    """Request distance before an intersection, paper eq. (5): v² / (2 a_comfy)."""
    return v_free_mps**2 / (2.0 * a_comfy)


def service_budget_s(v_free_mps: float, a_comfy: float = A_COMFY) -> float:
    """T_svc budget, paper eq. (7): S_thre / v_free."""
    return s_thre(v_free_mps, a_comfy) / v_free_mps if v_free_mps > 0 else math.inf


_PATHLIKE = re.compile(r"^[a-z_]+(\[\d+\])?(\.[a-z_]+(\[\d+\])?)*$")


def format_loc(loc: tuple[int | str, ...]) -> str:
    """('cavs', 1, 'links', 0, 'priority') -> 'cavs[1].links[0].priority'."""
    out = ""
    for part in loc:
        if isinstance(part, int):
            out += f"[{part}]"
        else:
            out += f".{part}" if out else str(part)
    return out


def problems_of(err: ValidationError) -> list[tuple[str, str]]:
    """Every error of a pydantic ValidationError as (path, message)."""
    found = []
    for item in err.errors(include_url=False):
        loc = format_loc(tuple(item["loc"]))
        msg = item["msg"].removeprefix("Value error, ")
        # Cross-reference checks of a whole model name their own path as "path: message".
        head, sep, rest = msg.partition(": ")
        if sep and _PATHLIKE.match(head):
            loc, msg = (f"{loc}.{head}" if loc else head), rest
        found.append((loc, msg))
    return found


M = TypeVar("M", bound=BaseModel)


def parse_model(model: type[M], data: Any, file: str = "<memory>",
                base_dir: Path | None = None) -> M:
    """Validate an already-parsed YAML document as `model`; relative paths against base_dir."""
    if not isinstance(data, dict):
        raise ConfigError(file, [("", "the document must be a mapping of top-level keys")])
    try:
        return model.model_validate(data, context={"base_dir": base_dir})
    except ValidationError as err:
        raise ConfigError(file, problems_of(err)) from None


def read_yaml(path: Path) -> Any:
    """A YAML file's document; unreadable files and syntax errors are ConfigErrors."""
    try:
        text = path.read_text(encoding="utf-8")
    except OSError as err:
        raise ConfigError(str(path), [("", f"cannot read: {err.strerror or err}")]) from None
    try:
        return yaml.safe_load(text)
    except yaml.YAMLError as err:
        mark = getattr(err, "problem_mark", None)
        where = f"line {mark.line + 1}, column {mark.column + 1}: " if mark else ""
        problem = getattr(err, "problem", None) or str(err)
        raise ConfigError(str(path), [("", f"not valid YAML: {where}{problem}")]) from None


def load_model(model: type[M], path: str | Path) -> M:
    """Read and validate a YAML file as `model`; raises ConfigError listing every problem."""
    path = Path(path)
    return parse_model(model, read_yaml(path), str(path), path.parent.resolve())


def parse_deployment(data: Any, file: str = "<memory>", base_dir: Path | None = None) -> Deployment:
    """Validate an already-parsed deployment document."""
    return parse_model(Deployment, data, file, base_dir)


def load_deployment(path: str | Path) -> Deployment:
    """Read and validate a deployment YAML; raises ConfigError listing every problem."""
    return load_model(Deployment, path)
