"""RSU recordings: an MCAP ROS 2 bag written with real message types and read back (types,
counts, values); replay through the detector and of the object lists; `smdt rsu replay` as a
process publishing ObjectLists on zenoh."""

from __future__ import annotations

import math
import queue
import subprocess
import sys
import threading
import time
from pathlib import Path
from typing import Any

import msgspec
import numpy as np
import pytest
import yaml
from rosbags.rosbag2 import Reader
from scipy.spatial.transform import Rotation

from smdt.agents.rsu.bag.pointcloud2 import PointCloudError, cloud_msg, frame_of_cloud
from smdt.agents.rsu.bag.record import (
    OBJECTS_TOPIC,
    POINTS_TOPIC,
    TF_STATIC_TOPIC,
    BagRecorder,
    free_bag_path,
)
from smdt.agents.rsu.bag.replay import BagReplay, ReplayError, bag_info, play, recorded_track_id
from smdt.agents.rsu.detector.detections import TrackedObject
from smdt.agents.rsu.detector.detector import Detector
from smdt.agents.rsu.detector.pose import SensorPose
from smdt.agents.rsu.perception.protocol import in_range, wire_objects
from smdt.config import LidarConfig, Pose, RsuConfig
from smdt.drivers.autoware import messages as msgs
from smdt.drivers.autoware.convert import convert_objects
from smdt.drivers.autoware.types import typestore
from smdt.drivers.robosense import LidarFrame, LidarStream
from smdt.fakes.lidar.scene import Box, Scene
from smdt.fakes.lidar.unit import FakeLidar
from smdt.messages import Label, Object, ObjectList
from smdt.transport import subscribe

T0 = 1_790_000_000.0
RSU = RsuConfig(id="rsu-9", pose=Pose(x=100.0, y=50.0, z=4.5, yaw_deg=-30.0), range_m=40.0,
                lidar=LidarConfig(model="RS80"))
CAR_XY, WALKER_XY = (112.0, 46.0), (104.0, 58.0)
REVOLUTIONS = 6


def assert_same_objects(got: list[Object], want: list[Object]) -> None:
    """Equal ids and labels; numbers equal up to the float32 fields of the ROS messages."""
    assert [(o.track_id, o.label) for o in got] == [(o.track_id, o.label) for o in want]
    for a, b in zip(got, want, strict=True):
        for name in ("x", "y", "z", "yaw", "vx", "vy", "length", "width", "height", "existence"):
            assert getattr(a, name) == pytest.approx(getattr(b, name), abs=1e-5), name


def frames() -> list[LidarFrame]:
    scene = Scene(boxes=(Box(*CAR_XY, 0.75, 4.5, 1.8, 1.5, -0.5, "car"),
                         Box(*WALKER_XY, 0.85, 0.5, 0.5, 1.7, 0.0, "pedestrian")),
                  ground_z=0.0, t_ref=T0)
    fake = FakeLidar("RS80", scene, mount=SensorPose(**RSU.pose.model_dump()), t0=T0)
    stream = LidarStream("RS80", calibration=fake.angles)
    out = []
    for r in range(REVOLUTIONS + 1):
        out += [f for f in stream.feed_msop(fake.revolution(r)) if f.complete]
    return out[:REVOLUTIONS]


@pytest.fixture(scope="module")
def recorded(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Any]:
    """A bag as the daemon writes it: every frame's points and its published objects."""
    path = tmp_path_factory.mktemp("rec") / "bag"
    detector = Detector(SensorPose(**RSU.pose.model_dump()))
    clock = iter(T0 + 1.0 + 0.1 * k for k in range(1000))
    recorder = BagRecorder(path, site="testsite", rsu=RSU, points=True, clock=lambda: next(clock))
    lists = []
    got = frames()
    for frame in got:
        objects, _ = wire_objects(detector.process(frame).objects)
        objects, _ = in_range(objects, RSU)
        recorder.write_objects(objects, frame.stamp)
        recorder.write_points(frame)
        lists.append((frame.stamp, objects))
    recorder.close()
    assert recorder.counts["record_errors"] == 0
    assert lists[-1][1], "the detector found nothing to record"
    return {"path": recorder.path, "frames": got, "lists": lists}


