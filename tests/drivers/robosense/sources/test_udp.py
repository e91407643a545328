"""The UDP receiver on loopback, fed by the fake unit, with bad packets injected on the wire."""

from __future__ import annotations

import socket
import threading

import numpy as np
import pytest

from smdt.drivers.robosense import (
    LidarFrame,
    LidarSource,
    LidarSourceError,
    UdpLidarSource,
    open_source,
)
from smdt.drivers.robosense.models import RS32, RS80, LidarModel, ReturnMode
from smdt.fakes.lidar.output import UdpLidarSender
from smdt.fakes.lidar.scene import Box, Scene
from smdt.fakes.lidar.unit import FakeLidar

SCENE = Scene(boxes=(Box(7.0, -2.0, -1.0, 4.4, 1.8, 1.6, 0.0, "car", vx=4.0),), ground_z=-1.8)
WAIT_S = 10.0


def udp_source(model: LidarModel | str, **options) -> UdpLidarSource:
    source = open_source("udp", model, host="127.0.0.1", msop_port=0, difop_port=0, **options)
    assert isinstance(source, UdpLidarSource)
    return source


def sender_for(source: UdpLidarSource, fake: FakeLidar) -> UdpLidarSender:
    return UdpLidarSender(fake, "127.0.0.1", source.msop_address[1], source.difop_address[1])


def send_paced(sender: UdpLidarSender, source: UdpLidarSource, rows: np.ndarray) -> None:
    """Send as fast as the receiver takes them: never more than a window ahead of it, so a
    slow CI machine cannot overflow the socket buffer and lose good packets."""
    base = source.counters["msop"]
    for i, row in enumerate(rows):
        if i % 64 == 0 and i >= 256:
            assert source.wait_for("msop", base + i - 256, WAIT_S)
        sender.send_msop(row.tobytes())


@pytest.mark.parametrize(("model", "mode"), [(RS32, ReturnMode.STRONGEST), (RS80, ReturnMode.DUAL)])
def test_receives_the_fake_stream_and_counts_bad_packets(model, mode) -> None:
    fake = FakeLidar(model, SCENE, return_mode=mode)
    per = fake.packets_per_revolution
    with udp_source(model) as source, sender_for(source, fake) as sender:
        early = fake.render(0, 1)[0].tobytes()
        sender.send_msop(early)  # before any DIFOP: dropped until calibration is known
        assert source.wait_for("uncalibrated", 1, WAIT_S)
        sender.send_difop()
        assert source.wait_for("difop", 1, WAIT_S)
        good = fake.render(0, 3 * per)
        send_paced(sender, source, good[: per + 5])
        assert source.wait_for("msop", per + 6, WAIT_S)  # settle before the injected ones
        sender.send_msop(good[per + 5].tobytes()[:1000])  # wrong length
        bad_magic = bytearray(good[per + 6].tobytes())
        bad_magic[0] ^= 0xFF
        sender.send_msop(bytes(bad_magic))
        bad_flag = bytearray(good[per + 7].tobytes())
        bad_flag[model.header_len + model.block_stride] = 0x00
        sender.send_msop(bytes(bad_flag))
        sender.send_msop(good[per].tobytes())  # replayed: older than what already arrived
        sender.send_difop(b"\x00" * 1248)  # a DIFOP with a bad magic
        sender.send_difop(b"\xa5\xff")  # and one far too short
        send_paced(sender, source, good[per + 8 :])
        sent_msop = 1 + 3 * per + 1  # early + the good ones + the replayed one
        assert source.wait_for("msop", sent_msop, WAIT_S)
        assert source.wait_for("difop", 3, WAIT_S)
        frames = [source.recv(timeout=WAIT_S) for _ in range(3)]
    counters = source.counters
    assert counters["uncalibrated"] == 1
    assert counters["wrong_length"] == 2  # the short MSOP and the short DIFOP
    assert counters["bad_magic"] == 2  # one MSOP, one DIFOP
    assert counters["bad_block_flag"] == 1
    assert counters["out_of_order"] == 1
    assert counters["packets"] == sent_msop + 3
    assert counters["frames"] >= 2
    assert counters["callback_errors"] == 0
    assert all(isinstance(f, LidarFrame) for f in frames[:2])
    first, second = frames[0], frames[1]
    assert first is not None
    assert second is not None
    assert second.complete
    assert second.seq == first.seq + 1
    assert second.stamp - first.stamp == pytest.approx(0.1, abs=2e-3)
    assert counters["points"] >= len(first) + len(second)
    assert np.isclose(second.z, -1.8, atol=0.03).mean() > 0.5


