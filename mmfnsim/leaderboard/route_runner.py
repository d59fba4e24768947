"""One route of an evaluation, tick by tick, as leaderboard 1.0 runs it (spec sections 1, 2, 8).

A :class:`RouteRun` is the immutable description (route, town, scenarios, seed, options); its
``run(agent_class)`` builds a fresh World and agent, loops, and returns the RouteRecord.
:class:`RouteEpisode` is the one stepping core under it: the evaluator's agent loop and the
gymnasium environment (:mod:`mmfnsim.envs`) both drive a route through it.

Per tick: snapshot -> sensors -> ``agent.run_step`` -> criteria on that snapshot (the state before
the control, as the leaderboard's cached state) -> end? -> apply control -> scenario triggers and
behaviours -> ``world.tick()``.
"""

from __future__ import annotations

import time
import traceback
import zlib
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from mmfnsim.errors import AgentError, MmfnError, SensorError
from mmfnsim.geometry.frames import internal_to_gnss, internal_yaw_to_carla
from mmfnsim.geometry.transforms import Location, Rotation, Transform
from mmfnsim.leaderboard.agent import AutonomousAgent, PrivilegedAccess, Track
from mmfnsim.leaderboard.criteria import build_criteria, route_outcome
from mmfnsim.leaderboard.criteria.base import TickState
from mmfnsim.leaderboard.dense_route import DenseRoute, densify, downsample
from mmfnsim.leaderboard.route_file import RouteConfig, route_length
from mmfnsim.leaderboard.scenario_file import ScenarioEvent
from mmfnsim.leaderboard.scenario_matching import match_scenarios, sample_scenarios
from mmfnsim.leaderboard.scenarios import BEHAVIORS, ActiveScenario, ScenarioSetup, ScenarioTick, ScenarioTriggerer
from mmfnsim.leaderboard.statistics import RouteRecord, build_record, route_status
from mmfnsim.map import RoadOption, Town
from mmfnsim.world.control import VehicleControl
from mmfnsim.world.snapshot import Snapshot

EGO_TYPE = "vehicle.lincoln.mkz2017"   # LB1 ego blueprint, rolename "hero"

CRASH_AGENT = "Agent crashed"
CRASH_SETUP = "Agent couldn't be set up"
CRASH_SENSORS = "Agent's sensors were invalid"
CRASH_SIMULATION = "Simulation crashed"


@dataclass(frozen=True)
class RunOptions:
    """Evaluation options that every route shares."""

    track: Track = Track.SENSORS
    traffic: bool = True
    scenario_choice: str = "highest"      # LB1; "random" = TransFuser cvpr2021
    seed: int = 0
    agent_config: str = ""
    control_loss_noise: bool = False
    record_dir: str | None = None
    max_ticks: int | None = None          # a safety stop for tests; None = only the route timeout


@dataclass(frozen=True)
class RouteRun:
    """The immutable description of one route run."""

    index: int
    repetition: int
    route: RouteConfig
    town_path: str
    scenarios: tuple[ScenarioEvent, ...] = ()
    options: RunOptions = field(default_factory=RunOptions)

    @property
    def world_seed(self) -> int:
        """The World's seed, from (seed, route id, repetition): independent of order and workers."""
        seq = np.random.SeedSequence([self.options.seed & 0xFFFFFFFF, zlib.crc32(self.route.id.encode()),
                                      self.repetition])
        return int(seq.generate_state(1, np.uint64)[0] >> np.uint64(1))

    def run(self, agent_class: type[AutonomousAgent], town: Town | None = None,
            log: Callable[[str], None] | None = None, progress: Callable[[dict], None] | None = None
            ) -> tuple[RouteRecord, list[str]]:
        """Run the route; returns its record and the sensor icon names of the agent's rig."""
        return _Runner(self, agent_class, town or Town.load(self.town_path), log, progress).run()


def plan_for_agent(dense: DenseRoute, town: Town) -> tuple[list, list]:
    """The downsampled global plan in GPS and CARLA-world Transforms (spec 2.4)."""
    keep = downsample(dense)
    gps, world = [], []
    for i in keep:
        wp = dense.waypoints[i]
        option = RoadOption(int(dense.options[i]))
        lat, lon, z = internal_to_gnss(wp.x, wp.y, wp.z, town.geo)
        gps.append(({"lat": float(lat), "lon": float(lon), "z": float(z)}, option))
        world.append((Transform(Location(wp.x, -wp.y, wp.z), Rotation(0.0, float(internal_yaw_to_carla(wp.yaw)), 0.0)),
                      option))
    return gps, world


