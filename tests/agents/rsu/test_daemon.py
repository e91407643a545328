"""The RSU daemon as a real process: fake LiDAR -> UDP on loopback -> `smdt rsu` -> zenoh -> a
subscriber that gets the objects in the map frame and Health; Autoware's CDR through both zenoh
mappings into the daemon; bad packets counted; sd_notify READY/STOPPING; SIGTERM exits 0.
"""

from __future__ import annotations

import math
import os
import queue
import signal
import socket
import struct
import subprocess
import sys
import threading
import time
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

import pytest
import requests
import yaml
from rosbags.rosbag2 import Reader

from smdt import keys
from smdt.agents.rsu.detector.pose import SensorPose
from smdt.agents.rsu.node import RsuNode
from smdt.bound_ports import parse_status
from smdt.config import Pose, load_deployment
from smdt.drivers.autoware import messages as msgs
from smdt.drivers.autoware import types
from smdt.drivers.robosense import Calibration
from smdt.fakes.lidar.output import LIDAR_IP, UdpLidarSender, write_pcap
from smdt.fakes.lidar.scene import Box, Scene
from smdt.fakes.lidar.unit import FakeLidar
from smdt.fakes.rigs.ports import ANY_PORT
from smdt.messages import Health, Label, Object, ObjectList
from smdt.transport import subscribe

REPO = Path(__file__).resolve().parents[3]
FIELD = REPO / "deploy" / "field.yaml"
RSU3 = Pose(x=-82.0, y=-10.0, z=4.5, yaw_deg=45.0)  # deploy/field.yaml, corner D
CAR_XY, PEDESTRIAN_XY = (-72.0, -4.0), (-78.0, 2.0)  # map frame, 12 m from rsu-3
TIMEOUT_S = 20.0


def field_copy(tmp_path: Path, zenoh_port: int, **rsu3: Any) -> Path:
    """deploy/field.yaml with edge devices on the test router and rsu-3's sections changed."""
    dep = yaml.safe_load(FIELD.read_text())
    dep["network"]["net"] = str(FIELD.parent / dep["network"]["net"])
    dep["transport"]["edge"] = {"mode": "client", "connect": [f"tcp/127.0.0.1:{zenoh_port}"]}
    (rsu,) = [r for r in dep["rsus"] if r["id"] == "rsu-3"]
    rsu["lidar"].update(host="127.0.0.1", sensor_host="127.0.0.1")  # the field's, on loopback
    for section, values in rsu3.items():
        rsu[section] = {**rsu.get(section, {}), **values} if isinstance(values, dict) else values
    path = tmp_path / "field.yaml"
    path.write_text(yaml.safe_dump(dep))
    return path


class Inbox:
    """ObjectLists and Health of rsu-3, as they arrive on the test router."""

    def __init__(self, session: Any) -> None:
        self.items: queue.Queue[ObjectList | Health] = queue.Queue()
        self._subs = [
            subscribe(session, key("tokyotech", "rsu-3"), kind,
                      lambda _key, msg: self.items.put(msg))
            for key, kind in ((keys.rsu_objects, ObjectList), (keys.rsu_health, Health))
        ]

    def wait_for(self, kind: type, pred: Callable[[Any], bool] = lambda _m: True,
                 timeout: float = TIMEOUT_S) -> Any:
        deadline = time.monotonic() + timeout
        while (left := deadline - time.monotonic()) > 0:
            try:
                msg = self.items.get(timeout=left)
            except queue.Empty:
                break
            if isinstance(msg, kind) and pred(msg):
                return msg
        raise AssertionError(f"no matching {kind.__name__} within {timeout} s")


