"""The expert performance table (the MMFN paper's Table I) on this simulator.

    python benchmarks/expert_table.py [--routes routes/neat12.xml] [--maps DIR] [--route-id ID ...]
                                      [--seeds 0 1 2] [--workers 2] [--out docs/results/expert_table.md]

Evaluates ``expert-auto``, ``expert-mmfn`` and ``expert-forecast`` (``--experts``) with background
traffic and all scenarios for each seed (checkpoints in benchmarks/results/expert_table/, resumable),
then writes per town and overall DS, RC and infractions per km (mean ± std over the seeds) as
Markdown, followed by every infraction and every failed route, each attributed to the scenario
whose actor it involved (or to background traffic), with the hand-written explanations of ``--notes`` between them.
"""

from __future__ import annotations

import argparse
import json
import re
import statistics
import sys
from collections import defaultdict
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from mmfn.cli import builtin_agents  # noqa: E402
from mmfnsim.leaderboard.evaluator import EvalConfig, default_scenarios, evaluate  # noqa: E402
from mmfnsim.leaderboard.results import read_checkpoint  # noqa: E402
from mmfnsim.leaderboard.route_runner import RunOptions  # noqa: E402
from mmfnsim.leaderboard.statistics import INFRACTION_KEYS, km_driven  # noqa: E402

EXPERTS = ("expert-auto", "expert-mmfn", "expert-forecast")
LABELS = {"expert-auto": "AUTO", "expert-mmfn": "MMFN", "expert-forecast": "FORECAST"}
# MMFN paper, Table I (CARLA 0.9.10, NEAT routes): DS / RC / Infra/km of AUTO and MMFN per town
PAPER = {"Town01": ((85.90, 94.00), (100.00, 100.00), (0.06, 0.02)),
         "Town02": ((62.58, 60.06), (95.29, 85.09), (0.16, 0.12)),
         "Town03": ((66.36, 79.55), (80.91, 88.07), (0.07, 0.04)),
         "Town04": ((88.79, 91.90), (98.36, 98.70), (0.01, 0.01)),
         "Town05": ((71.00, 87.60), (100.00, 94.60), (0.07, 0.02)),
         "Town06": ((60.92, 89.60), (100.00, 100.00), (0.06, 0.01))}


def run_expert(expert: str, seed: int, args) -> Path:
    tag = Path(args.routes).stem + ("_" + "-".join(args.route_id) if args.route_id else "")
    checkpoint = ROOT / "benchmarks" / "results" / "expert_table" / f"{tag}_{expert}_seed{seed}.json"
    scenarios = args.scenarios or default_scenarios(args.routes)
    cfg = EvalConfig(routes=args.routes, agent=expert, checkpoint=str(checkpoint), builtins=builtin_agents(),
                     scenarios=None if scenarios == "none" else scenarios, maps_dir=args.maps, workers=args.workers,
                     resume=checkpoint.exists(), route_ids=tuple(args.route_id), options=RunOptions(seed=seed))
    if checkpoint.exists():
        ck = read_checkpoint(checkpoint)
        done = len(ck.records) == (ck.progress or [0, -1])[1]
    else:
        done = False
    if not done:
        evaluate(cfg, show_progress=not args.quiet)
    return checkpoint


def infraction_actor(record, message: str) -> str:
    """Who an infraction involved: the scenario that spawned the other actor, or background traffic."""
    m = re.search(r" id=(\d+)", message)
    if m is None:
        return "–"
    aid = int(m.group(1))
    for sc in record.meta.get("scenarios", []):
        if aid in sc.get("actors", []):
            return f"{sc['type']} actor"
    return "map object" if aid == 0 else "background"


def town_stats(records) -> dict:
    """DS, RC means over routes and total infractions / km driven."""
    km = km_driven(records)
    n_inf = sum(sum(r.counts()[k] for k in INFRACTION_KEYS) for r in records)
    return {"ds": statistics.fmean(r.driving_score for r in records),
            "rc": statistics.fmean(r.route_completion for r in records),
            "infra_km": n_inf / max(km, 1e-3), "km": km, "n_inf": n_inf}


