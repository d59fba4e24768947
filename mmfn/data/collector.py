"""Expert data collection (mmfn-spec 6): drive routes with an expert and write MMFN frames.

A route runs through the evaluator's :class:`~mmfnsim.leaderboard.route_runner.RouteRun` (World,
background traffic, scenarios, criteria, timeouts) with a recording agent built at run time
(:func:`make_recording_agent`): the expert drives from the privileged ground truth and, every 10th
tick (``step % 10 == 0 and step != 0``, frame ``k = step / 10``, first file 0001; spec 6.1), the
:class:`RouteRecorder` reads the MMFN rig and writes one frame.

The recorder owns the rig (the MMFN mounts, seeded from the World's seed) and reads each sensor
only on the ticks whose data are saved: the LiDAR on ticks 10k - 1 (previous half sweep) and 10k
(current half), the camera and both radars on tick 10k.  The readings are what the rig produces
on that tick; the expert never sees them.  Before each saved frame the weather is drawn from the
14 presets with a Generator of (seed, route, repetition) (``weather_change``), else the route's.

Everything a route writes depends only on (seed, route, repetition), never on the worker count or
the order of routes.  A route folder counts once its ``route.json`` exists (written last);
a frame once its ``measurements/*.json`` exists (written last, every file through a rename).
"""

from __future__ import annotations

import gzip
import json
import math
import re
import shutil
import zlib
from collections import Counter
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from mmfn.data import formats as F
from mmfn.data.vectormap import rough_lanes
from mmfnsim.errors import MmfnError
from mmfnsim.leaderboard.agent import Track
from mmfnsim.leaderboard.route_file import RouteConfig, route_length
from mmfnsim.leaderboard.route_runner import CRASH_SIMULATION, RouteRun, RunOptions
from mmfnsim.leaderboard.statistics import route_status
from mmfnsim.map import RoadOption, Town
from mmfnsim.sensors import MMFN_SENSORS, PRESETS, SensorRig, WeatherParameters, render_bev, static_scene_from_town

__all__ = ["EXPERTS", "CollectError", "CollectSettings", "RouteJob", "RouteRecorder", "collect_route",
           "make_recording_agent"]

#: ``--expert`` names -> expert classes (mmfn-spec 1.4 and 1.2; ``forecast``: docs/experts.md).
EXPERTS = {"mmfn": "mmfn.experts.mmfn_pilot:MMFNPilot", "auto": "mmfn.experts.auto_pilot:AutoPilot",
           "forecast": "mmfn.experts.forecast_pilot:ForecastPilot"}
SAVE_EVERY = 10                      # ticks between frames (2 Hz at 20 Hz)
WEATHER_NAMES = tuple(PRESETS)       # weather_id = index in this tuple
#: measurements keys of spec 6.2, in its order
SPEC_KEYS = ("x", "y", "theta", "speed", "target_speed", "x_command", "y_command", "command", "steer",
             "throttle", "brake", "reverse")
#: the expert's other labels copied verbatim (near/far targets in G, angles, hazard flags)
LABEL_KEYS = ("near", "far", "far_command", "angle_near", "angle_far", "hazards")
#: weather_full keys (spec 6.2 order)
WEATHER_KEYS = ("cloudiness", "precipitation", "precipitation_deposits", "wind_intensity", "sun_azimuth_angle",
                "sun_altitude_angle", "fog_density", "fog_distance", "wetness", "fog_falloff")
FRONT = {"radar": 1.0, "radar_rear": 0.0}


class CollectError(MmfnError):
    """The collection itself failed (I/O, a recorder bug): the whole run stops."""


@dataclass(frozen=True)
class CollectSettings:
    """What every route of a collection shares (stored in the index; resume insists they match)."""

    expert: str = "mmfn"
    seed: int = 0
    weather_change: bool = True
    traffic: bool = True
    max_ticks: int | None = None     # a safety stop (tests, benchmarks); None = the route's own end
    scenarios: str | None = None

    def header(self) -> dict:
        return {"expert": self.expert, "seed": self.seed, "weather_change": self.weather_change,
                "traffic": self.traffic, "max_ticks": self.max_ticks,
                "scenarios": Path(self.scenarios).name if self.scenarios else None}

    def run_options(self) -> RunOptions:
        conf = json.dumps({"sensors": "none", "seed": self.seed})
        return RunOptions(track=Track.MAP, traffic=self.traffic, seed=self.seed, agent_config=conf,
                          max_ticks=self.max_ticks)


