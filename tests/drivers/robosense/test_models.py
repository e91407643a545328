"""Model detection from MSOP magic bytes: the magic names a family, never one model."""

from __future__ import annotations

from smdt.drivers.robosense import detect_model
from smdt.drivers.robosense.models import RS32, RS80, models_with_magic
from smdt.fakes.lidar.scene import Scene
from smdt.fakes.lidar.unit import FakeLidar


def test_shared_magic_is_never_taken_for_one_model() -> None:
    for model, family in ((RS32, ("RS16", "RS32", "RS-BP")),
                          (RS80, ("RS48", "RS80", "RS128", "Helios"))):  # fmt: skip
        packet = FakeLidar(model, Scene(ground_z=None)).render(0, 1)[0].tobytes()
        assert models_with_magic(packet) == family
        assert detect_model(packet) is None
    assert models_with_magic(b"\x00" * 1248) == ()
    assert models_with_magic(bytes.fromhex("55AA050A")) == ()  # too short to be either
