"""Read RoboSense captures (pcap or pcapng, via dpkt): UDP payloads over IPv4/IPv6, split by port.

Captures as people make them: `tcpdump -i any` writes LINKTYPE_LINUX_SLL2 (276; SLL, 113, before
libpcap 1.10), a switch port mirror gives Ethernet with 802.1Q or QinQ (802.1ad) tags, tunnels
and some tools write raw IP (101, or 228/229 for IPv4/IPv6). rs_driver's `input_pcap.hpp` cuts a
fixed Ethernet (+ one VLAN) header off every frame; here each link type is parsed by its own
header (tcpdump.org/linktypes.html), and a link type this reader does not know is an error that
names it, never a silent skip of every frame.
"""

from __future__ import annotations

import socket
import struct
from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import BinaryIO

import dpkt

from smdt.drivers.robosense.errors import CaptureError
from smdt.drivers.robosense.models import DIFOP_PORT, MSOP_PORT

LINKTYPE_LINUX_SLL2 = 276
LINKTYPE_IPV4 = 228
LINKTYPE_IPV6 = 229
# link type -> name, for the ones this reader decodes (tcpdump.org/linktypes.html)
LINK_TYPES: dict[int, str] = {
    0: "NULL", 1: "ETHERNET", 12: "RAW (OpenBSD DLT 12)", 14: "RAW (DLT 14)", 101: "RAW",
    108: "LOOP", 113: "LINUX_SLL", LINKTYPE_IPV4: "IPV4", LINKTYPE_IPV6: "IPV6",
    LINKTYPE_LINUX_SLL2: "LINUX_SLL2",
}  # fmt: skip
_RAW_IP_LINKTYPES = {12, 14, 101}  # DLT_RAW on various systems, LINKTYPE_RAW: v4 or v6
_PARSE_ERRORS = (dpkt.UnpackError, dpkt.NeedData, struct.error, ValueError, IndexError)


@dataclass(frozen=True)
class UdpPayload:
    """One UDP datagram of a capture: capture time (s), ports and payload bytes."""

    ts: float
    src_port: int
    dst_port: int
    data: bytes
    src: str = ""  # the sender's IP address


@dataclass
class Capture:
    """A capture split by destination port; `skipped` counts frames that were not IPv4/UDP."""

    path: str
    linktype: int = 1
    msop: list[UdpPayload] = field(default_factory=list)
    difop: list[UdpPayload] = field(default_factory=list)
    other_udp: int = 0
    skipped: int = 0
    truncated: bool = False


def _raw_ip(frame: bytes) -> dpkt.Packet:
    """An IPv4 or IPv6 packet by its version nibble (raw-IP link types carry either)."""
    if frame and frame[0] >> 4 == 6:
        return dpkt.ip6.IP6(frame)
    return dpkt.ip.IP(frame)


def _ip_of(linktype: int, frame: bytes) -> dpkt.Packet | None:
    """The IP packet inside one link-layer frame, or None when it carries something else.
    Ethernet frames may carry 802.1Q / 802.1ad (QinQ) tags: dpkt's Ethernet strips them."""
    if linktype == dpkt.pcap.DLT_EN10MB:
        packet = dpkt.ethernet.Ethernet(frame).data
    elif linktype == dpkt.pcap.DLT_LINUX_SLL:
        packet = dpkt.sll.SLL(frame).data
    elif linktype == LINKTYPE_LINUX_SLL2:
        packet = dpkt.sll2.SLL2(frame).data
    elif linktype in {dpkt.pcap.DLT_NULL, dpkt.pcap.DLT_LOOP}:
        packet = dpkt.loopback.Loopback(frame).data
    elif linktype in _RAW_IP_LINKTYPES:
        packet = _raw_ip(frame)
    elif linktype == LINKTYPE_IPV4:
        packet = dpkt.ip.IP(frame)
    elif linktype == LINKTYPE_IPV6:
        packet = dpkt.ip6.IP6(frame)
    else:  # checked when the capture is opened
        raise AssertionError(f"link type {linktype} not checked")
    return packet if isinstance(packet, (dpkt.ip.IP, dpkt.ip6.IP6)) else None


