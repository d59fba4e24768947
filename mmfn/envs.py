"""The mmfn adapters of the gymnasium environment (:mod:`mmfnsim.envs`), registered when this module is
imported: by the env itself through the ``mmfnsim.envs`` entry point (pyproject) the first time it meets
a name it does not know, or by ``gymnasium.make("mmfn.envs:mmfnsim/LeaderboardRoute-v0", ...)``.

* ``obs="mmfn"``: the MMFN rig (camera, LiDAR, front and rear radar, GNSS, IMU, speedometer and the
  OpenDRIVE map, mmfn-spec 2.2) as a learned agent sees it: :class:`~mmfn.agents.sensing.RouteSensing`
  then the training preprocessing (:func:`mmfn.preprocess.frame_inputs`, the cpu preset unless
  given), so every input of the six models has a fixed shape; plus the raw ``gps`` and ``imu`` readings.
* ``action="waypoints"``: (4, 2) waypoints in E_wp (x right, y backward, metres, 0.5 s apart), driven
  through the PID agent of mmfn-spec 5 (:class:`~mmfn.agents.pid.WaypointController`, MMFN gains).
* ``expert="mmfn"`` / ``"auto"`` (every ``expert-*`` of :data:`mmfn.experts.BUILTIN_AGENTS`).
"""

from __future__ import annotations

import gymnasium as gym
import numpy as np

from mmfn.agents.pid import MMFN_GAINS, PIDGains, WaypointController, finish_control
from mmfn.agents.sensing import RouteSensing
from mmfn.experts import BUILTIN_AGENTS
from mmfn.experts.base import mmfn_rig
from mmfn.preprocess import CPU, INPUT_NAMES, PreprocessConfig, frame_inputs, input_spec
from mmfnsim.envs.adapters import ActionAdapter, ObservationAdapter, finite_action, register
from mmfnsim.leaderboard.agent import Track
from mmfnsim.leaderboard.route_runner import plan_for_agent, sensor_rig
from mmfnsim.sensors.gnss_imu import speedometer_reading
from mmfnsim.world.control import VehicleControl

__all__ = ["MMFNObservation", "WaypointAction"]

_COMMANDS = (-1, 6)                                 # RoadOption VOID .. CHANGELANERIGHT


class MMFNObservation(ObservationAdapter):
    """A ``Dict`` of the model inputs (:data:`mmfn.preprocess.INPUT_NAMES`, shapes of ``preprocess``)
    plus ``gps`` (3,) [lat, lon, alt] and ``imu`` (7,) [accel xyz, gyro xyz, compass] as the rig reads them."""

    def __init__(self, preprocess: PreprocessConfig = CPU):
        self.preprocess = preprocess

    def space(self, env) -> gym.Space:
        spaces = {}
        for name, (shape, dtype) in input_spec(self.preprocess).items():
            if dtype == np.uint8:
                spaces[name] = gym.spaces.Box(0, 255, shape, np.uint8)
            elif dtype == np.int64:
                low, high = _COMMANDS if name == "command" else (0, self.preprocess.max_lanes)
                spaces[name] = gym.spaces.Box(low, high, shape, np.int64)
            else:
                spaces[name] = gym.spaces.Box(-np.inf, np.inf, shape, dtype.type)
        spaces["gps"] = gym.spaces.Box(-np.inf, np.inf, (3,), np.float64)
        spaces["imu"] = gym.spaces.Box(-np.inf, np.inf, (7,), np.float64)
        return gym.spaces.Dict(spaces)

    def reset(self, env) -> None:
        episode = env.episode
        self.rig = sensor_rig(episode.cfg, episode.town, mmfn_rig(Track.MAP), track=Track.MAP)
        self.sensing = RouteSensing(*plan_for_agent(episode.dense, episode.town), needs_map=True)

    def observe(self, env) -> dict:
        episode = env.episode
        data = self.rig.step(episode.snapshot, episode.ego_id)
        self.sensing.tick(data)
        out = frame_inputs(self.sensing.frame(INPUT_NAMES), self.preprocess, INPUT_NAMES)
        out["gps"] = np.asarray(data["gps"][1], np.float64)
        out["imu"] = np.asarray(data["imu"][1], np.float64)
        return out


class WaypointAction(ActionAdapter):
    """``Box`` (4, 2) of waypoints in E_wp (+-50 m), turned into a control by the PID agent (MMFN gains)."""

    def __init__(self, gains: PIDGains = MMFN_GAINS):
        self.gains = gains

    def space(self, env) -> gym.Space:
        return gym.spaces.Box(-50.0, 50.0, (4, 2), np.float32)

    def reset(self, env) -> None:
        self.controller = WaypointController(self.gains)

    def control(self, action, env) -> VehicleControl:
        episode = env.episode
        speed = speedometer_reading(episode.snapshot, episode.ego_row)["speed"]
        steer, throttle, brake, _ = self.controller(finite_action(action, env.action_space), speed)
        steer, throttle, brake = finish_control(steer, throttle, float(brake))
        return VehicleControl(steer=steer, throttle=throttle, brake=brake)


register("obs", "mmfn", MMFNObservation)
register("action", "waypoints", WaypointAction)
for _name, _path in BUILTIN_AGENTS.items():
    if _name.startswith("expert-"):
        register("expert", _name.removeprefix("expert-"), _path)
