"""The paper's Table II on this simulator: six models trained on AUTO and on MMFN expert data.

    python benchmarks/table2.py [--stage collect|train|evaluate|report|all] [--experts auto mmfn [forecast]]
                                [--models ...] [--seeds 0 1 2] [--root ~/.cache/mmfn/table2] [--workers 2]

Stages, each resumable (run the script again after a kill, or in a later session):

1. ``collect``: ``mmfn-collect`` with each expert on the same training routes (the six towns'
   ``routes/training/*_short.xml``, route ids 0-11 of each file: 72 routes), seed 0, traffic, all
   shipped scenarios, weather change: ROOT/data_<expert>. Deterministic: a later session re-creates
   the same bytes.
2. ``train``: every model on every dataset with one protocol (:data:`PROTOCOL`): ROOT/ckpt/<expert>/<model>,
   a finished cell's summary (protocol, dataset, best epoch, validation L1, wall time, samples/s, the
   per-epoch log) in benchmarks/results/table2/train_<expert>_<model>.json, which is committed.
   A committed cell whose checkpoint is gone (a fresh machine) is trained again, and the new run's best
   epoch and validation L1 are checked against the committed ones (``retrained`` in its JSON).
3. ``evaluate``: each trained checkpoint on ``routes/neat12.xml`` with traffic and all scenarios, one
   results file per seed in benchmarks/results/table2/eval/ (committed, resumable route by route);
   the experts' rows are the expert table's runs (benchmarks/results/expert_table/, same protocol).
4. ``report``: docs/results/table2.md and .json from whatever cells are finished, beside the paper's.

``--stage carla`` evaluates the shipped checkpoint on NEAT's routes on the CARLA towns (``../shared/carla``,
the expert table's route ids 0-11, same seeds): benchmarks/results/table2/eval/carla_*.json.

``--stage ship`` copies the MMFN-data MMFN-VectorNet checkpoint's weights, config, log and curves into
``mmfn/checkpoints/mmfn-vectornet/``: the checkpoint ``mmfn-eval --agent mmfn-vectornet`` drives by default.

Datasets and checkpoints stay outside the repository.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from expert_table import infraction_actor, mean_std, run_expert, town_stats  # noqa: E402

from mmfn.cli import agent_track, builtin_agents  # noqa: E402
from mmfn.data.collector import CollectSettings  # noqa: E402
from mmfn.data.dataset_index import read_index  # noqa: E402
from mmfn.data.driver import CollectConfig, collect  # noqa: E402
from mmfn.data.formats import write_atomic  # noqa: E402
from mmfn.models import MODEL_NAMES  # noqa: E402
from mmfn.train.checkpoint import CONFIG, WEIGHTS  # noqa: E402
from mmfn.train.loop import TrainConfig, train  # noqa: E402
from mmfnsim.leaderboard.agent import Track  # noqa: E402
from mmfnsim.leaderboard.evaluator import EvalConfig, default_scenarios, evaluate  # noqa: E402
from mmfnsim.leaderboard.results import read_checkpoint  # noqa: E402
from mmfnsim.leaderboard.route_runner import RunOptions  # noqa: E402
from mmfnsim.leaderboard.statistics import INFRACTION_KEYS  # noqa: E402

EXPERTS = ("auto", "mmfn")
#: ``--experts`` choices: the paper's two and, on request only, ``forecast`` (not the paper's; docs/experts.md)
ALL_EXPERTS = EXPERTS + ("forecast",)
ROUTE_FILES = sorted((ROOT / "routes" / "training").glob("*_short.xml"))
ROUTE_IDS = tuple(str(i) for i in range(12))
PROTOCOL = {"preset": "cpu", "epochs": 16, "batch": 32, "lr": 1e-4, "weight_decay": 0.01, "seed": 42,
            "val_fraction": 0.1, "collect_seed": 0, "routes": [p.name for p in ROUTE_FILES],
            "route_ids": list(ROUTE_IDS)}
RESULTS = ROOT / "benchmarks" / "results" / "table2"
EVAL = RESULTS / "eval"
NEAT12 = ROOT / "routes" / "neat12.xml"
REPORT = ROOT / "docs" / "results" / "table2.md"
NOTES = ROOT / "docs" / "results" / "table2_notes.md"      # hand-written traces, inserted into the report
LABELS = {"cilrs": "CILRS", "aim": "AIM", "transfuser": "TransFuser", "mmfn-radar": "MMFN (Radar)",
          "mmfn-image": "MMFN (Image)", "mmfn-vectornet": "MMFN (VectorNet)"}
#: the paper's Table II (CARLA 0.9.10, 207k frames per expert, paper preset): (DS, RC, Infra/km) mean, std
PAPER = {("auto", "cilrs"): ((20.52, 1.07), (33.05, 0.08), (1.70, 0.01)),
         ("auto", "aim"): ((67.56, 1.77), (86.53, 5.14), (1.03, 0.02)),
         ("auto", "transfuser"): ((56.25, 0.24), (62.66, 0.34), (0.64, 0.17)),
         ("auto", "mmfn-radar"): ((46.05, 5.95), (58.82, 8.73), (0.91, 0.08)),
         ("auto", "mmfn-image"): ((72.22, 3.51), (88.78, 0.43), (0.70, 0.11)),
         ("auto", "mmfn-vectornet"): ((75.62, 0.32), (82.17, 1.73), (0.50, 0.08)),
         ("auto", "expert"): ((84.08, 1.67), (98.62, 0.23), (0.35, 0.04)),
         ("mmfn", "cilrs"): ((18.18, 3.44), (30.04, 4.17), (1.65, 0.05)),
         ("mmfn", "aim"): ((73.45, 1.04), (90.33, 0.12), (0.73, 0.02)),
         ("mmfn", "transfuser"): ((62.36, 0.58), (79.43, 0.29), (0.97, 0.20)),
         ("mmfn", "mmfn-radar"): ((58.72, 2.47), (68.25, 3.96), (0.67, 0.08)),
         ("mmfn", "mmfn-image"): ((76.56, 0.41), (89.51, 1.09), (0.67, 0.08)),
         ("mmfn", "mmfn-vectornet"): ((88.75, 1.42), (96.53, 0.47), (0.41, 0.05)),
         ("mmfn", "expert"): ((92.32, 1.52), (97.32, 0.25), (0.17, 0.02))}
#: the paper's ordering of the six models on MMFN data, best first
PAPER_ORDER = ("mmfn-vectornet", "mmfn-image", "aim", "transfuser", "mmfn-radar", "cilrs")


def _routes_folder(root: Path) -> Path:
    """ROOT/routes: links to the six short route files (mmfn-collect takes one file or one folder)."""
    folder = root / "routes"
    folder.mkdir(parents=True, exist_ok=True)
    for src in ROUTE_FILES:
        link = folder / src.name
        if not link.exists():
            link.symlink_to(src)
    return folder


def stage_collect(root: Path, experts: list[str], workers: int) -> None:
    for expert in experts:
        out = root / f"data_{expert}"
        index = read_index(out)
        if index is not None and index.get("complete"):
            print(f"collect {expert}: done ({index['frames']} frames)")
            continue
        t = time.perf_counter()
        settings = CollectSettings(expert=expert, seed=PROTOCOL["collect_seed"], scenarios=str(ROOT / "scenarios"))
        cfg = CollectConfig(routes=str(_routes_folder(root)), out=str(out), settings=settings, workers=workers,
                            resume=index is not None, route_ids=ROUTE_IDS)
        done = collect(cfg, show_progress=True)
        print(f"collect {expert}: {done['frames']} frames in {time.perf_counter() - t:.0f} s")


def stage_train(root: Path, experts: list[str], models: list[str], workers: int) -> None:
    RESULTS.mkdir(parents=True, exist_ok=True)
    for expert in experts:
        data = root / f"data_{expert}"
        index = read_index(data)
        if index is None or not index.get("complete"):
            print(f"train on {expert} data: the dataset is not complete, run --stage collect first")
            continue
        for name in models:
            result = RESULTS / f"train_{expert}_{name}.json"
            out = root / "ckpt" / expert / name
            recorded = json.loads(result.read_text()) if result.is_file() else None
            if recorded and trained(out):
                print(f"train {name} on {expert} data: done")
                continue
            if recorded:
                print(f"train {name} on {expert} data: committed, but {out} is gone: training it again")
            cfg = TrainConfig(model=name, data=(str(data),), out=str(out), preset=PROTOCOL["preset"],
                              epochs=PROTOCOL["epochs"], batch=PROTOCOL["batch"], lr=PROTOCOL["lr"],
                              weight_decay=PROTOCOL["weight_decay"], seed=PROTOCOL["seed"],
                              val_fraction=PROTOCOL["val_fraction"], device="cpu", workers=workers,
                              threads=os.cpu_count(), resume=True)
            t = time.perf_counter()
            summary = train(cfg)
            run = _train_summary(summary, time.perf_counter() - t)
            if recorded:
                same = (run["best_epoch"], run["best_val_l1"]) == (recorded["best_epoch"], recorded["best_val_l1"])
                recorded.setdefault("retrained", []).append({**run, "same_as_committed": same})
                print(f"train {name} on {expert} data: " + ("the committed run reproduced" if same else
                      f"DIFFERS from the committed run (val L1 {run['best_val_l1']} vs {recorded['best_val_l1']})"))
            else:
                config = json.loads((out / CONFIG).read_text())
                recorded = {"expert": expert, "model": name, "protocol": PROTOCOL, "frames": index["frames"],
                            "train_samples": summary["train_samples"], "val_samples": summary["val_samples"],
                            "params": config["train"]["params"], **run, "log": summary["log"]}
            write_atomic(result, json.dumps(recorded, indent=1).encode() + b"\n")
            print(f"train {name} on {expert} data: best epoch {summary['best_epoch']}, "
                  f"val L1 {summary['best_loss']:.4f}")


def trained(ckpt: Path) -> bool:
    """Whether ``ckpt`` holds a finished checkpoint's weights and config."""
    return (ckpt / WEIGHTS).is_file() and (ckpt / CONFIG).is_file()


