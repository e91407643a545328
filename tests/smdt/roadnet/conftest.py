"""The real city net both roadnet test files check against: SUMO's DRT game map (tools/game)."""

from __future__ import annotations

from pathlib import Path

import pytest

from smdt.roadnet.net import RoadNet
from smdt.roadnet.sumo import load_roadnet
from smdt.sumo_home import sumo_tools_dir


@pytest.fixture(scope="session")
def city_file() -> Path:
    return sumo_tools_dir() / "game" / "DRT" / "osm.net.xml"


@pytest.fixture(scope="session")
def city(city_file: Path) -> RoadNet:
    return load_roadnet(city_file)
