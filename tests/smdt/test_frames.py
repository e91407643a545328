"""Device map frames against a real geo-referenced SUMO net (SUMO's DRT game city, UTM 33N):
round trips to the millimetre, and agreement with sumolib's own lon/lat conversion."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import sumolib
import yaml
from pyproj import Transformer

from smdt.config import FrameConfig
from smdt.frames import DeviceFrame, FrameError, device_frame, mgrs_square_origin, net_location
from smdt.sumo_home import sumo_home

NET = Path(sumo_home()) / "tools" / "game" / "DRT" / "osm.net.xml"
ORIGIN = {"latitude": 52.44, "longitude": 13.51, "altitude": 40.0}
PROJECTORS = {
    "LocalCartesianUTM": {"projector_type": "LocalCartesianUTM", "vertical_datum": "WGS84",
                          "map_origin": ORIGIN},
    "TransverseMercator": {"projector_type": "TransverseMercator", "vertical_datum": "WGS84",
                           "map_origin": ORIGIN},
    "MGRS": {"projector_type": "MGRS", "vertical_datum": "WGS84", "mgrs_grid": "33UUU"},
}


@pytest.fixture(scope="module")
def net() -> sumolib.net.Net:
    return sumolib.net.readNet(str(NET))


def write(tmp_path: Path, info: dict) -> Path:
    path = tmp_path / "map_projector_info.yaml"
    path.write_text(yaml.safe_dump(info))
    return path


@pytest.mark.parametrize("kind", sorted(PROJECTORS))
def test_a_round_trip_through_the_projection_is_exact_to_the_millimetre(tmp_path, kind, net):
    frame = device_frame(FrameConfig(projector=write(tmp_path, PROJECTORS[kind])), NET,
                         "cavs[0].frame")
    rng = np.random.default_rng(7)
    xmin, ymin, xmax, ymax = net.getBoundary()
    pts = np.column_stack((rng.uniform(xmin, xmax, 500), rng.uniform(ymin, ymax, 500)))
    yaw = rng.uniform(-np.pi, np.pi, 500)
    dev_xy, dev_z, dev_yaw = frame.to_device(pts, np.full(500, 3.0), yaw)
    back_xy, back_z, back_yaw = frame.to_net(dev_xy, dev_z, dev_yaw)
    assert np.abs(back_xy - pts).max() < 1e-3
    assert np.abs(np.angle(np.exp(1j * (back_yaw - yaw)))).max() < 1e-4
    assert np.allclose(back_z, 3.0)
    if kind == "MGRS":  # map coordinates: UTM 33N from the corner of square UU, row U
        lon, lat = np.array([net.convertXY2LonLat(x, y) for x, y in pts[:5]]).T
        ex, ey = Transformer.from_crs("EPSG:4326", "EPSG:32633", always_xy=True).transform(
            lon, lat)
        assert np.allclose(dev_xy[:5], np.column_stack((ex - 300_000, ey - 5_800_000)),
                           atol=1e-3)


def test_the_net_position_agrees_with_sumolib(tmp_path, net):
    """A vehicle at a known lon/lat: its LocalCartesianUTM map coordinates, computed with
    pyproj alone, land where sumolib puts that lon/lat on the net."""
    frame = device_frame(FrameConfig(projector=write(tmp_path, PROJECTORS["LocalCartesianUTM"])),
                         NET, "cavs[0].frame")
    utm = Transformer.from_crs("EPSG:4326", "EPSG:32633", always_xy=True)
    ox, oy = utm.transform(ORIGIN["longitude"], ORIGIN["latitude"])
    for lon, lat in [(13.50, 52.43), (13.55, 52.45), (13.47, 52.44)]:
        ex, ey = utm.transform(lon, lat)
        xy, _, _ = frame.to_net(np.array([[ex - ox, ey - oy]]), np.zeros(1), np.zeros(1))
        assert np.allclose(xy[0], net.convertLonLat2XY(lon, lat), atol=1e-3)


def test_the_mgrs_square_of_tokyo():
    _, easting, northing = mgrs_square_origin("54SUE")  # Tokyo, 35.68 N 139.65 E
    assert (easting, northing) == (300_000.0, 3_900_000.0)
    with pytest.raises(FrameError, match="not an MGRS 100 km square"):
        mgrs_square_origin("54SIE")


def test_a_rigid_frame_moves_and_turns():
    frame = DeviceFrame.rigid(100.0, -50.0, 2.0, 90.0)
    xy, z, yaw = frame.to_net(np.array([[10.0, 0.0]]), np.array([1.0]), np.array([0.0]))
    assert np.allclose(xy, [[100.0, -40.0]])
    assert np.allclose(z, 3.0)
    assert np.allclose(yaw, np.pi / 2)
    back, bz, byaw = frame.to_device(xy, z, yaw)
    assert np.allclose(back, [[10.0, 0.0]])
    assert np.allclose(bz, 1.0)
    assert np.allclose(byaw, 0)


def test_errors_name_the_field_and_the_file(tmp_path):
    bad = write(tmp_path, {"projector_type": "local"})
    with pytest.raises(FrameError, match="projector_type 'local' cannot be geo-referenced"):
        device_frame(FrameConfig(projector=bad), NET, "cavs[0].frame")
    field = Path(__file__).resolve().parents[2] / "deploy" / "field.net.xml"
    assert net_location(field) is None
    good = write(tmp_path, PROJECTORS["MGRS"])
    with pytest.raises(FrameError, match=r"cavs\[0\]\.frame\.projector: the net .* no geo"):
        device_frame(FrameConfig(projector=good), field, "cavs[0].frame")
    with pytest.raises(ValueError, match="either rigid"):
        FrameConfig(x=1.0, projector=good)
