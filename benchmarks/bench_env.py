"""Gymnasium env benchmark (one core): steps per second of ``mmfnsim/LeaderboardRoute-v0`` per mode.

    python benchmarks/bench_env.py [--steps 600] [--routes XML --route-id ID] [--json]

Per row one env on a short Harborview route (2+2 arterials) with background traffic and the shipped
scenarios, as ``mmfn-eval`` runs it. The policy is fixed (throttle 0.5 straight ahead, or waypoints
4 m/s straight ahead) and drives along the route's first straight among the traffic (an episode that
ends is reset, untimed). Three seeded resets are timed first, then after 20 warm-up steps
``--steps`` steps (a fraction for the heavy observations), with the thread's CPU time, so other
processes on the shared machine do not inflate the figure; wall-clock steps/s and the load average
(``os.getloadavg``) are recorded beside. Results go to benchmarks/results/bench_env.json.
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
import gymnasium as gym  # noqa: E402
import numpy as np  # noqa: E402

import mmfnsim.envs  # noqa: E402,F401

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_world import pin_one_core  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "benchmarks" / "results" / "bench_env.json"
BOX = np.array([0.0, 0.5, 0.0], np.float32)
WAYPOINTS = np.array([[0.0, -2.0], [0.0, -4.0], [0.0, -6.0], [0.0, -8.0]], np.float32)
#: (obs, action, expert, share of --steps)
ROWS = (("state", "box", None, 1.0), ("bev", "box", None, 0.5), ("mmfn", "box", None, 0.25),
        ("state", "waypoints", None, 1.0), ("state", "box", "mmfn", 1.0))


def bench(routes: str, route_id: str, obs: str, action: str, expert: str | None, steps: int) -> dict:
    env = gym.make(mmfnsim.envs.ENV_ID, routes=routes, route_id=route_id, obs=obs, action=action, expert=expert)
    act = BOX if action == "box" else WAYPOINTS
    env.reset(seed=0)                        # the first reset loads the town and builds the caches
    c0 = time.thread_time()
    for seed in (1, 2, 3):
        env.reset(seed=seed)
    reset_cpu = (time.thread_time() - c0) / 3
    for _ in range(20):
        env.step(act)
    cpu = wall = 0.0
    ended = []
    for _ in range(steps):
        c0, w0 = time.thread_time(), time.perf_counter()
        _, _, terminated, truncated, info = env.step(act)
        cpu += time.thread_time() - c0
        wall += time.perf_counter() - w0
        if terminated or truncated:          # untimed: resets are measured above
            ended.append(info["record"]["status"])
            env.reset(seed=4 + len(ended))
    env.close()
    return {"obs": obs, "action": action, "expert": expert, "steps": steps, "steps_per_s": round(steps / cpu, 1),
            "steps_per_s_wall": round(steps / wall, 1), "ms_per_step": round(1e3 * cpu / steps, 3),
            "ms_per_reset": round(1e3 * reset_cpu, 1), "episodes_ended": ended}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--steps", type=int, default=600)
    ap.add_argument("--routes", default=str(ROOT / "routes" / "training" / "routes_harborview_short.xml"))
    ap.add_argument("--route-id", default="0")
    ap.add_argument("--json", action="store_true", help="print the result as JSON")
    args = ap.parse_args(argv)
    cpu = pin_one_core()
    load_before = os.getloadavg()
    rows = []
    for obs, action, expert, share in ROWS:
        row = bench(args.routes, args.route_id, obs, action, expert, max(20, int(args.steps * share)))
        rows.append(row)
        if not args.json:
            print(f"{obs:>6} {action:>9} expert={str(expert):<5} {row['steps_per_s']:8.1f} steps/s (CPU) "
                  f"{row['steps_per_s_wall']:8.1f} wall  {row['ms_per_step']:7.2f} ms/step  "
                  f"reset {row['ms_per_reset']} ms", flush=True)
    result = {"machine": {"cpu_pinned": cpu, "platform": platform.platform(), "python": platform.python_version(),
                          "nproc": os.cpu_count(), "loadavg_before": [round(x, 2) for x in load_before],
                          "loadavg_after": [round(x, 2) for x in os.getloadavg()],
                          "note": "2-core VM shared with a long background job and other engineers' tests"},
              "routes": os.path.relpath(args.routes, ROOT), "route_id": args.route_id, "traffic": True,
              "scenarios": "shipped", "rows": rows,
              "reference_steps_per_s": {"highway-env": "about 5-54", "MetaDrive": "about 216",
                                        "source": "the issue's figures for this machine class (not measured here)"}}
    OUT.parent.mkdir(parents=True, exist_ok=True)
    OUT.write_text(json.dumps(result, indent=2) + "\n")
    if args.json:
        print(json.dumps(result, indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main())
