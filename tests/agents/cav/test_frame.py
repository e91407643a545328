"""A CAV whose Autoware map is its own frame (rigid offset and yaw from the net's): its poses
reach the cloud in net coordinates, and the route reaches Autoware.AI in its own frame."""

from __future__ import annotations

import numpy as np
import pytest

from smdt.fakes.rigs.cav import CavRig
from smdt.fakes.rigs.cav_field import RigOptions
from smdt.frames import DeviceFrame

pytestmark = pytest.mark.timeout(150)
FRAME = {"x": 1000.0, "y": -500.0, "yaw_deg": 30.0}


def distance_to(path: np.ndarray, points: np.ndarray) -> np.ndarray:
    return np.min(np.linalg.norm(points[:, None, :] - path[None, :, :], axis=2), axis=1)


def test_poses_go_up_in_the_net_frame_and_routes_come_down_in_the_vehicles(tmp_path):
    rig = CavRig(tmp_path, RigOptions(can=False, start_s=0.0, speed_mps=2.0, frame=FRAME))
    frame = DeviceFrame.rigid(FRAME["x"], FRAME["y"], 0.0, FRAME["yaw_deg"])
    try:
        rig.start()
        assert rig.observer.wait(lambda o: len(o.states) >= 20, 60)
        path = rig._default_path()  # the default route in net coordinates
        up = np.array([(s.x, s.y) for s in rig.observer.states[-10:]])
        assert distance_to(path, up).max() < 3.0  # on the road, in the net's frame
        assert rig.ai is not None
        assert rig.ai.loader.wait(lambda f: bool(f.lanes), 30)
        local = rig.ai.lane_xy()
        assert local is not None
        # what Autoware got is the route in its own frame: far from the net's numbers, and
        # back on the road once brought into the net's frame
        assert distance_to(path, local).min() > 100.0
        back, _, _ = frame.to_net(local, np.zeros(len(local)), np.zeros(len(local)))
        assert distance_to(path, back).max() < 1.0
    finally:
        codes = rig.stop()
    assert codes == {"cav": 0, "cloud": 0}
