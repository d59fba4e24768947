"""Wall and CPU time of a whole leaderboard evaluation (traffic and scenarios on).

    python benchmarks/bench_eval.py [--routes routes/neat12.xml] [--maps DIR] [--workers N] [--json]
    python benchmarks/bench_eval.py --learned mmfn-vectornet [--agent-config CKPT_DIR] [--results FILE]
                                    [--route-id ID ...]

Runs the scripted route follower twice over the routes: without sensors, and carrying the MMFN
sensor rig (camera 400x300, LiDAR, 2 radars, GNSS, IMU, speedometer).  Reports the wall seconds of
each, the CPU seconds of the evaluation's processes (the driver and its workers: what other jobs on
a shared machine do not inflate) and the simulated (game) seconds.  Results go to
benchmarks/results/bench_eval.json.

``--learned NAME`` instead times a learned agent (default: its shipped checkpoint) with the rig it
declares, and compares its wall and CPU seconds per game second with the route follower's rig run of
bench_eval.json, or, with ``--route-id``, with a rig run of the route follower on the same routes in
the same invocation (benchmarks/results/bench_eval_<NAME>[_<backend>][_routes-<ids>].json;
``--results`` keeps its results file).
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import resource
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from mmfn.cli import builtin_agents  # noqa: E402
from mmfnsim.leaderboard.evaluator import EvalConfig, default_scenarios, evaluate  # noqa: E402
from mmfnsim.leaderboard.results import read_checkpoint  # noqa: E402
from mmfnsim.leaderboard.route_runner import RunOptions  # noqa: E402


def cpu_seconds() -> float:
    """User + system CPU seconds of this process and its finished children (the evaluation's workers)."""
    own, kids = resource.getrusage(resource.RUSAGE_SELF), resource.getrusage(resource.RUSAGE_CHILDREN)
    return own.ru_utime + own.ru_stime + kids.ru_utime + kids.ru_stime


def timed(cfg: EvalConfig) -> tuple[float, float, list]:
    """(wall s, CPU s, records) of one evaluation."""
    t0, c0 = time.perf_counter(), cpu_seconds()
    evaluate(cfg, show_progress=False)
    wall, cpu = time.perf_counter() - t0, cpu_seconds() - c0
    return wall, cpu, read_checkpoint(cfg.checkpoint).records


def run(routes: str, maps: str | None, workers: int, rig: bool, out: Path, route_ids=()) -> dict:
    conf = out / ("rig.json" if rig else "plain.json")
    conf.write_text(json.dumps({"sensors": "mmfn" if rig else "none"}))
    checkpoint = out / ("rig_results.json" if rig else "plain_results.json")
    cfg = EvalConfig(routes=routes, agent="route-follower", checkpoint=str(checkpoint), builtins=builtin_agents(),
                     scenarios=default_scenarios(routes), maps_dir=maps, workers=workers, route_ids=tuple(route_ids),
                     options=RunOptions(agent_config=str(conf)))
    wall, cpu, records = timed(cfg)
    return {"wall_s": wall, "cpu_s": cpu, "game_s": sum(r.meta["duration_game"] for r in records),
            "statuses": [r.status for r in records]}


def run_learned(args, out: Path) -> None:
    from mmfn.cli import agent_track
    from mmfnsim.leaderboard.agent import Track

    builtins = builtin_agents()
    checkpoint = Path(args.results) if args.results else out / "learned_results.json"
    cfg = EvalConfig(routes=args.routes, agent=args.learned, checkpoint=str(checkpoint), builtins=builtins,
                     scenarios=default_scenarios(args.routes), maps_dir=args.maps, workers=args.workers,
                     route_ids=tuple(args.route_id),
                     options=RunOptions(track=Track(agent_track(args.learned, builtins)),
                                        agent_config=args.agent_config))
    if args.route_id:                  # the baseline on the same routes, in the same invocation
        rig = run(args.routes, args.maps, args.workers, True, out, args.route_id)
        base = {"wall_s": rig["wall_s"], "cpu_s": rig["cpu_s"], "game_s": rig["game_s"]}
    else:
        saved = json.loads((ROOT / "benchmarks" / "results" / "bench_eval.json").read_text())
        base = {"wall_s": saved["mmfn_rig_s"], "cpu_s": saved.get("mmfn_rig_cpu_s"), "game_s": saved["game_s"]}
    wall, cpu, records = timed(cfg)
    game = sum(r.meta["duration_game"] for r in records)
    ratio = (wall / game) / (base["wall_s"] / base["game_s"])
    cpu_ratio = None if base["cpu_s"] is None else (cpu / game) / (base["cpu_s"] / base["game_s"])
    backend = json.loads(Path(args.agent_config).read_text()).get("backend", "torch") \
        if args.agent_config.endswith(".json") else "torch"
    result = {"agent": args.learned, "agent_config": args.agent_config or "shipped", "backend": backend,
              "routes": args.routes, "route_ids": args.route_id or "all",
              "workers": args.workers, "wall_s": round(wall, 2), "cpu_s": round(cpu, 2), "game_s": round(game, 2),
              "wall_per_game_s": round(wall / game, 4), "cpu_per_game_s": round(cpu / game, 4),
              "route_follower_rig": {k: round(v, 2) if v is not None else None for k, v in base.items()},
              "ratio_to_route_follower_rig": round(ratio, 3),
              "cpu_ratio_to_route_follower_rig": None if cpu_ratio is None else round(cpu_ratio, 3),
              "load_average": os.getloadavg(), "statuses": [r.status for r in records]}
    suffix = ("" if backend == "torch" else f"_{backend}") + \
        (f"_routes-{'-'.join(args.route_id)}" if args.route_id else "")
    out_file = ROOT / "benchmarks" / "results" / f"bench_eval_{args.learned}{suffix}.json"
    out_file.write_text(json.dumps(result, indent=2))
    cpu_text = "" if cpu_ratio is None else f", {cpu_ratio:.2f}x its CPU time per game second"
    print(json.dumps(result) if args.json else
          f"{args.learned}: {wall:.0f} s wall ({cpu:.0f} s CPU) for {game:.0f} s of game time "
          f"({game / wall:.1f}x real time), {ratio:.2f}x the route follower's wall time per game second with "
          f"the rig{cpu_text}")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--routes", default=str(ROOT / "routes" / "neat12.xml"))
    ap.add_argument("--maps", default=None)
    ap.add_argument("--workers", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--json", action="store_true")
    ap.add_argument("--skip-rig", action="store_true")
    ap.add_argument("--learned", default=None, help="Time this learned agent instead (e.g. mmfn-vectornet).")
    ap.add_argument("--agent-config", default="", help="Its checkpoint folder (default: the shipped one).")
    ap.add_argument("--results", default=None, help="Keep the learned agent's results file here.")
    ap.add_argument("--route-id", action="append", default=[],
                    help="With --learned: only these routes, the route follower's rig run on them beside.")
    args = ap.parse_args()
    if args.route_id and not args.learned:
        ap.error("--route-id needs --learned (the route follower's baseline covers the whole route file)")
    out = Path(tempfile.mkdtemp(prefix="bench-eval-"))
    os.environ.setdefault("MMFNSIM_CACHE", str(out / "cache"))
    if args.learned:
        run_learned(args, out)
        return
    plain = run(args.routes, args.maps, args.workers, False, out)
    rig = None if args.skip_rig else run(args.routes, args.maps, args.workers, True, out)
    plain_s, game_s = plain["wall_s"], plain["game_s"]
    rig_s = float("nan") if rig is None else rig["wall_s"]
    result = {"no_sensors_s": round(plain_s, 2), "mmfn_rig_s": round(rig_s, 2), "game_s": round(game_s, 2),
              "no_sensors_cpu_s": round(plain["cpu_s"], 2),
              "mmfn_rig_cpu_s": None if rig is None else round(rig["cpu_s"], 2)}
    (ROOT / "benchmarks" / "results").mkdir(parents=True, exist_ok=True)
    (ROOT / "benchmarks" / "results" / "bench_eval.json").write_text(json.dumps(
        {"routes": args.routes, "workers": args.workers, "machine": platform.machine(), "cpus": os.cpu_count(),
         "load_average": os.getloadavg(), "statuses": plain["statuses"], **result}, indent=2))
    if args.json:
        print(json.dumps(result))
        return
    print(f"routes {args.routes} with {args.workers} worker(s): game time {game_s:.0f} s")
    print(f"  no sensors : {plain_s:8.1f} s wall  ({game_s / plain_s:6.1f}x real time)")
    if not args.skip_rig:
        print(f"  MMFN rig   : {rig_s:8.1f} s wall  ({game_s / rig_s:6.1f}x real time)")


if __name__ == "__main__":
    main()
