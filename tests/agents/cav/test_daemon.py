"""`smdt cav` and `smdt cloud` as real processes with three fake radios: switch on a cut, standalone
when all are cut (route kept, Autoware and CAN told), and resync without loss on restore."""

from __future__ import annotations

import re
import time

import pytest
import requests
from prometheus_client.parser import text_string_to_metric_families

from smdt.fakes.rigs.cav import CavRig
from smdt.fakes.rigs.cav_field import READER, RigOptions

pytestmark = pytest.mark.timeout(120)


@pytest.fixture(scope="module")
def rig(tmp_path_factory):
    r = CavRig(tmp_path_factory.mktemp("rig"), RigOptions(start_s=0.0, speed_mps=1.0,
                                                          notify=True)).start()
    yield r
    codes = r.stop()
    assert codes == {"cav": 0, "cloud": 0}, "daemons must exit 0 on SIGTERM"


def steady(rig: CavRig) -> int:
    """Wait until traffic flows on wimax in autonomous mode; the newest seq seen."""
    for radio in rig.radios.values():
        radio.restore()
    assert rig.observer.wait(lambda o: bool(o.states) and o.states[-1].active_link == "wimax"
                             and o.states[-1].mode == "autonomous", 30), rig.observer.states[-3:]
    return rig.observer.states[-1].seq


def first_arrivals(seqs: list[int]) -> list[int]:
    seen: set[int] = set()
    out = []
    for s in seqs:
        if s not in seen:
            seen.add(s)
            out.append(s)
    return out


def reconnect(rig: CavRig, start: int, timeout: float) -> tuple[float, list[int]]:
    """Restore every radio and wait for live autonomous states; (restore time, the seqs from
    `start`), checked to be whole and delivered in order."""
    for radio in rig.radios.values():
        radio.restore()
    restored = time.time()
    assert rig.observer.wait(lambda o: o.states[-1].stamp > restored
                             and o.states[-1].mode == "autonomous", timeout)
    seqs = [a.seq for a in rig.observer.states if a.seq >= start]
    assert sorted(set(seqs)) == list(range(start, max(seqs) + 1)), "a state was lost"
    assert first_arrivals(seqs) == sorted(set(seqs)), "states out of order"
    return restored, seqs


def cloud_ingest(rig: CavRig, name: str) -> float:
    text = requests.get(f"{rig.cloud_url}/metrics", timeout=2, verify=rig.verify,
                        headers={"Authorization": f"Bearer {READER}"}).text
    for fam in text_string_to_metric_families(text):
        for smp in fam.samples:
            if smp.name == name and smp.labels == {"topic": "cav/state", "source": "cav-1"}:
                return smp.value
    raise AssertionError(f"no {name} for cav-1 state")


def test_cutting_the_active_link_moves_traffic_to_the_next(rig):
    start = steady(rig)
    rig.radios["wimax"].cut("blackhole")
    cut = time.time()
    # the switch time is the bench's figure (smdt bench links); here only that it happens
    assert rig.observer.wait(lambda o: o.states[-1].active_link == "wifi", 20)
    rig.radios["wimax"].restore()
    # wimax comes back only after staying good (up_count probes, then clean for up_count more)
    assert rig.observer.wait(lambda o: o.states[-1].active_link == "wimax", 30)
    back = next(a.received for a in reversed(rig.observer.states) if a.active_link == "wifi")
    assert back - cut > 0.5
    seqs = [a.seq for a in rig.observer.states if a.seq >= start]
    assert sorted(set(seqs)) == list(range(start, max(seqs) + 1)), "a state was lost"
    assert first_arrivals(seqs) == sorted(set(seqs))
    switches = rig.metrics()
    assert switches["smdt_cav_link_switches_total{from_link=wimax,to_link=wifi}"] >= 1