def test_the_bag_holds_real_ros_types_counts_and_values(recorded: dict[str, Any]) -> None:
    store = typestore()
    frames_in, lists = recorded["frames"], recorded["lists"]
    with Reader(recorded["path"]) as reader:
        assert reader.connections[0].digest.startswith("RIHS01_")
        types = {c.topic: c.msgtype for c in reader.connections}
        counts = {c.topic: c.msgcount for c in reader.connections}
        messages = [(c.topic, store.deserialize_cdr(raw, c.msgtype))
                    for c, _, raw in reader.messages()]
    assert types == {TF_STATIC_TOPIC: "tf2_msgs/msg/TFMessage",
                     POINTS_TOPIC: "sensor_msgs/msg/PointCloud2",
                     OBJECTS_TOPIC: "autoware_perception_msgs/msg/TrackedObjects"}
    assert counts == {TF_STATIC_TOPIC: 1, POINTS_TOPIC: REVOLUTIONS, OBJECTS_TOPIC: REVOLUTIONS}

    (tf,) = [m for t, m in messages if t == TF_STATIC_TOPIC]
    (transform,) = tf.transforms
    assert (transform.header.frame_id, transform.child_frame_id) == ("map", "rsu_9_lidar")
    tr, q = transform.transform.translation, transform.transform.rotation
    assert (tr.x, tr.y, tr.z) == (100.0, 50.0, 4.5)
    assert Rotation.from_quat([q.x, q.y, q.z, q.w]).as_euler("xyz", degrees=True)[2] == \
        pytest.approx(-30.0)

    clouds = [m for t, m in messages if t == POINTS_TOPIC]
    cloud, frame = clouds[2], frames_in[2]
    assert [(f.name, f.offset, f.datatype) for f in cloud.fields] == [
        ("x", 0, 7), ("y", 4, 7), ("z", 8, 7), ("intensity", 12, 2), ("ring", 14, 4),
        ("t", 16, 8)]
    assert (cloud.width, cloud.height, cloud.point_step) == (len(frame), 1, 24)
    assert cloud.header.frame_id == "rsu_9_lidar"
    back = frame_of_cloud(cloud)
    assert back.stamp == pytest.approx(frame.stamp, abs=1e-9)
    for name in ("x", "y", "z", "intensity", "ring", "t"):
        np.testing.assert_array_equal(getattr(back, name), getattr(frame, name))

    object_msgs = [m for t, m in messages if t == OBJECTS_TOPIC]
    for msg, (stamp, objects) in zip(object_msgs, lists, strict=True):
        assert msg.header.frame_id == "map"
        assert msg.header.stamp.sec + msg.header.stamp.nanosec * 1e-9 == pytest.approx(stamp)
        ids = [recorded_track_id(o.object_id.uuid) for o in msg.objects]
        assert ids == [o.track_id for o in objects]
        conv = [msgspec.structs.replace(o, track_id=i)
                for o, i in zip(convert_objects(msg).objects, ids, strict=True)]
        assert_same_objects(conv, objects)

    info = bag_info(recorded["path"])
    assert (info.site, info.rsu_id) == ("testsite", "rsu-9")
    assert info.rsu_config().pose == RSU.pose


def test_replay_through_the_detector_and_of_the_object_lists(recorded: dict[str, Any]) -> None:
    info = bag_info(recorded["path"])
    from_points = BagReplay(info, info.rsu_config())
    assert from_points.source == "points"
    results = list(from_points.results())
    assert len(results) == REVOLUTIONS
    last = results[-1][1]
    labels = {o.label for o in last.objects}
    assert labels == {Label.CAR, Label.PEDESTRIAN}
    car = next(o for o in last.objects if o.label == Label.CAR)
    assert math.hypot(car.x - CAR_XY[0], car.y - CAR_XY[1]) < 0.5
    assert last.sensed_at == pytest.approx(recorded["frames"][-1].stamp)

    from_lists = BagReplay(info, info.rsu_config(), use_points=False)
    replayed = [r.objects for _, r in from_lists.results()]
    assert len(replayed) == len(recorded["lists"])
    for got, (_, want) in zip(replayed, recorded["lists"], strict=True):
        assert_same_objects(got, want)
    log_times = [t for t, _ in from_lists.results()]
    assert log_times == sorted(log_times)


class SteppedClock(threading.Event):
    """A stop event whose wait advances a fake clock instead of sleeping."""

    def __init__(self) -> None:
        super().__init__()
        self.now = 0.0

    def wait(self, timeout: float | None = None) -> bool:
        self.now += timeout or 0.0
        return self.is_set()


def test_play_paces_by_log_time_and_stops() -> None:
    paced = SteppedClock()
    sent: list[tuple[str, float]] = []
    items = iter([(10.0, "a"), (10.5, "b"), (12.0, "c")])
    assert play(items, lambda r: sent.append((r, paced.now)), speed=2.0, stop=paced,
                clock=lambda: paced.now) == 3
    assert sent == [("a", 0.0), ("b", 0.25), ("c", 1.0)]

    stop = threading.Event()
    assert play(iter([(0.0, "b"), (1.0, "x")]), lambda _r: stop.set(), speed=None,
                stop=stop) == 1


