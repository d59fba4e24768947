"""Scaling of the evaluation: wall time with 1 and 2 workers, the local backend against Ray.

    python benchmarks/bench_ray.py [--routes routes/neat12.xml] [--agent expert-mmfn] [--workers 1,2]
                                   [--backends local,ray] [--route-id ID ...] [--noop 200] [--results FILE] [--json]

Evaluates the routes (traffic and the shipped scenarios) once per (backend, workers), in the order
local 1, ray 1, local 2, ray 2, and checks that every run gives the same records (wall time aside).
A Ray run starts its own local instance through the backend, as ``mmfn-eval --backend ray`` does;
its wall time includes that start-up, which ``--noop`` times apart with that many empty tasks
through each backend (the bare dispatch cost).  The per-route overhead of Ray is (Ray wall - local
wall) / routes at the same worker count.  The load average is recorded before and after every run,
as other jobs share the machine.  Results go to benchmarks/results/bench_ray.json (or ``--results``)
after every run.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from mmfn.cli import agent_track, builtin_agents  # noqa: E402
from mmfnsim.backend import Backend, Task, run_tasks  # noqa: E402
from mmfnsim.leaderboard.agent import Track  # noqa: E402
from mmfnsim.leaderboard.evaluator import EvalConfig, default_scenarios, evaluate  # noqa: E402
from mmfnsim.leaderboard.results import comparable_records  # noqa: E402
from mmfnsim.leaderboard.route_runner import RunOptions  # noqa: E402


def _noop(payload, progress):
    return payload


def evaluation(args, backend: str, workers: int, out: Path) -> dict:
    builtins = builtin_agents()
    checkpoint = out / f"{backend}_{workers}.json"
    cfg = EvalConfig(routes=args.routes, agent=args.agent, checkpoint=str(checkpoint), builtins=builtins,
                     scenarios=default_scenarios(args.routes), workers=workers, route_ids=tuple(args.route_id),
                     options=RunOptions(track=Track(agent_track(args.agent, builtins))), backend=Backend(backend))
    load0 = os.getloadavg()
    t0 = time.perf_counter()
    evaluate(cfg, echo=lambda *_: None, show_progress=False)
    wall = time.perf_counter() - t0
    recs = comparable_records(checkpoint)
    return {"backend": backend, "workers": workers, "wall_s": round(wall, 2),
            "routes": len(recs), "game_s": round(sum(r["meta"]["duration_game"] for r in recs), 2),
            "load_before": [round(v, 2) for v in load0], "load_after": [round(v, 2) for v in os.getloadavg()],
            "records": recs}


def noop_dispatch(backend: str, n: int) -> dict:
    """Ray's start-up with its first task (s), then milliseconds per empty task (one worker)."""
    tasks = [Task(i, i) for i in range(n)]
    start = 0.0
    if backend == "ray":
        import ray

        t0 = time.perf_counter()
        ray.init(num_cpus=1, include_dashboard=False, logging_level="WARNING", _system_config={"worker_niceness": 0})
        run_tasks(Backend("ray"), 1, _noop, tasks[:1], lambda t, r: None)      # the worker process starts
        start = time.perf_counter() - t0
    t0 = time.perf_counter()
    try:
        run_tasks(Backend(backend), 1, _noop, tasks, lambda t, r: None)
    finally:
        if backend == "ray":
            ray.shutdown()
    return {"start_s": round(start, 2), "ms_per_task": round(1000 * (time.perf_counter() - t0) / n, 3)}


def summary(args, runs: list[dict], noop: dict) -> dict:
    by = {(r["backend"], r["workers"]): r for r in runs}
    overhead = {str(w): round((by["ray", w]["wall_s"] - by["local", w]["wall_s"]) / by["local", w]["routes"], 2)
                for (b, w) in by if b == "ray" and ("local", w) in by}
    return {"routes_file": args.routes, "agent": args.agent, "route_ids": args.route_id,
            "machine": platform.machine(), "cpus": os.cpu_count(),
            "records_identical": all(r["records"] == runs[0]["records"] for r in runs),
            "runs": [{k: v for k, v in r.items() if k != "records"} for r in runs],
            "ray_overhead_s_per_route": overhead, "noop": noop}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--routes", default=str(ROOT / "routes" / "neat12.xml"))
    ap.add_argument("--agent", default="expert-mmfn")
    ap.add_argument("--workers", default="1,2")
    ap.add_argument("--backends", default="local,ray")
    ap.add_argument("--route-id", action="append", default=[])
    ap.add_argument("--noop", type=int, default=200, help="Empty tasks timed per backend (0: none).")
    ap.add_argument("--results", default=str(ROOT / "benchmarks" / "results" / "bench_ray.json"))
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args()
    out = Path(tempfile.mkdtemp(prefix="bench-ray-"))
    noop = {b: noop_dispatch(b, args.noop) for b in args.backends.split(",")} if args.noop else {}
    runs = []
    for workers in [int(w) for w in args.workers.split(",")]:
        for backend in args.backends.split(","):
            runs.append(evaluation(args, backend, workers, out))
            r = runs[-1]
            print(f"{backend:>5} x{workers}: {r['wall_s']:8.1f} s wall, {r['routes']} routes, "
                  f"load {r['load_before'][0]:.2f} -> {r['load_after'][0]:.2f}", flush=True)
            result = summary(args, runs, noop)
            Path(args.results).parent.mkdir(parents=True, exist_ok=True)
            Path(args.results).write_text(json.dumps(result, indent=2))
    overhead, identical = result["ray_overhead_s_per_route"], result["records_identical"]
    if args.json:
        print(json.dumps(result))
        return
    print(f"records identical across runs: {identical}")
    print(f"Ray overhead per route (s): {overhead}; Ray start-up and empty tasks: {noop}")


if __name__ == "__main__":
    main()
