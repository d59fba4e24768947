"""``mmfn-collect``: plan the routes, run them (:mod:`mmfnsim.backend`: this process, a fork pool or
Ray), keep the index, resume.

Routes come from one XML file or every ``*.xml`` of a folder (sorted); route ``r`` of file
``routes_x.xml`` is written to ``DIR/routes_x/<town>_<id>/`` under the key ``routes_x/<id>``.
Workers (pool processes or Ray tasks) write their own route folders straight into ``DIR``, which on
a Ray cluster must be storage that every node mounts at the same path; they return only the route
summary.  The driver process alone writes ``index.json``, after every finished route.  Routes are
independent (their World, sensors, noise and weather are seeded from (seed, route, repetition)), so
the bytes do not depend on the backend, ``workers`` or resuming.  A Ray task that never finishes
(cancelled, its worker lost) leaves a route with no frames and the reason in its ``route.json`` log.
"""

from __future__ import annotations

import os
import socket
import sys
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

from mmfn.data.collector import (
    CollectError,
    CollectSettings,
    RouteJob,
    collect_route,
    expert_class,
    fail_route,
    route_folder,
)
from mmfn.data.dataset_index import INDEX, build_index, code_version, read_index, read_route, write_index
from mmfnsim.backend import Backend, Task, TaskFailure, run_tasks
from mmfnsim.leaderboard.evaluator import load_scenarios, route_timeout_s
from mmfnsim.leaderboard.route_file import parse_routes
from mmfnsim.leaderboard.route_runner import RouteRun
from mmfnsim.map.town import resolve_town_path

__all__ = ["CollectConfig", "collect", "plan_jobs", "route_files"]


@dataclass(frozen=True)
class CollectConfig:
    routes: str
    out: str
    settings: CollectSettings = field(default_factory=CollectSettings)
    maps_dir: str | None = None
    workers: int = 1
    resume: bool = False
    route_ids: tuple[str, ...] = ()       # only these route ids (of every file)
    backend: Backend = field(default_factory=Backend)


def route_files(routes: str | Path) -> list[Path]:
    p = Path(routes)
    if p.is_dir():
        files = sorted(p.glob("*.xml"))
        if not files:
            raise CollectError("the folder has no .xml route files", file=str(p))
        return files
    if not p.is_file():
        raise CollectError("route file or folder not found", file=str(p))
    return [p]


def plan_jobs(cfg: CollectConfig) -> list[RouteJob]:
    """Every route of the route files, in file then route order."""
    scenarios = load_scenarios(cfg.settings.scenarios)
    options = cfg.settings.run_options()
    towns: dict[str, str] = {}
    jobs: list[RouteJob] = []
    for path in route_files(cfg.routes):
        for route in parse_routes(path):
            if cfg.route_ids and route.id not in cfg.route_ids:
                continue
            if route.town not in towns:
                towns[route.town] = str(resolve_town_path(route.town, cfg.maps_dir))
            run = RouteRun(len(jobs), 0, route, towns[route.town], tuple(scenarios.get(route.town, ())), options)
            jobs.append(RouteJob(f"{path.stem}/{route.id}", route_folder(path.stem, route), path.name, run))
    keys = [j.key for j in jobs]
    if len(set(keys)) != len(keys):
        dup = sorted({k for k in keys if keys.count(k) > 1})
        raise CollectError(f"duplicated route ids: {', '.join(dup[:5])}")
    if not jobs:
        raise CollectError("no routes to collect", file=str(cfg.routes))
    return jobs


def _task(payload, progress) -> dict:
    """One route in a worker; the dataset folder must be visible there (shared storage on a cluster)."""
    job, out, settings = payload
    if not (Path(out) / INDEX).is_file():
        raise CollectError(f"the dataset folder is not visible on {socket.gethostname()} (pid {os.getpid()})",
                           file=out, hint="with --backend ray on a cluster, --out must be storage that every "
                                          "node mounts at the same path")
    return collect_route(job, out, settings, progress)


