"""Where the fake unit's packets go: a time-ordered stream, a pcap/pcapng file, or UDP."""

from __future__ import annotations

import socket
import threading
import time
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

import dpkt

from smdt.drivers.robosense.models import DIFOP_PORT, MSOP_PORT
from smdt.fakes.lidar.unit import FakeLidar

LIDAR_IP = "192.168.1.200"  # RoboSense factory defaults
HOST_IP = "192.168.1.102"
DIFOP_INTERVAL_S = 1.0


@dataclass(frozen=True)
class TimedPayload:
    ts: float
    kind: str  # "msop" | "difop"
    data: bytes


def timeline(
    fake: FakeLidar, *, revolutions: int, difop_interval: float = DIFOP_INTERVAL_S
) -> Iterator[TimedPayload]:
    """MSOP of `revolutions` turns with a DIFOP first and then every `difop_interval` s."""
    difop = fake.difop()
    next_difop = fake.t0
    per = fake.packets_per_revolution
    for rev in range(revolutions):
        packets = fake.render(rev * per, per)
        times = fake.packet_time(range(rev * per, (rev + 1) * per))
        for row, ts in zip(packets, times.tolist(), strict=True):
            if ts >= next_difop:
                yield TimedPayload(ts, "difop", difop)
                next_difop += difop_interval
            yield TimedPayload(ts, "msop", row.tobytes())


def _frame(data: bytes, sport: int, dport: int) -> bytes:
    udp = dpkt.udp.UDP(sport=sport, dport=dport, data=data)
    udp.ulen = len(udp)
    ip = dpkt.ip.IP(
        src=socket.inet_aton(LIDAR_IP), dst=socket.inet_aton(HOST_IP), p=dpkt.ip.IP_PROTO_UDP,
        data=udp, ttl=64,
    )  # fmt: skip
    ip.len = len(ip)
    eth = dpkt.ethernet.Ethernet(
        src=bytes.fromhex("406234000001"), dst=bytes.fromhex("ffffffffffff"),
        type=dpkt.ethernet.ETH_TYPE_IP, data=ip,
    )  # fmt: skip
    return bytes(eth)


def write_pcap(
    path: str | Path,
    fake: FakeLidar,
    *,
    revolutions: int = 1,
    msop_port: int = MSOP_PORT,
    difop_port: int = DIFOP_PORT,
    pcapng: bool | None = None,
    extra: list[TimedPayload] | None = None,
) -> int:
    """Write the fake's stream (plus `extra` payloads) as Ethernet/IPv4/UDP; returns frames
    written. pcapng when `pcapng` is True or the name ends in .pcapng."""
    path = Path(path)
    use_ng = path.suffix == ".pcapng" if pcapng is None else pcapng
    items = list(timeline(fake, revolutions=revolutions)) + list(extra or [])
    items.sort(key=lambda item: item.ts)
    with path.open("wb") as fh:
        writer = (dpkt.pcapng.Writer if use_ng else dpkt.pcap.Writer)(fh, snaplen=65535)
        for item in items:
            port = msop_port if item.kind == "msop" else difop_port
            writer.writepkt(_frame(item.data, port, port), ts=item.ts)
    return len(items)


class UdpLidarSender:
    """Sends the fake unit's packets to host:ports, like the sensor on the wire."""

    def __init__(
        self,
        fake: FakeLidar,
        host: str = "127.0.0.1",
        msop_port: int = MSOP_PORT,
        difop_port: int = DIFOP_PORT,
    ) -> None:
        self.fake = fake
        self.msop_address = (host, msop_port)
        self.difop_address = (host, difop_port)
        self._sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.sent = 0

    def close(self) -> None:
        self._sock.close()

    def __enter__(self) -> UdpLidarSender:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def send_msop(self, data: bytes) -> None:
        self._sock.sendto(data, self.msop_address)
        self.sent += 1

    def send_difop(self, data: bytes | None = None) -> None:
        self._sock.sendto(self.fake.difop() if data is None else data, self.difop_address)
        self.sent += 1

    def send(
        self,
        *,
        revolutions: int = 1,
        speed: float | None = 1.0,
        stop: threading.Event | None = None,
    ) -> int:
        """Send `revolutions` turns at `speed` times the sensor's own rate (None: as fast as the
        socket takes them). Returns packets sent."""
        start = self.sent
        wall0 = time.monotonic()
        for item in timeline(self.fake, revolutions=revolutions):
            if stop is not None and stop.is_set():
                break
            if speed:
                delay = wall0 + (item.ts - self.fake.t0) / speed - time.monotonic()
                if delay > 0:
                    time.sleep(delay)  # pacing at the sensor's rate, not synchronisation
            if item.kind == "msop":
                self.send_msop(item.data)
            else:
                self.send_difop(item.data)
        return self.sent - start
