"""The route the vehicle drives: the last one Autoware confirmed, kept on disk across restarts,
or the deployment's default route when there has never been one.

The default route's waypoint file is built with the cloud's own waypoint writer on the same
road network, so standalone driving and cloud routes follow the same lanes.
"""

from __future__ import annotations

import json
import logging
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from smdt.agents.cav.autoware.atomic_file import install_atomically
from smdt.agents.cav.routing.geometry import RouteGeometry, build_geometry
from smdt.config import CavConfig, Deployment
from smdt.errors import SmdtError
from smdt.roadnet.net import RoadNet
from smdt.waypoints import WaypointError, Waypoints, build_waypoints, parse_waypoints, sha256_hex

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class DrivenRoute:
    route_id: str
    version: int
    links: tuple[str, ...]
    source: str  # cloud, default, restored
    data: bytes
    waypoints: Waypoints
    geometry: RouteGeometry | None

    @property
    def sha256(self) -> str:
        return self.waypoints.sha256()


def make_route(net: RoadNet | None, *, route_id: str, version: int, links: tuple[str, ...],
               source: str, data: bytes, wp: Waypoints) -> DrivenRoute:
    geom = None
    if net is not None and links:
        try:
            geom = build_geometry(net, route_id, version, links, wp.xy)
        except SmdtError as err:
            log.warning("route %s v%d: no junction geometry (%s)", route_id, version, err)
    return DrivenRoute(route_id, version, links, source, data, wp, geom)


def default_route(dep: Deployment, cav: CavConfig, net: RoadNet,
                  max_gap_m: float) -> DrivenRoute | None:
    """The CAV's `default_route` (or the deployment's default) as a driven route."""
    wanted = cav.default_route
    cfg = next((r for r in dep.routes if r.id == wanted), None) if wanted else dep.default_route()
    if cfg is None:
        return None
    idx = np.array([net.link(e) for e in cfg.edges], dtype=np.int64)
    end = float(net.link_length[idx[-1]])
    if cav.destination is not None and cav.destination.edge == cfg.edges[-1]:
        end = min(cav.destination.pos, end)
    data = build_waypoints(net, idx, start_offset=0.0, end_offset=end,
                           spacing_m=dep.cloud.waypoint_spacing_m, v_max_kmh=cav.v_max_kmh).csv()
    wp = parse_waypoints(data, f"default route {cfg.id}", max_gap_m=max_gap_m)
    return make_route(net, route_id=cfg.id, version=0, links=tuple(cfg.edges),
                      source="default", data=data, wp=wp)


class RouteMemory:
    """`route.json` + `route.csv` in the CAV's state directory (None: nothing is kept)."""

    def __init__(self, directory: Path | None) -> None:
        self.directory = directory

    def save(self, route: DrivenRoute) -> None:
        if self.directory is None:
            return
        meta = {"route_id": route.route_id, "version": route.version,
                "links": list(route.links), "sha256": route.sha256, "source": route.source}
        install_atomically(route.data, self.directory / "route.csv")
        install_atomically(json.dumps(meta).encode(), self.directory / "route.json")

    def load(self, net: RoadNet | None, max_gap_m: float) -> DrivenRoute | None:
        if self.directory is None:
            return None
        meta_path, csv_path = self.directory / "route.json", self.directory / "route.csv"
        if not (meta_path.is_file() and csv_path.is_file()):
            return None
        try:
            meta = json.loads(meta_path.read_text())
            data = csv_path.read_bytes()
            if sha256_hex(data) != meta["sha256"]:
                raise WaypointError(str(csv_path), "does not match the sha256 in route.json")
            wp = parse_waypoints(data, str(csv_path), max_gap_m=max_gap_m)
            return make_route(net, route_id=str(meta["route_id"]), version=int(meta["version"]),
                              links=tuple(str(x) for x in meta["links"]), source="restored",
                              data=data, wp=wp)
        except (OSError, ValueError, KeyError, TypeError) as err:
            log.warning("ignoring the saved route in %s: %s", self.directory, err)
            return None
