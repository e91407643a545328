"""Baseline for `smdt bench lidar`: the textbook per-point decoder (struct.unpack + math).

Same formulas as the vectorized decoder, one channel record at a time, as a first port of the
vendor's C++ loop to Python would be written.
"""

from __future__ import annotations

import math
import struct
from datetime import datetime, timezone

from smdt.drivers.robosense import Calibration
from smdt.drivers.robosense.models import DISTANCE_UNIT_M, ONE_TURN, LidarModel, TimestampKind

Point = tuple[float, float, float, int, int, float]


def _packet_time(pkt: bytes, model: LidarModel) -> float:
    if model.timestamp_kind is TimestampKind.SECONDS_US:
        hi, lo, usec = struct.unpack_from(">HII", pkt, 10)
        return ((hi << 32) | lo) + usec * 1e-6
    yy, mo, dd, hh, mi, ss, ms, us = struct.unpack_from(">6BHH", pkt, 20)
    stamp = datetime(2000 + yy, mo, dd, hh, mi, ss, tzinfo=timezone.utc).timestamp()
    return stamp + ms * 1e-3 + us * 1e-6


def decode_naive(
    packets: list[bytes], model: LidarModel, calib: Calibration, *, rpm: int = 600
) -> list[Point]:
    """(x, y, z, intensity, ring, t) of every in-range point, single return."""
    rings = calib.ring.tolist()
    vert = [math.radians(v) for v in calib.vert_deg.tolist()]
    horiz = [h * 100.0 for h in calib.horiz_deg.tolist()]
    period = model.block_period_us
    nominal = model.nominal_azimuth_step(rpm)
    flag_len = len(model.block_flag)
    points: list[Point] = []
    for pkt in packets:
        if pkt[: len(model.msop_magic)] != model.msop_magic:
            continue
        t0 = _packet_time(pkt, model)
        azimuths = [
            struct.unpack_from(">H", pkt, model.header_len + b * model.block_stride + 2)[0]
            for b in range(model.blocks_per_packet)
        ]
        for b in range(model.blocks_per_packet):
            base = model.header_len + b * model.block_stride
            if pkt[base : base + flag_len] != model.block_flag:
                break
            az = azimuths[b]
            if b + 1 < model.blocks_per_packet:
                diff = (azimuths[b + 1] - az) % ONE_TURN
                diff = nominal if diff > 100 else diff
            else:
                diff = nominal
            for c in range(model.channels):
                raw, intensity = struct.unpack_from(">HB", pkt, base + 4 + 3 * c)
                dist = raw * DISTANCE_UNIT_M
                if not model.min_range <= dist <= model.max_range:
                    continue
                h = az + diff * model.firing_us[c] / period
                hf = math.radians((h + horiz[c]) * 0.01)
                hr = math.radians(h * 0.01)
                cv = math.cos(vert[c])
                x = dist * cv * math.cos(hf) + model.rx * math.cos(hr)
                y = -dist * cv * math.sin(hf) - model.rx * math.sin(hr)
                z = dist * math.sin(vert[c]) + model.rz
                t = t0 + b * period * 1e-6 + model.firing_us[c] * 1e-6
                points.append((x, y, z, intensity, rings[c], t))
    return points
