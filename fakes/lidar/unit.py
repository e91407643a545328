"""A fake RoboSense unit: renders a scene into real MSOP packets and a DIFOP, as the sensor would.

The head turns continuously: a channel's true azimuth is block azimuth + rotation during its
firing offset, so the decoder's interpolation is exercised, not mirrored. The scene is in the
sensor frame, or in a map frame when the unit is given its `mount` pose there.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from datetime import datetime, timezone, tzinfo
from typing import Any

import numpy as np

from smdt.agents.rsu.detector.pose import SensorPose
from smdt.drivers.robosense import Calibration
from smdt.drivers.robosense.diagnosis import Diagnosis, encode_diagnosis
from smdt.drivers.robosense.difop import RETURN_MODE_OFFSET, RPM_OFFSET, SERIAL_OFFSET
from smdt.drivers.robosense.layout import block_flag_value, magic_value, msop_dtype
from smdt.drivers.robosense.models import (
    DIFOP_MAGIC,
    DISTANCE_UNIT_M,
    ONE_TURN,
    PACKET_LEN,
    LidarModel,
    ReturnMode,
    TimestampKind,
    model_by_name,
)
from smdt.drivers.robosense.temperature import encode_temperature
from smdt.drivers.robosense.timestamps import calendar_zone
from smdt.fakes.lidar.calibration import default_calibration
from smdt.fakes.lidar.scene import SCENE_EPOCH, Box, Scene
from smdt.fakes.lidar.spin import Head, cast_spinning

DEFAULT_T0 = SCENE_EPOCH
DEFAULT_SERIAL = bytes.fromhex("5A1B2C3D4E5F")


@dataclass
class FakeLidar:
    """One simulated unit. `render` is pure: the same packet numbers give the same bytes.

    `mount`: the sensor's pose in the scene's frame (e.g. an RSU pole in the map frame, tilt
    included); None when the scene is given in the sensor frame.
    """

    model: LidarModel | str
    scene: Scene
    calibration: Calibration | None = None
    rpm: int = 600
    return_mode: ReturnMode = ReturnMode.STRONGEST
    t0: float = DEFAULT_T0
    phase_deg: float = 0.0
    serial: bytes = DEFAULT_SERIAL
    temperature_c: float = 41.5
    # the DIFOP's diagnosis block; None: what the unit's own state says (its rpm, boards near
    # its header temperature, no GPS)
    diagnosis: Diagnosis | None = None
    calendar_tz: str = "UTC"  # RS32: the zone its clock keeps (see timestamps.calendar_zone)
    range_noise_m: float = 0.0
    seed: int = 0
    mount: SensorPose | None = None
    _model: LidarModel = field(init=False, repr=False)
    _calib: Calibration = field(init=False, repr=False)

    def __post_init__(self) -> None:
        self._model = model_by_name(self.model)
        self._calib = (self.calibration or default_calibration(self._model)).check_model(
            self._model
        )

    @property
    def unit(self) -> LidarModel:
        return self._model

    @property
    def angles(self) -> Calibration:
        return self._calib

    @property
    def dual(self) -> bool:
        return self.return_mode is ReturnMode.DUAL

    @property
    def firings_per_packet(self) -> int:
        return self._model.blocks_per_packet // (2 if self.dual else 1)

    @property
    def azimuth_step(self) -> float:
        """True rotation (0.01°) between firings: 19.987 for an RS32 at 600 rpm."""
        return ONE_TURN * self.rpm / 60.0 * self._model.block_period_us * 1e-6

    @property
    def packets_per_revolution(self) -> int:
        return int(np.ceil(ONE_TURN / self.azimuth_step / self.firings_per_packet))

    def packet_time(self, packet: int | np.ndarray) -> np.ndarray:
        """Timestamp (s, whole µs as the wire carries) of each packet's first firing."""
        start = np.asarray(packet) * self.firings_per_packet * self._model.block_period_us
        return np.round(self.t0 * 1e6 + start) * 1e-6

    def revolution(self, index: int = 0) -> np.ndarray:
        """The packets of revolution `index` as a (P, 1248) uint8 array."""
        per = self.packets_per_revolution
        return self.render(index * per, per)

    def ground_truth(self, t: float) -> list[Box]:
        return self.scene.boxes_at(t)

    def render(self, first_packet: int, count: int) -> np.ndarray:
        """Packets first_packet .. first_packet+count-1 as a (count, 1248) uint8 array."""
        model, calib = self._model, self._calib
        fpp = self.firings_per_packet
        packets = np.arange(first_packet, first_packet + count)
        pkt_time = self.packet_time(packets)
        period = model.block_period_us * 1e-6
        fire_time = (pkt_time[:, None] + np.arange(fpp) * period).reshape(-1)
        firing = np.arange(first_packet * fpp, (first_packet + count) * fpp)
        az_true = self.phase_deg * 100.0 + firing * self.azimuth_step
        frac = np.asarray(model.firing_us) / model.block_period_us
        head = Head(turn=np.radians(self.azimuth_step * frac * 0.01),
                    horiz=np.radians(calib.horiz_deg), vert=np.radians(calib.vert_deg),
                    rx=model.rx, rz=model.rz)
        times = fire_time[:, None] + model.firing_offsets_s()
        hits = cast_spinning(self.scene, head, np.radians(az_true * 0.01), times, self.mount)
        returns = [(hits.first, hits.first_surface)]
        if self.dual:
            returns.append((hits.last, hits.last_surface))
        rng = np.random.default_rng([self.seed, first_packet])
        encoded = (self._encode_returns(d, s, rng) for d, s in returns)
        raw, intensity = zip(*encoded, strict=True)
        shape = (count, fpp, model.channels)
        # Dual return: each firing becomes two consecutive blocks with the same azimuth.
        raw_blocks = np.stack([r.reshape(shape) for r in raw], axis=2).reshape(count, -1, shape[2])
        int_blocks = np.stack([i.reshape(shape) for i in intensity], axis=2)
        int_blocks = int_blocks.reshape(raw_blocks.shape)
        azimuth = np.repeat(np.round(az_true).astype(np.int64) % ONE_TURN, len(returns))
        return self._pack(packets, pkt_time, azimuth.reshape(count, -1), raw_blocks, int_blocks)

    def _encode_returns(
        self, dist: np.ndarray, surface: np.ndarray, rng: np.random.Generator
    ) -> tuple[np.ndarray, ...]:
        model = self._model
        if self.range_noise_m > 0:
            dist = dist + rng.normal(0.0, self.range_noise_m, dist.shape)
        ok = np.isfinite(dist) & (dist >= model.min_range) & (dist <= model.max_range)
        raw = np.where(ok, np.round(np.where(ok, dist, 0.0) / DISTANCE_UNIT_M), 0).astype(np.uint16)
        table = np.array([self.scene.intensity_of(label) for label in self.scene.labels()])
        intensity = np.where(ok, table[np.maximum(surface, 0)], 0).astype(np.uint8)
        return raw, intensity

    def _pack(
        self,
        packets: np.ndarray,
        pkt_time: np.ndarray,
        azimuth: np.ndarray,
        raw: np.ndarray,
        intensity: np.ndarray,
    ) -> np.ndarray:
        model = self._model
        rec = np.zeros(packets.size, dtype=msop_dtype(model))
        rec["magic"] = magic_value(model)
        blocks = rec["blocks"]
        blocks["flag"] = block_flag_value(model)
        blocks["azimuth"] = azimuth
        blocks["channels"]["distance"] = raw
        blocks["channels"]["intensity"] = intensity
        us = np.round(pkt_time * 1e6).astype(np.int64)
        rec["temperature"] = encode_temperature(model, self.temperature_c)
        if model.timestamp_kind is TimestampKind.CALENDAR:
            wall = us + _utc_offsets_us(us, calendar_zone(self.calendar_tz))
            rec["calendar"], rec["ms"], rec["us"] = _calendar_fields(wall)
            # bytes 1242-1245 stay zero: reserved, as a real unit leaves them
            rec["tail"] = 0x00FF
        else:
            sec = us // 1_000_000
            rec["sec_hi"], rec["sec_lo"], rec["usec"] = sec >> 32, sec & 0xFFFFFFFF, us % 1_000_000
            if self.dual:
                blocks["return_id"][:, 1::2] = 1
        return rec.view(np.uint8).reshape(packets.size, PACKET_LEN)

    def difop(self) -> bytes:
        """The unit's DIFOP: rpm, return mode, serial and its angle tables."""
        model, calib = self._model, self._calib
        pkt = bytearray(PACKET_LEN)
        pkt[0:8] = DIFOP_MAGIC
        pkt[RPM_OFFSET : RPM_OFFSET + 2] = self.rpm.to_bytes(2, "big")
        pkt[SERIAL_OFFSET : SERIAL_OFFSET + 6] = self.serial
        pkt[RETURN_MODE_OFFSET] = model.return_code(self.return_mode)
        encode_diagnosis(pkt, self.diagnosis or Diagnosis(
            bottom_c=(self.temperature_c, self.temperature_c),
            top_c=(self.temperature_c + 2.0, self.temperature_c + 2.0),
            motor_rpm=float(self.rpm), pps_lock=False, gprmc_lock=False, utc_lock=False,
            compensation_ok=True))
        tables = (
            (model.difop_vert_offset, calib.vert_deg),
            (model.difop_horiz_offset, calib.horiz_deg),
        )
        for offset, angles in tables:
            for i, angle in enumerate(angles):
                value = round(abs(angle) / model.difop_angle_unit_deg)
                entry = bytes([0 if angle >= 0 else 1]) + value.to_bytes(2, "big")
                pkt[offset + 3 * i : offset + 3 * i + 3] = entry
        pkt[1246:1248] = b"\x0f\xf0"
        return bytes(pkt)


