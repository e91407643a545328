"""Captures as people make them, built byte by byte from the link-layer specifications
(tcpdump.org/linktypes.html, IEEE 802.1Q/802.1ad, RFC 791/768/8200, the pcap and pcapng formats):
every supported link type yields the same UDP payloads; an unknown one is an error naming it."""

from __future__ import annotations

import struct
from pathlib import Path

import numpy as np
import pytest

from smdt.drivers.robosense import CaptureError, LidarStream, read_capture
from smdt.drivers.robosense.cli import main as lidar_main
from smdt.drivers.robosense.models import RS32
from smdt.fakes.lidar.scene import Scene
from smdt.fakes.lidar.unit import FakeLidar

LIDAR = bytes([192, 168, 1, 200])
HOST = bytes([192, 168, 1, 102])
LIDAR6 = bytes.fromhex("fd000000000000000000000000000200")
HOST6 = bytes.fromhex("fd000000000000000000000000000102")
MAC_LIDAR = bytes.fromhex("406234000001")
MAC_HOST = bytes.fromhex("0a0b0c0d0e0f")


def ipv4_checksum(header: bytes) -> int:
    total = sum(struct.unpack(f">{len(header) // 2}H", header))
    while total >> 16:
        total = (total & 0xFFFF) + (total >> 16)
    return ~total & 0xFFFF


def udp(sport: int, dport: int, payload: bytes) -> bytes:
    return struct.pack(">HHHH", sport, dport, 8 + len(payload), 0) + payload  # checksum 0: none


def ipv4(payload: bytes, src: bytes = LIDAR, dst: bytes = HOST) -> bytes:
    header = struct.pack(">BBHHHBBH4s4s", 0x45, 0, 20 + len(payload), 1, 0x4000, 64, 17, 0,
                         src, dst)  # fmt: skip
    return header[:10] + struct.pack(">H", ipv4_checksum(header)) + header[12:] + payload


def ipv6(payload: bytes) -> bytes:
    return struct.pack(">IHBB16s16s", 6 << 28, len(payload), 17, 64, LIDAR6, HOST6) + payload


def ethernet(payload: bytes, *tags: tuple[int, int], ethertype: int = 0x0800) -> bytes:
    """Ethernet II; each tag is (TPID, VLAN id): 0x88A8 outer + 0x8100 inner is QinQ."""
    out = MAC_HOST + MAC_LIDAR
    for tpid, vid in tags:
        out += struct.pack(">HH", tpid, vid & 0x0FFF)
    return out + struct.pack(">H", ethertype) + payload


def sll(payload: bytes) -> bytes:
    # packet type 0 (to us), ARPHRD_ETHER, address length 6, address padded to 8, protocol
    return struct.pack(">HHH8sH", 0, 1, 6, MAC_LIDAR, 0x0800) + payload


def sll2(payload: bytes) -> bytes:
    # protocol, reserved, interface index, ARPHRD_ETHER, packet type, address length, address
    return struct.pack(">HHiHBB8s", 0x0800, 0, 3, 1, 0, 6, MAC_LIDAR) + payload


def pcap(linktype: int, frames: list[tuple[float, bytes]]) -> bytes:
    out = struct.pack("<IHHiIII", 0xA1B2C3D4, 2, 4, 0, 0, 65535, linktype)
    for ts, frame in frames:
        sec, usec = int(ts), round((ts - int(ts)) * 1e6)
        out += struct.pack("<IIII", sec, usec, len(frame), len(frame)) + frame
    return out


def _block(kind: int, body: bytes) -> bytes:
    body += b"\0" * (-len(body) % 4)
    length = 12 + len(body)
    return struct.pack("<II", kind, length) + body + struct.pack("<I", length)


def pcapng(linktype: int, frames: list[tuple[float, bytes]]) -> bytes:
    """Section header, one interface (µs timestamps), enhanced packet blocks."""
    out = _block(0x0A0D0D0A, struct.pack("<IHHq", 0x1A2B3C4D, 1, 0, -1))
    out += _block(0x00000001, struct.pack("<HHI", linktype, 0, 65535))
    for ts, frame in frames:
        us = round(ts * 1e6)
        head = struct.pack("<IIIII", 0, us >> 32, us & 0xFFFFFFFF, len(frame), len(frame))
        out += _block(0x00000006, head + frame)
    return out


@pytest.fixture(scope="module")
def unit() -> tuple[FakeLidar, list[tuple[float, str, bytes]]]:
    """A DIFOP, then the MSOP of one revolution, as (time, port kind, payload)."""
    fake = FakeLidar(RS32, Scene(ground_z=-1.8))
    msop = fake.revolution(0)
    times = fake.packet_time(np.arange(len(msop))).tolist()
    items = [(times[0], "difop", fake.difop())]
    items += [(t, "msop", row.tobytes()) for t, row in zip(times, msop, strict=True)]
    return fake, items


