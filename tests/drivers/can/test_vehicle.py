"""CAN vehicle interface against the fake ECU on python-can's virtual bus: the field DBC with
its counters, and a vendor-shaped DBC used through the deployment's mapping alone."""

from __future__ import annotations

import uuid
from pathlib import Path

import can
import pytest

from smdt.config import CanConfig
from smdt.drivers.can.integrity import checksum
from smdt.drivers.can.vehicle import CanError, CanVehicle, load_map, socketcan_bitrate
from smdt.fakes.rigs.cav_field import DBC, FIELD_DBC_COUNTERS
from smdt.fakes.vehicle.ecu import FakeEcu

VENDOR_DBC = Path(__file__).with_name("vendor_vehicle.dbc")
# The vendor file as it is, mapped by the deployment: speed in 0.01 km/h on a big-endian signal
# of a multiplexed frame, gear and autonomy codes of the vendor's own, SMDT's mode in the
# vendor's gateway frame; counters and CRC8 checksums on every frame SMDT reads or writes.
VENDOR_CAN = {
    "signals": {
        "speed": {"frame": "ESP_WheelSpeeds", "signal": "ESP_VehicleSpeed", "scale": 1 / 3.6},
        "speed_valid": {"frame": "ESP_WheelSpeeds", "signal": "ESP_VehicleSpeed_Valid"},
        "gear": {"frame": "TCU_Status", "signal": "TCU_GearSelected",
                 "values": {"P": [8], "R": [7], "N": [6], "D": [1, 2, 3, 4, 5]}},
        "autonomy": {"frame": "ADCU_Status", "signal": "ADCU_SysState",
                     "values": {"MANUAL": [0], "READY": [1], "AUTONOMOUS": [4], "FAULT": [15]}},
        "driver_override": {"frame": "ADCU_Status", "signal": "ADCU_DriverIntervention"},
        "mode": {"frame": "GW_ExtMode", "signal": "GW_ExtMode_Req",
                 "values": {"manual": [1], "autonomous": [2], "standalone": [3]}},
        "standalone": {"frame": "GW_ExtMode", "signal": "GW_ExtMode_Degraded"},
        "link_up": {"frame": "GW_ExtMode", "signal": "GW_ExtMode_LinkOk"},
        "route_version": {"frame": "GW_ExtMode", "signal": "GW_ExtMode_RouteVer"},
    },
    "frames": {
        "ESP_WheelSpeeds": {"counter": "ESP_WheelSpeeds_BZ", "checksum": "ESP_WheelSpeeds_CRC"},
        "TCU_Status": {"counter": "TCU_Status_BZ", "checksum": "TCU_Status_CRC",
                       "algorithm": "xor8"},
        "ADCU_Status": {"counter": "ADCU_Status_BZ", "checksum": "ADCU_Status_CRC"},
        "GW_ExtMode": {"counter": "GW_ExtMode_BZ", "checksum": "GW_ExtMode_CRC"},
    },
}


def _pair(cfg: CanConfig):
    vehicle = CanVehicle.open(cfg)
    ecu = FakeEcu(can.Bus(interface="virtual", channel=cfg.channel), load_map(cfg),
                  rate_hz=100).start()
    return vehicle, ecu


@pytest.fixture(params=["field", "vendor"])
def pair(request):
    channel = f"test-{uuid.uuid4().hex[:8]}"
    if request.param == "field":
        cfg = CanConfig(interface="virtual", channel=channel, dbc=DBC, frames=FIELD_DBC_COUNTERS)
    else:
        cfg = CanConfig(interface="virtual", channel=channel, dbc=VENDOR_DBC, **VENDOR_CAN)
    vehicle, ecu = _pair(cfg)
    yield vehicle, ecu, channel
    ecu.stop()
    vehicle.close()


def _wait_status(vehicle: CanVehicle, pred, timeout: float = 10.0):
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
    ecu.gear, ecu.speed_valid, ecu.driver_override = "N", False, True
    st = _wait_status(vehicle, lambda s: s.gear == "N" and not s.speed_valid)
    assert not st.speed_fresh(vehicle.clock())
    st = _wait_status(vehicle, lambda s: s.driver_override)
    assert vehicle.refused == {}


def test_mode_frame_reaches_the_ecu(pair):
    vehicle, ecu, _ = pair
    vehicle.start()
    vehicle.send_mode("standalone", standalone=True, link_up=False, route_version=70000)
    cmd = ecu.wait_mode(lambda m: m.standalone, timeout=10.0)
    assert cmd is not None
    assert cmd.mode == "standalone"
    assert not cmd.link_up
    assert cmd.route_version == 70000 % 65536
    vehicle.send_mode("autonomous", standalone=False, link_up=True, route_version=3)
    cmd = ecu.wait_mode(lambda m: m.mode == "autonomous", timeout=10.0)
    assert cmd is not None
    assert cmd.link_up
    assert cmd.route_version == 3
    assert ecu.refused == {}  # the vehicle's side accepted SMDT's counters and checksums


def test_malformed_frame_is_counted_not_raised(pair):
    vehicle, _, _ = pair
    speed_id = vehicle.map.signals["speed"]
    frame_id = next(i for i, f in vehicle.map.frames.items()
                    if f.message.name == speed_id.frame)
    before = vehicle.bad_frames
    vehicle.on_frame(can.Message(arbitration_id=frame_id, data=b"\x01", is_extended_id=False))
    assert vehicle.bad_frames == before + 1
    vehicle.on_frame(can.Message(arbitration_id=0x7FF, data=b"\x00" * 8, is_extended_id=False))
    assert vehicle.bad_frames == before + 1  # not a frame SMDT reads