class Daemon:
    """`python -m smdt.cli rsu` with a NOTIFY_SOCKET of our own (READY, STOPPING)."""

    def __init__(self, config: Path, tmp_path: Path) -> None:
        self.notify_path = str(tmp_path / "notify.sock")
        self.notify = socket.socket(socket.AF_UNIX, socket.SOCK_DGRAM)
        self.notify.bind(self.notify_path)
        self.log = (tmp_path / "rsu.log").open("w+")
        env = {**os.environ, "NOTIFY_SOCKET": self.notify_path, "WATCHDOG_USEC": "1000000"}
        self.proc = subprocess.Popen(
            [sys.executable, "-m", "smdt.cli", "rsu", "--config", str(config), "--id", "rsu-3"],
            stdout=self.log, stderr=subprocess.STDOUT, env=env)

    def wait_notify(self, key: str, poke: Callable[[], None] | None = None,
                    timeout: float = TIMEOUT_S) -> dict[str, str]:
        """The next notification carrying `key`; `poke` runs between 50 ms waits."""
        deadline = time.monotonic() + timeout
        self.notify.settimeout(0.05 if poke else timeout)
        while time.monotonic() < deadline:
            if poke is not None:
                poke()
            try:
                data = self.notify.recv(4096).decode()
            except TimeoutError:
                if self.proc.poll() is not None:
                    raise AssertionError(f"daemon exited ({self.proc.returncode}):\n"
                                         f"{self.output()}") from None
                continue
            fields = dict(line.split("=", 1) for line in data.splitlines())
            if key in fields:
                return fields
        raise AssertionError(f"no {key} from the daemon:\n{self.output()}")

    def output(self) -> str:
        self.log.flush()
        self.log.seek(0)
        return self.log.read()

    def stop(self) -> int:
        self.proc.send_signal(signal.SIGTERM)
        return self.proc.wait(timeout=TIMEOUT_S)

    def close(self) -> None:
        if self.proc.poll() is None:
            self.proc.kill()
            self.proc.wait()
        self.notify.close()
        self.log.close()


@pytest.fixture
def spawn(tmp_path: Path) -> Iterator[Callable[[Path], Daemon]]:
    daemons: list[Daemon] = []

    def start(config: Path) -> Daemon:
        daemons.append(Daemon(config, tmp_path))
        return daemons[-1]

    yield start
    for d in daemons:
        d.close()


def near(msg: ObjectList, label: Label, xy: tuple[float, float], tol: float = 0.5) -> bool:
    return any(o.label == label and math.hypot(o.x - xy[0], o.y - xy[1]) < tol
               for o in msg.objects)


def corner_scene(t0: float) -> Scene:
    """A parked car and a standing pedestrian near rsu-3, in the map frame (road at z = 0)."""
    car = Box(*CAR_XY, 0.75, 4.5, 1.8, 1.5, 0.4, "car")
    walker = Box(*PEDESTRIAN_XY, 0.85, 0.5, 0.5, 1.7, 0.0, "pedestrian")
    return Scene(boxes=(car, walker), ground_z=0.0, t_ref=t0)


def fake_rsu3(t0: float) -> FakeLidar:
    return FakeLidar("RS80", corner_scene(t0), mount=SensorPose(**RSU3.model_dump()), t0=t0)


