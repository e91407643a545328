"""The spinning-head caster gives the generic caster's hits on the same rays, and the packets
it renders decode back to the scene."""

from __future__ import annotations

import numpy as np
import pytest

from smdt.agents.rsu.detector.pose import SensorPose
from smdt.drivers.robosense import model_by_name
from smdt.fakes.lidar.calibration import default_calibration
from smdt.fakes.lidar.scene import Box, Scene, cast_rays
from smdt.fakes.lidar.spin import Head, cast_spinning

T0 = 1_800_000_000.0


def generic_rays(model_name: str, firings: int, step: float, mount: SensorPose | None
                 ) -> tuple[Head, np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """The rays of the first `firings` firings built one trigonometric call per ray."""
    model = model_by_name(model_name)
    calib = default_calibration(model)
    az = np.arange(firings) * step  # 0.01 deg
    frac = np.asarray(model.firing_us) / model.block_period_us
    h = np.radians((az[:, None] + step * frac) * 0.01)
    hf = h + np.radians(calib.horiz_deg)
    v = np.radians(calib.vert_deg)
    origins = np.stack([model.rx * np.cos(h), -model.rx * np.sin(h),
                        np.full_like(h, model.rz)], axis=-1).reshape(-1, 3)
    dirs = np.stack([np.cos(v) * np.cos(hf), -np.cos(v) * np.sin(hf),
                     np.broadcast_to(np.sin(v), h.shape)], axis=-1).reshape(-1, 3)
    if mount is not None:
        origins = mount.points_to_map(origins)
        dirs = (mount.rotation @ dirs.T).T
    times = T0 + np.arange(firings)[:, None] * model.block_period_us * 1e-6 \
        + model.firing_offsets_s()
    head = Head(turn=np.radians(step * frac * 0.01), horiz=np.radians(calib.horiz_deg),
                vert=v, rx=model.rx, rz=model.rz)
    return head, np.radians(az * 0.01), times, origins, dirs, times.ravel()


@pytest.mark.parametrize(("model", "mount"), [
    ("RS80", SensorPose(6.0, -6.0, 4.5, yaw_deg=135.0)),
    ("RS80", SensorPose(-82.0, -10.0, 4.5, yaw_deg=45.0, pitch_deg=4.0, roll_deg=-2.0)),
    ("RS32", None),
])
def test_same_hits_as_the_generic_caster(model: str, mount: SensorPose | None) -> None:
    if mount is None:
        boxes = (Box(8.0, 2.0, -1.0, 4.5, 1.8, 1.5, yaw=0.3, vx=-3.0),
                 Box(-5.0, -6.0, -1.0, 0.5, 0.5, 1.7, label="pedestrian"),
                 Box(0.5, 0.2, 0.0, 0.4, 0.4, 0.4))  # around the head itself
        ground = -1.8
    else:
        x, y = mount.x, mount.y
        boxes = (Box(x - 12.0, y + 3.0, 0.75, 4.5, 1.8, 1.5, yaw=1.2, vx=4.0, vy=1.0),
                 Box(x + 5.0, y - 20.0, 0.85, 0.5, 0.5, 1.7, label="pedestrian"),
                 Box(x, y, 2.0, 1.0, 1.0, 4.0, label="building"),  # the pole under the head
                 Box(x + 40.0, y + 40.0, 8.0, 3.0, 3.0, 3.0))  # above the horizon
        ground = 0.0
    scene = Scene(boxes=boxes, ground_z=ground, t_ref=T0)
    head, azimuth, times, origins, dirs, flat_times = generic_rays(model, 3000, 19.987, mount)
    fast = cast_spinning(scene, head, azimuth, times, mount)
    slow = cast_rays(scene, origins, dirs, flat_times)
    assert np.array_equal(fast.first_surface, slow.first_surface)
    assert np.array_equal(fast.last_surface, slow.last_surface)
    hit = np.isfinite(slow.first)
    assert np.array_equal(np.isfinite(fast.first), hit)
    assert np.allclose(fast.first[hit], slow.first[hit], rtol=1e-9, atol=1e-9)
    assert np.allclose(fast.last[hit], slow.last[hit], rtol=1e-9, atol=1e-9)
    assert (slow.first_surface >= 1).sum() > 100  # the boxes were really hit