def test_bad_paths_and_clouds_are_named(tmp_path: Path, recorded: dict[str, Any]) -> None:
    with pytest.raises(ReplayError, match="not a ROS 2 bag"):
        bag_info(tmp_path)
    assert free_bag_path(tmp_path / "new", T0) == tmp_path / "new"
    taken = free_bag_path(recorded["path"], T0)
    assert taken.name.startswith("bag-")
    assert not taken.exists()
    cloud = cloud_msg(recorded["frames"][0], "lidar")
    cloud.fields = [f for f in cloud.fields if f.name != "ring"]
    with pytest.raises(PointCloudError, match=r"PointCloud2\.fields: no 'ring'"):
        frame_of_cloud(cloud)
    cloud = cloud_msg(recorded["frames"][0], "lidar")
    cloud.width += 10
    with pytest.raises(PointCloudError, match=r"PointCloud2\.data"):
        frame_of_cloud(cloud)



def replay_into(router: Any, key: str, want: int, *args: str) -> list[ObjectList]:
    """Run `smdt rsu replay ARGS` against the router; the first `want` lists on `key`."""
    port, session = router
    got: queue.Queue[ObjectList] = queue.Queue()
    sub = subscribe(session, key, ObjectList, lambda _k, m: got.put(m))
    try:
        proc = subprocess.run(
            [sys.executable, "-m", "smdt.cli", "rsu", "replay", *args, "--speed", "0",
             "--wait-subscribers", "10", "--connect", f"tcp/127.0.0.1:{port}"],
            check=False, capture_output=True, text=True, timeout=60)
        assert proc.returncode == 0, proc.stdout + proc.stderr
        received = []
        deadline = time.monotonic() + 10
        while len(received) < want and time.monotonic() < deadline:
            received.append(got.get(timeout=max(0.0, deadline - time.monotonic())))
    finally:
        sub.undeclare()
    return received


def test_replay_command_publishes_object_lists(recorded: dict[str, Any], router: Any) -> None:
    received = replay_into(router, "smdt/testsite/rsu/rsu-9/objects", REVOLUTIONS,
                           str(recorded["path"]), "--objects")
    assert [m.seq for m in received] == list(range(REVOLUTIONS))
    for msg, (_, want) in zip(received, recorded["lists"], strict=True):
        assert_same_objects(msg.objects, want)
    assert [m.sensed_at for m in received] == pytest.approx([s for s, _ in recorded["lists"]])
    assert all(m.src == "rsu-9" for m in received)


def test_replay_command_detects_as_a_configured_rsu(recorded: dict[str, Any], router: Any,
                                                    tmp_path: Path, deploy_dir: Path) -> None:
    """--config/--id: the deployment's site, id, pose and zenoh; the points through the
    detector."""
    port, _ = router
    config = tmp_path / "dep.yaml"
    config.write_text(yaml.safe_dump({
        "site": "othersite",
        "network": {"net": str(deploy_dir / "field.net.xml")},
        "transport": {"edge": {"mode": "client", "connect": [f"tcp/127.0.0.1:{port}"]},
                      "insecure": True},
        "rsus": [{"id": "rsu-9b", "pose": RSU.pose.model_dump(), "lidar": {"model": "RS80"}}],
    }))
    received = replay_into(router, "smdt/othersite/rsu/rsu-9b/objects", REVOLUTIONS,
                           str(recorded["path"]), "--config", str(config), "--id", "rsu-9b")
    assert [m.src for m in received] == ["rsu-9b"] * REVOLUTIONS
    car = next(o for o in received[-1].objects if o.label == Label.CAR)
    assert math.hypot(car.x - CAR_XY[0], car.y - CAR_XY[1]) < 0.5


def test_wire_objects_keep_the_schema_bounds() -> None:
    good = TrackedObject(1, int(Label.CAR), 110.0, 50.0, 0.7, 0.1, 1.0, 0.0, 4.5, 1.8, 1.5, 0.9)
    huge = TrackedObject(2, int(Label.CAR), 110.0, 50.0, 0.7, 0.1, 1.0, 0.0, 80.0, 1.8, 1.5, 0.9)
    far = TrackedObject(3, int(Label.PEDESTRIAN), 200.0, 50.0, 0.8, 0.0, 0.0, 0.0, 0.5, 0.5,
                        1.7, 1.0)
    objects, dropped = wire_objects([good, huge, far])
    assert [o.track_id for o in objects] == [1, 3]
    assert dropped["invalid"] == 1
    assert isinstance(objects[0], Object)
    assert objects[0].label is Label.CAR
    near, n_far = in_range(objects, RSU)
    assert ([o.track_id for o in near], n_far) == ([1], 1)
    assert msgs.TRACKED_OBJECTS_TOPIC == OBJECTS_TOPIC