def _train_summary(summary: dict, wall_s: float) -> dict:
    log = summary["log"]
    return {"best_epoch": summary["best_epoch"], "best_val_l1": summary["best_loss"],
            "wall_s_this_run": round(wall_s, 1), "train_s": round(sum(r["seconds"] for r in log), 1),
            "samples_per_s": round(sum(r["samples_per_s"] for r in log) / len(log), 1),
            "load_average": os.getloadavg()}


def eval_path(expert: str, model: str, seed: int) -> Path:
    return EVAL / f"neat12_{expert}-data_{model}_seed{seed}.json"


def _finished(path: Path) -> bool:
    if not path.is_file():
        return False
    ck = read_checkpoint(path)
    return len(ck.records) == (ck.progress or [0, -1])[1]


def evaluate_cell(expert: str, model: str, seed: int, ckpt: Path, workers: int, out: Path | None = None,
                  routes: Path = NEAT12, maps: Path | None = None, route_ids: tuple[str, ...] = ()) -> Path:
    """``mmfn-eval --routes ROUTES --agent MODEL --agent-config CKPT --seed S`` into ``out`` (:func:`eval_path`)."""
    out = out or eval_path(expert, model, seed)
    if _finished(out):
        return out
    out.parent.mkdir(parents=True, exist_ok=True)
    builtins = builtin_agents()
    track = Track(agent_track(model, builtins))
    cfg = EvalConfig(routes=str(routes), agent=model, checkpoint=str(out), builtins=builtins,
                     scenarios=default_scenarios(str(routes)), maps_dir=str(maps) if maps else None,
                     workers=workers, resume=out.exists(), route_ids=route_ids,
                     options=RunOptions(track=track, seed=seed, agent_config=str(ckpt)))
    t = time.perf_counter()
    evaluate(cfg, show_progress=True)
    print(f"evaluate {model} ({expert} data) on {routes.name} seed {seed}: {time.perf_counter() - t:.0f} s")
    return out


