"""CAV users of the DT navigation inside SUMO: a route request when entering the network, the
pose and onboard detections sent up every step, and the cloud's re-plans put into SUMO.

S_thre rule: a vehicle inside a junction, or closer than S_thre = v_free²/(2 a_comfy) to the
end of its link, can no longer change its next link. A re-plan that would turn differently
there cannot take effect: the CAV keeps that turn and asks again from the next link (the
request it would send at S_thre). Otherwise the new route replaces the vehicle's route.
"""

from __future__ import annotations

import itertools
from collections import Counter
from collections.abc import Iterator

import numpy as np

from smdt.cloud.navigation.route_store import RouteVersion
from smdt.cloud.twin import DigitalTwin
from smdt.config import s_thre
from smdt.fakes.sumo.world import SumoWorld, Vehicles
from smdt.messages import CavState, Label, Object, ObjectList, Place
from smdt.sim.demand import Trip
from smdt.sim.sensing import Detections, Truth


def wrap(angle: np.ndarray) -> np.ndarray:
    """Angles to [-pi, pi)."""
    return (np.asarray(angle) + np.pi) % (2 * np.pi) - np.pi


class Fleet:
    """The CAV users' side of the navigation service, for one run."""

    def __init__(self, dt: DigitalTwin, world: SumoWorld, a_comfy: float) -> None:
        self.dt, self.world, self.net = dt, world, dt.net
        self.lock_m = np.array([s_thre(float(v), a_comfy) for v in dt.v_free])
        # each user's route as SUMO holds it (driven links included), as link indices
        self.routes: dict[str, list[int]] = {}
        self.dest: dict[str, Place] = {}
        self.counts: Counter[str] = Counter()
        self._seq: dict[str, Iterator[int]] = {}

    def _next_seq(self, vid: str) -> int:
        return next(self._seq.setdefault(vid, itertools.count()))

    def enter(self, trip: Trip, now: float) -> list[int]:
        """The route a CAV user gets from the cloud as it enters (static route as fallback)."""
        self.dest[trip.vid] = Place(edge=str(self.net.link_ids[trip.dest]),
                                    pos=float(self.net.link_length[trip.dest]))
        x, y = self.net.link_shape(trip.origin)[0]
        route = self.dt.request_route(trip.vid, now, x=float(x), y=float(y),
                                      destination=self.dest[trip.vid], link=trip.origin,
                                      offset=0.0)
        self.counts["requests"] += 1
        links = route.links.tolist()
        if route.status == "unreachable" or not links or links[0] != trip.origin:
            self.counts["fallback_static"] += 1
            links = list(trip.route)
        self.routes[trip.vid] = links
        return links

    def leave(self, vid: str) -> None:
        if self.routes.pop(vid, None) is not None:
            self.dt.remove_user(vid)

    def uplink(self, now: float, veh: Vehicles, rows: np.ndarray, truth: Truth,
               det: Detections | None) -> None:
        """Each user on the network sends its pose (CavState) and, unless `det` is None, what
        its onboard sensors detected (ObjectList), as a real CAV does over V2C."""
        yaw = wrap(veh.yaw)
        for k, i in enumerate(rows.tolist()):
            vid = veh.ids[i]
            self.dt.ingest_state(CavState(src=vid, seq=self._next_seq(vid), stamp=now,
                                          x=float(veh.xy[i, 0]), y=float(veh.xy[i, 1]),
                                          yaw=float(yaw[i]), speed=float(veh.speed[i])), now)
            if det is None:
                continue
            s = det.of(k)
            objs, xy = det.obj[s], det.xy[s]
            objects = [Object(track_id=int(o), label=Label(int(truth.label[o])), x=float(p[0]),
                              y=float(p[1]), yaw=float(truth.yaw[o]), vx=float(truth.vel[o, 0]),
                              vy=float(truth.vel[o, 1]))
                       for o, p in zip(objs.tolist(), xy.tolist(), strict=True)]
            self.dt.ingest_objects(ObjectList(src=vid, seq=self._next_seq(vid), stamp=now,
                                              sensed_at=now, objects=objects), now, role="cav")

    def apply(self, replanned: list[RouteVersion], now: float, veh: Vehicles,
              row_of: dict[str, int]) -> None:
        for route in replanned:
            if route.user_id in self.routes:
                self.counts["replans"] += 1
                self._apply(route, now, veh, row_of.get(route.user_id))

    def _apply(self, route: RouteVersion, now: float, veh: Vehicles, row: int | None) -> None:
        vid, links = route.user_id, route.links.tolist()
        old = self.routes[vid]
        if route.status == "unreachable" or not links:
            return
        if row is None:  # still waiting to enter: the whole route can change
            if links[0] == old[0] and self.world.set_route(vid, links):
                self.routes[vid] = links
                self.counts["applied"] += 1
            return
        idx = int(veh.route_index[row])
        cur = old[idx]
        nxt = old[idx + 1] if idx + 1 < len(old) else None
        inside = veh.link[row] < 0
        committed = nxt is not None and (
            inside or self.net.link_length[cur] - veh.lanepos[row] < self.lock_m[cur])
        if links[0] == cur:
            new = links
        elif links[0] == nxt or (inside and self.net.connection(cur, links[0]) >= 0):
            new = [cur, *links]
        else:
            new = []
        if committed and (len(new) < 2 or new[1] != nxt):
            self.counts["late"] += 1
            tail = self._request(vid, now, veh, row, link=nxt, offset=0.0)
            new = [cur, *tail] if tail[:1] == [nxt] else []
        elif not new:  # the cloud placed the user elsewhere: ask from where SUMO has it
            tail = self._request(vid, now, veh, row, link=cur,
                                 offset=float(veh.lanepos[row]))
            new = tail if tail[:1] == [cur] else []
        if not new:
            self.counts["unusable"] += 1
            return
        if new == old[idx:]:
            return
        if self.world.set_route(vid, new):
            self.routes[vid] = old[:idx] + new  # SUMO keeps the links already driven
            self.counts["applied"] += 1
        else:
            self.counts["rejected"] += 1

    def _request(self, vid: str, now: float, veh: Vehicles, row: int, *, link: int,
                 offset: float) -> list[int]:
        """A route request from a given link and offset (what the CAV asks at S_thre)."""
        self.counts["requests"] += 1
        route = self.dt.request_route(vid, now, x=float(veh.xy[row, 0]), y=float(veh.xy[row, 1]),
                                      destination=self.dest[vid], link=link, offset=offset)
        return [] if route.status == "unreachable" else route.links.tolist()
