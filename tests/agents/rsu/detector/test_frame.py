"""The point-frame check at the detector's boundary."""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np
import pytest

from smdt.agents.rsu.detector.frame import PointFrame, PointFrameError, validate_frame


def _frame(n: int = 5, **over: object) -> SimpleNamespace:
    cols = {
        "x": np.linspace(1, 5, n),
        "y": np.zeros(n),
        "z": np.full(n, -4.0),
        "intensity": np.arange(n, dtype=np.uint8),
        "ring": np.arange(n, dtype=np.uint16),
        "t": 10.0 + np.arange(n) * 1e-3,
        "stamp": 10.0,
    }
    cols.update(over)
    return SimpleNamespace(**cols)


def test_a_good_frame_passes_unchanged() -> None:
    clean, dropped = validate_frame(_frame())
    assert isinstance(clean, PointFrame)
    assert dropped == 0
    assert len(clean) == 5
    assert clean.ring.dtype == np.uint16
    np.testing.assert_array_equal(clean.xyz()[:, 0], np.linspace(1, 5, 5))


def test_non_finite_points_are_dropped_and_counted() -> None:
    x = np.linspace(1, 5, 5)
    x[1] = np.nan
    z = np.full(5, -4.0)
    z[3] = np.inf
    clean, dropped = validate_frame(_frame(x=x, z=z))
    assert dropped == 2
    assert len(clean) == 3
    np.testing.assert_array_equal(clean.ring, [0, 2, 4])


@pytest.mark.parametrize(
    ("over", "field"),
    [
        ({"y": np.zeros(4)}, "y"),
        ({"x": np.zeros((5, 1))}, "x"),
        ({"intensity": np.array(["a"] * 5)}, "intensity"),
        ({"intensity": np.full(5, 300)}, "intensity"),
        ({"ring": np.full(5, 1.5)}, "ring"),
        ({"stamp": float("nan")}, "stamp"),
        ({"stamp": "10"}, "stamp"),
        ({"t": np.full(5, 99.0)}, "t"),
    ],
)
def test_a_malformed_frame_names_its_field(over: dict[str, object], field: str) -> None:
    with pytest.raises(PointFrameError) as err:
        validate_frame(_frame(**over))
    assert err.value.field == field
    assert f"PointFrame.{field}" in str(err.value)


def test_a_missing_array_is_reported() -> None:
    frame = _frame()
    del frame.ring
    with pytest.raises(PointFrameError, match="ring: missing"):
        validate_frame(frame)