def stage_evaluate(root: Path, experts: list[str], models: list[str], seeds: list[int], workers: int) -> None:
    for expert in experts:
        for seed in seeds:
            evaluate_expert(expert, seed, workers)
        for name in models:
            ckpt = root / "ckpt" / expert / name
            if not (RESULTS / f"train_{expert}_{name}.json").is_file():
                print(f"evaluate {name} ({expert} data): not trained yet, run --stage train first")
                continue
            for seed in seeds:
                if not _finished(eval_path(expert, name, seed)) and not trained(ckpt):
                    print(f"evaluate {name} ({expert} data) seed {seed}: no checkpoint in {ckpt}, "
                          "run --stage train (it trains a committed cell again when its checkpoint is gone)")
                    continue
                evaluate_cell(expert, name, seed, ckpt, workers)


CARLA = ROOT.parent / "shared" / "carla"
CARLA_ROUTES, CARLA_MAPS = CARLA / "routes" / "neat_eval_routes.xml", CARLA / "maps"
CARLA_IDS = tuple(str(i) for i in range(12))     # the routes the expert table sets up (expert_table_carla.md)
SHIPPED = ROOT / "mmfn" / "checkpoints" / "mmfn-vectornet"


def carla_path(seed: int) -> Path:
    return EVAL / f"carla_neat_shipped-mmfn-vectornet_seed{seed}.json"


