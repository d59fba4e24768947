"""Frames, transforms and polylines shared by every layer."""

from mmfnsim.geometry.frames import (
    GeoReference,
    carla_to_internal,
    carla_yaw_to_internal,
    gnss_to_internal,
    internal_to_carla,
    internal_to_gnss,
    internal_yaw_to_carla,
)
from mmfnsim.geometry.transforms import Location, Rotation, Transform, Vector3D, wrap_angle

__all__ = [
    "GeoReference",
    "Location",
    "Rotation",
    "Transform",
    "Vector3D",
    "carla_to_internal",
    "carla_yaw_to_internal",
    "gnss_to_internal",
    "internal_to_carla",
    "internal_to_gnss",
    "internal_yaw_to_carla",
    "wrap_angle",
]
