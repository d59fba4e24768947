"""Shared plumbing of the privileged experts: configuration, sensor rig, route planners, noise.

Configuration (``--agent-config``): a path to a JSON file, an inline JSON object, or empty for
the defaults.  Keys (all optional)::

    {"sensors": "none" | "mmfn",   # no sensors (default: evaluation) or the MMFN rig (data collection)
     "track": "SENSORS" | "MAP",   # MAP adds the OpenDRIVE pseudo-sensor (needs "sensors": "mmfn")
     "seed": 0,                    # mixed with the route into the steering-noise Generator
     "steer_noise": true}          # steer + 0.01 N(0, 1) (spec 1.2); false = no noise

The experts drive from the ground truth of the privileged snapshot, so by default they carry no
sensors (no sensor cost); data collection asks for ``"sensors": "mmfn"``.
"""

from __future__ import annotations

import zlib
from dataclasses import dataclass

import numpy as np

from mmfn.experts.geometry import from_world
from mmfn.experts.hazards import Ego, SignalSet, StopSignMonitor, light_volumes, split_snapshot
from mmfn.experts.pid import PIDController
from mmfn.experts.route_planner import RoutePlanner
from mmfnsim.errors import AgentError
from mmfnsim.leaderboard.agent import AutonomousAgent, Track, config_int, read_json_config
from mmfnsim.map import RoadOption
from mmfnsim.world.control import VehicleControl

STEER_NOISE = 0.01             # spec 1.2: steer + 0.01 N(0, 1)
TURN_PID = (1.25, 0.75, 0.3, 40)
SPEED_PID = (5.0, 0.5, 1.0, 40)
WAYPOINT_PLANNER = (4.0, 50.0)   # dense route: near node (steering, command label)
COMMAND_PLANNER = (7.5, 25.0)    # downsampled route: far node (slow-down test, target point label)


@dataclass(frozen=True)
class ExpertConfig:
    sensors: str = "none"
    track: Track = Track.SENSORS
    seed: int = 0
    steer_noise: bool = True

    @classmethod
    def load(cls, conf: str | dict | None) -> ExpertConfig:
        """From ``--agent-config``: '' / None (defaults), a JSON file path, inline JSON, or a dict."""
        if isinstance(conf, dict):
            data = dict(conf)
        elif not conf:
            data = {}
        else:
            data = read_json_config(str(conf), "expert config")
            if data is None:
                raise AgentError(f"expert config not found: {conf}", hint="a JSON file or an inline JSON object")
        unknown = set(data) - {"sensors", "track", "seed", "steer_noise"}
        if unknown:
            raise AgentError(f"unknown expert config keys: {sorted(unknown)}",
                             hint="known: sensors, track, seed, steer_noise")
        sensors = str(data.get("sensors", "none")).lower()
        if sensors not in ("mmfn", "none"):
            raise AgentError(f"expert config 'sensors' must be 'mmfn' or 'none', got {sensors!r}")
        try:
            track = Track(str(data.get("track", "SENSORS")).upper())
        except ValueError:
            raise AgentError(f"expert config 'track' must be SENSORS or MAP, got {data.get('track')!r}") from None
        steer_noise = data.get("steer_noise", True)
        if not isinstance(steer_noise, bool):
            raise AgentError(f"expert config 'steer_noise' must be true or false, got {steer_noise!r}")
        return cls(sensors, track, config_int(data, "seed", 0, "expert config"), steer_noise)


def mmfn_rig(track: Track) -> list[dict]:
    """The MMFN agents' rig (spec 2.2, one camera model for recording and driving, 9 item 1)."""
    rig = [
        {"type": "sensor.camera.rgb", "id": "rgb", "x": 1.3, "y": 0.0, "z": 2.3,
         "roll": 0.0, "pitch": 0.0, "yaw": 0.0, "width": 400, "height": 300, "fov": 100},
        {"type": "sensor.lidar.ray_cast", "id": "lidar", "x": 1.3, "y": 0.0, "z": 2.5,
         "roll": 0.0, "pitch": 0.0, "yaw": -90.0},
        {"type": "sensor.other.radar", "id": "radar", "x": 2.8, "y": 0.0, "z": 1.0,
         "roll": 0.0, "pitch": 5.0, "yaw": 0.0, "fov": 35},
        {"type": "sensor.other.radar", "id": "radar_rear", "x": -2.8, "y": 0.0, "z": 1.0,
         "roll": 0.0, "pitch": 5.0, "yaw": -180.0, "fov": 35},
        {"type": "sensor.other.imu", "id": "imu", "x": 0.0, "y": 0.0, "z": 0.0,
         "roll": 0.0, "pitch": 0.0, "yaw": 0.0},
        {"type": "sensor.other.gnss", "id": "gps", "x": 0.0, "y": 0.0, "z": 0.0,
         "roll": 0.0, "pitch": 0.0, "yaw": 0.0},
        {"type": "sensor.speedometer", "id": "speed", "reading_frequency": 20},
    ]
    if track == Track.MAP:
        rig.append({"type": "sensor.opendrive_map", "id": "opendrive", "reading_frequency": 1})
    return rig