def carla_expert_path(expert: str, seed: int) -> Path:
    tag = f"neat_eval_routes_{'-'.join(CARLA_IDS)}"
    return ROOT / "benchmarks" / "results" / "expert_table" / f"{tag}_expert-{expert}_seed{seed}.json"


def stage_carla(seeds: list[int], workers: int) -> None:
    """The shipped checkpoint on NEAT's routes on the CARLA towns (skipped when ../shared/carla is absent)."""
    if not CARLA_ROUTES.is_file():
        print(f"carla: {CARLA_ROUTES} not found, skipped")
        return
    for seed in seeds:
        evaluate_cell("mmfn", "mmfn-vectornet", seed, SHIPPED, workers, out=carla_path(seed), routes=CARLA_ROUTES,
                      maps=CARLA_MAPS, route_ids=CARLA_IDS)


def expert_path(expert: str, seed: int) -> Path:
    """The expert table's run of ``expert`` (same routes, traffic, scenarios and seeds)."""
    return ROOT / "benchmarks" / "results" / "expert_table" / f"neat12_expert-{expert}_seed{seed}.json"


def evaluate_expert(expert: str, seed: int, workers: int) -> Path:
    args = argparse.Namespace(routes=str(NEAT12), route_id=[], scenarios=None, maps=None, workers=workers,
                              quiet=False)
    return run_expert(f"expert-{expert}", seed, args)


def kendall_tau(order_a, order_b) -> float:
    """Kendall's tau between two rankings of the same items (tau-a; no ties in a ranking)."""
    items = [x for x in order_a if x in order_b]
    ra = {x: i for i, x in enumerate(items)}
    rb = {x: i for i, x in enumerate(x for x in order_b if x in ra)}
    pairs = [(x, y) for i, x in enumerate(items) for y in items[i + 1:]]
    if not pairs:
        return float("nan")
    concordant = sum(1 if (ra[x] - ra[y]) * (rb[x] - rb[y]) > 0 else -1 for x, y in pairs)
    return concordant / len(pairs)


def _cell(paths: list[Path]) -> dict | None:
    """Per seed DS / RC / Infra/km over the 12 routes, infractions by kind and actor, failed routes."""
    runs = [read_checkpoint(p).records for p in paths if _finished(p)]
    if not runs:
        return None
    stats = [town_stats(records) for records in runs]
    kinds: dict[str, int] = {}
    failed = []
    for seed_records in runs:
        for r in seed_records:
            for key in INFRACTION_KEYS:
                for msg in r.infractions[key]:
                    k = f"{key} ({infraction_actor(r, msg)})"
                    kinds[k] = kinds.get(k, 0) + 1
            if r.status != "Completed":
                failed.append({"route": r.route_id, "status": r.status, "rc": round(r.route_completion, 1),
                               "failure": r.meta.get("failure", "")})
    return {"seeds": len(runs), **{k: [round(s[k], 3) for s in stats] for k in ("ds", "rc", "infra_km")},
            "infractions": dict(sorted(kinds.items(), key=lambda kv: -kv[1])), "failed": failed}


