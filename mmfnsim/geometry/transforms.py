"""CARLA 0.9.10's ``Vector3D`` / ``Location`` / ``Rotation`` / ``Transform`` value types (CARLA frame, degrees).

They exist for the agent API (``_global_plan_world_coord`` holds ``Transform`` objects, and an
unchanged leaderboard agent gets them as ``carla.Location`` ... through
:mod:`mmfnsim.leaderboard.carla_compat`), so that agents that read ``transform.location.x``, add
Locations or call ``transform.transform(point)`` port unchanged.  Components are Python floats
(CARLA stores float32).  Internally the simulator works in the OpenDRIVE frame with numpy arrays.
"""

from __future__ import annotations

import math

import numpy as np


def wrap_angle(a):
    """Wrap radians to [-pi, pi)."""
    return np.mod(np.add(a, np.pi), 2 * np.pi) - np.pi


class Vector3D:
    """``carla.Vector3D``: mutable x, y, z; ``+ -`` between vectors, ``* /`` by a number, ``== !=``."""

    __slots__ = ("x", "y", "z")

    def __init__(self, x=0.0, y=0.0, z=0.0):
        if isinstance(x, Vector3D):   # CARLA's conversion constructor, e.g. Location(vector)
            x, y, z = x.x, x.y, x.z
        self.x, self.y, self.z = float(x), float(y), float(z)

    def _result(self, other) -> type[Vector3D]:
        """Location op Location stays a Location (CARLA binds both); anything else is a Vector3D."""
        return type(self) if type(self) is type(other) else Vector3D

    def __add__(self, other: Vector3D) -> Vector3D:
        if not isinstance(other, Vector3D):
            return NotImplemented
        return self._result(other)(self.x + other.x, self.y + other.y, self.z + other.z)

    def __sub__(self, other: Vector3D) -> Vector3D:
        if not isinstance(other, Vector3D):
            return NotImplemented
        return self._result(other)(self.x - other.x, self.y - other.y, self.z - other.z)

    def __mul__(self, k: float) -> Vector3D:
        if isinstance(k, Vector3D):
            return NotImplemented
        return Vector3D(self.x * k, self.y * k, self.z * k)

    __rmul__ = __mul__

    def __truediv__(self, k: float) -> Vector3D:
        if isinstance(k, Vector3D):
            return NotImplemented
        return Vector3D(self.x / k, self.y / k, self.z / k)

    def __rtruediv__(self, k: float) -> Vector3D:
        return Vector3D(k / self.x, k / self.y, k / self.z)

    def __eq__(self, other) -> bool:
        if not isinstance(other, Vector3D):
            return NotImplemented
        return (self.x, self.y, self.z) == (other.x, other.y, other.z)

    __hash__ = None  # mutable, as CARLA's

    def __repr__(self) -> str:
        return f"{type(self).__name__}(x={self.x:.6f}, y={self.y:.6f}, z={self.z:.6f})"


class Location(Vector3D):
    """``carla.Location``: a Vector3D with ``distance``."""

    __slots__ = ()

    def distance(self, location: Vector3D) -> float:
        """Euclidean distance to ``location``."""
        return math.sqrt((self.x - location.x) ** 2 + (self.y - location.y) ** 2 + (self.z - location.z) ** 2)


class Rotation:
    """``carla.Rotation(pitch, yaw, roll)`` in degrees (Unreal's left-handed convention)."""

    __slots__ = ("pitch", "yaw", "roll")

    def __init__(self, pitch=0.0, yaw=0.0, roll=0.0):
        self.pitch, self.yaw, self.roll = float(pitch), float(yaw), float(roll)

    def _trig(self) -> tuple[float, float, float, float, float, float]:
        p, y, r = math.radians(self.pitch), math.radians(self.yaw), math.radians(self.roll)
        return math.cos(p), math.sin(p), math.cos(y), math.sin(y), math.cos(r), math.sin(r)

    def get_forward_vector(self) -> Vector3D:
        cp, sp, cy, sy, _, _ = self._trig()
        return Vector3D(cp * cy, cp * sy, sp)

    def get_right_vector(self) -> Vector3D:
        cp, sp, cy, sy, cr, sr = self._trig()
        return Vector3D(cy * sp * sr - sy * cr, sy * sp * sr + cy * cr, -cp * sr)

    def get_up_vector(self) -> Vector3D:
        cp, sp, cy, sy, cr, sr = self._trig()
        return Vector3D(-cy * sp * cr - sy * sr, -sy * sp * cr + cy * sr, cp * cr)

    def __eq__(self, other) -> bool:
        if not isinstance(other, Rotation):
            return NotImplemented
        return (self.pitch, self.yaw, self.roll) == (other.pitch, other.yaw, other.roll)

    __hash__ = None

    def __repr__(self) -> str:
        return f"Rotation(pitch={self.pitch:.6f}, yaw={self.yaw:.6f}, roll={self.roll:.6f})"


class Transform:
    """``carla.Transform(location, rotation)``; ``transform(point)`` maps a local point to the world."""

    __slots__ = ("location", "rotation")

    def __init__(self, location: Location | None = None, rotation: Rotation | None = None):
        self.location = Location() if location is None else location
        self.rotation = Rotation() if rotation is None else rotation

    def transform(self, in_point: Vector3D) -> Vector3D:
        """Rotate ``in_point`` by ``Rz(yaw) Ry(pitch) Rx(roll)`` and add the location.

        As CARLA's ``TransformPoint`` the point is updated in place; it is also returned.
        """
        f, r, u = self.get_forward_vector(), self.get_right_vector(), self.get_up_vector()
        x, y, z = in_point.x, in_point.y, in_point.z
        in_point.x = x * f.x + y * r.x + z * u.x + self.location.x
        in_point.y = x * f.y + y * r.y + z * u.y + self.location.y
        in_point.z = x * f.z + y * r.z + z * u.z + self.location.z
        return in_point

    def get_forward_vector(self) -> Vector3D:
        return self.rotation.get_forward_vector()

    def get_right_vector(self) -> Vector3D:
        return self.rotation.get_right_vector()

    def get_up_vector(self) -> Vector3D:
        return self.rotation.get_up_vector()

    def __eq__(self, other) -> bool:
        if not isinstance(other, Transform):
            return NotImplemented
        return self.location == other.location and self.rotation == other.rotation

    __hash__ = None

    def __repr__(self) -> str:
        return f"Transform({self.location!r}, {self.rotation!r})"
