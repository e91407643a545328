"""Map frames: a device's own map frame against the cloud's (the SUMO net's coordinates).

The cloud plans on the SUMO network; a vehicle's Autoware map is its own frame, and so is an
RSU's Autoware perception. Each device's `frame` (deployment) says how its frame lies in the
net's, in one of two ways:

- **rigid**: a 2-D offset, a yaw and a z offset, `net = R(yaw) · device + (x, y)`, `z + dz`;
- **geo-referenced**: the vehicle's Autoware `map_projector_info.yaml` (autoware
  map_projection_loader README: `projector_type` MGRS with `mgrs_grid`, LocalCartesianUTM or
  TransverseMercator with `map_origin` {latitude, longitude, altitude}) against the SUMO net's
  `<location projParameter=... netOffset=...>` (net = projection(lon, lat) + netOffset, as
  sumolib's `convertLonLat2XY`), through pyproj. MGRS map coordinates are the UTM coordinates
  within the 100 km square of the grid; LocalCartesianUTM's are UTM minus the origin's;
  TransverseMercator's are a transverse Mercator (UTM's scale 0.9996) centred on the origin, as
  Autoware's geography_utils projects them. Heights pass through (both sides use the
  ellipsoid's heights here; `z` adds an offset), headings are carried through the projections'
  convergence numerically.

Pure and vectorised: arrays in, arrays out; `DeviceFrame.identity()` where nothing is set.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import msgspec
import numpy as np
import yaml
from pyproj import CRS, Transformer

from smdt.errors import SmdtError
from smdt.messages import Object

MGRS_COLUMNS = ("ABCDEFGH", "JKLMNPQR", "STUVWXYZ")  # by (zone - 1) % 3
MGRS_ROWS = "ABCDEFGHJKLMNPQRSTUV"  # 100 km rows, 2,000 km cycle; even zones start at F
MGRS_BANDS = "CDEFGHJKLMNPQRSTUVWX"  # 8° latitude bands from 80°S (X is 12°)
HEADING_STEP_M = 0.5


class FrameError(SmdtError, ValueError):
    """A device frame that cannot be built: names the config field or the file."""


@dataclass(frozen=True)
class NetLocation:
    """The SUMO net's geo-reference: its PROJ string and netOffset (net = proj + offset)."""

    proj: str
    offset: tuple[float, float]


def net_location(path: Path | str) -> NetLocation | None:
    """The `<location>` of a SUMO .net.xml, read without loading the net; None when the net has
    no projection (projParameter "!")."""
    for _, elem in ET.iterparse(str(path), events=("start",)):
        if elem.tag == "location":
            proj = elem.get("projParameter", "!")
            dx, dy = (float(v) for v in elem.get("netOffset", "0,0").split(","))
            return None if proj.strip() in ("!", "") else NetLocation(proj, (dx, dy))
    return None


def mgrs_square_origin(grid: str) -> tuple[CRS, float, float]:
    """(UTM CRS, easting, northing) of the south-west corner of an MGRS 100 km square such as
    "54SUE" (zone 54, band S, column U, row E)."""
    g = grid.strip().upper()
    try:
        zone, band, col, row = int(g[:-3]), g[-3], g[-2], g[-1]
        if not 1 <= zone <= 60:
            raise ValueError
        easting = (MGRS_COLUMNS[(zone - 1) % 3].index(col) + 1) * 100_000.0
        row_n = ((MGRS_ROWS.index(row) - (5 if zone % 2 == 0 else 0)) % 20) * 100_000.0
        band_lat = -80.0 + 8.0 * MGRS_BANDS.index(band)
    except (ValueError, IndexError):
        raise FrameError(f"mgrs_grid {grid!r} is not an MGRS 100 km square (e.g. 54SUE)") \
            from None
    north = band_lat >= 0
    crs = CRS.from_dict({"proj": "utm", "zone": zone, "south": not north, "ellps": "WGS84"})
    to_utm = Transformer.from_crs("EPSG:4326", crs, always_xy=True)
    _, band_northing = to_utm.transform(-183.0 + 6.0 * zone, band_lat)
    northing = row_n
    while northing + 100_000.0 <= band_northing:  # the 2,000 km cycle the band falls in
        northing += 2_000_000.0
    return crs, easting, northing


