"""Fuzzing: any byte string decodes or raises the driver's own error; the stream never raises."""

from __future__ import annotations

import numpy as np
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from smdt.drivers.robosense import Calibration, LidarStream, MsopDecoder, PacketError, decode_difop
from smdt.drivers.robosense.models import RS32, RS80, ReturnMode

MODELS = st.sampled_from([RS32, RS80])
FUZZ = settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])


def _calib(channels: int) -> Calibration:
    return Calibration(np.linspace(-25, 15, channels), np.linspace(-3, 3, channels))


DECODERS = {
    (m.name, mode): MsopDecoder(m, _calib(m.channels), return_mode=mode)
    for m in (RS32, RS80)
    for mode in (ReturnMode.STRONGEST, ReturnMode.DUAL)
}


def _with_valid_frame(model, body: bytes) -> bytes:
    """Random bytes with the magic and block flags in place, so decoding goes deep."""
    pkt = bytearray(body.ljust(1248, b"\0")[:1248])
    pkt[: len(model.msop_magic)] = model.msop_magic
    for b in range(model.blocks_per_packet):
        base = model.header_len + b * model.block_stride
        pkt[base : base + len(model.block_flag)] = model.block_flag
    return bytes(pkt)


@FUZZ
@given(model=MODELS, data=st.binary(max_size=1400))
def test_difop_decodes_or_raises_packet_error(model, data: bytes) -> None:
    try:
        info = decode_difop(data, model)
    except PacketError:
        return
    assert info.rpm > 0
    for table in (info.vert_deg, info.horiz_deg):
        assert table is None or (np.all(table >= -90.0) and np.all(table <= 179.99))


@FUZZ
@given(model=MODELS, body=st.binary(min_size=1200, max_size=1248))
def test_difop_with_magic_decodes(model, body: bytes) -> None:
    pkt = (bytes.fromhex("A5FF005A11115555") + body)[:1248].ljust(1248, b"\x00")
    info = decode_difop(pkt, model)
    if info.calibration is not None:
        assert info.calibration.channels == model.channels


@FUZZ
@given(model=MODELS, dual=st.booleans(), data=st.binary(max_size=1300))
def test_msop_random_bytes_decode_or_raise(model, dual: bool, data: bytes) -> None:
    decoder = DECODERS[(model.name, ReturnMode.DUAL if dual else ReturnMode.STRONGEST)]
    try:
        batch = decoder.decode(data)
    except PacketError:  # anything else (IndexError, struct.error, ...) fails the test
        return
    assert len(data) == 1248
    assert len(batch) <= model.blocks_per_packet * model.channels


@FUZZ
@given(model=MODELS, dual=st.booleans(), body=st.binary(min_size=1248, max_size=1248))
def test_msop_structured_random_packets(model, dual: bool, body: bytes) -> None:
    decoder = DECODERS[(model.name, ReturnMode.DUAL if dual else ReturnMode.STRONGEST)]
    pkt = _with_valid_frame(model, body)
    reason = None
    try:
        batch = decoder.decode(pkt)
    except PacketError as err:
        reason = err.reason
    if reason is not None:
        assert reason == "bad_field"  # azimuth >= 360° or an impossible timestamp
        return
    for column in (batch.x, batch.y, batch.z, batch.t):
        assert np.all(np.isfinite(column))
    dist = np.sqrt(batch.x.astype(np.float64) ** 2 + batch.y**2 + batch.z**2)
    assert np.all(dist <= model.max_range + 0.1)
    assert np.all(batch.ring < model.channels)


@FUZZ
@given(
    model=MODELS,
    payloads=st.lists(st.binary(max_size=1300), max_size=6),
    structured=st.lists(st.binary(min_size=1248, max_size=1248), max_size=4),
    difop=st.binary(max_size=1300),
)
def test_stream_counts_every_payload_and_never_raises(model, payloads, structured, difop) -> None:
    stream = LidarStream(model, calibration=_calib(model.channels))
    stream.feed_difop(difop)
    msop = payloads + [_with_valid_frame(model, b) for b in structured]
    stream.feed_msop(msop)
    stream.flush()
    c = stream.counters
    assert c.packets == len(msop) + 1
    assert c.msop == len(msop)
    dropped = c.wrong_length + c.bad_magic + c.bad_block_flag + c.bad_field + c.out_of_order
    assert dropped <= len(msop) + 1
    wrong = sum(1 for p in [*msop, difop] if len(p) != 1248)
    assert c.wrong_length == wrong


def test_stream_counts_arrays_of_the_wrong_shape() -> None:
    stream = LidarStream(RS32, calibration=_calib(32))
    assert stream.feed_msop(np.zeros((3, 1000), dtype=np.uint8)) == []
    assert stream.feed_msop(np.zeros(1248, dtype=np.uint8)) == []  # one packet, bad magic
    assert stream.counters.wrong_length == 3
    assert stream.counters.bad_magic == 1
    assert stream.counters.msop == 4
