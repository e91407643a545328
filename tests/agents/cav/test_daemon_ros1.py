"""`smdt cav` with `autoware.loader: ros1` as a real process beside a real ROS 1 master: the
route it starts with reaches a rospy subscriber as the LaneArray of the installed file."""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest

from smdt.fakes.rigs.cav import CavRig
from smdt.fakes.rigs.cav_field import RigOptions
from smdt.waypoints import parse_waypoints

pytestmark = pytest.mark.timeout(300)


def test_the_cav_daemon_latches_its_route_on_ros1(rosmaster, ros1_listener, tmp_path):
    class Ros1Rig(CavRig):
        def deployment(self) -> dict[str, Any]:
            d = super().deployment()
            d["cavs"][0]["autoware"].update(loader="ros1", ros1={
                "master_uri": rosmaster.uri, "ros_ip": "127.0.0.1",
                "log_dir": str(self.dir / "ros")})
            return d

    lane_rule = ros1_listener()
    (tmp_path / "rig").mkdir()
    rig = Ros1Rig(tmp_path / "rig", RigOptions(start_s=0.0, speed_mps=0.0)).start()
    try:
        got = lane_rule.next(120.0)["lanes"][0]["waypoints"]
        installed = parse_waypoints((tmp_path / "rig" / "waypoints" / "smdt_route.csv")
                                    .read_bytes())
        assert np.array([(w["x"], w["y"]) for w in got]) == pytest.approx(installed.xy,
                                                                          abs=1e-9)
        assert [w["steering_state"] for w in got] == installed.columns[
            "steering_flag"].astype(int).tolist()
        assert not rig.ai.loader.lanes  # nothing went the zenoh way
    finally:
        codes = rig.stop()
    assert codes == {"cav": 0, "cloud": 0}
