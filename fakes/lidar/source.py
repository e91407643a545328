"""An in-process fake LiDAR source: the fake unit's real packets through the real pipeline.

Pick it by dotted name (`open_source("smdt.fakes.lidar.source:FakeLidarSource", ...)`) where a
test or a simulation wants frames without sockets; production code never names it.
"""

from __future__ import annotations

import threading
import time
from dataclasses import replace
from typing import Any

from smdt.drivers.robosense import LidarModel, LidarSource
from smdt.fakes.lidar.output import DIFOP_INTERVAL_S
from smdt.fakes.lidar.scene import Box, Scene
from smdt.fakes.lidar.unit import FakeLidar

BATCH_PACKETS = 64


class FakeLidarSource(LidarSource):
    """Renders `scene` revolution by revolution and feeds the packets in batches.

    The unit starts at `t0` (default: now) and the scene's boxes are where the scene says at
    that moment. `speed` paces against the wall clock (None: as fast as possible);
    `revolutions` ends the stream (None: until stopped). `fake_options` go to FakeLidar
    (return_mode, rpm, calibration, serial, range_noise_m, ...).
    """

    def __init__(
        self,
        model: LidarModel | str,
        *,
        scene: Scene,
        t0: float | None = None,
        speed: float | None = 1.0,
        revolutions: int | None = None,
        fake_options: dict[str, Any] | None = None,
        **options: Any,
    ) -> None:
        super().__init__(model, **options)
        start = time.time() if t0 is None else t0
        self.fake = FakeLidar(model, replace(scene, t_ref=start), t0=start, **(fake_options or {}))
        self._speed = speed
        self._revolutions = revolutions

    def ground_truth(self, t: float) -> list[Box]:
        return self.fake.ground_truth(t)

    def _run(self, stop: threading.Event) -> None:
        fake = self.fake
        per = fake.packets_per_revolution
        wall0 = time.monotonic()
        next_difop = fake.t0
        rev = 0
        while not stop.is_set() and (self._revolutions is None or rev < self._revolutions):
            for first in range(rev * per, (rev + 1) * per, BATCH_PACKETS):
                count = min(BATCH_PACKETS, (rev + 1) * per - first)
                t_first = float(fake.packet_time(first))
                if t_first >= next_difop:
                    self._handle_difop(fake.difop())
                    next_difop += DIFOP_INTERVAL_S
                t_last = float(fake.packet_time(first + count - 1))
                if self._speed and stop.wait(
                    max(0.0, wall0 + (t_last - fake.t0) / self._speed - time.monotonic())
                ):
                    return
                self._handle_msop(fake.render(first, count))
            rev += 1
        self._handle_end()