def test_lidar_packets_become_map_objects_and_health(tmp_path, router, spawn) -> None:
    port, session = router
    bag = tmp_path / "rsu3-bag"
    # port 0 everywhere: the daemon binds and says what it got (sd_notify STATUS=ports ...)
    config = field_copy(tmp_path, port, lidar={"msop_port": 0, "difop_port": 0},
                        record={"bag": str(bag), "points": True}, metrics_port=0)
    inbox = Inbox(session)
    daemon = spawn(config)
    bound = parse_status(daemon.wait_notify("STATUS")["STATUS"])
    assert bound is not None
    msop, difop, metrics_port = (int(bound[k]) for k in ("msop", "difop", "metrics"))
    assert 0 not in (msop, difop, metrics_port)
    fake = fake_rsu3(time.time())
    with UdpLidarSender(fake, "127.0.0.1", msop, difop) as tx:
        # READY needs calibration: DIFOP until the daemon has bound its ports and says so
        ready = daemon.wait_notify("READY", poke=tx.send_difop)
        assert ready["READY"] == "1"
        fake = tx.fake = fake_rsu3(time.time())
        done = threading.Event()
        sending = threading.Thread(target=tx.send, kwargs={"revolutions": 60, "speed": 1.0,
                                                           "stop": done})
        sending.start()
        try:
            first = inbox.wait_for(ObjectList, lambda m: near(m, Label.CAR, CAR_XY)
                                   and near(m, Label.PEDESTRIAN, PEDESTRIAN_XY))
            assert first.src == "rsu-3"
            assert first.frame == "map"
            # stamped after sensing; how long after is T_rsu's figure (a busy host stretches it)
            assert fake.t0 <= first.sensed_at <= first.stamp < first.sensed_at + 10.0
            assert len(first.objects) == 2
            health = inbox.wait_for(Health, lambda h: h.counters.get("published", 0) > 0)
            assert health.rates["packets_per_s"] > 0
            assert health.temperature_c == fake.temperature_c  # the unit's, from its packets
            assert health.lidar is not None  # and its DIFOP's diagnosis block
            assert health.lidar.bottom_board_c == fake.temperature_c
            assert health.lidar.motor_rpm == 600.0
            assert not health.lidar.utc_lock
            assert health.counters["frames"] > 0
            assert health.t_rsu_ms > 0
            assert health.rates["t_rsu_max_ms"] >= health.t_rsu_ms
            scraped = requests.get(f"http://127.0.0.1:{metrics_port}/metrics", timeout=5).text
            assert 'smdt_rsu_events_total{name="frames",rsu="rsu-3"}' in scraped
            assert "smdt_rsu_t_rsu_seconds_count" in scraped
            assert 'smdt_rsu_lidar_temperature_celsius{rsu="rsu-3"} 41.5' in scraped
            assert 'smdt_rsu_lidar_board_temperature_celsius{board="bottom",rsu="rsu-3"} 41.5' \
                in scraped
            assert 'smdt_rsu_lidar_time_lock{rsu="rsu-3",signal="utc"} 0.0' in scraped

            # Bad packets on the daemon's MSOP port are counted; the objects keep coming.
            tx.send_msop(b"\x00" * 100)
            tx.send_msop(b"\x13" * 1248)
            bad = inbox.wait_for(Health, lambda h: h.counters.get("bad_magic", 0) >= 1)
            assert bad.counters["wrong_length"] >= 1
            assert bad.status == "degraded"
            later = inbox.wait_for(ObjectList, lambda m: m.seq > first.seq + 1
                                   and near(m, Label.CAR, CAR_XY))
            assert later.sensed_at > first.sensed_at
            assert daemon.proc.poll() is None
        finally:
            done.set()
            sending.join()

    assert daemon.stop() == 0
    daemon.wait_notify("STOPPING")
    last = inbox.wait_for(Health, lambda h: h.status == "down", timeout=5.0)
    recorded = last.counters["recorded_TrackedObjects"]
    assert recorded == last.counters["published"] == last.counters["recorded_PointCloud2"]
    with Reader(bag) as reader:
        topics = {c.topic: (c.msgtype, c.msgcount) for c in reader.connections}
    assert topics["/tf_static"] == ("tf2_msgs/msg/TFMessage", 1)
    assert topics["/sensing/lidar/pointcloud"] == ("sensor_msgs/msg/PointCloud2", recorded)
    assert topics["/perception/object_recognition/tracking/objects"] == (msgs.TRACKED_OBJECTS,
                                                                         recorded)


