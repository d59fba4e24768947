"""The one place where frames are converted.

Internal frame: OpenDRIVE inertial, right-handed, x east, y north, z up, yaw in radians
counter-clockwise from +x.  CARLA world frame: left-handed, ``y_carla = -y``,
``yaw_carla_deg = -degrees(yaw)``.  GNSS: the leaderboard's Mercator conversion
(leaderboard-1.0 spec section 2.3), applied to CARLA coordinates.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from mmfnsim.errors import MapError

EARTH_RADIUS_EQUA = 6378137.0  # leaderboard route_manipulation.py


def carla_to_internal(x, y, z=0.0):
    """CARLA (x, y, z) -> internal (x, y, z); works on scalars and arrays."""
    return x, -y, z


def internal_to_carla(x, y, z=0.0):
    """Internal (x, y, z) -> CARLA (x, y, z); works on scalars and arrays."""
    return carla_to_internal(x, y, z)


def carla_yaw_to_internal(yaw_deg):
    """CARLA yaw in degrees (clockwise seen from above) -> internal yaw in radians (CCW)."""
    return -np.radians(yaw_deg)


def internal_yaw_to_carla(yaw_rad):
    """Internal yaw in radians -> CARLA yaw in degrees, wrapped to (-180, 180]."""
    return np.mod(-np.degrees(yaw_rad) + 180.0, 360.0) - 180.0


@dataclass(frozen=True)
class GeoReference:
    """Reference latitude / longitude of a map (OpenDRIVE ``geoReference``, default 42 / 2)."""

    lat_ref: float = 42.0  # leaderboard route_manipulation._get_latlon_ref default
    lon_ref: float = 2.0

    @classmethod
    def parse(cls, text: str | None) -> GeoReference:
        """Read ``+lat_0=`` / ``+lon_0=`` from a proj string the way the leaderboard does.

        A value that is not a finite number raises :class:`MapError` (the leaderboard crashes).
        """
        values = {"+lat_0": cls.lat_ref, "+lon_0": cls.lon_ref}
        for item in (text or "").split():
            key, equals, raw = item.partition("=")
            if equals and key in values:
                try:
                    values[key] = float(raw)
                except ValueError:
                    values[key] = math.nan
                if not math.isfinite(values[key]):
                    raise MapError(f"geoReference {key}={raw!r} is not a finite number")
        return cls(values["+lat_0"], values["+lon_0"])


def internal_to_gnss(x, y, z, geo: GeoReference):
    """Internal position -> (lat, lon, alt) in degrees / metres (spec 2.3, on CARLA x / y)."""
    cx, cy = np.asarray(x, dtype=float), -np.asarray(y, dtype=float)
    scale = math.cos(geo.lat_ref * math.pi / 180.0)
    mx = scale * geo.lon_ref * math.pi * EARTH_RADIUS_EQUA / 180.0 + cx
    my = scale * EARTH_RADIUS_EQUA * math.log(math.tan((90.0 + geo.lat_ref) * math.pi / 360.0)) - cy
    lon = mx * 180.0 / (math.pi * EARTH_RADIUS_EQUA * scale)
    lat = 360.0 * np.arctan(np.exp(my / (EARTH_RADIUS_EQUA * scale))) / math.pi - 90.0
    return lat, lon, np.asarray(z, dtype=float)


def gnss_to_internal(lat, lon, alt, geo: GeoReference):
    """Inverse of :func:`internal_to_gnss`."""
    scale = math.cos(geo.lat_ref * math.pi / 180.0)
    mx = np.asarray(lon, dtype=float) * math.pi * EARTH_RADIUS_EQUA * scale / 180.0
    my = EARTH_RADIUS_EQUA * scale * np.log(np.tan((90.0 + np.asarray(lat, dtype=float)) * math.pi / 360.0))
    cx = mx - scale * geo.lon_ref * math.pi * EARTH_RADIUS_EQUA / 180.0
    cy = scale * EARTH_RADIUS_EQUA * math.log(math.tan((90.0 + geo.lat_ref) * math.pi / 360.0)) - my
    return cx, -cy, np.asarray(alt, dtype=float)