# -- the collection -----------------------------------------------------------------------------
def collect(cfg: CollectConfig, echo: Callable[[str], None] = print, show_progress: bool = True) -> dict:
    """Collect the dataset; returns the final index."""
    cfg.backend.check()
    expert_class(cfg.settings.expert)              # fail early on a bad name
    jobs = plan_jobs(cfg)
    out = Path(cfg.out)
    header = cfg.settings.header()
    old = read_index(out)
    if old is not None and not cfg.resume:
        raise CollectError("the output folder already holds a dataset", file=str(out / INDEX),
                           hint="use --resume to continue it, or another --out")
    if old is not None:
        differs = {k: (old.get(k), v) for k, v in header.items() if old.get(k) != v}
        if differs:
            what = ", ".join(f"{k}: {a!r} -> {b!r}" for k, (a, b) in differs.items())
            raise CollectError(f"--resume with other settings than the dataset's ({what})", file=str(out / INDEX))
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as err:
        raise CollectError(f"cannot create the output folder: {err.strerror or err}", file=str(out),
                           hint="--out must name a folder that can be created") from None
    version = code_version()
    planned = [j.key for j in jobs]
    done: dict[str, dict] = {}
    for job in jobs:
        summary = read_route(out, job.folder) if cfg.resume else None
        if summary is not None and summary.get("key") == job.key and "task_failure" not in summary \
                and all(summary.get(k) == v for k, v in header.items()):
            done[job.key] = summary
    todo = [j for j in jobs if j.key not in done]
    if cfg.resume and done:
        echo(f"resuming: {len(done)} of {len(jobs)} routes already collected")
    write_index(out, build_index(header, planned, done, version))
    bars = _Bars(jobs, done, show_progress, min(cfg.workers, max(len(todo), 1)))

    def finished(task: Task, summary) -> None:
        if isinstance(summary, TaskFailure):
            bars.write(f"route {task.key}: {summary.reason}")
            summary = fail_route(task.payload[0], out, cfg.settings, summary.reason)
        done[summary["key"]] = summary
        write_index(out, build_index(header, planned, done, version))
        bars.route_done(summary)

    def progress(task: Task, info: dict | None) -> None:
        if info is None:
            bars.stop(task.key)
        else:
            bars.update(task.key, info)

    tasks = [Task(job.key, (job, str(out), cfg.settings), route_timeout_s(job.route)) for job in todo]
    try:
        run_tasks(cfg.backend, cfg.workers, _task, tasks, finished, progress)
    finally:
        bars.close()
    return build_index(header, planned, done, version)


class _Bars:
    """tqdm bars: overall (route metres, with frames and frames/s) and one per running route."""

    def __init__(self, jobs: list[RouteJob], done: dict, enabled: bool, slots: int):
        self.enabled = enabled
        self.length = {j.key: max(j.length, 1.0) for j in jobs}
        self.label = {j.key: f"{j.route.town} {j.route.id}" for j in jobs}
        self.done_m = sum(self.length[k] for k in done)
        self.frames = 0
        self.partial: dict[str, float] = {}
        self.route_frames: dict[str, int] = {}
        self.slots: dict[str, tuple] = {}   # key -> (bar, position)
        self.free = list(range(1, slots + 1))
        self.t0 = time.perf_counter()
        if enabled:
            from tqdm import tqdm

            self._tqdm = tqdm
            total = sum(self.length.values())
            self.bar = tqdm(total=round(total), initial=round(self.done_m), unit="m", position=0,
                            desc=f"dataset ({len(done)}/{len(jobs)} routes)", dynamic_ncols=True, smoothing=0.05)
            self.n_done, self.n_all = len(done), len(jobs)

    def start(self, key: str) -> None:
        if self.enabled and key not in self.slots:
            pos = self.free.pop(0) if self.free else len(self.slots) + 1
            bar = self._tqdm(total=100, desc=f"route {self.label[key]}", unit="%", position=pos, leave=False,
                             dynamic_ncols=True, bar_format="{desc}: {percentage:3.0f}%|{bar}|{postfix}")
            self.slots[key] = (bar, pos)

    def update(self, key: str, info: dict) -> None:
        if not self.enabled:
            return
        self.start(key)
        bar = self.slots[key][0]
        bar.n = min(float(info["rc"]), 100.0)
        bar.set_postfix_str(f"{info['frames']} frames, {info['game_time']:.0f} s game", refresh=False)
        bar.refresh()
        self.route_frames[key] = int(info["frames"])
        self.partial[key] = self.length[key] * min(float(info["rc"]), 100.0) / 100.0
        self._overall()

    def _overall(self) -> None:
        frames = self.frames + sum(self.route_frames.values())
        rate = frames / max(time.perf_counter() - self.t0, 1e-9)
        self.bar.n = round(self.done_m + sum(self.partial.values()))
        self.bar.set_description(f"dataset ({self.n_done}/{self.n_all} routes)", refresh=False)
        self.bar.set_postfix_str(f"{frames} frames, {rate:.1f} frames/s", refresh=False)
        self.bar.refresh()

    def stop(self, key: str) -> None:
        slot = self.slots.pop(key, None)
        if slot is not None:
            self.free.append(slot[1])
            self.free.sort()
            slot[0].close()

    def route_done(self, summary: dict) -> None:
        key = summary["key"]
        self.stop(key)
        self.partial.pop(key, None)
        self.route_frames.pop(key, None)
        self.frames += int(summary["frames"])
        self.done_m += self.length.get(key, 0.0)
        if self.enabled:
            self.n_done += 1
            self._overall()

    def write(self, line: str) -> None:
        if self.enabled:
            self.bar.write(line)
        else:
            print(line, file=sys.stderr)

    def close(self) -> None:
        if self.enabled:
            for key in list(self.slots):
                self.stop(key)
            self.bar.close()