def test_all_links_cut_goes_standalone_then_resyncs_without_loss(rig):
    start = steady(rig)
    route_before = rig.observer.states[-1].route_id
    lanes_before = len(rig.ai.loader.lanes)
    for radio in rig.radios.values():
        radio.cut("blackhole")
    cut = time.time()
    # the vehicle is told on CAN (SMDT_MODE_CMD standalone=1, link_up=0) ...
    assert rig.wait_ecu(lambda modes: bool(modes) and modes[-1]["standalone"], 20)
    went_standalone = time.time() - cut
    assert went_standalone >= 1.0  # standalone.after_s = 1: not before the links are down 1 s
    assert not rig.ecu_modes[-1]["link_up"]
    assert rig.ecu_modes[-1]["mode"] == "standalone"
    assert rig.metrics()["smdt_cav_mode{mode=standalone}"] == 1.0
    # ... and Autoware; the route is kept
    assert rig.ai.loader.wait(lambda f: any(x["mode"] == "standalone" for x in f.modes), 15)
    n = len(rig.ecu_modes)
    assert rig.wait_ecu(lambda modes: len(modes) >= n + 10, 15)  # a second more (10 Hz frames)
    assert len(rig.ai.loader.lanes) == lanes_before
    assert rig.metrics()["smdt_cav_queue_length"] >= 5
    restored, _ = reconnect(rig, start, 20)
    offline = [a for a in rig.observer.states if cut + 2.0 < a.stamp < restored]
    assert offline, "the states queued while standalone were not delivered"
    assert {a.mode for a in offline} == {"standalone"}  # they say what the CAV was doing
    assert {a.route_id for a in offline} == {route_before}  # driving the route it had
    assert cloud_ingest(rig, "smdt_ingest_missing") == 0.0
    assert rig.metrics()["smdt_cav_queue_length"] == 0  # live states only follow a flush
    assert rig.ai.loader.wait(lambda f: f.modes[-1]["mode"] == "autonomous", 15)
    assert any(not e["standalone"] and e["link_up"] for e in rig.ecu_modes[-5:])


def test_ready_only_when_serving_and_the_watchdog_from_the_loop(rig):
    steady(rig)
    with rig.lines_changed:
        assert rig.lines_changed.wait_for(
            lambda: sum("WATCHDOG=1" in n for n in rig.notices) >= 2, 15)
    ready = next(i for i, n in enumerate(rig.notices) if "READY=1" in n)
    # READY says where the traffic goes. On a busy host the daemon may be serving before a probe
    # has passed (standalone, queueing to disk) or on a link that is not the preferred one.
    assert re.search(r"STATUS=cav-1: link (wimax|wifi|mmwave), mode autonomous"
                     r"|STATUS=cav-1: link none, mode standalone", rig.notices[ready]), \
        rig.notices[ready]
    assert all("WATCHDOG=1" not in n for n in rig.notices[:ready])


def test_the_disk_queue_survives_a_restart_while_standalone(rig):
    start = steady(rig)
    for radio in rig.radios.values():
        radio.cut("blackhole")
    cut = time.time()
    assert rig.wait_ecu(lambda modes: bool(modes) and modes[-1]["standalone"], 20)
    assert rig.stop_cav() == 0  # SIGTERM while offline: the queue stays on disk
    stopped = time.time()
    rig.start_cav()  # ready again once it knows it is standalone
    assert rig.metrics()["smdt_cav_queue_length"] >= 5
    restored, _ = reconnect(rig, start, 15)  # nothing lost across the restart
    assert any(cut < a.stamp < stopped for a in rig.observer.states)  # the first run's
    assert any(stopped < a.stamp < restored for a in rig.observer.states)  # the second run's


def test_a_destination_from_the_vehicle_triggers_a_route_request(rig):
    steady(rig)
    rig.autoware_session.put("cav1/smdt/destination", b'{"edge": "not an edge/"}')
    rig.autoware_session.put("cav1/smdt/destination", b'{"edge": "D2C", "pos": 20}')
    assert rig.wait_log("cav", "new destination from the vehicle", 15)
    assert rig.wait_log("cav", "route manual", 20)
    assert any("ignoring a destination command" in line for line in rig.lines["cav"])
