"""The MSOP header temperature, checked against bytes worked out by hand from rs_driver's
`parseTempInLe` (RS32 bytes 38-39) and `parseTempInBe` (RS80 bytes 8-9)."""

from __future__ import annotations

import numpy as np
import pytest

from smdt.drivers.robosense import LidarStream
from smdt.drivers.robosense.layout import PacketView
from smdt.drivers.robosense.models import PACKET_LEN, RS32, RS80, LidarModel
from smdt.drivers.robosense.temperature import encode_temperature, temperatures_c
from smdt.fakes.lidar.scene import Scene
from smdt.fakes.lidar.unit import FakeLidar

# 41.5 °C = 664 steps = 0b10100_11000; -10 °C = 160 steps = 0b00101_00000
HAND = [
    (RS32, 38, bytes([0xC0, 0x14]), 41.5),  # lsb 24 << 3, msb 20
    (RS32, 38, bytes([0x00, 0x85]), -10.0),  # neg bit, msb 5
    (RS80, 8, bytes([0x29, 0x80]), 41.5),  # msb 41, lsb 8 << 4
    (RS80, 8, bytes([0x8A, 0x00]), -10.0),  # neg bit, msb 10
]


@pytest.mark.parametrize(("model", "offset", "raw", "celsius"), HAND)
def test_hand_built_header_bytes(model: LidarModel, offset: int, raw: bytes,
                                 celsius: float) -> None:  # fmt: skip
    packet = np.zeros((1, PACKET_LEN), dtype=np.uint8)
    packet[0, offset : offset + 2] = list(raw)
    assert temperatures_c(PacketView(packet, model), model)[0] == celsius
    assert bytes(encode_temperature(model, celsius)) == raw


@pytest.mark.parametrize("model", [RS32, RS80])
def test_the_stream_reports_the_fake_units_temperature(model: LidarModel) -> None:
    fake = FakeLidar(model, Scene(ground_z=-1.8), temperature_c=-7.25)
    stream = LidarStream(model)
    assert stream.temperature_c is None
    stream.feed_difop(fake.difop())
    stream.feed_msop(fake.render(0, 4))
    assert stream.temperature_c == -7.25


def test_out_of_range_is_refused() -> None:
    with pytest.raises(ValueError, match="does not fit"):
        encode_temperature(RS80, 200.0)
