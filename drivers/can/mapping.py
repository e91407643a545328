"""SMDT's vehicle signals on a vendor's DBC: which frames to let through the bus filter, how to
read speed, gear, autonomy and override from them, and how to write the mode frame.

Built from the deployment (`cavs[].can.signals`, `cavs[].can.frames`) and the DBC loaded with
cantools; every name is checked against the DBC when built, so a mapping that does not fit the
vendor's file fails at start with the field and the file named. Pure: bytes in, values out.
Multiplexed frames are decoded by cantools; a mapped signal absent from a frame's decoded
page (another multiplexer value) simply is not in that frame.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from cantools.database.can import Database, Message

from smdt.config import CanConfig, CanFrameIntegrity, CanSignalRef
from smdt.drivers.can.integrity import Counter, CounterTrack, checksum
from smdt.errors import SmdtError

INPUTS = ("speed", "speed_valid", "gear", "autonomy", "driver_override")
OUTPUTS = ("mode", "standalone", "link_up", "route_version")


class MappingError(SmdtError, ValueError):
    """The deployment's CAN mapping names a frame or signal the DBC does not have."""


class IntegrityError(ValueError):
    """A frame failed its integrity check; `reason` is the counter name it is counted under."""

    def __init__(self, reason: str, detail: str) -> None:
        super().__init__(detail)
        self.reason = reason


@dataclass
class _Frame:
    message: Message
    integrity: CanFrameIntegrity | None
    counter: CounterTrack | None = None
    checksum_byte: int | None = None


@dataclass
class VehicleMap:
    """The checked mapping; `read` turns frames into SMDT values, `mode_frame` writes one."""

    db: Database
    signals: dict[str, CanSignalRef]
    frames: dict[int, _Frame] = field(default_factory=dict)
    output: _Frame | None = None

    @classmethod
    def build(cls, cfg: CanConfig, db: Database, dbc: Path | str = "") -> VehicleMap:
        where = f"{dbc or cfg.dbc}"
        refs = {name: getattr(cfg.signals, name) for name in (*INPUTS, *OUTPUTS)}
        refs = {name: ref for name, ref in refs.items() if ref is not None}
        out = cls(db=db, signals=refs)
        for name, ref in refs.items():
            message = _message(db, ref.frame, f"can.signals.{name}.frame", where)
            if ref.signal not in {s.name for s in message.signals}:
                raise MappingError(f"can.signals.{name}.signal: frame {ref.frame} of {where} "
                                   f"has no signal {ref.signal!r}")
            entry = _entry(message, cfg.frames.get(ref.frame), where)
            if name in OUTPUTS:
                out.output = entry
            else:
                out.frames.setdefault(message.frame_id, entry)
        for frame in cfg.frames:
            _message(db, frame, f"can.frames.{frame}", where)
        return out

    def filters(self) -> list[dict[str, Any]]:
        """python-can `can_filters`: only the frames SMDT reads (exact id match)."""
        return [{"can_id": f.message.frame_id,
                 "can_mask": 0x1FFFFFFF if f.message.is_extended_frame else 0x7FF,
                 "extended": f.message.is_extended_frame} for f in self.frames.values()]

    def read(self, frame_id: int, data: bytes) -> dict[str, Any]:
        """SMDT's values in one received frame (only those it carries). Raises IntegrityError
        on a bad checksum or a repeated counter, and cantools' errors on undecodable bytes."""
        return decode(self.frames[frame_id], self.signals, data, INPUTS)

    def read_mode(self, data: bytes) -> dict[str, Any]:
        """The mode frame as the vehicle reads it (checked as strictly as SMDT checks its own)."""
        assert self.output is not None
        return decode(self.output, self.signals, data, OUTPUTS)

    def mode_frame(self, values: dict[str, Any], counter: int) -> tuple[int, bytes, bool]:
        """(id, data, extended) of the mode output; VALUES by SMDT name (mode by its name)."""
        assert self.output is not None
        return encode(self.output, self.signals, values, counter)

    def reads(self, frame_id: int) -> bool:
        return frame_id in self.frames


def decode(entry: _Frame, signals: dict[str, CanSignalRef], data: bytes,
           names: tuple[str, ...]) -> dict[str, Any]:
    """The SMDT values NAMES that one frame carries, after its integrity check."""
    _check(entry, data)
    raw = entry.message.decode(data, decode_choices=False)
    return {name: _to_smdt(ref, entry.message, raw[ref.signal])
            for name, ref in signals.items()
            if name in names and ref.frame == entry.message.name and ref.signal in raw}


