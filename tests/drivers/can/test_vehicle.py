"""CAN vehicle interface against the fake ECU on python-can's virtual bus, with the field DBC."""

from __future__ import annotations

import uuid

import can
import pytest

from smdt.config import CanConfig
from smdt.drivers.can.vehicle import CanError, CanVehicle, load_dbc
from smdt.fakes.rigs.cav_field import DBC
from smdt.fakes.vehicle.ecu import FakeEcu


@pytest.fixture
def pair():
    channel = f"test-{uuid.uuid4().hex[:8]}"
    db = load_dbc(str(DBC))
    cfg = CanConfig(interface="virtual", channel=channel, dbc=DBC)
    vehicle = CanVehicle.open(cfg)
    ecu = FakeEcu(can.Bus(interface="virtual", channel=channel), db, rate_hz=100).start()
    yield vehicle, ecu, channel
    ecu.stop()
    vehicle.close()


def _wait_status(vehicle: CanVehicle, pred, timeout: float = 2.0):
    st = vehicle.wait_status(pred, timeout)
    assert st is not None, f"vehicle status never matched: {vehicle.status()}"
    return st


def test_reads_speed_gear_and_autonomy(pair):
    vehicle, ecu, _ = pair
    ecu.speed_kph, ecu.gear, ecu.autonomy = 18.0, "D", "AUTONOMOUS"
    vehicle.start()
    st = _wait_status(vehicle, lambda s: s.speed_valid and s.gear == "D" and s.autonomy)
    assert st.speed_mps == pytest.approx(5.0, abs=0.01)
    assert st.autonomy == "AUTONOMOUS"
    assert st.speed_fresh(vehicle.clock())
    ecu.gear, ecu.speed_valid = "N", False
    st = _wait_status(vehicle, lambda s: s.gear == "N" and not s.speed_valid)
    assert not st.speed_fresh(vehicle.clock())


def test_mode_frame_reaches_the_ecu(pair):
    vehicle, ecu, _ = pair
    vehicle.start()
    vehicle.send_mode("standalone", standalone=True, link_up=False, route_version=70000)
    cmd = ecu.wait_mode(lambda m: m.standalone, timeout=2.0)
    assert cmd is not None
    assert cmd.mode == "standalone"
    assert not cmd.link_up
    assert cmd.route_version == 70000 % 65536
    vehicle.send_mode("autonomous", standalone=False, link_up=True, route_version=3)
    cmd = ecu.wait_mode(lambda m: m.mode == "autonomous", timeout=2.0)
    assert cmd is not None
    assert cmd.link_up
    assert cmd.route_version == 3


def test_malformed_frame_is_counted_not_raised(pair):
    vehicle, _, channel = pair
    injector = can.Bus(interface="virtual", channel=channel)
    try:
        before = vehicle.bad_frames
        vehicle.on_frame(can.Message(arbitration_id=256, data=b"\x01", is_extended_id=False))
        assert vehicle.bad_frames == before + 1
        vehicle.on_frame(can.Message(arbitration_id=0x7FF, data=b"\x00" * 8,
                                     is_extended_id=False))
        assert vehicle.bad_frames == before + 1
    finally:
        injector.shutdown()


def test_dbc_without_the_mode_frame_is_refused(tmp_path):
    text = DBC.read_text().split("BO_ 512")[0]
    bad = tmp_path / "bad.dbc"
    bad.write_text(text)
    with pytest.raises(CanError, match="SMDT_MODE_CMD"):
        load_dbc(str(bad))
