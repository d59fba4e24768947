"""A validated set of sensors on the ego vehicle that turns a Snapshot into the leaderboard's input_data."""

from __future__ import annotations

import time
import zlib

import numpy as np

from mmfnsim.errors import SensorError
from mmfnsim.geometry.frames import GeoReference
from mmfnsim.sensors import spec as S
from mmfnsim.sensors.camera import CameraConfig, CameraModel, CameraSensor
from mmfnsim.sensors.gnss_imu import GnssConfig, ImuConfig, gnss_reading, imu_reading, speedometer_reading
from mmfnsim.sensors.ground import GroundTexture
from mmfnsim.sensors.lidar import LidarConfig, LidarSensor
from mmfnsim.sensors.pose import Mount
from mmfnsim.sensors.prisms import ActorBoxes
from mmfnsim.sensors.radar import RadarConfig, RadarSensor
from mmfnsim.sensors.scene import StaticScene
from mmfnsim.sensors.weather import WeatherParameters, weather_preset
from mmfnsim.world.snapshot import Snapshot

__all__ = ["MMFN_SENSORS", "SensorRig", "sensor_rng"]

#: The MMFN agents' rig (mmfn-spec 2.2, e2e_agent/mmfn_*.py): x forward, y right, z up, degrees.
MMFN_SENSORS = [
    {"type": S.CAMERA, "id": "rgb", "x": 1.3, "y": 0.0, "z": 2.3, "roll": 0.0, "pitch": 0.0, "yaw": 0.0,
     "width": 400, "height": 300, "fov": 100},
    {"type": S.LIDAR, "id": "lidar", "x": 1.3, "y": 0.0, "z": 2.5, "roll": 0.0, "pitch": 0.0, "yaw": -90.0},
    {"type": S.RADAR, "id": "radar", "x": 2.8, "y": 0.0, "z": 1.0, "roll": 0.0, "pitch": 5.0, "yaw": 0.0,
     "fov": 35},
    {"type": S.RADAR, "id": "radar_rear", "x": -2.8, "y": 0.0, "z": 1.0, "roll": 0.0, "pitch": 5.0,
     "yaw": -180.0, "fov": 35},
    {"type": S.IMU, "id": "imu", "x": 0.0, "y": 0.0, "z": 0.0, "roll": 0.0, "pitch": 0.0, "yaw": 0.0},
    {"type": S.GNSS, "id": "gps", "x": 0.0, "y": 0.0, "z": 0.0, "roll": 0.0, "pitch": 0.0, "yaw": 0.0},
    {"type": S.SPEEDOMETER, "id": "speed", "reading_frequency": 20},
]


def sensor_rng(seed: int, sensor_id: str) -> np.random.Generator:
    """The Generator of one sensor: seeded from (seed, crc32(id)), independent of every other sensor."""
    return np.random.default_rng([int(seed) & 0xFFFFFFFF, zlib.crc32(str(sensor_id).encode())])