def stage_report(experts: list[str], models: list[str], seeds: list[int]) -> None:
    cells: dict[str, dict] = {}
    for expert in experts:
        cells[f"{expert}|expert"] = _cell([expert_path(expert, s) for s in seeds])
        for name in models:
            cells[f"{expert}|{name}"] = _cell([eval_path(expert, name, s) for s in seeds])
    train_info = {f"{e}|{m}": json.loads((RESULTS / f"train_{e}_{m}.json").read_text())
                  for e in experts for m in models if (RESULTS / f"train_{e}_{m}.json").is_file()}

    def fmt(cell, key, digits):
        return "–" if cell is None else mean_std(cell[key], digits)

    def paper(expert, name, i, digits):
        if (expert, name) not in PAPER:         # the forecast expert is not the paper's
            return "–"
        m, sd = PAPER[(expert, name)][i]
        return f"{m:.{digits}f} ± {sd:.{digits}f}"

    p = PROTOCOL
    out = ["# Table II: driving performance of the six models with AUTO and MMFN expert data", "",
           f"Protocol (one for all cells): data = `mmfn-collect` of each expert on {len(p['routes'])} route files "
           f"x route ids 0-{len(p['route_ids']) - 1} (72 routes of `routes/training/*_short.xml`, seed "
           f"{p['collect_seed']}, traffic, all scenarios, weather change); training: {p['preset']} preset, "
           f"{p['epochs']} epochs, batch {p['batch']}, AdamW lr {p['lr']}, weight decay {p['weight_decay']}, "
           f"seed {p['seed']}, validation {p['val_fraction']:.0%} of the routes, best validation L1 kept; "
           f"evaluation: `routes/neat12.xml`, traffic, all scenarios, seeds {seeds} (mean ± std over the "
           "seeds finished; '–' = not run yet). Infra/km = all infractions / km driven, as the expert table. "
           "Paper: CARLA 0.9.10, 207k frames per expert, paper preset, its own routes.", ""]
    for expert in experts:
        out += [f"## {expert.upper()} expert data", "",
                "| model | DS | RC | Infra/km | seeds | paper DS | paper RC | paper Infra/km | val L1 |",
                "|---|---|---|---|---|---|---|---|---|"]
        for name in (*PAPER_ORDER[::-1], "expert"):
            c = cells.get(f"{expert}|{name}")
            t = train_info.get(f"{expert}|{name}")
            label = "Expert" if name == "expert" else LABELS[name]
            val = f"{t['best_val_l1']:.3f}" if t else "–"
            out.append(f"| {label} | {fmt(c, 'ds', 1)} | {fmt(c, 'rc', 1)} | {fmt(c, 'infra_km', 2)} | "
                       f"{c['seeds'] if c else 0} | {paper(expert, name, 0, 2)} | {paper(expert, name, 1, 2)} | "
                       f"{paper(expert, name, 2, 2)} | {val} |")
        done = [m for m in PAPER_ORDER if cells.get(f"{expert}|{m}")]
        if len(done) >= 2:
            ours = sorted(done, key=lambda m: -sum(cells[f"{expert}|{m}"]["ds"]) / cells[f"{expert}|{m}"]["seeds"])
            tau = kendall_tau(ours, [m for m in PAPER_ORDER if m in done])
            out += ["", f"Ordering by DS here: {' > '.join(LABELS[m] for m in ours)}; the paper's "
                    f"{' > '.join(LABELS[m] for m in PAPER_ORDER if m in done)}; Kendall's tau {tau:+.2f} "
                    f"over {len(done)} models."]
        out.append("")
    if {"auto", "mmfn"} <= set(experts):
        out += ["## MMFN data minus AUTO data", "", "| model | ΔDS | ΔRC | ΔInfra/km | paper ΔDS |",
                "|---|---|---|---|---|"]
        for name in PAPER_ORDER[::-1]:
            a, m = cells.get(f"auto|{name}"), cells.get(f"mmfn|{name}")
            pd = PAPER[("mmfn", name)][0][0] - PAPER[("auto", name)][0][0]
            if a and m:
                d = [sum(m[k]) / m["seeds"] - sum(a[k]) / a["seeds"] for k in ("ds", "rc", "infra_km")]
                out.append(f"| {LABELS[name]} | {d[0]:+.1f} | {d[1]:+.1f} | {d[2]:+.2f} | {pd:+.2f} |")
            else:
                out.append(f"| {LABELS[name]} | – | – | – | {pd:+.2f} |")
        out.append("")
    out += carla_section(seeds)
    out += ["## What the learned agents still do wrong", "",
            "Infractions by kind (and the actor involved) over all finished seeds, and the routes that did not "
            "complete, with the failure reason the evaluator recorded.", ""]
    if NOTES.is_file():
        out += [NOTES.read_text().strip(), ""]
    for key, c in cells.items():
        expert, name = key.split("|")
        if c is None or name == "expert":
            continue
        kinds = ", ".join(f"{k}: {n}" for k, n in c["infractions"].items()) or "none"
        out.append(f"- **{LABELS[name]}, {expert.upper()} data**: {kinds}.")
        for f in c["failed"][:6]:
            why = f" ({f['failure']})" if f["failure"] else ""
            out.append(f"  - {f['route']}: {f['status']}, RC {f['rc']}{why}")
    REPORT.parent.mkdir(parents=True, exist_ok=True)
    write_atomic(REPORT, ("\n".join(out) + "\n").encode())
    write_atomic(REPORT.with_suffix(".json"), json.dumps({"protocol": PROTOCOL, "seeds": seeds, "cells": cells,
                                                          "train": {k: {kk: v[kk] for kk in ("best_epoch",
                                                                        "best_val_l1", "train_s", "samples_per_s")}
                                                                    for k, v in train_info.items()}},
                                                         indent=1).encode() + b"\n")
    print("\n".join(out[:40]))


