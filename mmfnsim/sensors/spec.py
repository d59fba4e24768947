"""Leaderboard sensor declarations: parsing (:class:`SensorSpec`) and rig validation.

The dicts are the ones an agent's ``sensors()`` returns (leaderboard-1.0 spec section 6.1); the
limits are ``agent_wrapper.validate_sensor_configuration``'s.  Mount poses are in CARLA's vehicle
frame: x forward, y right, z up (metres); roll, pitch, yaw in degrees, yaw positive to the right.
"""

from __future__ import annotations

import math
from collections import Counter
from dataclasses import dataclass, field

from mmfnsim.errors import SensorError

__all__ = [
    "CAMERA",
    "GNSS",
    "IMU",
    "LIDAR",
    "MAX_CAMERA_SIDE",
    "MAX_SENSOR_RADIUS",
    "OPENDRIVE",
    "RADAR",
    "SENSOR_LIMITS",
    "SPEEDOMETER",
    "SensorSpec",
    "validate_rig",
]

CAMERA = "sensor.camera.rgb"
LIDAR = "sensor.lidar.ray_cast"
RADAR = "sensor.other.radar"
GNSS = "sensor.other.gnss"
IMU = "sensor.other.imu"
OPENDRIVE = "sensor.opendrive_map"
SPEEDOMETER = "sensor.speedometer"

#: Allowed types and how many of each (LB1 agent_wrapper.py ``SENSORS_LIMITS``).
SENSOR_LIMITS = {CAMERA: 4, LIDAR: 1, RADAR: 2, GNSS: 1, IMU: 1, OPENDRIVE: 1, SPEEDOMETER: 1}
#: Every sensor within this distance of the vehicle origin (LB1 ``MAX_ALLOWED_RADIUS_SENSOR``).
MAX_SENSOR_RADIUS = 3.0
#: Largest camera width / height in pixels (ours, not LB1's: rendering takes ~130 bytes per pixel).
MAX_CAMERA_SIDE = 4096

_POSE_KEYS = ("x", "y", "z", "roll", "pitch", "yaw")
_PSEUDO = (OPENDRIVE, SPEEDOMETER)


def _num(d: dict, key: str, default: float, sid: str) -> float:
    v = d.get(key, default)
    try:
        out = float(v)
    except (TypeError, ValueError):
        raise SensorError(f"sensor '{sid}': '{key}' must be a number, got {v!r}") from None
    if not math.isfinite(out):
        raise SensorError(f"sensor '{sid}': '{key}' must be finite, got {v!r}")
    return out


