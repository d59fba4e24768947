"""Wall time of a whole leaderboard evaluation (traffic and scenarios on).

    python benchmarks/bench_eval.py [--routes routes/neat12.xml] [--maps DIR] [--workers N] [--json]
    python benchmarks/bench_eval.py --learned mmfn-vectornet [--agent-config CKPT_DIR] [--results FILE]

Runs the scripted route follower twice over the routes: without sensors, and carrying the MMFN
sensor rig (camera 400x300, LiDAR, 2 radars, GNSS, IMU, speedometer).  Reports the wall seconds of
each and the simulated (game) seconds.  Results go to benchmarks/results/bench_eval.json.

``--learned NAME`` instead times a learned agent (default: its shipped checkpoint) with the rig it
declares, and compares its wall seconds per game second with the route follower's rig run of
bench_eval.json (benchmarks/results/bench_eval_<NAME>.json; ``--results`` keeps its results file).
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

from mmfn.cli import builtin_agents  # noqa: E402
from mmfnsim.leaderboard.evaluator import EvalConfig, default_scenarios, evaluate  # noqa: E402
from mmfnsim.leaderboard.results import read_checkpoint  # noqa: E402
from mmfnsim.leaderboard.route_runner import RunOptions  # noqa: E402


def run(routes: str, maps: str | None, workers: int, rig: bool, out: Path) -> tuple[float, float, list]:
    conf = out / ("rig.json" if rig else "plain.json")
    conf.write_text(json.dumps({"sensors": "mmfn" if rig else "none"}))
    checkpoint = out / ("rig_results.json" if rig else "plain_results.json")
    cfg = EvalConfig(routes=routes, agent="route-follower", checkpoint=str(checkpoint), builtins=builtin_agents(),
                     scenarios=default_scenarios(routes), maps_dir=maps, workers=workers,
                     options=RunOptions(agent_config=str(conf)))
    t0 = time.perf_counter()
    evaluate(cfg, show_progress=False)
    wall = time.perf_counter() - t0
    records = read_checkpoint(checkpoint).records
    return wall, sum(r.meta["duration_game"] for r in records), [r.status for r in records]


def run_learned(args, out: Path) -> None:
    from mmfn.cli import agent_track
    from mmfnsim.leaderboard.agent import Track

    builtins = builtin_agents()
    checkpoint = Path(args.results) if args.results else out / "learned_results.json"
    cfg = EvalConfig(routes=args.routes, agent=args.learned, checkpoint=str(checkpoint), builtins=builtins,
                     scenarios=default_scenarios(args.routes), maps_dir=args.maps, workers=args.workers,
                     options=RunOptions(track=Track(agent_track(args.learned, builtins)),
                                        agent_config=args.agent_config))
    t0 = time.perf_counter()
    evaluate(cfg, show_progress=False)
    wall = time.perf_counter() - t0
    records = read_checkpoint(checkpoint).records
    game = sum(r.meta["duration_game"] for r in records)
    base = json.loads((ROOT / "benchmarks" / "results" / "bench_eval.json").read_text())
    ratio = (wall / game) / (base["mmfn_rig_s"] / base["game_s"])
    backend = json.loads(Path(args.agent_config).read_text()).get("backend", "torch") \
        if args.agent_config.endswith(".json") else "torch"
    result = {"agent": args.learned, "agent_config": args.agent_config or "shipped", "backend": backend,
              "routes": args.routes,
              "workers": args.workers, "wall_s": round(wall, 2), "game_s": round(game, 2),
              "wall_per_game_s": round(wall / game, 4), "route_follower_rig_wall_per_game_s":
              round(base["mmfn_rig_s"] / base["game_s"], 4), "ratio_to_route_follower_rig": round(ratio, 3),
              "load_average": os.getloadavg(), "statuses": [r.status for r in records]}
    suffix = "" if backend == "torch" else f"_{backend}"
    out_file = ROOT / "benchmarks" / "results" / f"bench_eval_{args.learned}{suffix}.json"
    out_file.write_text(json.dumps(result, indent=2))
    print(json.dumps(result) if args.json else
          f"{args.learned}: {wall:.0f} s wall for {game:.0f} s of game time ({game / wall:.1f}x real time), "
          f"{ratio:.2f}x the route follower's wall time per game second with the rig")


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
    args = ap.parse_args()
    out = Path(tempfile.mkdtemp(prefix="bench-eval-"))
    os.environ.setdefault("MMFNSIM_CACHE", str(out / "cache"))
    if args.learned:
        run_learned(args, out)
        return
    plain_s, game_s, statuses = run(args.routes, args.maps, args.workers, False, out)
    rig_s = float("nan") if args.skip_rig else run(args.routes, args.maps, args.workers, True, out)[0]
    result = {"no_sensors_s": round(plain_s, 2), "mmfn_rig_s": round(rig_s, 2), "game_s": round(game_s, 2)}
    (ROOT / "benchmarks" / "results").mkdir(parents=True, exist_ok=True)
    (ROOT / "benchmarks" / "results" / "bench_eval.json").write_text(json.dumps(
        {"routes": args.routes, "workers": args.workers, "machine": platform.machine(), "cpus": os.cpu_count(),
         "statuses": statuses, **result}, indent=2))
    if args.json:
        print(json.dumps(result))
        return
    print(f"routes {args.routes} with {args.workers} worker(s): game time {game_s:.0f} s")
    print(f"  no sensors : {plain_s:8.1f} s wall  ({game_s / plain_s:6.1f}x real time)")
    if not args.skip_rig:
        print(f"  MMFN rig   : {rig_s:8.1f} s wall  ({game_s / rig_s:6.1f}x real time)")


if __name__ == "__main__":
    main()