def route_seed(positions: np.ndarray, seed: int) -> np.random.Generator:
    """A Generator fixed by the route's geometry and the config seed (no global RNG)."""
    key = zlib.crc32(np.round(np.asarray(positions, float)[:, :2], 2).tobytes())
    return np.random.default_rng([int(seed) & 0xFFFFFFFF, key])


class ExpertAgent(AutonomousAgent):
    """Base of the AUTO and MMFN experts: config, rig, planners' routes, ego state, output.

    Subclasses implement :meth:`_control` (the spec's per-step law) and set ``self.last_step``.
    """

    def setup(self, path_to_conf_file: str) -> None:
        self.config = ExpertConfig.load(path_to_conf_file)
        if self.config.track == Track.MAP and self.config.sensors == "none":
            raise AgentError("expert config: track MAP needs the mmfn rig (it adds the OpenDRIVE sensor)")
        self.track = self.config.track
        self.step = -1
        self.initialized = False
        self.rng: np.random.Generator | None = None
        self.last_step: dict = {}
        self._signals: tuple[SignalSet, SignalSet] | None = None

    def sensors(self) -> list[dict]:
        return mmfn_rig(self.track) if self.config.sensors == "mmfn" else []

    # -- route -------------------------------------------------------------------------------
    def dense_route_internal(self) -> tuple[np.ndarray, list[RoadOption]]:
        """``_plan_HACK``: the full 1 m route, internal frame (K, 3), with its RoadOptions."""
        route = self.privileged.route
        return np.asarray(route.positions, float)[:, :3], [RoadOption(int(o)) for o in route.options]

    def plan_internal(self) -> tuple[np.ndarray, list[RoadOption]]:
        """``_global_plan_world_coord`` (CARLA-frame Transforms) back in the internal frame, (K, 3)."""
        plan = self._global_plan_world_coord or []
        if not plan:
            return self.dense_route_internal()
        loc = np.array([[t.location.x, t.location.y, t.location.z] for t, _ in plan], float)
        return np.column_stack([from_world(loc), loc[:, 2]]), [RoadOption(int(o)) for _, o in plan]

    # -- per step ----------------------------------------------------------------------------
    def _init(self) -> None:
        """First run_step: planners on the routes, the noise Generator (subclasses extend)."""
        dense_xy, _ = self.dense_route_internal()
        self.rng = route_seed(dense_xy, self.config.seed)
        self.initialized = True

    def _init_followers(self, frame) -> None:
        """The two route planners (dense route, plan; node positions through ``frame``: to_gps or to_world),
        the turn and speed PIDs and the stop-sign monitor, as every expert of mmfn-spec 1 has them."""
        dense_xy, dense_cmd = self.dense_route_internal()
        plan_xy, plan_cmd = self.plan_internal()
        self.waypoint_planner = RoutePlanner(*WAYPOINT_PLANNER)
        self.waypoint_planner.set_route(frame(dense_xy), dense_cmd, dense_xy[:, 2])
        self.command_planner = RoutePlanner(*COMMAND_PLANNER)
        self.command_planner.set_route(frame(plan_xy), plan_cmd, plan_xy[:, 2])
        self.turn_controller = PIDController(*TURN_PID)
        self.speed_controller = PIDController(*SPEED_PID)
        self.stop_monitor = StopSignMonitor()

    def state(self):
        """(snapshot, ego, other vehicles, walkers) now."""
        priv = self.privileged
        snap = priv.world.snapshot()
        ego, vehicles, walkers = split_snapshot(snap, priv.ego_id)
        return snap, ego, vehicles, walkers

    def signals(self) -> tuple[SignalSet, SignalSet]:
        """(light trigger volumes, stop signs).

        The World's lights (it infers lights on signal-less maps), else the Town's, as approach
        trigger boxes (:func:`~mmfn.experts.hazards.light_volumes`, built once per route); stop signs
        keep the Town's trigger volumes, which the RunningStopTest criterion also uses.
        """
        if self._signals is None:
            world, town = self.privileged.world, self.privileged.town
            lights = getattr(world, "traffic_lights", None)
            stops = getattr(world, "stop_signs", None)
            lights = list(town.traffic_lights) if lights is None else list(lights)
            stops = list(town.stop_signs) if stops is None else list(stops)
            self._signals = (SignalSet(light_volumes(town, lights)), SignalSet(stops))
        return self._signals

    def run_step(self, input_data, timestamp) -> VehicleControl:
        self.step += 1
        if not self.initialized:
            self._init()
        snap, ego, vehicles, walkers = self.state()
        steer, throttle, brake, reverse = self._control(snap, ego, vehicles, walkers)
        noisy = steer
        if self.config.steer_noise:
            noisy = steer + STEER_NOISE * float(self.rng.standard_normal())
        # CARLA clamps the control on apply; the evaluator requires valid ranges
        return VehicleControl(throttle=float(np.clip(throttle, 0.0, 1.0)), steer=float(np.clip(noisy, -1.0, 1.0)),
                              brake=float(bool(brake)), reverse=bool(reverse))

    def _control(self, snap, ego: Ego, vehicles, walkers) -> tuple[float, float, bool, bool]:
        raise NotImplementedError

    def destroy(self) -> None:
        """Route end: the next run_step (a new route) re-initialises planners, PIDs and noise."""
        self.initialized = False
        self._signals = None
        self.step = -1