def encode(entry: _Frame, signals: dict[str, CanSignalRef], values: dict[str, Any],
           counter: int) -> tuple[int, bytes, bool]:
    """One frame with VALUES (SMDT names) in it, its counter and its checksum filled in."""
    message = entry.message
    raw: dict[str, float] = {s.name: (s.initial or 0) for s in message.signals}
    for name, value in values.items():
        ref = signals[name]
        if ref.frame == message.name:
            raw[ref.signal] = _from_smdt(ref, message, value)
    integrity = entry.integrity
    if integrity is not None and integrity.counter is not None:
        bits = message.get_signal_by_name(integrity.counter).length
        raw[integrity.counter] = counter % (1 << bits)
    data = bytearray(message.encode(raw, strict=False))
    if integrity is not None and entry.checksum_byte is not None:
        data[entry.checksum_byte] = checksum(integrity.algorithm, bytes(data),
                                             entry.checksum_byte)
    return message.frame_id, bytes(data), message.is_extended_frame


def frame_of(vehicle_map: VehicleMap, name: str) -> _Frame:
    """The frame entry that carries SMDT signal NAME (the fake ECU writes through it)."""
    ref = vehicle_map.signals[name]
    if vehicle_map.output is not None and vehicle_map.output.message.name == ref.frame:
        return vehicle_map.output
    return next(f for f in vehicle_map.frames.values() if f.message.name == ref.frame)


def _message(db: Database, name: str, key: str, where: str) -> Message:
    try:
        return db.get_message_by_name(name)
    except KeyError:
        raise MappingError(f"{key}: {where} has no frame {name!r}") from None


def _entry(message: Message, integrity: CanFrameIntegrity | None, where: str) -> _Frame:
    entry = _Frame(message=message, integrity=integrity)
    if integrity is None:
        return entry
    names = {s.name: s for s in message.signals}
    if integrity.counter is not None:
        if integrity.counter not in names:
            raise MappingError(f"can.frames.{message.name}.counter: no signal "
                               f"{integrity.counter!r} in {where}")
        entry.counter = CounterTrack(modulo=1 << names[integrity.counter].length)
    if integrity.checksum is not None:
        sig = names.get(integrity.checksum)
        if sig is None:
            raise MappingError(f"can.frames.{message.name}.checksum: no signal "
                               f"{integrity.checksum!r} in {where}")
        if sig.length != 8 or sig.start % 8 != (7 if sig.byte_order == "big_endian" else 0):
            raise MappingError(f"can.frames.{message.name}.checksum: {sig.name} must be one "
                               "whole byte of the frame")
        entry.checksum_byte = sig.start // 8
    return entry


def _check(entry: _Frame, data: bytes) -> None:
    integrity = entry.integrity
    if integrity is None:
        return
    if entry.checksum_byte is not None:
        if len(data) <= entry.checksum_byte:
            raise IntegrityError("short", f"{entry.message.name}: {len(data)} bytes")
        want = checksum(integrity.algorithm, data, entry.checksum_byte)
        if data[entry.checksum_byte] != want:
            raise IntegrityError("checksum", f"{entry.message.name}: checksum "
                                f"{data[entry.checksum_byte]:#04x}, computed {want:#04x}")
    if entry.counter is not None and integrity.counter is not None:
        raw = entry.message.decode(data, decode_choices=False, scaling=False)
        if entry.counter.step(int(raw[integrity.counter])) is Counter.REPEATED:
            raise IntegrityError("counter", f"{entry.message.name}: counter "
                                f"{int(raw[integrity.counter])} repeated (stale frame)")


def _to_smdt(ref: CanSignalRef, message: Message, value: float) -> Any:
    if ref.values is not None:
        code = int(value)
        return next((n for n, codes in ref.values.items() if code in codes), str(code))
    choices = message.get_signal_by_name(ref.signal).choices
    if choices:
        return str(choices.get(int(value), int(value)))
    return float(value) * ref.scale + ref.offset


def _from_smdt(ref: CanSignalRef, message: Message, value: Any) -> float:
    if ref.values is not None:
        if value not in ref.values:
            raise ValueError(f"no code for {value!r} in can.signals values of {ref.signal}")
        return ref.values[value][0]
    if isinstance(value, str):
        choices = message.get_signal_by_name(ref.signal).choices or {}
        code = next((c for c, n in choices.items() if str(n) == value), None)
        if code is None:
            raise ValueError(f"{ref.signal} of {message.name} has no value named {value!r}")
        return code
    if isinstance(value, bool):
        return int(value)
    return (float(value) - ref.offset) / ref.scale