def _utc_offsets_us(us: np.ndarray, zone: tzinfo | None) -> np.ndarray:
    """Per instant (epoch µs), the zone's offset from UTC in µs (None: the host's zone)."""
    def offset(t: int) -> int:
        when = datetime.fromtimestamp(t * 1e-6, timezone.utc)
        local = when.astimezone() if zone is None else when.astimezone(zone)
        delta = local.utcoffset()
        return round(delta.total_seconds() * 1e6) if delta is not None else 0

    if us.size == 0:
        return np.zeros(0, dtype=np.int64)
    first, last = offset(int(us[0])), offset(int(us[-1]))
    if first == last:
        return np.full(us.shape, first, dtype=np.int64)
    return np.array([offset(int(t)) for t in us], dtype=np.int64)


def _calendar_fields(us: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """RS32 header fields (year-2000, month, day, h, m, s), ms, us of wall-clock microseconds."""
    stamp = us.astype("datetime64[us]")
    day = stamp.astype("datetime64[D]")
    month = stamp.astype("datetime64[M]")
    year = stamp.astype("datetime64[Y]").astype(np.int64) + 1970
    of_day = (stamp - day).astype(np.int64)
    sec_of_day, sub = np.divmod(of_day, 1_000_000)
    cal = np.stack(
        [
            year - 2000,
            month.astype(np.int64) % 12 + 1,
            (day - month).astype(np.int64) + 1,
            sec_of_day // 3600,
            sec_of_day // 60 % 60,
            sec_of_day % 60,
        ],
        axis=1,
    )
    return cal, sub // 1000, sub % 1000


def render_revolution(
    model: LidarModel | str,
    scene: Scene,
    *,
    revolution: int = 0,
    **options: Any,
) -> np.ndarray:
    """Pure: one revolution of `scene` as (P, 1248) MSOP packets (options as for FakeLidar)."""
    return FakeLidar(model, scene, **options).revolution(revolution)


def ground_truth(scene: Scene, t: float) -> list[Box]:
    """Pure: the scene's boxes at time `t` (what a perfect detector would report)."""
    return scene.boxes_at(t)