def test_forged_difops_change_nothing_in_a_running_rsu(tmp_path, router, spawn) -> None:
    """Issue 13's attack: a DIFOP with another rpm and angle table, from another host of the
    field network and from the sensor's own address. The first is dropped as wrong_source, the
    second counted and not applied; the RSU keeps reporting the car where it stands."""
    port, session = router
    # port 0: the daemon binds MSOP/DIFOP itself and says what it got (STATUS=ports ...)
    config = field_copy(tmp_path, port, lidar={"msop_port": 0, "difop_port": 0})
    inbox = Inbox(session)
    daemon = spawn(config)
    bound = parse_status(daemon.wait_notify("STATUS")["STATUS"])
    assert bound is not None
    msop, difop = int(bound["msop"]), int(bound["difop"])
    fake = fake_rsu3(time.time())
    tilted = Calibration(fake.angles.vert_deg + 3.0, fake.angles.horiz_deg)
    forged = FakeLidar("RS80", corner_scene(time.time()), calibration=tilted, rpm=1200).difop()
    with (UdpLidarSender(fake, "127.0.0.1", msop, difop) as tx,
          socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as attacker):  # fmt: skip
        attacker.bind(("127.0.0.2", 0))
        daemon.wait_notify("READY", poke=tx.send_difop)
        fake = tx.fake = fake_rsu3(time.time())
        done = threading.Event()
        sending = threading.Thread(target=tx.send, kwargs={"revolutions": 60, "speed": 1.0,
                                                           "stop": done})
        sending.start()
        try:
            inbox.wait_for(ObjectList, lambda m: near(m, Label.CAR, CAR_XY))
            attacker.sendto(forged, ("127.0.0.1", difop))
            tx.send_difop(forged)  # as if from the sensor's address
            hit = inbox.wait_for(Health, lambda h: h.counters.get("wrong_source", 0) >= 1
                                 and h.counters.get("difop_rpm_changed", 0) >= 1)
            assert hit.counters["difop_calibration_changed"] >= 1
            assert hit.status == "degraded"
            # objects sensed after the forged DIFOPs still put the car where it stands
            after = inbox.wait_for(ObjectList, lambda m: m.sensed_at > hit.stamp
                                   and near(m, Label.CAR, CAR_XY))
            assert after.src == "rsu-3"
        finally:
            done.set()
            sending.join()
    assert "127.0.0.2" in daemon.output()
    assert "not applied" in daemon.output()
    assert daemon.stop() == 0


@pytest.mark.parametrize("mapping", ["ros2dds", "rmw_zenoh"])
def test_autoware_objects_through_both_mappings(tmp_path, router, spawn, mapping,
                                                rmw_key) -> None:
    port, session = router
    config = field_copy(tmp_path, port, perception={"source": "autoware",
                                                    "autoware": {"mapping": mapping}})
    inbox = Inbox(session)
    daemon = spawn(config)
    daemon.wait_notify("READY")
    daemon.wait_notify("WATCHDOG")  # from the main loop, at half of WATCHDOG_USEC
    topic = msgs.TRACKED_OBJECTS_TOPIC
    key = rmw_key(topic, msgs.TRACKED_OBJECTS) if mapping == "rmw_zenoh" else topic.strip("/")
    publisher = session.declare_publisher(key)
    seq = iter(range(1, 1_000_000))

    def put(data: bytes) -> None:
        attachment = None
        if mapping == "rmw_zenoh":  # without it rmw_zenoh subscribers drop the sample
            attachment = struct.pack("<qqB16s", next(seq), time.time_ns(), 16, bytes(16))
        publisher.put(data, attachment=attachment)

    # Autoware on the RSU reports in its LiDAR frame; the daemon brings it to the map.
    truth = [Object(track_id=7, label=Label.CAR, x=CAR_XY[0], y=CAR_XY[1], z=0.75, yaw=0.4,
                    vx=3.0, vy=1.0, length=4.5, width=1.8, height=1.5, existence=0.9),
             Object(track_id=8, label=Label.PEDESTRIAN, x=PEDESTRIAN_XY[0], y=PEDESTRIAN_XY[1],
                    z=0.85, length=0.5, width=0.5, height=1.7)]

    def publish() -> None:
        put(b"\x00\x01\x00\x00 not a TrackedObjects")
        msg = msgs.tracked_objects(truth, time.time(), frame_id="rsu_3_lidar", sensor_pose=RSU3)
        put(types.serialize(msg, msgs.TRACKED_OBJECTS))

    stop = threading.Event()

    def keep_publishing() -> None:  # until the daemon's subscription has reached the router
        while not stop.wait(0.05):
            publish()

    pub = threading.Thread(target=keep_publishing, daemon=True)
    pub.start()
    try:
        got = inbox.wait_for(ObjectList, lambda m: len(m.objects) == 2)
        health = inbox.wait_for(Health, lambda h: h.counters.get("received", 0) > 0)
    finally:
        stop.set()
        pub.join()
    car = next(o for o in got.objects if o.label == Label.CAR)
    walker = next(o for o in got.objects if o.label == Label.PEDESTRIAN)
    assert math.hypot(car.x - CAR_XY[0], car.y - CAR_XY[1]) < 1e-3
    assert math.hypot(walker.x - PEDESTRIAN_XY[0], walker.y - PEDESTRIAN_XY[1]) < 1e-3
    assert car.yaw == pytest.approx(0.4, abs=1e-4)
    assert (car.vx, car.vy) == pytest.approx((3.0, 1.0), abs=1e-4)
    assert got.frame == "map"
    assert got.sensed_at <= got.stamp
    assert health.counters["malformed"] >= 1
    assert health.rates["messages_per_s"] > 0
    assert daemon.stop() == 0