def carla_section(seeds: list[int]) -> list[str]:
    """Per town DS / RC / Infra/km of the shipped checkpoint beside the experts on NEAT's CARLA-town routes."""
    runs = {"shipped MMFN-VectorNet": [carla_path(s) for s in seeds],
            **{f"expert-{e}": [carla_expert_path(e, s) for s in seeds] for e in ALL_EXPERTS}}
    per: dict[tuple[str, str], dict[str, list[float]]] = {}
    towns: list[str] = []
    for who, paths in runs.items():
        for path in (p for p in paths if _finished(p)):
            records = read_checkpoint(path).records
            groups: dict[str, list] = {}
            for r in records:
                groups.setdefault(r.meta.get("town", "?"), []).append(r)
            for town, recs in [*groups.items(), ("overall", records)]:
                towns += [] if town in towns else [town]
                for k, v in town_stats(recs).items():
                    per.setdefault((who, town), {}).setdefault(k, []).append(v)
    if not any(who == "shipped MMFN-VectorNet" for who, _ in per):
        return []
    towns = [t for t in towns if t != "overall"] + ["overall"]
    out = ["## The shipped checkpoint on NEAT's routes on the CARLA towns", "",
           f"`{CARLA_ROUTES.name}` with `--maps {CARLA_MAPS.name}`, route ids {CARLA_IDS[0]}-{CARLA_IDS[-1]} "
           "(the routes the expert table sets up), traffic, all scenarios; DS / RC / Infra/km per town, "
           "mean ± std over the seeds run "
           f"({', '.join(str(len([p for p in ps if _finished(p)])) for ps in runs.values())} seeds: "
           f"{', '.join(runs)}).", "",
           "| town | " + " | ".join(f"DS {w}" for w in runs) + " | " + " | ".join(f"RC {w}" for w in runs)
           + " | Infra/km shipped |", "|---|" + "---|" * (2 * len(runs) + 1)]
    for town in towns:
        cells = [per.get((w, town)) for w in runs]
        out.append(f"| {town} | " + " | ".join(mean_std(c["ds"]) if c else "–" for c in cells) + " | "
                   + " | ".join(mean_std(c["rc"]) if c else "–" for c in cells) + " | "
                   + (mean_std(cells[0]["infra_km"], 2) if cells[0] else "–") + " |")
    return out + [""]


SHIP = ("model.safetensors", "config.json", "log.csv", "curves.png")


def stage_ship(root: Path) -> None:
    src, dst = root / "ckpt" / "mmfn" / "mmfn-vectornet", ROOT / "mmfn" / "checkpoints" / "mmfn-vectornet"
    if not (RESULTS / "train_mmfn_mmfn-vectornet.json").is_file():
        print("ship: MMFN-VectorNet on MMFN data is not trained yet (--stage train --experts mmfn)")
        return
    dst.mkdir(parents=True, exist_ok=True)
    for name in SHIP:
        write_atomic(dst / name, (src / name).read_bytes())
    print(f"ship: {dst} ({sum((dst / n).stat().st_size for n in SHIP) / 1e6:.1f} MB)")


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--stage", default="all",
                    choices=["collect", "train", "evaluate", "carla", "report", "ship", "all"])
    ap.add_argument("--experts", nargs="+", choices=ALL_EXPERTS, default=list(EXPERTS))
    ap.add_argument("--models", nargs="+", choices=MODEL_NAMES, default=list(MODEL_NAMES))
    ap.add_argument("--root", type=Path, default=Path.home() / ".cache" / "mmfn" / "table2")
    ap.add_argument("--seeds", type=int, nargs="+", default=[0, 1, 2])
    ap.add_argument("--workers", type=int, default=2)
    args = ap.parse_args()
    if args.stage in ("collect", "all"):
        stage_collect(args.root, args.experts, args.workers)
    if args.stage in ("train", "all"):
        stage_train(args.root, args.experts, args.models, args.workers)
    if args.stage in ("evaluate", "all"):
        stage_evaluate(args.root, args.experts, args.models, args.seeds, args.workers)
    if args.stage in ("carla", "all"):
        stage_carla(args.seeds, args.workers)
    if args.stage == "ship":
        stage_ship(args.root)
    if args.stage in ("report", "all"):
        stage_report(args.experts, args.models, args.seeds)
    return 0


if __name__ == "__main__":
    sys.exit(main())