def sensor_rig(run: RouteRun, town: Town, sensors, track: Track | None = None):
    """The :class:`~mmfnsim.sensors.rig.SensorRig` of ``sensors`` as the evaluator builds it for ``run``:
    the route's weather, the run's World seed, the run's track unless ``track`` is given."""
    from mmfnsim.sensors.rig import SensorRig
    from mmfnsim.sensors.scene import static_scene_from_town
    from mmfnsim.sensors.weather import WeatherParameters

    track = Track(track or run.options.track).value
    weather = WeatherParameters(**run.route.weather, name=run.route.weather_id or "route")
    return SensorRig(sensors, static_scene_from_town(town), geo=town.geo, xodr=town.xodr, seed=run.world_seed,
                     track=track, weather=weather)


def _sensor_icons(specs) -> list[str]:
    names = {"sensor.camera.rgb": "carla_camera", "sensor.lidar.ray_cast": "carla_lidar",
             "sensor.other.radar": "carla_radar", "sensor.other.gnss": "carla_gnss", "sensor.other.imu": "carla_imu",
             "sensor.opendrive_map": "carla_opendrive_map", "sensor.speedometer": "carla_speedometer"}
    return [names.get(s.type, s.type) for s in specs]


class RouteEpisode:
    """The stepping core of one route, shared by the evaluator's runner and the gymnasium env.

    Built: the dense route, the World, the ego, the scenarios, background traffic and the criteria,
    in LB1's order.  Then :meth:`start` (the spawn tick) and per tick :meth:`observe` (snapshot),
    :meth:`judge` (the criteria on that snapshot, the state before the control; True = the route
    ends now) and, unless it ended, :meth:`advance` (scenario control changes, apply the control,
    scenario triggers and behaviours, ``world.tick()``); :meth:`finish` gives the record.
    """

    def __init__(self, run: RouteRun, town: Town):
        from mmfnsim.world.world import World

        self.cfg, self.town = run, town
        self._wall0 = time.perf_counter()
        self.meta = {"route_length": route_length(run.route.keypoints), "duration_game": 0.0, "duration_system": 0.0,
                     "town": run.route.town, "repetition": run.repetition, "seed": run.options.seed}
        self.dense = densify(run.route, town)
        self.meta["dense_length"] = self.dense.length
        self.world = world = World(town, seed=run.world_seed)
        first = self.dense.waypoints[0]
        self.ego_id = world.spawn_vehicle(EGO_TYPE, first.x, first.y, first.yaw, role_name="hero")
        world.ego_id = self.ego_id
        self.scenarios = self._scenarios()     # LB1: scenario actors before background traffic
        if run.options.traffic:
            snap = world.snapshot()
            world.spawn_background_traffic(avoid=[tuple(p) for p in snap.position[:, :2]])
        self.meta["scenarios"] = [sc.meta() for sc in self.scenarios]
        self.criteria = build_criteria(self.dense, town, lights=world.traffic_lights)
        self.ticks = 0                          # observations so far
        self.odometer = 0.0
        self.snapshot: Snapshot | None = None
        self.ego_row = -1
        self.game_time = 0.0
        self.tick_state: TickState | None = None
        self._last_pos: np.ndarray | None = None
        self._triggerer: ScenarioTriggerer | None = None
        self._seen_events = 0

    def _scenarios(self) -> list[ActiveScenario]:
        cfg, dense = self.cfg, self.dense
        if not cfg.scenarios:
            return []
        groups = match_scenarios(dense.carla_positions(), dense.carla_yaw_deg(), dense.options, list(cfg.scenarios))
        chosen = sample_scenarios(groups, choice=cfg.options.scenario_choice)
        active = []
        for k, match in enumerate(chosen):
            behavior = None
            cls = BEHAVIORS.get(match.event.scenario_type)
            if cls is not None:
                rng = np.random.default_rng([cfg.world_seed & 0xFFFFFFFF, k, 77])
                setup = ScenarioSetup(self.world, self.town, dense, match, self.ego_id, rng,
                                      {"control_loss_noise": cfg.options.control_loss_noise})
                behavior = cls(setup)
                try:
                    behavior.setup()
                except Exception as err:  # noqa: BLE001 - LB1: a scenario that fails to build is skipped
                    behavior.cleanup()
                    trig = np.array(match.event.trigger[:3], float) * np.array([1.0, -1.0, 1.0])
                    active.append(ActiveScenario(match, None, trig, skipped=f"{type(err).__name__}: {err}"))
                    continue
            trig = np.array(match.event.trigger[:3], float) * np.array([1.0, -1.0, 1.0])
            active.append(ActiveScenario(match, behavior, trig))
        return active

    def start(self) -> None:
        """The spawn tick: the first observation sees GameTime 0.05."""
        self._triggerer = ScenarioTriggerer(self.dense, self.scenarios)
        self.world.tick()
        self._seen_events = len(self.world.collision_events)

    def observe(self) -> Snapshot:
        """This tick's snapshot (also ``self.snapshot``, ``ego_row``, ``game_time``); advances the odometer."""
        world = self.world
        self.ticks += 1
        snap = self.snapshot = world.snapshot()
        self.ego_row = snap.index_of(world.ego_id)
        ego_pos = snap.position[self.ego_row]
        if self._last_pos is not None:
            self.odometer += float(np.hypot(*(ego_pos[:2] - self._last_pos[:2])))
        self._last_pos = ego_pos.copy()
        self.game_time = float(world.game_time)
        return snap

    def judge(self) -> bool:
        """The criteria on this tick's snapshot with the ego's new contacts; True when the route ends."""
        world = self.world
        collisions = tuple(e for e in world.collision_events[self._seen_events:] if e.actor_id == world.ego_id)
        self._seen_events = len(world.collision_events)
        self.tick_state = TickState(self.snapshot, self.ego_row, self.game_time, self.town, self.dense, collisions)
        return self.criteria.update(self.tick_state)

    def advance(self, control: VehicleControl) -> None:
        """Apply the control (as the active scenarios change it), run the scenarios, tick the World."""
        world, snap, t = self.world, self.snapshot, self.game_time
        for sc in self.scenarios:
            if sc.behavior is not None and sc.triggered and not sc.finished:
                control = sc.behavior.modify_control(control)
        world.apply_control(world.ego_id, control)
        stick = ScenarioTick(snap, t, self._triggerer.cur, self.odometer)
        for sc in self._triggerer.update(snap.position[self.ego_row]):
            if sc.behavior is not None:
                sc.behavior.on_trigger(stick)
        for sc in self.scenarios:
            if sc.behavior is not None and sc.triggered and not sc.finished and sc.behavior.tick(stick):
                sc.finished = True
                sc.behavior.cleanup()
        world.tick()

    def finish(self, crash: str = "", failure: str = "") -> RouteRecord:
        """End the route (scenario cleanup, criteria terminate) and build its record; call once."""
        cfg = self.cfg
        for sc in self.scenarios:
            if sc.behavior is not None:
                sc.behavior.cleanup()
        if self.tick_state is not None:
            self.criteria.terminate(self.tick_state)
        outcome = route_outcome(self.criteria)
        meta = self.meta
        meta["scenarios"] = [sc.meta() for sc in self.scenarios]
        meta["duration_game"] = float(self.world.game_time)
        meta["duration_system"] = time.perf_counter() - self._wall0
        if crash:
            meta["failure"] = failure
        status = route_status(outcome.completed, outcome.events, crash)
        return build_record(cfg.index, cfg.route.name, outcome.events, outcome.route_completion, status, meta)