class SensorRig:
    """Sensors declared with leaderboard dicts, each with its own state and Generator.

    ``rig.step(snapshot)`` returns ``{id: (frame, data)}`` in the leaderboard layout (spec 6.2).
    The OpenDRIVE pseudo-sensor is in the dict on the first step and then every
    ``1 / (reading_frequency * dt)`` steps (the leaderboard does not wait for it).
    """

    def __init__(self, sensors, scene: StaticScene, *, geo: GeoReference | None = None, xodr: str | None = None,
                 seed: int = 0, weather="ClearNoon", track="SENSORS", dt: float = 0.05,
                 lidar: LidarConfig | None = None, camera: CameraConfig | None = None,
                 radar_ground_returns: bool = False, profile: bool = False):
        self.specs = S.validate_rig(sensors, track)
        self.scene = scene
        self.geo = geo or GeoReference()
        self.xodr = xodr
        self.seed = int(seed)
        self.dt = float(dt)
        self.weather: WeatherParameters = weather_preset(weather)
        self._lidar_cfg = lidar or LidarConfig(dt=dt)
        self._camera_cfg = camera or CameraConfig()
        self._radar_ground = radar_ground_returns
        self.profile = profile
        self.timings: dict[str, float] = {}       # CPU ms of this thread per sensor, last step
        self.wall_timings: dict[str, float] = {}  # wall-clock ms per sensor, last step
        if any(s.type == S.OPENDRIVE for s in self.specs) and xodr is None:
            raise SensorError("sensor.opendrive_map declared but the rig has no xodr text")
        self.ground = GroundTexture(scene)
        self.reset()

    def reset(self) -> None:
        """Fresh state: sweep angles at 0, Generators re-seeded, step counter at 0."""
        self._steps = 0
        self._sensors = {}
        for s in self.specs:
            rng = sensor_rng(self.seed, s.id)
            mount = Mount.from_spec(s)
            if s.type == S.LIDAR:
                self._sensors[s.id] = LidarSensor(mount, rng, self._lidar_cfg)
            elif s.type == S.RADAR:
                cfg = RadarConfig(s.horizontal_fov, s.vertical_fov, ground_returns=self._radar_ground, dt=self.dt)
                self._sensors[s.id] = RadarSensor(mount, rng, cfg)
            elif s.type == S.CAMERA:
                self._sensors[s.id] = CameraSensor(CameraModel(s.width, s.height, s.fov), mount, rng, self.ground,
                                                   self._camera_cfg)
            else:
                self._sensors[s.id] = (mount, rng)

    def set_weather(self, weather) -> None:
        self.weather = weather_preset(weather)

    def step(self, snapshot: Snapshot, ego_id: int | None = None) -> dict:
        """All readings for one snapshot: ``{id: (frame, data)}``."""
        eid = snapshot.ego_id if ego_id is None else ego_id
        try:
            row = snapshot.index_of(int(eid))
        except KeyError:
            raise SensorError(f"ego actor {eid} is not in the snapshot") from None
        frame = int(snapshot.frame)
        boxes = ActorBoxes.of(snapshot)
        out = {}
        for s in self.specs:
            if self.profile:
                c0, t0 = time.thread_time(), time.perf_counter()
            obj = self._sensors[s.id]
            if s.type == S.CAMERA:
                data = obj.render(self.scene, snapshot, row, self.weather, boxes)
            elif s.type in (S.LIDAR, S.RADAR):
                data = obj.measure(self.scene, snapshot, row, boxes)
            elif s.type == S.GNSS:
                data = gnss_reading(snapshot, row, obj[0], self.geo, obj[1], GnssConfig())
            elif s.type == S.IMU:
                data = imu_reading(snapshot, row, obj[0], obj[1], ImuConfig())
            elif s.type == S.SPEEDOMETER:
                data = speedometer_reading(snapshot, row)
            elif s.type == S.OPENDRIVE:
                every = max(1, round(min(1.0 / (s.reading_frequency * self.dt), 2 ** 62)))   # 1e-310 Hz: once
                if self._steps % every:
                    continue
                data = {"opendrive": self.xodr}
            else:  # validate_rig rejects anything else
                continue
            out[s.id] = (frame, data)
            if self.profile:  # profiling only: clocks never influence the readings
                self.timings[s.id] = (time.thread_time() - c0) * 1e3
                self.wall_timings[s.id] = (time.perf_counter() - t0) * 1e3
        self._steps += 1
        return out

    @property
    def lidar_angles(self) -> dict[str, float]:
        """Current sweep angle (degrees) of each LiDAR."""
        return {k: v.angle for k, v in self._sensors.items() if isinstance(v, LidarSensor)}

    def __repr__(self) -> str:
        kinds = ", ".join(f"{s.id}:{s.type.rsplit('.', 1)[-1]}" for s in self.specs)
        return f"SensorRig({kinds}; weather={self.weather.name}, seed={self.seed})"
