"""Model benchmark: parameters, inference ms per frame, training samples/s, loader samples/s.

    python benchmarks/bench_models.py [--presets cpu paper] [--models ...] [--data DIR] [--device cpu|cuda]
                                      [--amp] [--json]

For every model and preset:

- ``params``: trainable parameters;
- ``forward_ms``: eager PyTorch forward at batch 1 on ONE thread (median of the timed runs);
- ``onnx_ms``: the same through ONNX Runtime on one thread (cpu preset; the model exported with
  ``mmfn.train.export`` from a checkpoint of its initial weights, outputs checked against PyTorch);
- ``train_samples_per_s``: forward + backward + AdamW step at the default batch (cpu 32, paper 24 =
  MMFN's per-GPU batch) on TWO threads (CPU) or on the GPU (``--device cuda``, ``--amp`` for mixed precision);
- ``loader_samples_per_s``: random global batches from the preprocessed cache of ``--data`` (built when
  missing), the way the training loop reads them.

Times are wall-clock medians on a machine that may be shared; the load average is recorded beside.
Results: benchmarks/results/bench_models.json (``bench_models_<device>.json`` for a GPU run).
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import statistics
import sys
import tempfile
import time
from pathlib import Path

import torch

from mmfn.models import MODEL_NAMES, build_model, model_info, preprocess_config
from mmfn.train.checkpoint import save_best
from mmfn.train.export import OnnxModel, example_inputs, export_onnx

ROOT = Path(__file__).resolve().parents[1]
DEFAULT_BATCH = {"cpu": 32, "paper": 24}
DEFAULT_DATA = Path.home() / ".cache" / "mmfn" / "table2" / "data_mmfn"


def _median_ms(fn, runs: int, warmup: int = 2) -> float:
    for _ in range(warmup):
        fn()
    times = []
    for _ in range(runs):
        t = time.perf_counter()
        fn()
        times.append((time.perf_counter() - t) * 1000)
    return statistics.median(times)


def _labels(batch: int) -> dict[str, torch.Tensor]:
    g = torch.Generator().manual_seed(0)
    return {"waypoints": torch.randn(batch, 4, 2, generator=g), "steer": torch.rand(batch, generator=g),
            "throttle": torch.rand(batch, generator=g), "brake": torch.rand(batch, generator=g).round()}


def bench_model(name: str, preset: str, device: torch.device, amp: bool, runs: int) -> dict:
    pcfg = preprocess_config(name, preset)
    model = build_model(name, preset, seed=0).to(device)
    row = {"model": name, "preset": preset, "params": model_info(name, preset)["params"]}

    if device.type == "cpu":
        torch.set_num_threads(1)
        one = {k: torch.from_numpy(v) for k, v in example_inputs(model, pcfg, batch=1).items()}
        model.eval()
        with torch.no_grad():
            row["forward_ms"] = round(_median_ms(lambda: model(one), runs if preset == "cpu" else 3), 2)
        if preset == "cpu":
            with tempfile.TemporaryDirectory() as tmp:
                save_best(tmp, model, {"model": name, "preset": preset, "overrides": {},
                                       "preprocess": pcfg.to_dict(), "epoch": 0})
                row["onnx_max_abs_diff"] = export_onnx(tmp)["max_abs_diff"]
                runner = OnnxModel(Path(tmp) / "model.onnx", threads=1)
                arrays = example_inputs(model, pcfg, batch=1)
                row["onnx_ms"] = round(_median_ms(lambda: runner(arrays), runs), 2)
        torch.set_num_threads(2)

    batch = DEFAULT_BATCH[preset]
    inputs = {k: torch.from_numpy(v).to(device) for k, v in example_inputs(model, pcfg, batch=batch).items()}
    inputs.update({k: v.to(device) for k, v in _labels(batch).items()})
    inputs["speed"] = inputs.get("speed", torch.rand(batch, device=device) * 8)
    opt = torch.optim.AdamW(model.parameters(), lr=1e-4)
    scaler = torch.amp.GradScaler("cuda", enabled=amp and device.type == "cuda")
    model.train()

    def step():
        with torch.autocast(device.type, dtype=torch.float16 if device.type == "cuda" else torch.bfloat16,
                            enabled=amp):
            loss = model.loss(model(inputs), inputs)
        opt.zero_grad(set_to_none=True)
        scaler.scale(loss).backward()
        scaler.step(opt)
        scaler.update()
        if device.type == "cuda":
            torch.cuda.synchronize()

    steps = max(3, runs // 4) if preset == "cpu" or device.type == "cuda" else 1
    ms = _median_ms(step, steps, warmup=1)
    row["train_batch"] = batch
    row["train_samples_per_s"] = round(batch / ms * 1000, 1)
    return row


def bench_loader(data: Path, preset: str, batch: int, model: str, batches: int = 60) -> dict:
    """Samples/s of random training batches of ``model``'s inputs and labels (page cache warmed once)."""
    from mmfn.models import build_model
    from mmfn.train.dataset import load_datasets
    from mmfn.train.loop import epoch_batches

    with torch.device("meta"):
        names = tuple(build_model(model, preset).inputs)
    t = time.perf_counter()
    train_ds, _ = load_datasets([data], preprocess_config(model, preset), names=names, progress=True)
    prepared = time.perf_counter() - t
    order = epoch_batches(len(train_ds), batch, seed=42, epoch=1)[:batches]
    for b in order:                                   # warm the page cache, as every epoch after the first
        train_ds.get_batch(b)
    t = time.perf_counter()
    for b in order:
        train_ds.get_batch(b)
    seconds = time.perf_counter() - t
    return {"model": model, "preset": preset, "samples": len(train_ds), "cache_open_or_build_s": round(prepared, 1),
            "loader_samples_per_s": round(sum(len(b) for b in order) / seconds, 1)}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--presets", nargs="+", default=["cpu", "paper"])
    ap.add_argument("--models", nargs="+", default=list(MODEL_NAMES))
    ap.add_argument("--data", type=Path, default=DEFAULT_DATA, help="an mmfn-collect dataset for the loader")
    ap.add_argument("--device", default="cpu")
    ap.add_argument("--amp", action="store_true")
    ap.add_argument("--runs", type=int, default=20)
    ap.add_argument("--json", action="store_true")
    ap.add_argument("--loader-only", action="store_true", help="only the loader (needs --data)")
    args = ap.parse_args()
    device = torch.device(args.device)
    rows = []
    for preset in [] if args.loader_only else args.presets:
        for name in args.models:
            rows.append({**bench_model(name, preset, device, args.amp, args.runs), "load_average": os.getloadavg()})
            print(json.dumps(rows[-1]), file=sys.stderr)
    loader = []
    if args.data.is_dir() and device.type == "cpu":
        torch.set_num_threads(2)
        loader = [{**bench_loader(args.data, p, DEFAULT_BATCH[p], m), "load_average": os.getloadavg()}
                  for p in args.presets for m in args.models]
    out = ROOT / "benchmarks" / "results" / ("bench_models.json" if device.type == "cpu" else
                                             f"bench_models_{device.type}{'_amp' if args.amp else ''}.json")
    old = json.loads(out.read_text()) if out.is_file() else {}
    measured = {(r["model"], r["preset"]) for r in rows}
    kept = [{"load_average": old.get("load_average"), **r} for r in old.get("models", [])
            if (r["model"], r["preset"]) not in measured]
    kept_loader = [r for r in old.get("loader", []) if "model" in r
                   and (r["model"], r["preset"]) not in {(x["model"], x["preset"]) for x in loader}]
    result = {"machine": f"{platform.machine()} {os.cpu_count()} cores", "device": str(device), "amp": args.amp,
              "torch": torch.__version__, "models": kept + rows, "loader": kept_loader + loader}
    out.write_text(json.dumps(result, indent=1) + "\n")          # rows of earlier runs are kept
    if args.json:
        print(json.dumps(result, indent=1))
    else:
        print(f"{'model':<15} {'preset':<6} {'params':>12} {'fwd ms':>8} {'onnx ms':>8} {'train/s':>8}")
        for r in rows:
            print(f"{r['model']:<15} {r['preset']:<6} {r['params']:>12,} {r.get('forward_ms', '-'):>8} "
                  f"{r.get('onnx_ms', '-'):>8} {r['train_samples_per_s']:>8}")
        for r in loader:
            print(f"loader {r['model']} {r['preset']}: {r['loader_samples_per_s']} samples/s ({r['samples']} samples)")
    print(f"results: {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
