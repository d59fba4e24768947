"""From the leaderboard's ``input_data`` to the frame the training data has, tick by tick.

:class:`RouteSensing` is what a learned agent knows of the world: its pose from GNSS and compass,
the route planner on the global plan, the 360 deg LiDAR sweep (this tick's half and the previous
one), and with the MAP track the Town of the OpenDRIVE pseudo-sensor.  :meth:`RouteSensing.frame`
gives a dict with the keys and conventions of a saved frame (:func:`mmfn.data.formats.load_frame`),
so :func:`mmfn.preprocess.frame_inputs` turns it into exactly what the dataset cache holds:

* rgb: the BGRA camera as RGB (the PNG the recorder writes is lossless);
* lidar: current then previous half, quantised as the dataset stores it (1/256 m);
* radar: front then rear detections with the is-front column, float32;
* maps: :func:`mmfnsim.sensors.render_bev_at` of the ego alone (the MMFN palette draws no other actor);
* vectormap: the rough lanes around the pose;
* measurements: speed, the pose in G with the compass, the target point and its command.

Target point (mmfn-spec 9 item 4): the labels come from the expert's RoutePlanner(7.5, 25) on the
global plan and the original agents drive with RoutePlanner(4, 50), so the network meets targets
farther away than any it was trained on.  Here training and driving both use (7.5, 25), and the
conditional command is the command of that target node (``far_command`` in the measurements).
"""

from __future__ import annotations

import hashlib
import math
from dataclasses import dataclass

import numpy as np

from mmfn.data.formats import quantise_lidar
from mmfn.data.labels import target_point
from mmfn.data.vectormap import rough_lanes
from mmfn.experts.base import COMMAND_PLANNER
from mmfn.experts.geometry import compass, to_world, world_to_gps
from mmfn.experts.route_planner import RoutePlanner
from mmfnsim.errors import AgentError
from mmfnsim.geometry.frames import GeoReference, gnss_to_internal
from mmfnsim.map import Town
from mmfnsim.sensors import render_bev_at, static_scene_from_town

__all__ = ["EGO_EXTENT", "TARGET_PLANNER", "Pose", "RouteSensing", "calibrate_geo"]

#: CARLA's Lincoln MKZ 2017 bounding-box half extents (what agents hard-code for their own box)
EGO_EXTENT = (2.4508416652679443, 1.0641621351242065, 0.7553732395172119)
TARGET_PLANNER = COMMAND_PLANNER            # (7.5, 25.0) for labels and for driving
EARTH_RADIUS_EQUA = 6378137.0


@dataclass(frozen=True)
class Pose:
    """The ego's pose in the internal frame (x east, y north, yaw counter-clockwise)."""

    x: float
    y: float
    yaw: float


def calibrate_geo(plan_gps: list, plan_world: list) -> GeoReference:
    """The map's geo reference from the first node of the global plan, known in GPS and in metres.

    The leaderboard hands a route as both; a sensor-only agent thus converts its GNSS readings back
    to metres exactly as the simulator projected them, whatever the map's reference.
    """
    gps, transform = plan_gps[0][0], plan_world[0][0]
    lat, lon = float(gps["lat"]), float(gps["lon"])
    cx, cy = float(transform.location.x), float(transform.location.y)
    merc = math.log(math.tan((90.0 + lat) * math.pi / 360.0))
    lat_ref = lat
    for _ in range(50):                     # fixed point: the scale depends on the reference latitude
        scale = math.cos(math.radians(lat_ref))
        nxt = 360.0 * math.atan(math.exp(merc + cy / (EARTH_RADIUS_EQUA * scale))) / math.pi - 90.0
        if nxt == lat_ref:
            break
        lat_ref = nxt
    scale = math.cos(math.radians(lat_ref))
    lon_ref = lon - cx * 180.0 / (math.pi * EARTH_RADIUS_EQUA * scale)
    return GeoReference(lat_ref, lon_ref)


_TOWN: dict[str, Town] = {}


def town_from_xodr(text: str) -> Town:
    """The Town of the OpenDRIVE sensor's text (the last one kept in memory, built ones cached on disk)."""
    key = hashlib.sha256(text.encode()).hexdigest()
    if key not in _TOWN:
        _TOWN.clear()
        _TOWN[key] = Town.from_string(text, "opendrive_sensor", use_cache=True)
    return _TOWN[key]


