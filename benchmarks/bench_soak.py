"""Long runs in one process: resident memory, live pymunk objects and open files stay flat.

    python benchmarks/bench_soak.py [--reps 20] [--minutes 30] [--routes routes/neat12.xml] [--agent expert-mmfn]
                                    [--collect-routes FILE_OR_DIR] [--skip-eval] [--skip-collect] [--json]

Evaluation: every repetition of the routes (traffic and the shipped scenarios, seeds from (seed,
route, repetition) as always) runs in this process through the evaluator's own route runner
(``run_one``), repetition after repetition, and every record is saved to a results file.
Collection: ``collect_route`` with the MMFN expert and the MMFN rig drives the routes of
``--collect-routes`` one after another (in plan order, starting over when all are done: a route
driven again replaces its folder), writing the dataset index after every route, until ``--minutes``
have passed.  After every repetition (evaluation) and every route
(collection) the benchmark collects garbage and counts the resident set (VmRSS), the pymunk bodies
and shapes alive, and the open file descriptors.  Pass criteria: resident memory grows by less than
50 MB after the first repetition / route; pymunk objects and descriptors return to their level after
the first; every record and every frame file is present.  Results: benchmarks/results/bench_soak.json (a part run alone,
``--skip-eval`` or ``--skip-collect``, replaces only its own part).
"""

from __future__ import annotations

import argparse
import gc
import json
import os
import platform
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

import cv2  # noqa: E402
import pymunk  # noqa: E402

from mmfn.cli import agent_track, builtin_agents  # noqa: E402
from mmfn.data import formats as F  # noqa: E402
from mmfn.data.collector import CollectSettings, collect_route  # noqa: E402
from mmfn.data.dataset_index import build_index, code_version, write_index  # noqa: E402
from mmfn.data.driver import CollectConfig, plan_jobs  # noqa: E402
from mmfnsim.leaderboard.agent import Track  # noqa: E402
from mmfnsim.leaderboard.evaluator import EvalConfig, default_scenarios, plan_runs, run_one  # noqa: E402
from mmfnsim.leaderboard.results import ResultsFile, read_checkpoint  # noqa: E402
from mmfnsim.leaderboard.route_runner import RunOptions  # noqa: E402

GROWTH_LIMIT_MB = 50.0


def sample() -> dict:
    """RSS (MB), live pymunk bodies and shapes, open descriptors, after a full garbage collection."""
    gc.collect()
    rss = next(int(line.split()[1]) for line in Path("/proc/self/status").read_text().splitlines()
               if line.startswith("VmRSS:")) / 1024
    bodies = shapes = 0
    for obj in gc.get_objects():
        if isinstance(obj, pymunk.Body):
            bodies += 1
        elif isinstance(obj, pymunk.Shape):
            shapes += 1
    return {"rss_mb": round(rss, 1), "pymunk_bodies": bodies, "pymunk_shapes": shapes,
            "open_fds": len(os.listdir("/proc/self/fd"))}


def verdict(samples: list[dict]) -> dict:
    first, last = samples[0], samples[-1]
    return {"rss_growth_mb": round(last["rss_mb"] - first["rss_mb"], 1),
            "rss_max_growth_mb": round(max(s["rss_mb"] for s in samples) - first["rss_mb"], 1),
            "rss_ok": last["rss_mb"] - first["rss_mb"] < GROWTH_LIMIT_MB,
            "no_leaked_pymunk": all(s["pymunk_bodies"] <= first["pymunk_bodies"]
                                    and s["pymunk_shapes"] <= first["pymunk_shapes"] for s in samples),
            "no_leaked_fds": all(s["open_fds"] <= first["open_fds"] for s in samples)}


