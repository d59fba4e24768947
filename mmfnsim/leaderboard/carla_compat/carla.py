"""The part of CARLA 0.9.10's ``carla`` module that leaderboard agents touch, for agent files run here.

``VehicleControl``, ``Vector3D``, ``Location``, ``Rotation`` and ``Transform`` are the simulator's own
classes (so the evaluator takes an agent's control as it is and ``_global_plan_world_coord`` holds
these Transforms); ``GeoLocation`` and ``WeatherParameters`` are value types.  Installed as ``carla``
only while an agent file is imported and only when no real ``carla`` is importable
(:mod:`mmfnsim.leaderboard.carla_compat`).
"""

from __future__ import annotations

from mmfnsim.geometry.transforms import Location, Rotation, Transform, Vector3D
from mmfnsim.sensors.weather import PRESETS
from mmfnsim.world.control import VehicleControl

__all__ = ["GeoLocation", "Location", "Rotation", "Transform", "Vector3D", "VehicleControl", "WeatherParameters"]


class GeoLocation:
    """``carla.GeoLocation(latitude, longitude, altitude)``: degrees, degrees, metres."""

    __slots__ = ("latitude", "longitude", "altitude")

    def __init__(self, latitude=0.0, longitude=0.0, altitude=0.0):
        self.latitude, self.longitude, self.altitude = float(latitude), float(longitude), float(altitude)

    def __eq__(self, other) -> bool:
        if not isinstance(other, GeoLocation):
            return NotImplemented
        return (self.latitude, self.longitude, self.altitude) == (other.latitude, other.longitude, other.altitude)

    __hash__ = None

    def __repr__(self) -> str:
        return (f"GeoLocation(latitude={self.latitude:.6f}, longitude={self.longitude:.6f}, "
                f"altitude={self.altitude:.6f})")


_WEATHER_FIELDS = ("cloudiness", "precipitation", "precipitation_deposits", "wind_intensity", "sun_azimuth_angle",
                   "sun_altitude_angle", "fog_density", "fog_distance", "fog_falloff", "wetness")


class WeatherParameters:
    """``carla.WeatherParameters``: every argument defaults to 0.0 (CARLA 0.9.10); the presets are class attributes.

    The 14 presets (``WeatherParameters.ClearNoon`` ... ``SoftRainSunset``) carry the numbers of
    :data:`mmfnsim.sensors.weather.PRESETS`.
    """

    __slots__ = _WEATHER_FIELDS

    def __init__(self, cloudiness=0.0, precipitation=0.0, precipitation_deposits=0.0, wind_intensity=0.0,
                 sun_azimuth_angle=0.0, sun_altitude_angle=0.0, fog_density=0.0, fog_distance=0.0, fog_falloff=0.0,
                 wetness=0.0):
        values = (cloudiness, precipitation, precipitation_deposits, wind_intensity, sun_azimuth_angle,
                  sun_altitude_angle, fog_density, fog_distance, fog_falloff, wetness)
        for name, value in zip(_WEATHER_FIELDS, values):
            setattr(self, name, float(value))

    def __eq__(self, other) -> bool:
        if not isinstance(other, WeatherParameters):
            return NotImplemented
        return all(getattr(self, f) == getattr(other, f) for f in _WEATHER_FIELDS)

    __hash__ = None

    def __repr__(self) -> str:
        return "WeatherParameters(" + ", ".join(f"{f}={getattr(self, f):g}" for f in _WEATHER_FIELDS) + ")"


for _name, _preset in PRESETS.items():
    setattr(WeatherParameters, _name, WeatherParameters(*(getattr(_preset, f) for f in _WEATHER_FIELDS)))
del _name, _preset
