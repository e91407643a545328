"""`smdt lidar decode|info CAPTURE`: decode RoboSense captures to frames, or say what DIFOP says."""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from smdt.drivers.robosense.calibration import Calibration, load_angle_csv
from smdt.drivers.robosense.difop import DifopInfo, decode_difop
from smdt.drivers.robosense.errors import CaptureError, LidarError, PacketError
from smdt.drivers.robosense.frames import LidarFrame
from smdt.drivers.robosense.models import (
    DIFOP_PORT,
    MODELS,
    MSOP_PORT,
    RS32,
    LidarModel,
    ReturnMode,
    detect_model,
    model_by_name,
    models_with_magic,
)
from smdt.drivers.robosense.msop import check_range
from smdt.drivers.robosense.sources.capture import Capture, read_capture
from smdt.drivers.robosense.stream import LidarStream
from smdt.drivers.robosense.timestamps import calendar_zone

DECODE_BATCH = 2048
_POINT_FIELDS = ("x", "y", "z", "intensity", "ring", "t")
_DROP_COUNTERS = ("wrong_length", "bad_magic", "bad_block_flag", "bad_field", "out_of_order")


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="smdt lidar", description=__doc__)
    sub = parser.add_subparsers(dest="command", required=True)
    common = argparse.ArgumentParser(add_help=False)
    common.add_argument("capture", help="pcap or pcapng capture of the unit's UDP traffic")
    common.add_argument("--model", choices=sorted(MODELS), type=str.upper,
                        help="RS32 or RS80 (needed: the MSOP magic bytes are shared with "
                             "other models)")  # fmt: skip
    common.add_argument("--msop-port", type=int, default=MSOP_PORT)
    common.add_argument("--difop-port", type=int, default=DIFOP_PORT)
    dec = sub.add_parser("decode", parents=[common], help="decode the capture into frames (npz)")
    dec.add_argument("--angles", help="per-unit angle CSV (vert_deg,horiz_deg per line)")
    dec.add_argument("--min-range", type=float, help="drop points nearer than this (m)")
    dec.add_argument("--max-range", type=float, help="drop points farther than this (m)")
    modes = [m.value for m in ReturnMode if m is not ReturnMode.OTHER]
    dec.add_argument(
        "--return-mode", choices=modes, help="override the DIFOP's (dual needs it without DIFOP)"
    )
    dec.add_argument("--split-deg", type=float, default=0.0, help="frame split azimuth (deg)")
    dec.add_argument("--calendar-tz", default="UTC",
                     help="zone of the RS32 calendar timestamps: UTC, local or an IANA name")
    dec.add_argument("--out", required=True, help="output .npz of points and frame indices")
    sub.add_parser("info", parents=[common], help="print the DIFOP's rpm, mode, serial, angles")
    return parser


def _magic_of(capture: Capture) -> tuple[str, ...]:
    for payload in capture.msop[:16]:
        names = models_with_magic(payload.data)
        if names:
            return names
    return ()


def _unknown_model(capture: Capture) -> str:
    names = _magic_of(capture)
    if not names:
        return "unknown model: no MSOP packet starts with a RoboSense magic"
    return f"unknown model: its MSOP magic is sent by {', '.join(names)}; pass --model"


def _model_of(capture: Capture, name: str | None) -> LidarModel:
    """The model named on the command line, else one the magic bytes prove (never a guess)."""
    if name:
        return model_by_name(name)
    for payload in capture.msop[:16]:
        model = detect_model(payload.data)
        if model is not None:
            return model
    raise CaptureError(capture.path, _unknown_model(capture))


def _difops(capture: Capture, model: LidarModel) -> tuple[list[DifopInfo], int]:
    infos: list[DifopInfo] = []
    bad = 0
    for payload in capture.difop:
        try:
            infos.append(decode_difop(payload.data, model))
        except PacketError:
            bad += 1
    return infos, bad


def _first_valid(infos: list[DifopInfo]) -> DifopInfo | None:
    return next((info for info in infos if info.calibration is not None), None)


def decode(args: argparse.Namespace) -> int:
    capture = read_capture(args.capture, msop_port=args.msop_port, difop_port=args.difop_port)
    if not capture.msop:
        raise CaptureError(args.capture, f"no UDP packets to MSOP port {args.msop_port}")
    model = _model_of(capture, args.model)
    infos, _ = _difops(capture, model)
    difop = _first_valid(infos) or (infos[0] if infos else None)
    calib: Calibration | None = load_angle_csv(args.angles, model) if args.angles else None
    if calib is None:
        calib = difop.calibration if difop else None
    if calib is None:
        why = "no DIFOP packet" if not infos else "no DIFOP with valid angle tables"
        raise CaptureError(args.capture, f"{why} on port {args.difop_port}; pass --angles FILE.csv")
    mode = ReturnMode(args.return_mode) if args.return_mode else None
    stream = LidarStream(
        model,
        calibration=calib,
        return_mode=mode or (difop.return_mode if difop else ReturnMode.STRONGEST),
        rpm=difop.rpm if difop else 600,
        min_range=args.min_range,
        max_range=args.max_range,
        split_deg=args.split_deg,
        calendar_tz=args.calendar_tz,
    )
    frames: list[LidarFrame] = []
    rows = [p.data for p in capture.msop]
    for start in range(0, len(rows), DECODE_BATCH):
        frames += stream.feed_msop(rows[start : start + DECODE_BATCH])
    frames += stream.flush()
    _save(args.out, frames, model)
    _print_frames(args.capture, model, frames, stream)
    return 0