def test_callback_gets_frames_and_its_errors_are_counted() -> None:
    fake = FakeLidar(RS32, SCENE)
    got: list[LidarFrame] = []
    two = threading.Event()

    def on_frame(frame: LidarFrame) -> None:
        got.append(frame)
        if len(got) == 2:
            two.set()
        if len(got) == 1:
            raise RuntimeError("detector failed on this frame")

    with udp_source(RS32, on_frame=on_frame) as source, sender_for(source, fake) as sender:
        sender.send(revolutions=3, speed=4.0)
        assert two.wait(WAIT_S)
        assert source.recv(timeout=0.01) is None  # frames went to the callback, not the queue
    assert source.counters["callback_errors"] == 1
    assert [f.seq for f in got[:2]] == [0, 1]
    assert source.error is None


def test_queue_keeps_the_newest_frames() -> None:
    fake = FakeLidar(RS32, Scene(ground_z=-1.8))
    with udp_source(RS32, queue_size=1) as source, sender_for(source, fake) as sender:
        sender.send(revolutions=4, speed=4.0)
        assert source.wait_for("msop", 4 * fake.packets_per_revolution, WAIT_S)
        frame = source.recv(timeout=WAIT_S)
    assert frame is not None
    assert frame.seq == source.counters["frames"] - 1
    assert source.counters["frames_dropped"] == source.counters["frames"] - 1


def test_angle_csv_calibrates_without_difop(tmp_path) -> None:
    fake = FakeLidar(RS80, SCENE)
    with udp_source(RS80, calibration=fake.angles) as source, sender_for(source, fake) as sender:
        send_paced(sender, source, fake.render(0, 2 * fake.packets_per_revolution))
        assert source.wait_for("frames", 1, WAIT_S)
    assert source.counters["uncalibrated"] == 0
    assert source.counters["difop"] == 0


def test_bind_failure_and_unknown_source_are_lidar_errors() -> None:
    with udp_source(RS32) as first:
        port = first.msop_address[1]
        with pytest.raises(LidarSourceError, match=f"127.0.0.1:{port}"):
            UdpLidarSource(RS32, host="127.0.0.1", msop_port=port, difop_port=0)
    with pytest.raises(LidarSourceError, match="unknown LiDAR source 'serial'"):
        open_source("serial", RS32)


def test_pcap_source_replays_a_capture(tmp_path) -> None:
    from smdt.fakes.lidar.output import write_pcap

    cap = tmp_path / "rs32.pcap"
    fake = FakeLidar(RS32, SCENE)
    write_pcap(cap, fake, revolutions=2)
    source: LidarSource = open_source("pcap", RS32, path=cap, realtime=True, speed=5.0)
    with source:
        frames = [source.recv(timeout=WAIT_S) for _ in range(3)]
        assert source.finished.wait(WAIT_S)
    assert [f.seq for f in frames if f is not None] == [0, 1, 2]
    assert frames[2] is not None
    assert not frames[2].complete  # the trailing blocks, flushed at the end of the capture
    assert source.counters["msop"] == 2 * fake.packets_per_revolution


def test_only_the_sensor_address_is_heard(caplog) -> None:
    """A receiver bound to one address with `sensor_host`: another sender on the network (here
    127.0.0.2, a second loopback address) is counted as wrong_source, and its forged DIFOP
    changes nothing; the unit's own packets decode as usual."""
    fake = FakeLidar(RS80, SCENE)
    forged = FakeLidar(RS80, SCENE, rpm=1200).difop()
    with (udp_source(RS80, sensor_host="127.0.0.1") as source, sender_for(source, fake) as unit,
          socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as attacker):  # fmt: skip
        assert source.msop_address[0] == "127.0.0.1"
        attacker.bind(("127.0.0.2", 0))
        attacker.sendto(forged, source.difop_address)
        attacker.sendto(fake.render(0, 1)[0].tobytes(), source.msop_address)
        assert source.wait_for("wrong_source", 2, WAIT_S)
        assert source.counters["packets"] == 0  # not the unit's: not in its packet count
        assert not source.stream.calibrated
        unit.send_difop()
        send_paced(unit, source, fake.render(0, 2 * fake.packets_per_revolution))
        assert source.wait_for("frames", 1, WAIT_S)
        attacker.sendto(forged, source.difop_address)
        assert source.wait_for("wrong_source", 3, WAIT_S)
    assert source.stream.rpm == 600
    assert source.counters["difop_rpm_changed"] == 0
    assert "127.0.0.2" in caplog.text


def test_the_receiver_binds_the_configured_address() -> None:
    with udp_source(RS32) as first:
        port = first.msop_address[1]
        # another address of the host, same port: a separate socket, so the bind was specific
        other = open_source("udp", RS32, host="127.0.0.2", msop_port=port, difop_port=0)
        assert isinstance(other, UdpLidarSource)
        try:
            assert other.msop_address == ("127.0.0.2", port)
        finally:
            other.stop()
