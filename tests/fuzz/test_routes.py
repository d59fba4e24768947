"""Route XML (``parse_routes``): any file gives routes or one RouteError line."""

from __future__ import annotations

from pathlib import Path

import pytest
from hypothesis import given
from hypothesis import strategies as st

from mmfnsim.errors import RouteError
from mmfnsim.leaderboard.route_file import parse_routes
from tests.fuzz.strategies import FUZZ, expect_clear, mutated_xml

ROUTES = Path(__file__).resolve().parents[2] / "routes"
NEAT12 = (ROUTES / "neat12.xml").read_text()
WEATHER = '''<routes>
  <route id="3" town="Meadowvale">
    <weather cloudiness="30" precipitation="0" precipitation_deposits="0" wind_intensity="0.35"
             sun_azimuth_angle="0" sun_altitude_angle="70" wetness="0" fog_distance="0" fog_density="0"/>
    <waypoint x="97.0" y="-101.75" z="0.0"/>
    <waypoint x="283.0" y="-1.75" z="0.0"/>
  </route>
</routes>
'''


@pytest.fixture(scope="module")
def path(tmp_path_factory) -> Path:
    return tmp_path_factory.mktemp("routes") / "r.xml"


def _parse(path: Path, data: bytes):
    path.write_bytes(data)
    out = expect_clear(lambda: parse_routes(path))
    if isinstance(out, Exception):
        assert isinstance(out, RouteError) and out.file == str(path)
    else:
        for route in out:
            assert route.keypoints.shape[0] >= 2 and route.keypoints.shape[1] == 3


@FUZZ
@given(text=st.one_of(mutated_xml(NEAT12), mutated_xml(WEATHER)))
def test_mutated_route_files(path, text):
    _parse(path, text.encode("utf-8", "surrogatepass"))


@FUZZ
@given(data=st.binary(max_size=300))
def test_random_bytes(path, data):
    _parse(path, data)
