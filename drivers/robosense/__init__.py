"""The RoboSense driver's public API in one import (the modules behind it each do one job)."""

from __future__ import annotations

from smdt.drivers.robosense.calibration import Calibration, load_angle_csv, write_angle_csv
from smdt.drivers.robosense.difop import DifopInfo, decode_difop
from smdt.drivers.robosense.errors import (
    BadBlockFlagError,
    BadFieldError,
    BadMagicError,
    CalibrationError,
    CaptureError,
    LidarError,
    LidarSourceError,
    PacketError,
    WrongLengthError,
)
from smdt.drivers.robosense.frames import FrameAssembler, LidarFrame
from smdt.drivers.robosense.models import (
    MODELS,
    RS32,
    RS80,
    LidarModel,
    ReturnMode,
    detect_model,
    model_by_name,
)
from smdt.drivers.robosense.msop import MsopDecoder, PointBatch, classify, packet_array
from smdt.drivers.robosense.sources.base import (
    FrameCallback,
    LidarSource,
    open_source,
    source_class,
)
from smdt.drivers.robosense.sources.capture import Capture, CaptureReader, UdpPayload, read_capture
from smdt.drivers.robosense.sources.pcap import PcapLidarSource
from smdt.drivers.robosense.sources.udp import UdpLidarSource
from smdt.drivers.robosense.stream import LidarCounters, LidarStream

__all__ = [
    "MODELS", "RS32", "RS80", "BadBlockFlagError", "BadFieldError", "BadMagicError",
    "Calibration", "CalibrationError", "Capture", "CaptureError", "CaptureReader", "DifopInfo",
    "FrameAssembler", "FrameCallback", "LidarCounters", "LidarError", "LidarFrame", "LidarModel",
    "LidarSource", "LidarSourceError", "LidarStream", "MsopDecoder", "PacketError",
    "PcapLidarSource", "PointBatch", "ReturnMode", "UdpLidarSource", "UdpPayload",
    "WrongLengthError", "classify", "decode_difop", "detect_model", "load_angle_csv",
    "model_by_name", "open_source", "packet_array", "read_capture", "source_class",
    "write_angle_csv",
]  # fmt: skip
