"""Data collection benchmark (one core): simulated ticks/s and saved frames/s with the full MMFN rig.

    python benchmarks/bench_collect.py [--routes FILE] [--route-id ID] [--ticks 1200] [--expert mmfn] [--json]

Drives one route with ``mmfn-collect``'s code path exactly (World, background traffic, the shipped
scenarios, the expert, the recorder writing every 10th tick to a temporary folder) for ``--ticks``
ticks.  Default route: the first of routes/training/routes_meadowvale_short.xml, or a generated
300 m route on Meadowvale when that file is absent.  Rates use the process CPU time (one thread:
OpenCV and BLAS are pinned to one thread), so other jobs on a shared machine do not inflate them;
wall-clock rates and the load average are recorded beside.  The breakdown is CPU ms per saved
frame by stage.  ``--json`` prints ``{ticks_per_s, frames_per_s, bytes_per_frame}``; everything goes
to benchmarks/results/bench_collect.json (``bench_collect_auto.json`` for ``--expert auto``).
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import sys
import tempfile
import time
from collections import defaultdict
from pathlib import Path

os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
import cv2  # noqa: E402
import numpy as np  # noqa: E402

cv2.setNumThreads(1)

import mmfn.data.collector as C  # noqa: E402
from mmfn.data import formats as F  # noqa: E402
from mmfn.data.collector import CollectSettings, RouteJob, collect_route, route_folder  # noqa: E402
from mmfn.data.vectormap import RoughLanes  # noqa: E402
from mmfnsim.leaderboard.evaluator import load_scenarios  # noqa: E402
from mmfnsim.leaderboard.route_file import RouteConfig, parse_routes  # noqa: E402
from mmfnsim.leaderboard.route_runner import RouteRun  # noqa: E402
from mmfnsim.map import Town  # noqa: E402
from mmfnsim.map.town import resolve_town_path  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
DEFAULT_ROUTES = ROOT / "routes" / "training" / "routes_meadowvale_short.xml"


def _fallback_route() -> RouteConfig:
    town = Town.load("Meadowvale")
    for sp in town.spawn_points:
        start = town.get_waypoint(float(sp[0]), float(sp[1]))
        ahead = start.next(300.0) if start is not None else []
        if ahead:
            return RouteConfig("bench", "Meadowvale", np.array([[start.x, -start.y, 0.0],
                                                                 [ahead[0].x, -ahead[0].y, 0.0]]))
    raise SystemExit("no route found")


class Stages:
    """CPU time (thread) per wrapped stage."""

    def __init__(self):
        self.ms = defaultdict(float)
        self.calls = defaultdict(int)
        self.in_frame = False

    def wrap(self, owner, name: str, label: str) -> None:
        fn = getattr(owner, name)

        def timed(*args, **kw):
            t0 = time.thread_time()
            try:
                return fn(*args, **kw)
            finally:
                self.ms[label] += (time.thread_time() - t0) * 1e3
                self.calls[label] += 1

        setattr(owner, name, timed)

    def wrap_rig(self) -> None:
        """SensorRig.step, split into the LiDAR rig and the camera + radars rig."""
        fn = C.SensorRig.step

        def timed(rig, *args, **kw):
            if [s.id for s in rig.specs] == ["lidar"]:
                label = "lidar_current_half" if self.in_frame else "lidar_previous_half"
            else:
                label = "camera_radars"
            t0 = time.thread_time()
            try:
                return fn(rig, *args, **kw)
            finally:
                self.ms[label] += (time.thread_time() - t0) * 1e3
                self.calls[label] += 1

        C.SensorRig.step = timed


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--routes", default=str(DEFAULT_ROUTES))
    ap.add_argument("--route-id", default=None)
    ap.add_argument("--ticks", type=int, default=1200)
    ap.add_argument("--expert", default="mmfn", choices=["mmfn", "auto"])
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args()

    if Path(args.routes).is_file():
        routes = parse_routes(args.routes)
        route = next((r for r in routes if args.route_id in (None, r.id)), routes[0])
        stem = Path(args.routes).stem
    else:
        route, stem = _fallback_route(), "generated"
    scen_dir = ROOT / "scenarios"
    scenarios = load_scenarios(str(scen_dir)) if scen_dir.is_dir() and any(scen_dir.glob("*.json")) else {}
    settings = CollectSettings(expert=args.expert, seed=0, max_ticks=args.ticks,
                               scenarios=str(scen_dir) if scenarios else None)
    town_path = str(resolve_town_path(route.town))
    town = Town.shared(town_path)
    C.rough_lanes(town)
    C.static_scene_from_town(town)                  # per-town set-up, once per worker: not timed
    run = RouteRun(0, 0, route, town_path, tuple(scenarios.get(route.town, ())), settings.run_options())
    job = RouteJob(f"{stem}/{route.id}", route_folder(stem, route), Path(args.routes).name, run)

    st = Stages()
    save = C.RouteRecorder._save

    def timed_save(rec, *a, **kw):
        st.in_frame = True
        t0 = time.thread_time()
        try:
            return save(rec, *a, **kw)
        finally:
            st.ms["frame_total"] += (time.thread_time() - t0) * 1e3
            st.in_frame = False

    C.RouteRecorder._save = timed_save
    st.wrap_rig()
    st.wrap(C, "render_bev", "raster_map")
    st.wrap(RoughLanes, "query", "vector_map")
    for name, label in (("png_bytes", "encode_png"), ("encode_lidar", "encode_lidar"), ("write_atomic", "write")):
        st.wrap(F, name, label)

    with tempfile.TemporaryDirectory() as tmp:
        c0, w0 = time.process_time(), time.perf_counter()
        summary = collect_route(job, tmp, settings)
        cpu, wall = time.process_time() - c0, time.perf_counter() - w0
        route_dir = Path(tmp) / job.folder
        by_folder = {f: sum(p.stat().st_size for p in (route_dir / f).iterdir()) for f in F.FOLDERS}
        xodr = (route_dir / "opendrive.xodr.gz").stat().st_size
    ticks, frames = summary["ticks"], summary["frames"]
    stage_ms = {k: v / max(frames, 1) for k, v in sorted(st.ms.items())}
    frame_ms = stage_ms.get("frame_total", 0.0)
    stage_ms["other"] = frame_ms - sum(v for k, v in stage_ms.items()
                                       if k not in ("frame_total", "lidar_previous_half"))
    tick_ms = (cpu * 1e3 - frame_ms * frames - st.ms["lidar_previous_half"]) / max(ticks, 1)
    result = {
        "machine": {"cpu": platform.machine(), "python": platform.python_version(), "numpy": np.__version__,
                    "opencv": cv2.__version__, "threads": 1, "load_average_1min": os.getloadavg()[0],
                    "cores": os.cpu_count()},
        "route": {"file": job.file, "id": route.id, "town": route.town, "status": summary["status"],
                  "route_completion": summary["route_completion"], "scenarios": bool(scenarios), "traffic": True},
        "expert": args.expert,
        "ticks": ticks, "frames": frames, "cpu_s": cpu, "wall_s": wall,
        "ticks_per_s": ticks / cpu, "frames_per_s": frames / cpu,
        "ticks_per_s_wall": ticks / wall, "frames_per_s_wall": frames / wall,
        "bytes_per_frame": sum(by_folder.values()) / max(frames, 1),
        "bytes_per_frame_by_folder": {k: v / max(frames, 1) for k, v in by_folder.items()},
        "xodr_bytes_per_route": xodr,
        "cpu_ms_per_saved_frame": stage_ms,
        "cpu_ms_per_tick_simulation_and_expert": tick_ms,
        "sensor_steps": {k: st.calls[k] for k in ("lidar_previous_half", "lidar_current_half", "camera_radars")},
    }
    out = ROOT / "benchmarks" / "results" / ("bench_collect.json" if args.expert == "mmfn" else
                                             f"bench_collect_{args.expert}.json")
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(result, indent=2) + "\n")
    if args.json:
        print(json.dumps({k: round(result[k], 2) for k in ("ticks_per_s", "frames_per_s", "bytes_per_frame")}))
    else:
        print(json.dumps(result, indent=2))
    sys.stdout.flush()


if __name__ == "__main__":
    main()
