"""An RSU recording read as Foxglove reads it: with the `mcap` package, not rosbags' reader —
every channel has a ros2msg schema that carries its dependencies' definitions, CDR messages,
and the messages decode back to what was recorded."""

from __future__ import annotations

from pathlib import Path

import mcap.reader as mcap_reader  # the test extra installs it: a missing one fails
import pytest

from smdt.agents.rsu.bag.record import OBJECTS_TOPIC, TF_STATIC_TOPIC, BagRecorder
from smdt.config import LidarConfig, Pose, RsuConfig
from smdt.drivers.autoware.types import typestore
from smdt.messages import Label, Object

T0 = 1_790_000_000.0
RSU = RsuConfig(id="rsu-7", pose=Pose(x=20.0, y=-5.0, z=4.5, yaw_deg=90.0), range_m=40.0,
                lidar=LidarConfig(model="RS80"))


def test_rsu_recording_opens_with_the_mcap_reader(tmp_path: Path) -> None:
    clock = iter(T0 + 0.1 * k for k in range(100))
    rec = BagRecorder(tmp_path / "bag", site="s", rsu=RSU, points=False,
                      clock=lambda: next(clock))
    lists = [[Object(track_id=1, label=Label.CAR, x=21.0 + k, y=-4.0, vx=1.0, length=4.5,
                     width=1.8, height=1.5),
              Object(track_id=2, label=Label.PEDESTRIAN, x=25.0, y=-2.0 - k)] for k in range(4)]
    for k, objects in enumerate(lists):
        rec.write_objects(objects, T0 + 0.1 * k)
    rec.close()
    (path,) = rec.path.glob("*.mcap")
    store = typestore()
    with path.open("rb") as f:
        reader = mcap_reader.make_reader(f)
        summary = reader.get_summary()
        assert summary is not None
        channels = {c.topic: c for c in summary.channels.values()}
        assert set(channels) == {TF_STATIC_TOPIC, OBJECTS_TOPIC}
        for channel in channels.values():
            assert channel.message_encoding == "cdr"
            schema = summary.schemas[channel.schema_id]
            assert schema.encoding == "ros2msg"
        objects_schema = summary.schemas[channels[OBJECTS_TOPIC].schema_id]
        assert objects_schema.name == "autoware_perception_msgs/msg/TrackedObjects"
        # Foxglove parses a schema on its own: the nested types must be spelled out in it
        assert b"MSG: autoware_perception_msgs/TrackedObject" in objects_schema.data
        assert summary.schemas[channels[TF_STATIC_TOPIC].schema_id].name == \
            "tf2_msgs/msg/TFMessage"
        got = []
        for schema, channel, message in reader.iter_messages(topics=[OBJECTS_TOPIC]):
            msg = store.deserialize_cdr(message.data, schema.name)
            got.append(msg)
            assert channel.topic == OBJECTS_TOPIC
        assert summary.statistics is not None
        assert summary.statistics.message_count == len(lists) + 1  # + /tf_static
    assert len(got) == len(lists)
    for msg, objects in zip(got, lists, strict=True):
        assert msg.header.frame_id == "map"
        xs = sorted(o.kinematics.pose_with_covariance.pose.position.x for o in msg.objects)
        assert xs == pytest.approx(sorted(o.x for o in objects))