@dataclass(frozen=True)
class RouteJob:
    """One route of a collection: its key (``<file stem>/<route id>``), folder and RouteRun."""

    key: str
    folder: str
    file: str
    run: RouteRun

    @property
    def route(self) -> RouteConfig:
        return self.run.route

    @property
    def length(self) -> float:
        return float(route_length(self.run.route.keypoints))


def route_folder(file_stem: str, route: RouteConfig) -> str:
    rid = re.sub(r"[^A-Za-z0-9_.-]", "_", str(route.id))
    return f"{file_stem}/{route.town}_{rid}"


def expert_class(name: str):
    import importlib

    if name not in EXPERTS:
        raise CollectError(f"unknown expert {name!r}", hint="one of " + ", ".join(EXPERTS))
    module, _, cls = EXPERTS[name].partition(":")
    return getattr(importlib.import_module(module), cls)


def weather_rng(seed: int, key: str, repetition: int) -> np.random.Generator:
    """The weather Generator of one route: (seed, crc32(route key), repetition)."""
    return np.random.default_rng([int(seed) & 0xFFFFFFFF, zlib.crc32(key.encode()), int(repetition), 0x77EA])


# -- the recorder ----------------------------------------------------------------------------
@dataclass
class RouteStats:
    """Per-route aggregates kept while recording (the ``--stats`` distributions)."""

    commands: Counter = field(default_factory=Counter)
    hazards: Counter = field(default_factory=Counter)
    weathers: Counter = field(default_factory=Counter)
    brake: int = 0
    distance: float = 0.0
    speed_sum: float = 0.0
    bytes: Counter = field(default_factory=Counter)

    def to_json(self) -> dict:
        return {"commands": {RoadOption(int(k)).name: v for k, v in sorted(self.commands.items())},
                "hazards": dict(sorted(self.hazards.items())), "weathers": dict(sorted(self.weathers.items())),
                "brake_frames": self.brake, "distance_m": round(self.distance, 3), "speed_sum": self.speed_sum,
                "bytes": dict(sorted(self.bytes.items()))}


