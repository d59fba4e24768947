"""The paper's Table II on this simulator: six models trained on AUTO and on MMFN expert data.

    python benchmarks/table2.py [--stage collect|train|all] [--experts auto mmfn] [--models ...]
                                [--root ~/.cache/mmfn/table2] [--workers 2]

Stages, each resumable (run the script again after a kill, or in a later session):

1. ``collect``: ``mmfn-collect`` with each expert on the same training routes (the six towns'
   ``routes/training/*_short.xml``, route ids 0-11 of each file: 72 routes), seed 0, traffic, all
   shipped scenarios, weather change: ROOT/data_<expert>. Deterministic: a later session re-creates
   the same bytes.
2. ``train``: every model on every dataset with one protocol (:data:`PROTOCOL`): ROOT/ckpt/<expert>/<model>,
   a finished cell's summary (protocol, dataset, best epoch, validation L1, wall time, samples/s, the
   per-epoch log) in benchmarks/results/table2/train_<expert>_<model>.json, which is committed.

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

from mmfn.data.collector import CollectSettings  # noqa: E402
from mmfn.data.dataset_index import read_index  # noqa: E402
from mmfn.data.driver import CollectConfig, collect  # noqa: E402
from mmfn.data.formats import write_atomic  # noqa: E402
from mmfn.models import MODEL_NAMES  # noqa: E402
from mmfn.train.loop import TrainConfig, train  # noqa: E402

EXPERTS = ("auto", "mmfn")
ROUTE_FILES = sorted((ROOT / "routes" / "training").glob("*_short.xml"))
ROUTE_IDS = tuple(str(i) for i in range(12))
PROTOCOL = {"preset": "cpu", "epochs": 16, "batch": 32, "lr": 1e-4, "weight_decay": 0.01, "seed": 42,
            "val_fraction": 0.1, "collect_seed": 0, "routes": [p.name for p in ROUTE_FILES],
            "route_ids": list(ROUTE_IDS)}
RESULTS = ROOT / "benchmarks" / "results" / "table2"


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
            if result.is_file():
                print(f"train {name} on {expert} data: done")
                continue
            out = root / "ckpt" / expert / name
            cfg = TrainConfig(model=name, data=(str(data),), out=str(out), preset=PROTOCOL["preset"],
                              epochs=PROTOCOL["epochs"], batch=PROTOCOL["batch"], lr=PROTOCOL["lr"],
                              weight_decay=PROTOCOL["weight_decay"], seed=PROTOCOL["seed"],
                              val_fraction=PROTOCOL["val_fraction"], device="cpu", workers=workers,
                              threads=os.cpu_count(), resume=True)
            t = time.perf_counter()
            summary = train(cfg)
            config = json.loads((out / "config.json").read_text())
            log = summary["log"]
            write_atomic(result, json.dumps({
                "expert": expert, "model": name, "protocol": PROTOCOL, "frames": index["frames"],
                "train_samples": summary["train_samples"], "val_samples": summary["val_samples"],
                "params": config["train"]["params"], "best_epoch": summary["best_epoch"],
                "best_val_l1": summary["best_loss"],
                "wall_s_this_run": round(time.perf_counter() - t, 1),
                "train_s": round(sum(r["seconds"] for r in log), 1),
                "samples_per_s": round(sum(r["samples_per_s"] for r in log) / len(log), 1),
                "load_average": os.getloadavg(), "log": log}, indent=1).encode() + b"\n")
            print(f"train {name} on {expert} data: best epoch {summary['best_epoch']}, "
                  f"val L1 {summary['best_loss']:.4f}")


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--stage", choices=["collect", "train", "all"], default="all")
    ap.add_argument("--experts", nargs="+", choices=EXPERTS, default=list(EXPERTS))
    ap.add_argument("--models", nargs="+", choices=MODEL_NAMES, default=list(MODEL_NAMES))
    ap.add_argument("--root", type=Path, default=Path.home() / ".cache" / "mmfn" / "table2")
    ap.add_argument("--workers", type=int, default=2)
    args = ap.parse_args()
    if args.stage in ("collect", "all"):
        stage_collect(args.root, args.experts, args.workers)
    if args.stage in ("train", "all"):
        stage_train(args.root, args.experts, args.models, args.workers)
    return 0


if __name__ == "__main__":
    sys.exit(main())
