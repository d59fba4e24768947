"""Cost of the experts' own computation: CPU ms per tick of ``run_step`` without sensors.

    python benchmarks/bench_experts.py [--routes FILE] [--route-id ID] [--ticks 800] [--repeats 3]
                                       [--experts expert-forecast expert-mmfn expert-auto] [--json]

Drives one route per expert through the evaluator's own route runner (background traffic and the
shipped scenarios, no sensors: the experts are privileged) and times every call of the agent's
``run_step`` with the thread's CPU time, so other jobs on a shared machine do not inflate it; the
load average is recorded beside.  The route is cut after ``--ticks`` ticks (``max_ticks``) and driven
``--repeats`` times (the same ticks each time); the figure is the median of the repeats' means.
Default: route 0 of routes/training/routes_meadowvale_short.xml (40 background cars).  Results:
benchmarks/results/bench_experts.json.  The issue's target for ``expert-forecast``: <= 1 ms.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import sys
import time
from pathlib import Path

os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
import numpy as np  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from mmfn.cli import builtin_agents  # noqa: E402
from mmfnsim.leaderboard.agent import load_agent_class  # noqa: E402
from mmfnsim.leaderboard.evaluator import default_scenarios, load_scenarios  # noqa: E402
from mmfnsim.leaderboard.route_file import parse_routes  # noqa: E402
from mmfnsim.leaderboard.route_runner import RouteRun, RunOptions  # noqa: E402
from mmfnsim.map import Town  # noqa: E402
from mmfnsim.map.town import resolve_town_path  # noqa: E402

DEFAULT_ROUTES = ROOT / "routes" / "training" / "routes_meadowvale_short.xml"
TARGET_MS = {"expert-forecast": 1.0}


def timed_class(base: type) -> tuple[type, list[float]]:
    """``base`` with its ``run_step`` timed (thread CPU ms per call)."""
    ms: list[float] = []

    class Timed(base):
        def run_step(self, input_data, timestamp):
            t0 = time.thread_time()
            try:
                return super().run_step(input_data, timestamp)
            finally:
                ms.append((time.thread_time() - t0) * 1e3)

    Timed.__name__ = Timed.__qualname__ = base.__name__
    return Timed, ms


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--routes", default=str(DEFAULT_ROUTES))
    ap.add_argument("--route-id", default=None)
    ap.add_argument("--ticks", type=int, default=800)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--experts", nargs="+", default=["expert-forecast", "expert-mmfn", "expert-auto"])
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args()

    routes = parse_routes(args.routes)
    route = next((r for r in routes if args.route_id in (None, r.id)), None)
    if route is None:
        raise SystemExit(f"error: {args.routes}: no route with id {args.route_id}")
    scen = default_scenarios(args.routes)
    scenarios = load_scenarios(scen)
    town_path = str(resolve_town_path(route.town))
    town = Town.shared(town_path)
    builtins = builtin_agents()
    load = os.getloadavg()
    out = {}
    for name in args.experts:
        means, steady = [], []
        for _ in range(args.repeats):
            agent_class, ms = timed_class(load_agent_class(name, builtins))
            run = RouteRun(0, 0, route, town_path, tuple(scenarios.get(route.town, ())),
                           RunOptions(seed=0, max_ticks=args.ticks))
            record, _ = run.run(agent_class, town)
            steady.append(np.asarray(ms[2:]))            # steps 0 and 1 set the agent up
            means.append(float(steady[-1].mean()))
        every = np.concatenate(steady)
        out[name] = {"ticks": len(ms), "repeats": args.repeats, "ms_per_tick": float(np.median(means)),
                     "ms_per_tick_each_repeat": [round(m, 4) for m in means], "ms_p50": float(np.median(every)),
                     "ms_p99": float(np.percentile(every, 99)), "status": record.status,
                     "target_ms": TARGET_MS.get(name)}
        print(f"{name:16s} {out[name]['ms_per_tick']:.3f} ms/tick (repeats {out[name]['ms_per_tick_each_repeat']}, "
              f"p50 {out[name]['ms_p50']:.3f}, p99 {out[name]['ms_p99']:.3f}) over {len(ms)} ticks", file=sys.stderr)
    result = {"machine": {"cpu": platform.machine(), "python": platform.python_version(), "cores": os.cpu_count(),
                          "load_average": [round(x, 2) for x in load]},
              "route": {"file": Path(args.routes).name, "id": route.id, "town": route.town},
              "ticks": args.ticks, "experts": out}
    dest = ROOT / "benchmarks" / "results" / "bench_experts.json"
    dest.parent.mkdir(parents=True, exist_ok=True)
    dest.write_text(json.dumps(result, indent=2) + "\n")
    print(json.dumps(result if not args.json else {k: round(v["ms_per_tick"], 3) for k, v in out.items()}, indent=2))


if __name__ == "__main__":
    main()