def _save(out: str, frames: list[LidarFrame], model: LidarModel) -> None:
    columns: dict[str, Any] = {
        name: np.concatenate([getattr(f, name) for f in frames]) if frames else np.zeros(0)
        for name in _POINT_FIELDS
    }
    columns["frame"] = np.repeat(np.arange(len(frames), dtype=np.int32), [len(f) for f in frames])
    try:
        np.savez_compressed(
            out,
            **columns,
            frame_stamp=np.array([f.stamp for f in frames], dtype=np.float64),
            frame_complete=np.array([f.complete for f in frames], dtype=bool),
            model=np.array(model.name),
        )
    except OSError as err:
        raise LidarError(f"{out}: cannot write frames: {err.strerror or err}") from err


def _print_frames(
    path: str, model: LidarModel, frames: list[LidarFrame], stream: LidarStream
) -> None:
    print(f"{path}: {model.name}, {len(frames)} frames, {stream.counters.points} points")
    for i, frame in enumerate(frames):
        kind = "complete" if frame.complete else "partial"
        print(f"  frame {i}: {len(frame)} points, stamp {frame.stamp:.6f}, {kind}")
    counts = stream.counters.as_dict()
    bad = {k: counts[k] for k in _DROP_COUNTERS if counts[k]}
    if bad:
        print("  dropped: " + ", ".join(f"{k} {v}" for k, v in bad.items()))


def info(args: argparse.Namespace) -> int:
    capture = read_capture(args.capture, msop_port=args.msop_port, difop_port=args.difop_port)
    try:
        model: LidarModel | None = _model_of(capture, args.model)
    except CaptureError:
        model = None
    print(f"{args.capture}: {model.name if model else _unknown_model(capture)}")
    span = capture.msop[-1].ts - capture.msop[0].ts if len(capture.msop) > 1 else 0.0
    rate = f", {(len(capture.msop) - 1) / span:.0f} packets/s" if span > 0 else ""
    print(f"  MSOP: {len(capture.msop)} packets on port {args.msop_port}{rate}")
    infos, bad = _difops(capture, model or RS32)  # the header fields are every model's
    print(f"  DIFOP: {len(capture.difop)} packets on port {args.difop_port}"
          + (f" ({bad} undecodable)" if bad else ""))  # fmt: skip
    if capture.truncated:
        print("  capture is truncated (last record cut short)")
    if not infos:
        raise CaptureError(args.capture, f"no decodable DIFOP packet on port {args.difop_port}")
    difop = _first_valid(infos) or infos[0]
    print(f"  serial: {difop.serial}")
    print(f"  rpm: {difop.rpm} ({difop.rpm / 60:.0f} Hz)")
    if model is None:  # the code's meaning and the tables' layout depend on the model
        print(f"  return mode: 0x{difop.return_code:02X}")
        print("  angle tables: not read (pass --model)")
        return 0
    print(f"  return mode: {difop.return_mode.value} (0x{difop.return_code:02X})")
    diag = infos[-1].diagnosis  # the state: the latest one
    locks = [name for name, on in (("PPS", diag.pps_lock), ("GPRMC", diag.gprmc_lock),
                                   ("UTC", diag.utc_lock)) if on]
    print(f"  boards: bottom {diag.bottom_board_c:.1f} °C, top {diag.top_board_c:.1f} °C"
          f"{'' if diag.compensation_ok else ' (temperature compensation abnormal)'}")
    print(f"  motor: {diag.motor_rpm:.1f} rpm; time lock: {', '.join(locks) or 'none'}")
    for name, table, problem in (
        ("vertical", difop.vert_deg, difop.vert_problem),
        ("horizontal", difop.horiz_deg, difop.horiz_problem),
    ):
        if table is None:
            print(f"  {name} angles: invalid ({problem})")
        else:
            print(f"  {name} angles: {table.size} found, {table.min():.3f}..{table.max():.3f} deg")
    valid = sum(1 for i in infos if i.calibration is not None)
    print(f"  DIFOPs with valid angle tables: {valid} of {len(infos)}")
    return 0


def main(argv: Sequence[str]) -> int:
    parser = _parser()
    args = parser.parse_args(list(argv))
    if args.command == "decode":
        try:
            check_range(model_by_name(args.model or "RS32"), args.min_range, args.max_range)
        except ValueError as err:
            parser.error(str(err))
        try:
            calendar_zone(args.calendar_tz)
        except ValueError as err:
            parser.error(f"--calendar-tz: {err}")
        if Path(args.out).suffix != ".npz":
            parser.error(f"--out {args.out}: expected a .npz file name")
        return decode(args)
    return info(args)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
