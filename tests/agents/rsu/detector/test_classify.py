"""Shape classes and completion of half-seen vehicles."""

from __future__ import annotations

import math

import numpy as np
import pytest

from smdt.agents.rsu.detector.boxfit import Footprints
from smdt.agents.rsu.detector.classify import classify, complete_boxes
from smdt.agents.rsu.detector.detections import Label


@pytest.mark.parametrize(
    ("dims", "label"),
    [
        ((0.5, 0.45, 1.7), Label.PEDESTRIAN),
        ((1.8, 0.6, 1.7), Label.BICYCLE),
        ((4.5, 1.8, 1.5), Label.CAR),
        ((4.4, 0.3, 1.5), Label.CAR),  # one side seen
        ((1.8, 1.3, 1.5), Label.CAR),  # seen end-on
        ((12.0, 2.5, 3.2), Label.BUS),
        ((7.5, 2.4, 3.0), Label.TRUCK),
        ((0.3, 0.3, 4.0), Label.UNKNOWN),  # a pole
        ((1.2, 1.0, 0.6), Label.UNKNOWN),  # a bush
        ((30.0, 1.0, 4.0), Label.UNKNOWN),  # a wall
    ],
)
def test_shapes_get_their_class(dims: tuple[float, float, float], label: Label) -> None:
    ln, w, h = (np.array([v]) for v in dims)
    got, prob = classify(ln, w, h, np.array([80]))
    assert got[0] == label
    assert 0.0 < prob[0] < 1.0


def test_confidence_grows_with_points_and_is_lower_for_unknown_shapes() -> None:
    ln, w, h = np.full(3, 4.5), np.full(3, 1.8), np.full(3, 1.5)
    _, prob = classify(ln, w, h, np.array([3, 30, 300]))
    assert prob[0] < prob[1] < prob[2]
    _, unknown = classify(np.array([30.0]), np.array([1.0]), np.array([3.0]), np.array([300]))
    assert unknown[0] < prob[2]


def test_a_one_sided_car_grows_away_from_the_sensor() -> None:
    # Seen broadside from the origin: only the near long side, at y = 9.1.
    boxes = Footprints(np.array([20.0]), np.array([9.1]), np.array([4.5]), np.array([0.2]),
                       np.array([0.0]))  # fmt: skip
    out = complete_boxes(boxes, np.array([int(Label.CAR)]), (0.0, 0.0))
    assert out.width[0] == pytest.approx(1.8)
    assert out.y[0] == pytest.approx(9.1 + 0.8)
    assert out.x[0] == pytest.approx(20.0)


def test_an_end_on_car_is_turned_and_lengthened() -> None:
    boxes = Footprints(np.array([30.0]), np.array([0.0]), np.array([1.8]), np.array([1.2]),
                       np.array([math.pi / 2]))  # fmt: skip
    out = complete_boxes(boxes, np.array([int(Label.CAR)]), (0.0, 0.0))
    assert out.length[0] == pytest.approx(4.4)
    assert out.width[0] == pytest.approx(1.8)
    assert abs(math.sin(out.yaw[0])) < 1e-9
    assert out.x[0] == pytest.approx(30.0 + (4.4 - 1.2) / 2)