PORTS = {"msop": 6699, "difop": 7788}
LINKS = {
    "ethernet": (1, lambda p: ethernet(ipv4(p))),
    "ethernet 802.1Q": (1, lambda p: ethernet(ipv4(p), (0x8100, 20))),
    "ethernet QinQ 802.1ad": (1, lambda p: ethernet(ipv4(p), (0x88A8, 100), (0x8100, 20))),
    "ethernet IPv6": (1, lambda p: ethernet(ipv6(p), ethertype=0x86DD)),
    "linux SLL (113)": (113, lambda p: sll(ipv4(p))),
    "linux SLL2 (276, tcpdump -i any)": (276, lambda p: sll2(ipv4(p))),
    "raw IP (101)": (101, ipv4),
    "raw IPv6 (101)": (101, ipv6),
    "IPv4 (228)": (228, ipv4),
    "IPv6 (229)": (229, ipv6),
}


def write(path: Path, linktype: int, frames: list[tuple[float, bytes]], ng: bool) -> Path:
    path.write_bytes((pcapng if ng else pcap)(linktype, frames))
    return path


@pytest.mark.parametrize("ng", [False, True], ids=["pcap", "pcapng"])
@pytest.mark.parametrize("link", list(LINKS))
def test_every_link_type_decodes_to_the_same_frames(tmp_path, unit, link, ng) -> None:
    _fake, items = unit
    linktype, wrap = LINKS[link]
    frames = [(t, wrap(udp(PORTS[k], PORTS[k], data))) for t, k, data in items]
    frames.insert(1, (items[0][0], wrap(udp(5353, 5353, b"mdns"))))  # other UDP: counted
    cap = read_capture(write(tmp_path / "c.cap", linktype, frames, ng))
    assert cap.linktype == linktype
    assert len(cap.difop) == 1
    assert len(cap.msop) == len(items) - 1
    assert cap.other_udp == 1
    assert cap.skipped == 0
    assert not cap.truncated
    assert [p.data for p in cap.msop] == [d for _, k, d in items if k == "msop"]
    assert cap.msop[0].ts == pytest.approx(items[1][0], abs=1e-6)
    assert cap.msop[0].src in {"192.168.1.200", "fd00::200"}
    stream = LidarStream(RS32)
    stream.feed_difop(cap.difop[0].data)
    out = stream.feed_msop([p.data for p in cap.msop]) + stream.flush()
    assert stream.counters.points > 30_000
    assert sum(len(f) for f in out) == stream.counters.points


def test_non_ip_and_fragmented_frames_are_skipped_and_counted(tmp_path, unit) -> None:
    _, items = unit
    t, _, data = items[1]
    arp = ethernet(bytes(28), ethertype=0x0806)
    fragment = bytearray(ethernet(ipv4(udp(6699, 6699, data))))
    fragment[14 + 6] |= 0x20  # IPv4 "more fragments"
    good = ethernet(ipv4(udp(6699, 6699, data)))
    cap = read_capture(write(tmp_path / "f.pcap", 1, [(t, arp), (t, bytes(fragment)), (t, good)],
                             False))  # fmt: skip
    assert len(cap.msop) == 1
    assert cap.skipped == 2


@pytest.mark.parametrize("ng", [False, True], ids=["pcap", "pcapng"])
def test_unknown_link_type_is_an_error_that_names_it(tmp_path, unit, ng) -> None:
    _, items = unit
    path = write(tmp_path / "u.cap", 147, [(items[1][0], ipv4(udp(6699, 6699, items[1][2])))], ng)
    with pytest.raises(CaptureError, match=r"link type 147 is not supported") as err:
        read_capture(path)
    assert str(path) in str(err.value)
    assert "LINUX_SLL2 (276)" in str(err.value)


def test_lidar_cli_reports_an_unknown_link_type(tmp_path, unit) -> None:
    _, items = unit
    path = write(tmp_path / "u.pcap", 105, [(items[1][0], b"\0" * 40)], False)  # 802.11
    with pytest.raises(CaptureError, match="link type 105"):
        lidar_main(["info", str(path)])


def test_pcapng_interfaces_of_different_link_types_are_refused(tmp_path, unit) -> None:
    """dpkt reads every packet with the first interface's link type: refuse, don't misread."""
    _, items = unit
    t, _, data = items[1]
    head = _block(0x0A0D0D0A, struct.pack("<IHHq", 0x1A2B3C4D, 1, 0, -1))
    eth = _block(0x00000001, struct.pack("<HHI", 1, 0, 65535))
    cooked = _block(0x00000001, struct.pack("<HHI", 276, 0, 65535))
    us = round(t * 1e6)

    def packet(iface: int, frame: bytes) -> bytes:
        fields = struct.pack("<IIIII", iface, us >> 32, us & 0xFFFFFFFF, len(frame), len(frame))
        return _block(0x00000006, fields + frame)

    mixed = tmp_path / "mixed.pcapng"
    mixed.write_bytes(head + eth + cooked + packet(0, ethernet(ipv4(udp(6699, 6699, data))))
                      + packet(1, sll2(ipv4(udp(6699, 6699, data)))))  # fmt: skip
    with pytest.raises(CaptureError, match=r"different link types \[1, 276\]"):
        read_capture(mixed)
    same = tmp_path / "same.pcapng"
    frame = ethernet(ipv4(udp(6699, 6699, data)))
    same.write_bytes(head + eth + eth + packet(0, frame) + packet(1, frame))
    assert len(read_capture(same).msop) == 2