class RouteSensing:
    """One route of a learned agent: call :meth:`tick` every step, :meth:`frame` when predicting."""

    def __init__(self, plan_gps: list, plan_world: list, needs_map: bool):
        if not plan_gps or not plan_world:
            raise AgentError("the agent got an empty global plan")
        self.geo = calibrate_geo(plan_gps, plan_world)
        nodes = np.array([[t.location.x, t.location.y] for t, _ in plan_world], float)
        self.planner = RoutePlanner(*TARGET_PLANNER)
        self.planner.set_route(nodes, [int(o) for _, o in plan_world])
        self.needs_map = needs_map
        self.town: Town | None = None
        self.pose: Pose | None = None
        self.target: tuple[np.ndarray, int] | None = None
        self.speed = 0.0
        self._lidar: tuple[np.ndarray | None, np.ndarray | None] = (None, None)   # (current, previous)
        self._data: dict = {}

    # -- every tick ------------------------------------------------------------------------------
    def pose_from(self, input_data: dict) -> Pose:
        """Pose from the GNSS and the IMU compass (a NaN compass counts as 0, spec 5)."""
        lat, lon, alt = (float(v) for v in input_data["gps"][1][:3])
        x, y, _ = gnss_to_internal(lat, lon, alt, self.geo)
        theta = float(input_data["imu"][1][-1])
        if not math.isfinite(theta):
            theta = 0.0
        return Pose(float(x), float(y), math.pi / 2 - theta)

    def tick(self, input_data: dict, pose: Pose | None = None) -> None:
        """Advance one step: pose (from the sensors unless given), planner, LiDAR halves, map."""
        self.pose = self.pose_from(input_data) if pose is None else pose
        self.target = self.planner.run_step(to_world([self.pose.x, self.pose.y]))
        self.speed = float(input_data["speed"][1]["speed"]) if "speed" in input_data else 0.0
        if "lidar" in input_data:
            self._lidar = (np.asarray(input_data["lidar"][1], np.float32), self._lidar[0])
        if self.needs_map and "opendrive" in input_data and self.town is None:
            self.town = town_from_xodr(input_data["opendrive"][1]["opendrive"])
            self.scene, self.lanes = static_scene_from_town(self.town), rough_lanes(self.town)
        self._data = input_data

    # -- the frame ---------------------------------------------------------------------------------
    def target_point(self) -> np.ndarray:
        """This tick's target node in E_wp (x right, y backward), as the ``target_point`` input."""
        return target_point(self._measurements())

    def _measurements(self) -> dict:
        pose = self.pose
        g = world_to_gps(to_world([pose.x, pose.y]))
        far = world_to_gps(self.target[0])
        return {"speed": self.speed, "x": float(g[0]), "y": float(g[1]), "theta": float(compass(pose.yaw)),
                "x_command": float(far[0]), "y_command": float(far[1]), "far_command": int(self.target[1])}

    def frame(self, names) -> dict:
        """The saved-frame dict of this tick, with the keys the model ``names`` need."""
        data, pose, names = self._data, self.pose, set(names)
        out: dict = {}
        if "rgb" in names:
            out["rgb"] = np.ascontiguousarray(data["rgb"][1][..., 2::-1])
        if "lidar" in names:
            current, previous = self._lidar
            parts = [current] + ([previous] if previous is not None else [])
            out["lidar"] = quantise_lidar(np.concatenate(parts))
        if names & {"radar", "radar_adj"}:
            out["radar"] = np.concatenate([np.column_stack([np.asarray(data[i][1], np.float32),
                                                            np.full(len(data[i][1]), flag, np.float32)])
                                           for i, flag in (("radar", 1.0), ("radar_rear", 0.0))]).astype(np.float32)
        if names & {"map", "lanes", "lane_count"}:
            if self.town is None:
                raise AgentError("no OpenDRIVE map received yet (the model needs the MAP track)")
            if "map" in names:
                out["maps"] = render_bev_at(self.scene, (pose.x, pose.y, 0.0), pose.yaw, EGO_EXTENT)
            if names & {"lanes", "lane_count"}:
                out["vectormap"] = self.lanes.query(pose.x, pose.y, pose.yaw)
        out["measurements"] = self._measurements()
        return out