class RouteRecorder:
    """Sensors and the per-route writer of one route (created when the plan arrives)."""

    def __init__(self, route_dir: Path, town: Town, world, ego_id: int, job: RouteJob, settings: CollectSettings):
        self.dir = Path(route_dir)
        self.world, self.ego_id = world, int(ego_id)
        self.settings = settings
        self.expert_name = settings.expert
        seed = job.run.world_seed
        self.scene = static_scene_from_town(town)
        self.lanes = rough_lanes(town)
        specs = {s["id"]: s for s in MMFN_SENSORS}
        route_weather = WeatherParameters(**job.route.weather, name=job.route.weather_id or "route")
        self.lidar = SensorRig([specs["lidar"]], self.scene, geo=town.geo, seed=seed)
        self.rig = SensorRig([specs["rgb"], specs["radar"], specs["radar_rear"]], self.scene, geo=town.geo,
                             seed=seed, weather=route_weather)
        self.weather_rng = weather_rng(settings.seed, job.key, job.run.repetition)
        self.ticks = 0
        self.frames = 0
        self.stats = RouteStats()
        self._prev_lidar: np.ndarray | None = None
        self._last_xy: tuple[float, float] | None = None
        self.error: BaseException | None = None

    def step(self, agent, control, timestamp: float) -> None:
        """Called after the expert's ``run_step`` of every tick; cheap except on saved ticks."""
        step = self.ticks
        self.ticks += 1
        phase = step % SAVE_EVERY
        if phase == SAVE_EVERY - 1:
            snap = self.world.snapshot()
            self._prev_lidar = self.lidar.step(snap, self.ego_id)["lidar"][1]
        elif phase == 0 and step:
            try:
                self._save(agent, control, timestamp, step)
            except BaseException as err:
                self.error = err
                raise

    def _draw_weather(self) -> int:
        if self.settings.weather_change:
            idx = int(self.weather_rng.integers(len(WEATHER_NAMES)))
            self.rig.set_weather(WEATHER_NAMES[idx])
            return idx
        name = self.rig.weather.name
        return WEATHER_NAMES.index(name) if name in WEATHER_NAMES else -1

    def _save(self, agent, control, timestamp: float, step: int) -> None:
        k = step // SAVE_EVERY
        weather_id = self._draw_weather()
        snap = self.world.snapshot()
        row = snap.index_of(self.ego_id)
        lidar = self.lidar.step(snap, self.ego_id)["lidar"][1]
        data = self.rig.step(snap, self.ego_id)
        radar = np.concatenate([np.column_stack([data[i][1], np.full(len(data[i][1]), FRONT[i])])
                                for i in ("radar", "radar_rear")]).astype(np.float32)
        bev = render_bev(self.scene, snap, row)
        x, y = float(snap.position[row, 0]), float(snap.position[row, 1])
        lanes = self.lanes.query(x, y, float(snap.yaw[row]))
        meas = self._measurements(agent, control, timestamp, step, k, weather_id)
        name = F.frame_name(k)
        files = (("rgb", F.png_bytes(data["rgb"][1][..., :3])),
                 ("lidar", F.encode_lidar(lidar, self._prev_lidar)),
                 ("radar", F.npy_bytes(radar)),
                 ("maps", F.png_bytes(bev[..., ::-1])),        # PNG RGB = the values MMFN-Image is fed
                 ("vectormap", F.npz_bytes({"lanes": lanes})),
                 ("measurements", F.json_bytes(meas)))         # last: marks the frame complete
        for folder, blob in files:
            F.write_atomic(self.dir / folder / (name + F.EXTENSIONS[folder]), blob)
            self.stats.bytes[folder] += len(blob)
        self.frames = k
        self._account(meas, x, y)

    def _measurements(self, agent, control, timestamp: float, step: int, k: int, weather_id: int) -> dict:
        ls = agent.last_step
        w = self.rig.weather
        meas = {key: ls[key] for key in SPEC_KEYS}
        meas["weather_full"] = {key: float(getattr(w, key)) for key in WEATHER_KEYS}
        meas["weather_id"] = weather_id
        meas["weather"] = w.name
        for key in LABEL_KEYS:
            meas[key] = ls[key]
        meas["control"] = {"steer": float(control.steer), "throttle": float(control.throttle),
                           "brake": float(control.brake), "reverse": bool(control.reverse)}
        meas["expert"] = self.expert_name
        meas["expert_state"] = {key: ls[key] for key in sorted(ls) if key not in meas
                                and key not in ("step", "frame", "command")}
        meas["frame"] = k
        meas["step"] = step
        meas["game_time"] = round(float(timestamp), 6)
        return _plain(meas)

    def _account(self, meas: dict, x: float, y: float) -> None:
        st = self.stats
        st.commands[int(meas["command"])] += 1
        for name, hazard in meas["hazards"].items():
            if hazard is not None:
                st.hazards[name] += 1
        st.weathers[meas["weather"]] += 1
        st.brake += bool(meas["brake"])
        st.speed_sum += float(meas["speed"])
        if self._last_xy is not None:
            st.distance += float(np.hypot(x - self._last_xy[0], y - self._last_xy[1]))
        self._last_xy = (x, y)


def _plain(obj):
    """JSON-ready copy: numpy scalars as Python numbers, non-finite floats as null."""
    if isinstance(obj, dict):
        return {str(k): _plain(v) for k, v in obj.items()}
    if isinstance(obj, list | tuple):
        return [_plain(v) for v in obj]
    if isinstance(obj, np.ndarray):
        return _plain(obj.tolist())
    if isinstance(obj, np.generic):
        obj = obj.item()
    if isinstance(obj, float) and not math.isfinite(obj):
        return None
    return obj


def make_recording_agent(expert_cls, make_recorder: Callable[[object], RouteRecorder]):
    """A subclass of ``expert_cls`` that drives as the expert and records every 10th tick.

    ``make_recorder(agent)`` is called once the privileged access exists (``set_global_plan``).
    The agent declares no sensors to the evaluator (the recorder owns the rig) and the MAP track.
    """

    class RecordingAgent(expert_cls):
        def setup(self, path_to_conf_file):
            super().setup(path_to_conf_file)
            self.track = Track.MAP
            self.recorder: RouteRecorder | None = None

        def sensors(self):
            return []

        def set_global_plan(self, global_plan_gps, global_plan_world_coord):
            super().set_global_plan(global_plan_gps, global_plan_world_coord)
            self.recorder = make_recorder(self)

        def run_step(self, input_data, timestamp):
            control = super().run_step(input_data, timestamp)
            self.recorder.step(self, control, timestamp)
            return control

    RecordingAgent.__name__ = RecordingAgent.__qualname__ = f"Recording{expert_cls.__name__}"
    return RecordingAgent