def test_a_capture_through_the_node_in_process(tmp_path) -> None:
    """`lidar.source: pcap` (paced like the sensor), the same node the daemon runs."""
    capture = tmp_path / "rsu3.pcap"
    write_pcap(capture, fake_rsu3(time.time()), revolutions=6)  # from the unit's LIDAR_IP
    # rsu.zenoh overrides transport.edge: a peer of its own, no router needed in-process
    config = field_copy(tmp_path, 0, lidar={"source": "pcap", "pcap": str(capture),
                                            "sensor_host": LIDAR_IP},
                        zenoh={"mode": "peer", "listen": [ANY_PORT]})
    got: queue.Queue[ObjectList | Health] = queue.Queue()
    node = RsuNode(load_deployment(config), "rsu-3")
    healths: list[Health] = []

    def on_message(_key: str, msg: ObjectList | Health) -> None:
        got.put(msg)
        if isinstance(msg, Health):
            healths.append(msg)

    subs = [subscribe(node.session, key("tokyotech", "rsu-3"), kind, on_message)
            for key, kind in ((keys.rsu_objects, ObjectList), (keys.rsu_health, Health))]
    try:
        node.open()
        while node.perception.failure() is None:  # until the capture has ended
            node.step(0.05)
        while node.step(0.0) is not None:
            pass
        assert node.ready()
        counts = node.counters()
        # a Health that reports the end: close() sends one more, but it races the session's close
        deadline = time.monotonic() + 10.0
        while time.monotonic() < deadline and not any(
                h.status == "down" and h.counters["published"] == counts["published"]
                for h in list(healths)):
            node.step(0.05)
    finally:
        node.close()
        for sub in subs:
            sub.undeclare()
    assert counts["frames_partial"] == 1  # the last turn, flushed at the end
    assert counts["published"] == counts["processed"] >= 4
    items = []
    while not got.empty():
        items.append(got.get())
    lists = [m for m in items if isinstance(m, ObjectList)]
    assert [m.seq for m in lists] == list(range(counts["published"]))
    assert near(lists[-1], Label.CAR, CAR_XY)
    assert near(lists[-1], Label.PEDESTRIAN, PEDESTRIAN_XY)
    final = [m for m in items if isinstance(m, Health)][-1]
    assert final.status == "down"
    assert final.counters["published"] == counts["published"]