def mean_std(values: list[float], digits: int = 1) -> str:
    if len(values) == 1:
        return f"{values[0]:.{digits}f}"
    return f"{statistics.fmean(values):.{digits}f} ± {statistics.stdev(values):.{digits}f}"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--routes", default=str(ROOT / "routes" / "neat12.xml"))
    ap.add_argument("--maps", default=None)
    ap.add_argument("--scenarios", default=None)
    ap.add_argument("--route-id", action="append", default=[])
    ap.add_argument("--seeds", type=int, nargs="+", default=[0, 1, 2])
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--out", default=str(ROOT / "docs" / "results" / "expert_table.md"))
    ap.add_argument("--notes", default=str(ROOT / "docs" / "results" / "expert_notes.md"),
                    help="Hand-written explanations, inserted before the list of infractions.")
    ap.add_argument("--paper", action="store_true", help="Add the paper's Table I (for the CARLA towns).")
    ap.add_argument("--experts", nargs="+", choices=EXPERTS, default=list(EXPERTS))
    ap.add_argument("--quiet", action="store_true")
    args = ap.parse_args()
    experts = [e for e in EXPERTS if e in args.experts]
    per = defaultdict(lambda: defaultdict(list))      # (expert, town) -> metric -> [per seed]
    lines_inf, lines_fail = [], []
    causes: dict[tuple[str, str, str], int] = defaultdict(int)      # (expert, key, actor) -> count
    towns: list[str] = []
    for expert in experts:
        for seed in args.seeds:
            records = read_checkpoint(run_expert(expert, seed, args)).records
            by_town = defaultdict(list)
            for r in records:
                town = r.meta.get("town", "?")
                by_town[town].append(r)
                if town not in towns:
                    towns.append(town)
                for key in INFRACTION_KEYS:
                    for msg in r.infractions[key]:
                        who = infraction_actor(r, msg)
                        causes[(expert, key, who)] += 1
                        lines_inf.append(f"| {expert} | {seed} | {r.route_id} ({town}) | {key} | {who} | {msg} |")
                if r.status != "Completed":
                    lines_fail.append(f"| {expert} | {seed} | {r.route_id} ({town}) | {r.status} | "
                                      f"{r.route_completion:.1f} |")
            for town, recs in list(by_town.items()) + [("overall", records)]:
                for k, v in town_stats(recs).items():
                    per[(expert, town)][k].append(v)
    out = [f"# Expert driving performance: `{Path(args.routes).name}`", "",
           f"Seeds {args.seeds}, background traffic and all scenarios, per town the mean over its routes; "
           "mean ± std over seeds. Infra/km = all infractions of the 9 record keys / km driven "
           "(RC/100 x keypoint route length, TransFuser 2022 style).", "",
           "| town | " + " | ".join(f"{metric} {LABELS[e]}" for metric in ("DS", "RC", "Infra/km") for e in experts)
           + " |", "|---" * (1 + 3 * len(experts)) + "|"]
    for town in towns + ["overall"]:
        cells = [mean_std(per[(e, town)][metric], digits) for metric, digits in (("ds", 1), ("rc", 1), ("infra_km", 2))
                 for e in experts]
        out.append(f"| {town} | " + " | ".join(cells) + " |")
    if args.paper:
        out += ["", "The paper's Table I (CARLA 0.9.10, its NEAT routes; its Infra/km look like the "
                "leaderboard code's RC-in-percent per-km values, i.e. 100x smaller than infractions/km):", "",
                "| town | DS AUTO | DS MMFN | RC AUTO | RC MMFN | Infra/km AUTO | Infra/km MMFN |",
                "|---|---|---|---|---|---|---|"]
        for town, (ds, rc, ik) in PAPER.items():
            cells = [*ds, *rc]
            out.append(f"| {town} | " + " | ".join(f"{v:.2f}" for v in cells) + f" | {ik[0]:.2f} | {ik[1]:.2f} |")
    out += ["", "## Routes that did not complete", "", "| expert | seed | route | status | RC |",
            "|---|---|---|---|---|"]
    out += lines_fail or ["| – | – | – | none | – |"]
    out += ["", "## Infractions by kind and actor (all seeds)", "", "| expert | key | actor | count |",
            "|---|---|---|---|"]
    out += [f"| {e} | {k} | {w} | {n} |" for (e, k, w), n in sorted(causes.items())] or ["| – | – | – | 0 |"]
    notes = Path(args.notes)
    if notes.exists():
        out += ["", notes.read_text().strip()]
    out += ["", "## Every infraction", "", "| expert | seed | route | key | actor | message |",
            "|---|---|---|---|---|---|"]
    out += lines_inf or ["| – | – | – | none | – | – |"]
    Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    Path(args.out).write_text("\n".join(out) + "\n")
    summary = {f"{e}|{t}": v for (e, t), v in per.items()}
    Path(args.out).with_suffix(".json").write_text(json.dumps(summary, indent=1))
    print("\n".join(out[:len(towns) + 8]))


if __name__ == "__main__":
    main()