# -- one route --------------------------------------------------------------------------------
def collect_route(job: RouteJob, out_dir: str | Path, settings: CollectSettings,
                  progress: Callable[[dict], None] | None = None) -> dict:
    """Drive one route and write its folder; returns the route summary (also ``route.json``).

    A folder left over from a killed run is deleted first.  Raises :class:`CollectError` when
    writing fails; an expert that infracts or crashes only ends its route.
    """
    route_dir = Path(out_dir) / job.folder
    if route_dir.exists():
        shutil.rmtree(route_dir)
    for folder in F.FOLDERS:
        (route_dir / folder).mkdir(parents=True, exist_ok=True)
    town = Town.shared(job.run.town_path)
    F.write_atomic(route_dir / "opendrive.xodr.gz", gzip.compress(town.xodr.encode(), 6, mtime=0))
    holder: dict[str, RouteRecorder] = {}

    def make(agent) -> RouteRecorder:
        priv = agent.privileged
        holder["rec"] = RouteRecorder(route_dir, town, priv.world, priv.ego_id, job, settings)
        return holder["rec"]

    def report(info: dict) -> None:
        if progress is not None:
            rec = holder.get("rec")
            progress({**info, "frames": rec.frames if rec else 0})

    lines: list[str] = []
    agent_cls = make_recording_agent(expert_class(settings.expert), make)
    record, crash = None, None
    try:
        record, _ = job.run.run(agent_cls, town, lines.append, report)
    except Exception as err:  # noqa: BLE001 - as the evaluator: a failing route is recorded, the collection goes on
        crash = f"{type(err).__name__}: {err}"
    rec = holder.get("rec")
    if rec is not None and rec.error is not None:
        err = rec.error
        raise CollectError(f"route {job.key}: writing frame {rec.frames + 1} failed: {type(err).__name__}: {err}") \
            from err
    if crash is not None:
        lines.append(f"route {job.route.id}: simulation crashed: {crash}")
    summary = route_summary(job, settings, record, rec, lines)
    F.write_atomic(route_dir / "route.json", F.json_bytes(summary))
    return summary


def fail_route(job: RouteJob, out_dir: str | Path, settings: CollectSettings, reason: str) -> dict:
    """A route whose task never finished (cancelled, its worker lost): no frames, the reason in its log and in
    ``task_failure``, which makes ``--resume`` drive it again (a crash inside the route is final: it would recur)."""
    route_dir = Path(out_dir) / job.folder
    if route_dir.exists():
        shutil.rmtree(route_dir)
    route_dir.mkdir(parents=True)
    summary = {**route_summary(job, settings, None, None, [f"route {job.route.id}: {reason}"]), "task_failure": reason}
    F.write_atomic(route_dir / "route.json", F.json_bytes(summary))
    return summary


def route_summary(job: RouteJob, settings: CollectSettings, record, rec: RouteRecorder | None,
                  lines: list[str]) -> dict:
    """``route.json``: the route, the settings, its frames and its outcome (a crash without a record)."""
    frames = rec.frames if rec else 0
    return {
        "key": job.key, "file": job.file, "id": job.route.id, "town": job.route.town, "folder": job.folder,
        "repetition": job.run.repetition, "world_seed": job.run.world_seed, **settings.header(),
        "frames": frames, "ticks": rec.ticks if rec else 0,
        "status": record.status if record else route_status(False, (), CRASH_SIMULATION),
        "route_completion": record.route_completion if record else 0.0,
        "driving_score": record.driving_score if record else 0.0,
        "infractions": {k: v for k, v in record.counts().items() if v} if record else {},
        "route_length_m": round(job.length, 3), "log": lines,
        "stats": rec.stats.to_json() if rec else RouteStats().to_json(),
    }