def _udp_in(ip: dpkt.Packet) -> dpkt.udp.UDP | None:
    """The whole UDP datagram an IP packet holds; None for other protocols and fragments."""
    if isinstance(ip, dpkt.ip.IP):
        if ip.p != dpkt.ip.IP_PROTO_UDP or ip.offset != 0 or ip.mf:
            return None
    elif ip.nxt != dpkt.ip.IP_PROTO_UDP:  # IPv6 with extension headers (fragments) too
        return None
    udp = ip.data
    return udp if isinstance(udp, dpkt.udp.UDP) else None


def link_type_name(linktype: int) -> str:
    return LINK_TYPES.get(linktype, "unsupported")


_PCAPNG_SHB = 0x0A0D0D0A
_PCAPNG_IDB = 0x00000001


def pcapng_link_types(fileobj: BinaryIO) -> list[int]:
    """The link type of every interface of a pcapng file, in order ([] for a classic pcap).
    dpkt's reader takes the first interface's for every packet, so a file whose interfaces
    differ must be refused rather than misread."""
    start = fileobj.tell()
    try:
        head = fileobj.read(12)
        if len(head) < 12 or struct.unpack("<I", head[:4])[0] != _PCAPNG_SHB:
            return []
        order = "<" if head[8:12] == b"\x4d\x3c\x2b\x1a" else ">"
        fileobj.seek(start)
        types: list[int] = []
        while len(block := fileobj.read(8)) == 8:
            kind, length = struct.unpack(order + "II", block)
            if length < 12:
                break  # damaged: the packet reader reports it as truncated
            if kind == _PCAPNG_IDB:
                body = fileobj.read(4)
                if len(body) < 4:
                    break
                types.append(struct.unpack(order + "H", body[:2])[0])
                fileobj.seek(length - 12, 1)
            else:
                fileobj.seek(length - 8, 1)
        return types
    finally:
        fileobj.seek(start)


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
            self._file.seek(0)
            kinds = sorted(set(pcapng_link_types(self._file)))
            self._reader = _open_reader(self.path, self._file)  # from the start again
            if len(kinds) > 1:
                raise CaptureError(
                    self.path, f"pcapng interfaces have different link types {kinds}; capture "
                    "one interface (or -i any), or split it by interface first",
                )  # fmt: skip
            if self._linktype not in LINK_TYPES:
                known = ", ".join(f"{n} ({t})" for t, n in sorted(LINK_TYPES.items()))
                raise CaptureError(
                    self.path, f"link type {self._linktype} is not supported; this reader "
                    f"decodes {known}",
                )  # fmt: skip
        except BaseException:
            self._file.close()
            raise
        self.skipped = 0
        self.truncated = False

    @property
    def linktype(self) -> int:
        return self._linktype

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
            udp = _udp_in(ip) if ip is not None else None
            if udp is None:
                return None
            src = socket.inet_ntop(
                socket.AF_INET6 if isinstance(ip, dpkt.ip6.IP6) else socket.AF_INET, ip.src
            )
            return UdpPayload(ts, int(udp.sport), int(udp.dport), bytes(udp.data), src)
        except _PARSE_ERRORS:
            return None


def read_capture(
    path: str | Path, *, msop_port: int = MSOP_PORT, difop_port: int = DIFOP_PORT
) -> Capture:
    """All MSOP and DIFOP datagrams of a capture (by destination port), in capture order."""
    reader = CaptureReader(path)
    capture = Capture(path=str(path), linktype=reader.linktype)
    for payload in reader:
        if payload.dst_port == msop_port:
            capture.msop.append(payload)
        elif payload.dst_port == difop_port:
            capture.difop.append(payload)
        else:
            capture.other_udp += 1
    capture.skipped, capture.truncated = reader.skipped, reader.truncated
    return capture
