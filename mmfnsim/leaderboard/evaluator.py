"""The leaderboard-1.0 evaluation of many routes: results file, resume, repetitions, workers.

``evaluate(EvalConfig)`` runs every (route, repetition) in index order ``route_position *
repetitions + rep``, writes the checkpoint atomically after every route and the global record at
the end.  With ``workers > 1`` routes run in parallel processes, with ``backend`` Ray one Ray task per
(route, repetition) (:mod:`mmfnsim.backend`); this process alone writes the results.  Every route's
World is seeded from (seed, route id, repetition) only, so the records are the same as with one local
worker.  A Ray task cancelled for overrunning its route's timeout, or whose worker died too often, is
recorded as a failed route (``Simulation crashed``) with the reason in ``meta.failure``.
"""

from __future__ import annotations

import sys
import time
import traceback
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

from mmfnsim.backend import Backend, Task, TaskFailure, run_tasks
from mmfnsim.errors import AgentError, MmfnError, ScenarioError
from mmfnsim.leaderboard.agent import load_agent_class
from mmfnsim.leaderboard.criteria.timeout import INITIAL_SECONDS_DELAY, SECONDS_GIVEN_PER_METERS
from mmfnsim.leaderboard.results import ResultsFile
from mmfnsim.leaderboard.route_file import RouteConfig, parse_routes, route_length
from mmfnsim.leaderboard.route_runner import CRASH_SENSORS, CRASH_SIMULATION, RouteRun, RunOptions
from mmfnsim.leaderboard.scenario_file import ScenarioEvent, parse_scenarios
from mmfnsim.leaderboard.statistics import DEFAULT_PER_KM, RouteRecord, build_record, route_status
from mmfnsim.map import Town
from mmfnsim.map.town import resolve_town_path


@dataclass(frozen=True)
class EvalConfig:
    routes: str
    agent: str
    checkpoint: str
    builtins: dict[str, str] = field(default_factory=dict)
    scenarios: str | None = None          # a JSON file, a folder of them, or None
    maps_dir: str | None = None
    repetitions: int = 1
    workers: int = 1
    resume: bool = False
    per_km: str = DEFAULT_PER_KM
    route_ids: tuple[str, ...] = ()       # a subset of route ids (empty = all)
    options: RunOptions = field(default_factory=RunOptions)
    backend: Backend = field(default_factory=Backend)


def load_scenarios(path: str | None) -> dict[str, list[ScenarioEvent]]:
    """Scenario events by town from a JSON file or every JSON file of a folder ({} for None)."""
    if path is None:
        return {}
    p = Path(path)
    if p.is_dir():
        merged: dict[str, list[ScenarioEvent]] = {}
        files = sorted(p.glob("*.json"))
        if not files:
            raise ScenarioError("the folder has no .json scenario files", file=str(p))
        for f in files:
            for town, events in parse_scenarios(f).items():
                merged.setdefault(town, []).extend(events)
        return merged
    return parse_scenarios(p)


def default_scenarios(routes: str) -> str | None:
    """The shipped scenario files: ``scenarios/`` beside the routes' folder, or in the working directory."""
    for candidate in (Path(routes).resolve().parent.parent / "scenarios", Path("scenarios")):
        if candidate.is_dir() and any(candidate.glob("*.json")):
            return str(candidate)
    return None


def plan_runs(cfg: EvalConfig) -> list[RouteRun]:
    routes = parse_routes(cfg.routes)
    if cfg.route_ids:
        wanted = set(cfg.route_ids)
        missing = wanted - {r.id for r in routes}
        if missing:
            raise MmfnError(f"no route with id {', '.join(sorted(missing))}", file=cfg.routes)
        routes = [r for r in routes if r.id in wanted]
    scenarios = load_scenarios(cfg.scenarios)
    towns: dict[str, str] = {}
    runs = []
    for position, route in enumerate(routes):
        if route.town not in towns:
            towns[route.town] = str(resolve_town_path(route.town, cfg.maps_dir))
        for rep in range(cfg.repetitions):
            runs.append(RouteRun(position * cfg.repetitions + rep, rep, route, towns[route.town],
                                 tuple(scenarios.get(route.town, ())), cfg.options))
    return runs


def _failed_record(run: RouteRun, crash: str, wall: float, failure: str) -> RouteRecord:
    meta = {"route_length": route_length(run.route.keypoints), "duration_game": 0.0, "duration_system": wall,
            "town": run.route.town, "repetition": run.repetition, "seed": run.options.seed, "failure": failure}
    return build_record(run.index, run.route.name, [], 0.0, route_status(False, [], crash), meta)


