"""The RSU's uplink: ObjectList and Health on `smdt/<site>/rsu/<id>/objects|health`.

Each stream carries its own `seq` (0, 1, 2, ...): the cloud counts gaps per stream.
"""

from __future__ import annotations

import time
from collections.abc import Callable

import zenoh

from smdt import keys
from smdt.agents.rsu.health import Status
from smdt.messages import Health, LidarStatus, Object, ObjectList
from smdt.transport import Publisher


class Uplink:
    """Stamps and sends what the RSU perceived; `clock` gives the send time (`stamp`)."""

    def __init__(self, session: zenoh.Session, site: str, rsu_id: str,
                 clock: Callable[[], float] = time.time) -> None:
        self.rsu_id = rsu_id
        self._clock = clock
        self._objects: Publisher[ObjectList] = Publisher(session, keys.rsu_objects(site, rsu_id))
        self._health: Publisher[Health] = Publisher(session, keys.rsu_health(site, rsu_id))
        self.objects_seq = 0
        self.health_seq = 0

    def send_objects(self, objects: list[Object], sensed_at: float) -> ObjectList:
        msg = ObjectList(src=self.rsu_id, seq=self.objects_seq, stamp=self._clock(),
                         sensed_at=sensed_at, objects=objects)
        self._objects.put(msg)
        self.objects_seq += 1
        return msg

    def send_health(self, status: Status, rates: dict[str, float], counters: dict[str, int],
                    t_rsu_ms: float, *, temperature_c: float | None = None,
                    lidar: LidarStatus | None = None) -> Health:
        msg = Health(src=self.rsu_id, seq=self.health_seq, stamp=self._clock(), status=status,
                     rates=rates, counters=counters, t_rsu_ms=t_rsu_ms,
                     temperature_c=temperature_c, lidar=lidar)
        self._health.put(msg)
        self.health_seq += 1
        return msg

    def has_subscribers(self) -> bool:
        return self._objects.has_subscribers()

    def close(self) -> None:
        self._objects.close()
        self._health.close()
