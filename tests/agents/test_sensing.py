"""RouteSensing's pose: the geo reference solved from the plan, GNSS back to metres, compass NaN -> 0."""

from __future__ import annotations

import math

import numpy as np
import pytest

from mmfn.agents.sensing import RouteSensing, calibrate_geo
from mmfnsim.geometry.frames import GeoReference, internal_to_gnss
from mmfnsim.geometry.transforms import Location, Rotation, Transform
from mmfnsim.map import RoadOption


def _plan(geo: GeoReference, points):
    gps, world = [], []
    for x, y in points:
        lat, lon, z = internal_to_gnss(x, y, 0.0, geo)
        gps.append(({"lat": float(lat), "lon": float(lon), "z": float(z)}, RoadOption.LANEFOLLOW))
        world.append((Transform(Location(x, -y, 0.0), Rotation(0.0, 0.0, 0.0)), RoadOption.LANEFOLLOW))
    return gps, world


@pytest.mark.parametrize("geo", [GeoReference(49.0, 8.0), GeoReference(0.0, 0.0), GeoReference(42.0, 2.0),
                                 GeoReference(-33.9, 151.2)])
def test_the_geo_reference_is_recovered_from_the_plan(geo):
    gps, world = _plan(geo, [(312.5, -87.25), (350.0, -87.25), (390.0, -60.0)])
    got = calibrate_geo(gps, world)
    assert got.lat_ref == pytest.approx(geo.lat_ref, abs=1e-9) and got.lon_ref == pytest.approx(geo.lon_ref, abs=1e-9)
    sensing = RouteSensing(gps, world, needs_map=False)
    for x, y in [(330.0, -80.0), (-1200.0, 2500.0)]:                 # on the route and 2.7 km away
        lat, lon, alt = internal_to_gnss(x, y, 0.0, geo)
        pose = sensing.pose_from({"gps": (0, np.array([lat, lon, alt])), "imu": (0, np.r_[np.zeros(6), 0.3])})
        assert abs(pose.x - x) < 1e-6 and abs(pose.y - y) < 1e-6
        assert pose.yaw == pytest.approx(math.pi / 2 - 0.3)


def test_a_nan_compass_counts_as_north():
    gps, world = _plan(GeoReference(49.0, 8.0), [(0.0, 0.0), (50.0, 0.0)])
    sensing = RouteSensing(gps, world, needs_map=False)
    lat, lon, alt = internal_to_gnss(10.0, 0.0, 0.0, GeoReference(49.0, 8.0))
    pose = sensing.pose_from({"gps": (0, np.array([lat, lon, alt])), "imu": (0, np.r_[np.zeros(6), np.nan])})
    assert pose.yaw == math.pi / 2


def test_an_empty_plan_is_refused():
    from mmfnsim.errors import AgentError

    with pytest.raises(AgentError, match="empty global plan"):
        RouteSensing([], [], needs_map=False)
