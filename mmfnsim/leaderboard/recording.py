"""``mmfn-eval --record DIR``: one rerun recording per route.

Static: the town and the dense route (coloured by RoadOption).  Per tick: every actor, the light
states, the ego trail, the sensor data the agent asked for (camera images, LiDAR and radar points
in the world frame), what the agent publishes in ``agent.debug_points`` (e.g. a learned agent's
predicted waypoints and target point) and the infractions as labelled markers where and when they
happened.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import rerun as rr

from mmfnsim.map import RoadOption
from mmfnsim.sensors.pose import Mount, sensor_pose
from mmfnsim.sensors.spec import CAMERA, LIDAR, RADAR
from mmfnsim.viz.rerun_log import RerunLogger

OPTION_COLORS = {RoadOption.LANEFOLLOW: (90, 160, 255), RoadOption.LEFT: (255, 170, 40),
                 RoadOption.RIGHT: (220, 60, 220), RoadOption.STRAIGHT: (60, 220, 120),
                 RoadOption.CHANGELANELEFT: (255, 255, 80), RoadOption.CHANGELANERIGHT: (255, 255, 80)}

EGO_MOUNT = Mount.from_carla()
AGENT_COLORS = {"waypoints": (255, 220, 0), "target_point": (255, 60, 60)}


class RouteRecorder:
    """Feeds a route's ticks into a rerun recording at ``DIR/<route_id>_rep<N>.rrd``."""

    def __init__(self, folder: str | Path, name: str, world, route, specs=()):
        self.path = Path(folder) / f"{name}.rrd"
        self.log = RerunLogger(self.path, application_id=f"mmfn-eval/{name}")
        self.world = world
        self.specs = {s.id: s for s in specs}
        self.mounts = {s.id: Mount.from_spec(s) for s in specs if s.type in (LIDAR, RADAR)}
        self.n_events = 0
        self.log.log_town(world.town, lights=world.traffic_lights)
        pts = route.positions + np.array([0.0, 0.0, 0.15])
        cols = [OPTION_COLORS.get(RoadOption(int(o)), (200, 200, 200)) for o in route.options]
        self.log.rec.log("route/dense", rr.Points3D(pts, colors=cols, radii=0.15), static=True)

    def tick(self, snapshot, input_data: dict, criteria, agent_points: dict | None = None) -> None:
        """One tick; ``agent_points`` = ``{name: (N, 2|3) points in the ego's CARLA frame (x forward, y right)}``."""
        self.log.log_world(self.world, snapshot)
        rec = self.log.rec
        row = snapshot.index_of(snapshot.ego_id)
        for name, pts in (agent_points or {}).items():
            local = np.zeros((len(pts), 3))
            local[:, :np.shape(pts)[1]] = pts
            world = self._ego_points(snapshot, row, local + np.array([0.0, 0.0, 0.3]))
            rec.log(f"agent/{name}", rr.Points3D(world, colors=AGENT_COLORS.get(name, (255, 255, 255)), radii=0.25))
        for sid, (_, data) in input_data.items():
            spec = self.specs.get(sid)
            if spec is None:
                continue
            if spec.type == CAMERA:
                rec.log(f"sensors/{sid}", rr.Image(data[:, :, 2::-1]))
            elif spec.type == LIDAR and len(data):
                rec.log(f"sensors/{sid}", rr.Points3D(self._world_points(snapshot, row, sid, data[:, :3]),
                                                      colors=(120, 220, 255), radii=0.04))
            elif spec.type == RADAR and len(data):
                depth, alt, az = data[:, 0], data[:, 1], data[:, 2]
                local = np.stack([depth * np.cos(alt) * np.cos(az), depth * np.cos(alt) * np.sin(az),
                                  depth * np.sin(alt)], 1)
                rec.log(f"sensors/{sid}", rr.Points3D(self._world_points(snapshot, row, sid, local),
                                                      colors=(255, 80, 80), radii=0.2))
        events = [e for c in criteria.all for e in c.events]
        if len(events) > self.n_events:
            loc = snapshot.position[row] + np.array([0.0, 0.0, 2.5])
            for event in events[self.n_events:]:
                rec.log("infractions", rr.Points3D([loc], colors=(255, 40, 40), radii=0.8, labels=[event.key]))
                rec.log("infractions/log", rr.TextLog(event.message, level=rr.TextLogLevel.WARN))
            self.n_events = len(events)

    def _world_points(self, snapshot, row: int, sid: str, carla_local: np.ndarray) -> np.ndarray:
        """Sensor-frame points (CARLA axes: x forward, y right, z up) -> world."""
        return self._to_world(sensor_pose(snapshot.position[row], float(snapshot.yaw[row]), self.mounts[sid]),
                              carla_local)

    def _ego_points(self, snapshot, row: int, carla_local: np.ndarray) -> np.ndarray:
        """Ego-frame points (CARLA axes, origin on the ground under the ego's centre) -> world."""
        return self._to_world(sensor_pose(snapshot.position[row], float(snapshot.yaw[row]), EGO_MOUNT), carla_local)

    @staticmethod
    def _to_world(pose, carla_local: np.ndarray) -> np.ndarray:
        internal = np.asarray(carla_local, float) * np.array([1.0, -1.0, 1.0])
        return pose.origin + internal @ pose.rotation.T

    def finish(self, record) -> None:
        self.log.rec.log("result", rr.TextLog(f"{record.route_id}: {record.status}, DS {record.driving_score:.2f}, "
                                              f"RC {record.route_completion:.2f}, IP {record.infraction_penalty:.3f}"))
        self.log.close()