def run_one(run: RouteRun, agent: str, builtins: dict[str, str], log_path: str | None = None,
            progress: Callable[[dict], None] | None = None) -> tuple[RouteRecord, list[str], list[str]]:
    """Run one route in this process: (record, sensor icons, log lines). Never raises."""
    lines: list[str] = []
    t0 = time.perf_counter()
    try:
        agent_class = load_agent_class(agent, builtins)
    except AgentError as err:
        lines.append(f"route {run.route.id}: {err}")
        return _failed_record(run, "Agent couldn't be set up", time.perf_counter() - t0, lines[-1]), [], lines
    try:
        record, icons = run.run(agent_class, Town.shared(run.town_path), lines.append, progress)
        return record, icons, lines
    except MmfnError as err:
        lines.append(f"route {run.route.id}: {err}")
    except Exception as err:  # noqa: BLE001 - our own failure: the route is recorded as a simulation crash
        lines.append(f"route {run.route.id}: simulation crashed: {type(err).__name__}: {err}")
        if log_path:
            with open(log_path, "a") as fh:
                fh.write(f"--- route {run.route.id} (index {run.index})\n{traceback.format_exc()}\n")
    return _failed_record(run, CRASH_SIMULATION, time.perf_counter() - t0, lines[-1]), [], lines


def route_timeout_s(route: RouteConfig) -> float:
    """The route's timeout as a backend deadline: LB1's 0.8 s/m + 5 s of the keypoints' length (a lower
    bound of the dense length that the timeout criterion uses)."""
    return SECONDS_GIVEN_PER_METERS * route_length(route.keypoints) + INITIAL_SECONDS_DELAY


def _task(payload, progress):
    run, agent, builtins, log_path = payload
    return run_one(run, agent, builtins, log_path, progress)


def evaluate(cfg: EvalConfig, echo: Callable[[str], None] = print, show_progress: bool = True) -> dict:
    """Run the evaluation; returns the global summary (``compute_global``'s dict)."""
    cfg.backend.check()
    runs = plan_runs(cfg)
    if not runs:
        raise MmfnError("the route file has no routes", file=cfg.routes)
    results = ResultsFile(cfg.checkpoint)
    results.start(len(runs), resume=cfg.resume)
    done = {r.index for r in results.records}
    todo = [run for run in runs if run.index not in done]
    if cfg.resume and done:
        echo(f"resuming: {len(done)} of {len(runs)} routes already recorded")
    log_path = str(Path(cfg.checkpoint).with_suffix(".log"))
    sensors: list[str] | None = results._data.get("sensors") or None
    bar = _Progress(len(runs), len(done), show_progress)

    def store(task: Task, out) -> None:
        nonlocal sensors
        run = task.payload[0]
        if isinstance(out, TaskFailure):
            line = f"route {run.route.id}: {out.reason}"
            out = _failed_record(run, CRASH_SIMULATION, 0.0, line), [], [line]
        record, icons, lines = out
        for line in lines:
            bar.write(line)
        if sensors is None and icons:
            sensors = icons
        finished = {r.index for r in results.records} | {record.index}
        results.save_record(record, next((i for i in range(len(runs)) if i not in finished), len(runs)))
        bar.route_done(run, record)
        if record.status.endswith(CRASH_SENSORS):
            results.set_entry_status("Rejected", False)
            raise AgentError("the agent's sensors are invalid (see the log above); evaluation stopped")

    tasks = [Task(run.index, (run, cfg.agent, cfg.builtins, log_path), route_timeout_s(run.route)) for run in todo]
    one = cfg.backend.kind == "local" and (cfg.workers <= 1 or len(todo) <= 1)
    try:
        run_tasks(cfg.backend, cfg.workers, _task, tasks, store, bar.route_progress if one else None)
    finally:
        bar.close()
    return results.finish(per_km=cfg.per_km, sensors=sensors or [])


class _Progress:
    """tqdm bars: routes overall and, with one worker, the current route's game time and RC."""

    def __init__(self, total: int, done: int, enabled: bool):
        self.enabled = enabled
        self.route_bar = None
        if enabled:
            from tqdm import tqdm
            self._tqdm = tqdm
            self.bar = tqdm(total=total, initial=done, desc="routes", unit="route", position=0, dynamic_ncols=True)
        else:
            self.bar = None

    def write(self, line: str) -> None:
        if self.bar is not None:
            self.bar.write(line)
        else:
            print(line, file=sys.stderr)

    def start_route(self, run: RouteRun) -> None:
        if self.enabled:
            self.route_bar = self._tqdm(desc=f"route {run.route.id} ({run.route.town})", unit="s game", position=1,
                                        leave=False, dynamic_ncols=True, bar_format="{desc}: {n:.0f} s game {postfix}")

    def route_progress(self, task: Task, info: dict | None) -> None:
        if self.enabled and self.route_bar is None:
            self.start_route(task.payload[0])
        if self.route_bar is not None and info is not None:
            self.route_bar.n = info["game_time"]
            self.route_bar.set_postfix_str(f"RC {info['rc']:.1f}%, infractions {info['infractions']}")

    def route_done(self, run: RouteRun, record: RouteRecord) -> None:
        if self.route_bar is not None:
            self.route_bar.close()
            self.route_bar = None
        if self.bar is not None:
            self.bar.update(1)
            self.bar.write(f"route {run.route.id:>4} rep {run.repetition} {run.route.town:<14} "
                           f"DS {record.driving_score:6.2f}  RC {record.route_completion:6.2f}  "
                           f"IP {record.infraction_penalty:5.3f}  {record.status}")

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()