def projector_crs(info: dict[str, Any], source: str) -> tuple[CRS, float, float]:
    """(CRS, x0, y0) of an Autoware map_projector_info: map = CRS coordinates - (x0, y0)."""
    kind = str(info.get("projector_type", ""))
    if kind == "MGRS":
        if "mgrs_grid" not in info:
            raise FrameError(f"{source}: projector_type MGRS needs mgrs_grid")
        return mgrs_square_origin(str(info["mgrs_grid"]))
    if kind in ("LocalCartesianUTM", "TransverseMercator"):
        origin = info.get("map_origin")
        try:
            lat, lon = float(origin["latitude"]), float(origin["longitude"])
        except (TypeError, KeyError, ValueError):
            raise FrameError(f"{source}: {kind} needs map_origin.latitude and .longitude") \
                from None
        if kind == "TransverseMercator":
            crs = CRS.from_dict({"proj": "tmerc", "lat_0": lat, "lon_0": lon, "k": 0.9996,
                                 "x_0": 0, "y_0": 0, "ellps": "WGS84"})
            return crs, 0.0, 0.0
        zone = int((lon + 180.0) // 6.0) % 60 + 1
        crs = CRS.from_dict({"proj": "utm", "zone": zone, "south": lat < 0, "ellps": "WGS84"})
        x0, y0 = Transformer.from_crs("EPSG:4326", crs, always_xy=True).transform(lon, lat)
        return crs, x0, y0
    raise FrameError(f"{source}: projector_type {kind!r} cannot be geo-referenced (MGRS, "
                      "LocalCartesianUTM or TransverseMercator; a local map takes a rigid "
                      "frame: x, y, yaw_deg)")


def load_projector(path: Path | str) -> dict[str, Any]:
    try:
        info = yaml.safe_load(Path(path).read_text())
    except (OSError, yaml.YAMLError) as err:
        raise FrameError(f"{path}: cannot read the map projector info: {err}") from err
    if not isinstance(info, dict):
        raise FrameError(f"{path}: a map_projector_info.yaml is a mapping")
    return info


@dataclass(frozen=True)
class DeviceFrame:
    """A device's map frame in the net's. `to_net` and `to_device` take (N, 2) positions,
    (N,) heights and (N,) headings (rad) and return the same in the other frame."""

    yaw: float = 0.0
    offset: tuple[float, float] = (0.0, 0.0)
    dz: float = 0.0
    forward: Transformer | None = None  # device CRS -> net CRS (geo-referenced frames)
    device_origin: tuple[float, float] = (0.0, 0.0)
    net_offset: tuple[float, float] = (0.0, 0.0)

    @classmethod
    def identity(cls) -> DeviceFrame:
        return cls()

    @classmethod
    def rigid(cls, x: float, y: float, z: float = 0.0, yaw_deg: float = 0.0) -> DeviceFrame:
        return cls(yaw=math.radians(yaw_deg), offset=(x, y), dz=z)

    @classmethod
    def geo(cls, projector: dict[str, Any], net: NetLocation, source: str = "projector",
            dz: float = 0.0) -> DeviceFrame:
        crs, x0, y0 = projector_crs(projector, source)
        forward = Transformer.from_crs(crs, CRS.from_proj4(net.proj), always_xy=True)
        return cls(forward=forward, device_origin=(x0, y0), net_offset=net.offset, dz=dz)

    @property
    def is_identity(self) -> bool:
        return (self.forward is None and self.yaw == 0.0 and self.offset == (0.0, 0.0)
                and self.dz == 0.0)

    def _points(self, xy: np.ndarray, inverse: bool) -> np.ndarray:
        xy = np.asarray(xy, dtype=np.float64).reshape(-1, 2)
        if self.forward is not None:
            if not inverse:
                px, py = self.forward.transform(xy[:, 0] + self.device_origin[0],
                                                xy[:, 1] + self.device_origin[1])
                return np.column_stack((np.asarray(px) + self.net_offset[0],
                                        np.asarray(py) + self.net_offset[1]))
            px, py = self.forward.transform(xy[:, 0] - self.net_offset[0],
                                            xy[:, 1] - self.net_offset[1],
                                            direction="INVERSE")
            return np.column_stack((np.asarray(px) - self.device_origin[0],
                                    np.asarray(py) - self.device_origin[1]))
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        if not inverse:
            return xy @ np.array([[c, s], [-s, c]]) + np.asarray(self.offset)
        return (xy - np.asarray(self.offset)) @ np.array([[c, -s], [s, c]])

    def _convert(self, xy: np.ndarray, z: np.ndarray, yaw: np.ndarray,
                 inverse: bool) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        xy = np.asarray(xy, dtype=np.float64).reshape(-1, 2)
        z = np.asarray(z, dtype=np.float64)
        yaw = np.asarray(yaw, dtype=np.float64)
        out = self._points(xy, inverse)
        dz = -self.dz if inverse else self.dz
        if self.forward is None:
            turned = yaw - self.yaw if inverse else yaw + self.yaw
        else:  # the heading through the projections: a short step along it, converted
            ahead = xy + HEADING_STEP_M * np.column_stack((np.cos(yaw), np.sin(yaw)))
            d = self._points(ahead, inverse) - out
            turned = np.arctan2(d[:, 1], d[:, 0])
        return out, z + dz, np.arctan2(np.sin(turned), np.cos(turned))

    def to_net(self, xy: np.ndarray, z: np.ndarray,
               yaw: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        return self._convert(xy, z, yaw, inverse=False)

    def to_device(self, xy: np.ndarray, z: np.ndarray,
                  yaw: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        return self._convert(xy, z, yaw, inverse=True)


def device_frame(cfg: Any, net_path: Path | str, where: str) -> DeviceFrame:
    """The DeviceFrame of a device's `frame` config (smdt.config.FrameConfig, or None for the
    net's own frame); WHERE names the config field in errors (``cavs[0].frame``)."""
    if cfg is None:
        return DeviceFrame.identity()
    if cfg.projector is None:
        return DeviceFrame.rigid(cfg.x, cfg.y, cfg.z, cfg.yaw_deg)
    location = net_location(net_path)
    if location is None:
        raise FrameError(f"{where}.projector: the net {net_path} has no geo-reference "
                          "(<location projParameter>): use a rigid frame")
    return DeviceFrame.geo(load_projector(cfg.projector), location, str(cfg.projector),
                           dz=cfg.z)


def objects_to_net(frame: DeviceFrame, objects: list[Object]) -> list[Object]:
    """OBJECTS (in the device's map frame) in the net's: positions, headings and velocities."""
    if frame.is_identity or not objects:
        return objects
    xy = np.array([(o.x, o.y) for o in objects])
    z = np.array([o.z for o in objects])
    yaw = np.array([o.yaw for o in objects])
    speed = np.array([math.hypot(o.vx, o.vy) for o in objects])
    course = np.array([math.atan2(o.vy, o.vx) for o in objects])
    nxy, nz, nyaw = frame.to_net(xy, z, yaw)
    _, _, ncourse = frame.to_net(xy, z, course)
    return [msgspec.structs.replace(o, x=float(p[0]), y=float(p[1]), z=float(h), yaw=float(a),
                                    vx=float(v * math.cos(c)), vy=float(v * math.sin(c)))
            for o, p, h, a, v, c in zip(objects, nxy, nz, nyaw, speed, ncourse, strict=True)]
