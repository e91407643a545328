"""Read RoboSense captures (pcap or pcapng, via dpkt): UDP payloads over IPv4, split by port."""

from __future__ import annotations

import struct
from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import BinaryIO

import dpkt

from smdt.drivers.robosense.errors import CaptureError
from smdt.drivers.robosense.models import DIFOP_PORT, MSOP_PORT

_RAW_IP_LINKTYPES = {12, 14, 101}  # DLT_RAW on various systems, LINKTYPE_RAW
_PARSE_ERRORS = (dpkt.UnpackError, dpkt.NeedData, struct.error, ValueError, IndexError)


@dataclass(frozen=True)
class UdpPayload:
    """One UDP datagram of a capture: capture time (s), ports and payload bytes."""

    ts: float
    src_port: int
    dst_port: int
    data: bytes


@dataclass
class Capture:
    """A capture split by destination port; `skipped` counts frames that were not IPv4/UDP."""

    path: str
    msop: list[UdpPayload] = field(default_factory=list)
    difop: list[UdpPayload] = field(default_factory=list)
    other_udp: int = 0
    skipped: int = 0
    truncated: bool = False


def _ip_of(linktype: int, frame: bytes) -> dpkt.ip.IP | None:
    if linktype == dpkt.pcap.DLT_EN10MB:
        packet = dpkt.ethernet.Ethernet(frame).data
    elif linktype == dpkt.pcap.DLT_LINUX_SLL:
        packet = dpkt.sll.SLL(frame).data
    elif linktype in {dpkt.pcap.DLT_NULL, dpkt.pcap.DLT_LOOP}:
        packet = dpkt.loopback.Loopback(frame).data
    elif linktype in _RAW_IP_LINKTYPES:
        packet = dpkt.ip.IP(frame)
    else:
        return None
    return packet if isinstance(packet, dpkt.ip.IP) else None


def _open_reader(path: str, fileobj: BinaryIO) -> dpkt.pcap.Reader:
    try:
        return dpkt.pcap.UniversalReader(fileobj)
    except _PARSE_ERRORS as err:
        raise CaptureError(path, f"not a pcap or pcapng capture ({err})") from err


class CaptureReader:
    """Iterate the UDP datagrams of a capture; `skipped`/`truncated` are known after iterating."""

    def __init__(self, path: str | Path) -> None:
        self.path = str(path)
        try:
            self._file: BinaryIO = open(path, "rb")  # noqa: SIM115 - closed by close()/__iter__
        except OSError as err:
            raise CaptureError(self.path, f"cannot open capture: {err.strerror or err}") from err
        try:
            self._reader = _open_reader(self.path, self._file)
            self._linktype = int(self._reader.datalink())
        except BaseException:
            self._file.close()
            raise
        self.skipped = 0
        self.truncated = False

    def close(self) -> None:
        self._file.close()

    def __iter__(self) -> Iterator[UdpPayload]:
        try:
            frames = iter(self._reader)
            while True:
                try:
                    ts, frame = next(frames)
                except StopIteration:
                    return
                except _PARSE_ERRORS:  # a record header cut short: the capture ends here
                    self.truncated = True
                    return
                payload = self._udp_of(float(ts), bytes(frame))
                if payload is None:
                    self.skipped += 1
                else:
                    yield payload
        finally:
            self.close()

    def _udp_of(self, ts: float, frame: bytes) -> UdpPayload | None:
        try:
            ip = _ip_of(self._linktype, frame)
            if ip is None or ip.p != dpkt.ip.IP_PROTO_UDP or ip.offset != 0 or ip.mf:
                return None
            udp = ip.data
            if not isinstance(udp, dpkt.udp.UDP):
                return None
            return UdpPayload(ts, int(udp.sport), int(udp.dport), bytes(udp.data))
        except _PARSE_ERRORS:
            return None


def read_capture(
    path: str | Path, *, msop_port: int = MSOP_PORT, difop_port: int = DIFOP_PORT
) -> Capture:
    """All MSOP and DIFOP datagrams of a capture (by destination port), in capture order."""
    reader = CaptureReader(path)
    capture = Capture(path=str(path))
    for payload in reader:
        if payload.dst_port == msop_port:
            capture.msop.append(payload)
        elif payload.dst_port == difop_port:
            capture.difop.append(payload)
        else:
            capture.other_udp += 1
    capture.skipped, capture.truncated = reader.skipped, reader.truncated
    return capture