def soak_eval(args, out: Path) -> dict:
    builtins = builtin_agents()
    cfg = EvalConfig(routes=args.routes, agent=args.agent, checkpoint=str(out / "soak.json"), builtins=builtins,
                     scenarios=default_scenarios(args.routes), repetitions=args.reps,
                     options=RunOptions(track=Track(agent_track(args.agent, builtins))))
    runs = plan_runs(cfg)
    results = ResultsFile(cfg.checkpoint)
    results.start(len(runs))
    before = sample()
    samples, t0 = [], time.perf_counter()
    for rep in range(args.reps):
        for run in [r for r in runs if r.repetition == rep]:
            record, _, _ = run_one(run, cfg.agent, cfg.builtins, str(out / "soak.log"))
            results.save_record(record)
        samples.append({"repetition": rep, "wall_s": round(time.perf_counter() - t0, 1), **sample()})
        print(f"eval rep {rep}: {samples[-1]}", flush=True)
    results.finish()
    records = read_checkpoint(cfg.checkpoint).records
    crashed = [r.index for r in records if "crashed" in r.status or "set up" in r.status]
    return {"routes": args.routes, "agent": args.agent, "repetitions": args.reps, "before": before,
            "after_each_repetition": samples, "records": len(records), "records_expected": len(runs),
            "all_records": [r.index for r in records] == list(range(len(runs))), "crashed_routes": crashed,
            **verdict(samples)}


def frames_complete(root: Path, folder: str, frames: int) -> bool:
    """Every sensor file of frames 1..frames is there, and no other."""
    route = root / folder
    return all(sorted(int(p.stem) for p in (route / sub).iterdir()) == list(range(1, frames + 1)) for sub in F.FOLDERS)


def soak_collect(args, out: Path) -> dict:
    settings = CollectSettings(expert="mmfn", scenarios=str(ROOT / "scenarios"))
    jobs = plan_jobs(CollectConfig(routes=args.collect_routes, out=str(out), settings=settings))
    header, version = settings.header(), code_version()
    before = sample()
    samples, done, t0 = [], {}, time.perf_counter()
    planned = [j.key for j in jobs]
    i = 0
    while time.perf_counter() - t0 < 60 * args.minutes:
        summary = collect_route(jobs[i % len(jobs)], out, settings)
        done[summary["key"]] = summary
        write_index(out, build_index(header, planned, done, version))
        samples.append({"route": summary["key"], "frames": summary["frames"],
                        "wall_s": round(time.perf_counter() - t0, 1), **sample()})
        print(f"collect {summary['key']}: {samples[-1]}", flush=True)
        i += 1
    frames = sum(s["frames"] for s in samples)
    complete = [frames_complete(out, summary["folder"], summary["frames"]) for summary in done.values()]
    return {"routes": args.collect_routes, "minutes": args.minutes, "wall_s": samples[-1]["wall_s"] if samples else 0,
            "routes_collected": len(samples), "frames": frames, "every_frame_present": all(complete),
            "before": before, "after_each_route": samples, **verdict(samples)}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--routes", default=str(ROOT / "routes" / "neat12.xml"))
    ap.add_argument("--agent", default="expert-mmfn")
    ap.add_argument("--reps", type=int, default=20)
    ap.add_argument("--minutes", type=float, default=30.0)
    ap.add_argument("--collect-routes", default=str(ROOT / "routes" / "training" / "routes_meadowvale_short.xml"))
    ap.add_argument("--skip-eval", action="store_true")
    ap.add_argument("--skip-collect", action="store_true")
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args()
    cv2.setNumThreads(1)                  # as every evaluation and collection task runs
    out = Path(tempfile.mkdtemp(prefix="bench-soak-"))
    path = ROOT / "benchmarks" / "results" / "bench_soak.json"
    result = json.loads(path.read_text()) if path.is_file() else {}      # a part run alone keeps the other
    result.update({"machine": platform.machine(), "cpus": os.cpu_count()})
    if not args.skip_eval:
        result["eval"] = {"load_before": os.getloadavg(), **soak_eval(args, out / "eval"),
                          "load_after": os.getloadavg()}
    if not args.skip_collect:
        result["collect"] = {"load_before": os.getloadavg(), **soak_collect(args, out / "data"),
                             "load_after": os.getloadavg()}
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(result, indent=2))
    if args.json:
        print(json.dumps(result))
        return
    for part in ("eval", "collect"):
        if part in result:
            r = result[part]
            print(f"{part}: RSS growth {r['rss_growth_mb']} MB (max {r['rss_max_growth_mb']}), ok {r['rss_ok']}; "
                  f"pymunk ok {r['no_leaked_pymunk']}; fds ok {r['no_leaked_fds']}")


if __name__ == "__main__":
    main()
