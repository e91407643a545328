"""Traffic monitoring, one DT step: fused objects -> map matching -> observed links -> link
state (Greenshields) -> event conditions, plus the evidence behind an event that opens."""

from __future__ import annotations

import numpy as np

from smdt.cloud.events.book import Conditions, Kind, Where, conditions
from smdt.cloud.events.field_rules import Vehicles
from smdt.cloud.monitoring.fusion import Objects
from smdt.cloud.monitoring.observation import Observation, Observed
from smdt.cloud.monitoring.traffic import TrafficState
from smdt.cloud.routing.graph import LinkGraph
from smdt.cloud.twin_config import EngineConfig
from smdt.messages import VEHICLE_LABELS, Label
from smdt.roadnet.mapmatch import MapMatcher
from smdt.roadnet.net import RoadNet

_VEHICLE = np.zeros(256, dtype=bool)
_VEHICLE[list(VEHICLE_LABELS)] = True


class Monitor:
    """Where the DT's vehicles and pedestrians are, and what that means for each link."""

    def __init__(self, net: RoadNet, graph: LinkGraph, v_free: np.ndarray,
                 config: EngineConfig) -> None:
        th = config.thresholds
        self.net, self.graph, self.config = net, graph, config
        self.matcher = MapMatcher(net, max_dist=config.match_max_dist_m)
        self.observation = Observation(net, config)
        self.traffic = TrafficState(net.link_length, v_free, net.link_k_max,
                                    floor_speed=th.floor_speed_mps,
                                    observed_ttl_s=th.observed_ttl_s)
        self._veh: dict[str, np.ndarray] = {}
        self._ped_xy = np.zeros((0, 2))
        self._ped_index = np.zeros(0, np.int64)
        self._own = np.zeros(0, np.int64)

    def observed(self, now: float, rsu_seen: dict[str, float],
                 cav_seen: dict[str, tuple[float, float, float]]) -> Observed:
        """Links and junctions some sensor that reported recently can see."""
        return self.observation.observed(now, rsu_seen, cav_seen)

    def update(self, now: float, objs: Objects, observed: Observed) -> Conditions:
        th = self.config.thresholds
        veh = _VEHICLE[objs.label] | (objs.own >= 0)
        speed = objs.speed
        moving_dir = np.arctan2(objs.values[:, 4], objs.values[:, 3])
        # a detector's yaw of a standing car may be off by pi; a CAV's own yaw is not
        heading = np.where(objs.own >= 0, objs.values[:, 2],
                           np.where(speed > 1.0, moving_dir, np.nan))
        res = self.matcher.match(objs.xy[veh], heading[veh])
        in_junction = res.conn >= 0
        self._veh = {
            "index": np.flatnonzero(veh),
            "link": res.link.astype(np.int64),
            "on_link": np.where(in_junction, -1, res.link).astype(np.int64),
            "node": np.where(in_junction, self.graph.link_from[np.maximum(res.link, 0)],
                             -1).astype(np.int64),
            "speed": speed[veh],
            "offset": res.offset.astype(np.float64),
            "lane": res.lane.astype(np.int64),
            "dt_id": objs.dt_id[veh],
            "own": objs.own[veh],
            "fresh": objs.last_seen[veh] >= now,
        }
        self.traffic.update(now, self._veh["link"], self._veh["speed"], observed.links)
        ped = objs.label == Label.PEDESTRIAN
        self._ped_xy, self._ped_index, self._own = objs.xy[ped], np.flatnonzero(ped), objs.own
        # a CAV's own pose is not accident evidence: users wait at their start and at junctions
        other = objs.own[self._veh["index"]] < 0
        return conditions(th, self.observation.node_tree, ped_xy=self._ped_xy,
                          veh_link=np.where(other, self._veh["on_link"], -1),
                          veh_node=np.where(other, self._veh["node"], -1),
                          veh_speed=self._veh["speed"], n_links=self.net.n_links)

    def vehicles(self, names: list[str]) -> Vehicles:
        """The last step's vehicles for the field rules; `names[i]`: source i's device id."""
        v = self._veh
        own = v["own"] >= 0
        return Vehicles(v["dt_id"], v["on_link"], np.nan_to_num(v["offset"]), v["lane"],
                        v["speed"], own, v["fresh"],
                        [names[o] if o >= 0 else "" for o in v["own"].tolist()])

    def evidence_rows(self, kind: Kind, where: Where, index: int) -> np.ndarray:
        """Rows of the last step's objects behind an event condition at an element."""
        th = self.config.thresholds
        if kind == "pedestrian_gathering":
            d = np.hypot(*(self._ped_xy - self.net.node_xy[index]).T)
            return self._ped_index[d <= th.gathering_radius_m]
        elem = self._veh["on_link"] if where == "link" else self._veh["node"]
        rows = self._veh["index"][(elem == index) & (self._veh["speed"] < th.v_thre_mps)]
        return rows[self._own[rows] < 0]
