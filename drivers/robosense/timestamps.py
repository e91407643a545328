"""MSOP packet timestamps: RS32 calendar fields (taken as UTC), RS80 seconds + microseconds."""

from __future__ import annotations

import numpy as np

from smdt.drivers.robosense.layout import PacketView
from smdt.drivers.robosense.models import LidarModel, TimestampKind

_DAYS_IN_MONTH = np.array([0, 31, 29, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31])


def _days_from_civil(year: np.ndarray, month: np.ndarray, day: np.ndarray) -> np.ndarray:
    """Days since 1970-01-01 of a proleptic Gregorian date (H. Hinnant's algorithm)."""
    y = year - (month <= 2)
    era = y // 400
    yoe = y - era * 400
    mp = (month + 9) % 12
    doy = (153 * mp + 2) // 5 + day - 1
    doe = yoe * 365 + yoe // 4 - yoe // 100 + doy
    return era * 146097 + doe - 719468


def _calendar(view: PacketView) -> tuple[np.ndarray, ...]:
    cal = view.header("calendar").astype(np.int64)
    ms, us = view.header("ms").astype(np.int64), view.header("us").astype(np.int64)
    return (*(cal[:, i] for i in range(6)), ms, us)


def timestamps_valid(view: PacketView, model: LidarModel) -> np.ndarray:
    """Per packet: do the timestamp fields hold a real instant?"""
    if model.timestamp_kind is TimestampKind.SECONDS_US:
        return view.header("usec") < 1_000_000
    yy, month, day, hour, minute, second, ms, us = _calendar(view)
    month_ok = (month >= 1) & (month <= 12)
    leap = ((yy % 4) == 0)  # years 2000..2255: 2000 is a leap year, 2100 and 2200 are not
    leap &= (yy != 100) & (yy != 200)
    limit = _DAYS_IN_MONTH[np.where(month_ok, month, 0)] - ((month == 2) & ~leap)
    return (
        month_ok
        & (day >= 1)
        & (day <= limit)
        & (hour < 24)
        & (minute < 60)
        & (second < 60)
        & (ms < 1000)
        & (us < 1000)
    )


def packet_times(view: PacketView, model: LidarModel) -> np.ndarray:
    """Seconds since the epoch (float64) of each packet's first block."""
    if model.timestamp_kind is TimestampKind.SECONDS_US:
        sec = (view.header("sec_hi").astype(np.int64) << 32) | view.header("sec_lo")
        return sec.astype(np.float64) + view.header("usec") * 1e-6
    yy, month, day, hour, minute, second, ms, us = _calendar(view)
    days = _days_from_civil(2000 + yy, month, day)
    whole = days * 86400 + hour * 3600 + minute * 60 + second
    return whole.astype(np.float64) + ms * 1e-3 + us * 1e-6
