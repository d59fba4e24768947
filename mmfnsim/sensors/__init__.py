"""Sensors: read-only functions of (Snapshot, StaticScene) with the CARLA leaderboard's data layouts.

Start with :class:`SensorRig` (leaderboard sensor dicts -> ``input_data``), :class:`StaticScene` /
:func:`static_scene_from_town` (the static geometry) and :func:`validate_rig`.  Conventions are in
docs/sensors.md.
"""

from mmfnsim.sensors.bev import BevConfig, bev_masks, render_bev, render_bev_at
from mmfnsim.sensors.camera import CameraConfig, CameraModel, CameraSensor
from mmfnsim.sensors.gnss_imu import compass_from_yaw, gnss_reading, imu_reading, speedometer_reading
from mmfnsim.sensors.ground import GroundTexture
from mmfnsim.sensors.lidar import LidarConfig, LidarSensor, lidar_scan
from mmfnsim.sensors.pose import Mount, SensorPose, sensor_pose
from mmfnsim.sensors.radar import RadarConfig, RadarSensor, radar_scan
from mmfnsim.sensors.rig import MMFN_SENSORS, SensorRig, sensor_rng
from mmfnsim.sensors.scene import (
    GroundPolygon,
    LightHead,
    Marking,
    Prism,
    StaticScene,
    Surface,
    static_scene_from_town,
)
from mmfnsim.sensors.spec import MAX_SENSOR_RADIUS, SENSOR_LIMITS, SensorSpec, validate_rig
from mmfnsim.sensors.weather import PRESETS, WeatherParameters, lighting, weather_preset

__all__ = [
    "MAX_SENSOR_RADIUS",
    "MMFN_SENSORS",
    "PRESETS",
    "SENSOR_LIMITS",
    "BevConfig",
    "CameraConfig",
    "CameraModel",
    "CameraSensor",
    "GroundPolygon",
    "GroundTexture",
    "LidarConfig",
    "LidarSensor",
    "LightHead",
    "Marking",
    "Mount",
    "Prism",
    "RadarConfig",
    "RadarSensor",
    "SensorPose",
    "SensorRig",
    "SensorSpec",
    "StaticScene",
    "Surface",
    "WeatherParameters",
    "bev_masks",
    "compass_from_yaw",
    "gnss_reading",
    "imu_reading",
    "lidar_scan",
    "lighting",
    "radar_scan",
    "render_bev",
    "render_bev_at",
    "sensor_pose",
    "sensor_rng",
    "speedometer_reading",
    "static_scene_from_town",
    "validate_rig",
    "weather_preset",
]