class _Runner:
    """A leaderboard agent driving a :class:`RouteEpisode` (``mmfn-eval``)."""

    def __init__(self, run: RouteRun, agent_class, town: Town, log, progress):
        self.cfg = run
        self.agent_class = agent_class
        self.town = town
        self.log = log or (lambda msg: None)
        self.progress = progress
        self.icons: list[str] = []
        self.recorder = None
        self.failure = ""

    def run(self) -> tuple[RouteRecord, list[str]]:
        cfg, town = self.cfg, self.town
        episode = RouteEpisode(cfg, town)
        world, dense = episode.world, episode.dense
        crash = ""
        agent = None
        rig = None
        try:
            agent = self.agent_class(cfg.options.agent_config)
        except Exception as err:  # noqa: BLE001 - any failure of user code
            crash = self._crash(CRASH_SETUP, f"route {cfg.route.id}: agent setup failed: {type(err).__name__}: {err}")
        if agent is not None:
            try:
                track = getattr(agent, "track", Track.SENSORS)
                if Track(getattr(track, "value", track)) != cfg.options.track:
                    raise SensorError(f"the agent's track is {agent.track}, the evaluation's {cfg.options.track.value}")
                rig = self._rig(agent.sensors(), world, town)
            except (SensorError, ValueError) as err:
                crash = self._crash(CRASH_SENSORS, f"route {cfg.route.id}: invalid sensors: {err}")
            except Exception as err:  # noqa: BLE001
                crash = self._crash(CRASH_SETUP,
                                    f"route {cfg.route.id}: agent sensors() failed: {type(err).__name__}: {err}")
        if cfg.options.record_dir and not crash:
            from mmfnsim.leaderboard.recording import RouteRecorder

            self.recorder = RouteRecorder(cfg.options.record_dir, f"{cfg.route.name}_rep{cfg.repetition}", world, dense,
                                          rig.specs if rig is not None else ())
        if not crash:
            gps, world_plan = plan_for_agent(dense, town)
            agent._privileged = PrivilegedAccess(world, town, episode.ego_id, dense)
            try:
                agent.set_global_plan(gps, world_plan)
            except Exception as err:  # noqa: BLE001
                crash = self._crash(CRASH_SETUP,
                                    f"route {cfg.route.id}: set_global_plan failed: {type(err).__name__}: {err}")
        if not crash:
            crash = self._loop(episode, agent, rig)
        record = episode.finish(crash, self.failure)
        if agent is not None:
            try:
                agent.destroy()
            except Exception as err:  # noqa: BLE001
                self.log(f"route {cfg.route.id}: agent destroy() failed: {type(err).__name__}: {err}")
            agent._privileged = None
        if self.recorder is not None:
            self.recorder.finish(record)
        return record, self.icons

    def _crash(self, kind: str, message: str) -> str:
        """Log why the route fails; the message also goes into the record (``meta.failure``)."""
        self.log(message)
        self.failure = message
        return kind

    def _rig(self, sensors, world, town):
        from mmfnsim.sensors.spec import validate_rig

        specs = validate_rig(sensors, self.cfg.options.track.value)
        self.icons = _sensor_icons(specs)
        if not specs:
            return None
        return sensor_rig(self.cfg, town, sensors)

    def _loop(self, episode: RouteEpisode, agent, rig) -> str:
        """Tick until the route ends; returns the crash kind ('' for none)."""
        cfg = self.cfg
        episode.start()
        while True:
            snap = episode.observe()
            t = episode.game_time
            try:
                input_data = rig.step(snap, episode.ego_id) if rig is not None else {}
            except MmfnError as err:
                return self._crash(CRASH_SIMULATION, f"route {cfg.route.id}: sensors failed: {err}")
            try:
                control = VehicleControl.coerce(agent.run_step(input_data, t))
                if not isinstance(control, VehicleControl) or not control.is_valid():
                    raise AgentError(f"run_step returned an invalid control: {control!r}")
            except Exception as err:  # noqa: BLE001 - a crashing agent fails its route, the evaluation goes on
                why = f"route {cfg.route.id}: agent crashed at t={t:.2f}s: {type(err).__name__}: {err}"
                return self._crash(CRASH_AGENT, why)
            control.manual_gear_shift = False
            ended = episode.judge()
            criteria = episode.criteria
            if self.progress is not None and episode.ticks % 20 == 0:
                self.progress({"game_time": t, "rc": criteria.route_completion, "infractions": criteria.n_events})
            if self.recorder is not None:
                self.recorder.tick(snap, input_data, criteria, getattr(agent, "debug_points", None))
            if ended or (cfg.options.max_ticks is not None and episode.ticks >= cfg.options.max_ticks):
                return ""
            episode.advance(control)


def format_exception(err: BaseException) -> str:
    """One line for the console, the traceback for the log file."""
    return f"{type(err).__name__}: {err}\n" + "".join(traceback.format_exception(err))