def test_only_the_mapped_frames_pass_the_bus_filter(pair):
    vehicle, _, channel = pair  # not started: the test reads the vehicle's bus itself
    assert {f["can_id"] for f in vehicle.bus.filters} == set(vehicle.map.frames)
    injector = can.Bus(interface="virtual", channel=channel)
    try:
        for _ in range(20):
            injector.send(can.Message(arbitration_id=0x123, data=b"\xff" * 8,
                                      is_extended_id=False))
        seen = [vehicle.bus.recv(timeout=0.05) for _ in range(100)]
        ids = {m.arbitration_id for m in seen if m is not None}
        assert ids, "the ECU's frames did not arrive"
        assert ids <= set(vehicle.map.frames)  # 0x123 was filtered out
    finally:
        injector.shutdown()


def test_a_frame_of_another_multiplexer_page_is_no_speed():
    cfg = CanConfig(interface="virtual", channel="x", dbc=VENDOR_DBC, **VENDOR_CAN)
    vehicle_map = load_map(cfg)
    entry = next(f for f in vehicle_map.frames.values() if f.message.name == "ESP_WheelSpeeds")
    data = bytearray(entry.message.encode(
        {"ESP_WheelSpeeds_Mux": 1, "ESP_WheelSpeed_FL": 30.0, "ESP_WheelSpeed_FR": 30.5,
         "ESP_WheelSpeeds_BZ": 1, "ESP_WheelSpeeds_CRC": 0}))
    data[0] = checksum("crc8_sae_j1850", bytes(data), 0)
    assert vehicle_map.read(entry.message.frame_id, bytes(data)) == {}


def test_a_stale_counter_or_a_bad_checksum_is_refused_and_counted():
    channel = f"test-{uuid.uuid4().hex[:8]}"
    cfg = CanConfig(interface="virtual", channel=channel, dbc=VENDOR_DBC, **VENDOR_CAN)
    vehicle, ecu = _pair(cfg)
    try:
        ecu.speed_kph = 36.0
        vehicle.start()
        _wait_status(vehicle, lambda s: s.speed_mps > 9.9)
        ecu.faults.add("checksum")
        ecu.speed_kph = 72.0
        with vehicle._lock:
            assert vehicle._lock.wait_for(lambda: vehicle.refused["checksum"] >= 5, 10)
        assert vehicle.status().speed_mps == pytest.approx(10.0, abs=0.01)  # not applied
        ecu.faults = {"stuck_counter"}  # its first frame is new (72 km/h), then it repeats
        _wait_status(vehicle, lambda s: s.speed_mps == pytest.approx(20.0, abs=0.01))
        ecu.speed_kph = 108.0
        with vehicle._lock:
            assert vehicle._lock.wait_for(lambda: vehicle.refused["counter"] >= 5, 10)
        assert vehicle.status().speed_mps == pytest.approx(20.0, abs=0.01)  # stale: not applied
        ecu.faults = set()
        _wait_status(vehicle, lambda s: s.speed_mps == pytest.approx(30.0, abs=0.01))
    finally:
        ecu.stop()
        vehicle.close()


def test_a_mapping_that_does_not_fit_the_dbc_names_the_field_and_the_file(tmp_path):
    bad = {**VENDOR_CAN, "signals": {**VENDOR_CAN["signals"],
                                     "speed": {"frame": "ESP_WheelSpeeds", "signal": "Speed"}}}
    cfg = CanConfig(interface="virtual", channel="x", dbc=VENDOR_DBC, **bad)
    with pytest.raises(CanError, match=r"can\.signals\.speed\.signal: .*vendor_vehicle\.dbc.*"
                                       r"'Speed'"):
        load_map(cfg)
    cfg = CanConfig(interface="virtual", channel="x", dbc=DBC)  # the field names on a vendor DBC
    cfg = cfg.model_copy(update={"dbc": VENDOR_DBC})
    with pytest.raises(CanError, match=r"can\.signals\.\w+\.frame: .* no frame 'VEHICLE_SPEED'"):
        load_map(cfg)


def test_the_mode_output_is_one_frame():
    signals = {**VENDOR_CAN["signals"], "link_up": {"frame": "TCU_Status", "signal": "X"}}
    with pytest.raises(ValueError, match="link_up is written with the mode"):
        CanConfig(dbc=VENDOR_DBC, signals=signals)


def test_socketcan_bitrate_is_read_from_ip_json():
    # `ip -details -json link show dev can0` (iproute2 ip/iplink_can.c: linkinfo.info_data)
    out = ('[{"ifindex":5,"ifname":"can0","flags":["NOARP","UP"],"mtu":16,"link_type":"can",'
           '"linkinfo":{"info_kind":"can","info_data":{"ctrlmode":[],"state":"ERROR-ACTIVE",'
           '"restart_ms":100,"bittiming":{"bitrate":250000,"sample_point":"0.875","tq":250,'
           '"prop_seg":6,"phase_seg1":7,"phase_seg2":2,"sjw":1,"brp":2}}}}]')
    assert socketcan_bitrate("can0", out) == 250000
    assert socketcan_bitrate("lo", '[{"ifname":"lo","link_type":"loopback"}]') is None
    assert socketcan_bitrate("can0", "not json") is None