@dataclass(frozen=True)
class SensorSpec:
    """One parsed sensor dict.  Defaults are CARLA's blueprint defaults where a key is missing."""

    type: str
    id: str
    x: float = 0.0
    y: float = 0.0
    z: float = 0.0
    roll: float = 0.0
    pitch: float = 0.0
    yaw: float = 0.0
    width: int = 800          # camera image_size_x default
    height: int = 600         # camera image_size_y default
    fov: float = 90.0         # camera fov default; radar: used for both fovs (LB1)
    horizontal_fov: float = 30.0  # radar only (CARLA default 30; LB1 sets it to ``fov``)
    vertical_fov: float = 10.0    # radar only (CARLA default 10; LB1 sets it to ``fov``)
    reading_frequency: float = 20.0
    has_pose: bool = True     # False for the pseudo-sensors (speedometer, opendrive_map)
    extra: dict = field(default_factory=dict, compare=False, repr=False)

    @classmethod
    def from_dict(cls, d: dict) -> SensorSpec:
        """Parse one leaderboard sensor dict; raises :class:`SensorError` on a bad one."""
        if not isinstance(d, dict):
            raise SensorError(f"a sensor must be a dict, got {type(d).__name__}")
        stype, sid = d.get("type"), d.get("id")
        if not isinstance(stype, str) or not stype:
            raise SensorError(f"sensor {d.get('id', '?')!r} has no 'type'")
        if sid is None or str(sid) == "":
            raise SensorError(f"sensor of type '{stype}' has no 'id'")
        sid = str(sid)
        pose = {k: _num(d, k, 0.0, sid) for k in _POSE_KEYS}
        kw = dict(type=stype, id=sid, **pose, has_pose=stype not in _PSEUDO,
                  reading_frequency=_num(d, "reading_frequency", 20.0, sid),
                  extra={k: v for k, v in d.items() if k not in (*_POSE_KEYS, "type", "id")})
        if stype == CAMERA:
            w, h = _num(d, "width", 800, sid), _num(d, "height", 600, sid)
            if w < 1 or h < 1 or w != int(w) or h != int(h):
                raise SensorError(f"sensor '{sid}': width/height must be positive integers, got {w}x{h}")
            if max(w, h) > MAX_CAMERA_SIDE:
                raise SensorError(f"sensor '{sid}': camera {int(w)}x{int(h)} is larger than {MAX_CAMERA_SIDE} px "
                                  "on a side", hint="see docs/sensors.md, Validation")
            fov = _num(d, "fov", 90.0, sid)
            if not 0.0 < fov < 180.0:
                raise SensorError(f"sensor '{sid}': camera fov must be in (0, 180), got {fov}")
            kw.update(width=int(w), height=int(h), fov=fov)
        elif stype == RADAR:
            fov = d.get("fov")
            hf = _num(d, "horizontal_fov", 30.0 if fov is None else fov, sid)
            vf = _num(d, "vertical_fov", 10.0 if fov is None else fov, sid)
            for name, v in (("horizontal_fov", hf), ("vertical_fov", vf)):
                if not 0.0 < v < 180.0:
                    raise SensorError(f"sensor '{sid}': radar {name} must be in (0, 180), got {v}")
            kw.update(fov=hf, horizontal_fov=hf, vertical_fov=vf)
        if kw["reading_frequency"] <= 0:
            raise SensorError(f"sensor '{sid}': reading_frequency must be > 0")
        return cls(**kw)

    @property
    def radius(self) -> float:
        """Distance of the mount from the vehicle origin."""
        return math.sqrt(self.x ** 2 + self.y ** 2 + self.z ** 2)


def validate_rig(sensors, track="SENSORS") -> list[SensorSpec]:
    """Validate a list of sensor dicts (or specs) like the leaderboard and return the parsed specs.

    ``track`` is ``"SENSORS"`` or ``"MAP"`` (a string or an enum whose name is one of them).
    Checks: allowed types, SENSORS forbids ``sensor.opendrive_map``, mounts within 3 m, count
    limits, unique ids.  Raises :class:`SensorError` naming the offending sensor.
    """
    track_name = str(getattr(track, "name", track)).upper()
    if track_name not in ("SENSORS", "MAP"):
        raise SensorError(f"unknown track {track!r}", hint="use 'SENSORS' or 'MAP'")
    if not isinstance(sensors, list | tuple):
        raise SensorError(f"sensors() must return a list of sensor dicts, got {type(sensors).__name__}")
    specs = [s if isinstance(s, SensorSpec) else SensorSpec.from_dict(s) for s in sensors]
    for s in specs:
        if track_name == "SENSORS" and s.type == OPENDRIVE:
            raise SensorError(f"sensor '{s.id}': illegal sensor '{s.type}' for track SENSORS",
                              hint="sensor.opendrive_map is allowed on the MAP track only")
        if s.type not in SENSOR_LIMITS:
            raise SensorError(f"sensor '{s.id}': illegal sensor type '{s.type}'",
                              hint="allowed: " + ", ".join(SENSOR_LIMITS))
        if s.has_pose and s.radius > MAX_SENSOR_RADIUS:
            raise SensorError(f"sensor '{s.id}': mount ({s.x}, {s.y}, {s.z}) is {s.radius:.2f} m from the "
                              f"vehicle origin, more than {MAX_SENSOR_RADIUS} m")
    for stype, n in Counter(s.type for s in specs).items():
        if n > SENSOR_LIMITS[stype]:
            raise SensorError(f"too many '{stype}': {n} requested, at most {SENSOR_LIMITS[stype]} allowed")
    seen = set()
    for s in specs:
        if s.id in seen:
            raise SensorError(f"duplicated sensor id '{s.id}'")
        seen.add(s.id)
    return specs
