"""The training loop of mmfn-spec 4.7: AdamW, L1 waypoints (CILRS its own loss), seeded, resumable.

One epoch = the training samples in an order drawn from ``(seed, epoch)``, cut into global
batches of ``batch`` (the last incomplete batch is dropped; a split smaller than one batch is one
batch); under torchrun each rank takes its share of every global batch.  torch's generator (weight
init, dropout) is seeded from ``seed`` and re-seeded from ``(seed, epoch)`` at the start of each
epoch, and the state after every epoch is saved, so ``--resume`` after a kill repeats the
interrupted epoch from the same state and ends with the same weights as an uninterrupted run
(CPU, same thread count).  Validation loss after every ``val_every`` epochs; the best weights are
the checkpoint.
"""

from __future__ import annotations

import math
import os
import random
import time
from collections.abc import Callable, Iterator
from concurrent.futures import ThreadPoolExecutor
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np
import torch

from mmfn.data.dataset_index import code_version
from mmfn.train import checkpoint as ckpt
from mmfn.train.dataset import DrivingDataset, load_datasets
from mmfn.train.distributed import Dist, init_distributed, shard, wrap_model
from mmfn.train.report import read_log, write_curves, write_log
from mmfnsim.errors import MmfnError

__all__ = ["TrainConfig", "TrainingError", "train"]


class TrainingError(MmfnError):
    """Training cannot start or cannot go on (NaN loss, a checkpoint folder in the way, ...)."""


@dataclass(frozen=True)
class TrainConfig:
    model: str
    data: tuple[str, ...]
    out: str
    preset: str = "cpu"
    val: tuple[str, ...] = ()
    val_towns: tuple[str, ...] = ()
    val_fraction: float | None = None   # None: 0.1 of the routes unless --val / --val-towns are given
    epochs: int = 10
    batch: int = 32
    lr: float = 1e-4                    # MMFN / TransFuser: AdamW lr 1e-4, no schedule
    weight_decay: float = 0.01          # AdamW's default, which MMFN keeps
    seed: int = 42                      # MMFN phase2_train_net.py
    device: str = "auto"
    amp: bool = False
    workers: int = 1                    # loader threads preparing the next batches
    val_every: int = 1
    resume: bool = False
    threads: int | None = None          # torch intra-op threads (None: torch's default)
    pretrained_backbones: str | None = None
    lidar_grid: str = "mmfn"            # the BEV grid of mmfn-spec 3.1: MMFN's, or TransFuser's ("tf")
    overrides: dict = field(default_factory=dict)   # model preset overrides (tests: dropout=0.0)
    max_batches: int | None = None      # per epoch (smoke runs, tests)

    def settings(self) -> dict:
        """What must be equal for --resume to continue a run (epochs may grow)."""
        s = asdict(self)
        for k in ("epochs", "resume", "workers", "device", "out", "val_every"):
            s.pop(k)
        s["data"], s["val"], s["val_towns"] = list(self.data), list(self.val), list(self.val_towns)
        return s


def _device(name: str) -> torch.device:
    if name == "auto":
        return torch.device("cuda" if torch.cuda.is_available() else "cpu")
    if name.startswith("cuda") and not torch.cuda.is_available():
        raise TrainingError("--device cuda but no CUDA device is available")
    if name != "cpu" and not name.startswith("cuda"):
        raise TrainingError(f"unknown device {name!r} (auto, cpu, cuda, cuda:N)")
    return torch.device(name)


def _epoch_seed(seed: int, epoch: int) -> int:
    return int(np.random.SeedSequence([seed, epoch]).generate_state(1)[0])


def epoch_batches(n: int, batch: int, seed: int, epoch: int) -> list[np.ndarray]:
    """The global batches of one epoch: a permutation of ``range(n)`` from ``(seed, epoch)``."""
    order = np.random.default_rng([seed, epoch]).permutation(n)
    size = min(batch, n)
    return [order[i:i + size] for i in range(0, n - size + 1, size)]


@dataclass(frozen=True)
class TrainData:
    train: DrivingDataset
    val: DrivingDataset | None

    @property
    def skipped_frames(self) -> int:
        return self.train.skipped_frames + (self.val.skipped_frames if self.val else 0)

    def describe(self) -> dict:
        return {"train": self.train.describe(), "val": self.val.describe() if self.val else None}


def open_data(cfg: TrainConfig, pcfg, names, d: Dist, show_progress: bool) -> TrainData:
    """The training / validation split; the caches are built by the first process, then opened by all."""
    val_fraction = cfg.val_fraction if cfg.val_fraction is not None else (0.0 if cfg.val or cfg.val_towns else 0.1)

    def load(progress: bool) -> TrainData:
        return TrainData(*load_datasets(cfg.data, pcfg, val=cfg.val, val_towns=cfg.val_towns,
                                        val_fraction=val_fraction, seed=cfg.seed, names=names,
                                        workers=min(4, os.cpu_count() or 1), progress=progress))

    if not d.active:
        return load(show_progress)
    if d.main:
        data = load(show_progress)
    torch.distributed.barrier()
    return data if d.main else load(False)


def _prefetch(data: DrivingDataset, batches: list, workers: int) -> Iterator[dict]:
    """Batches in order, ``workers`` threads preparing up to 2 x workers ahead."""
    if workers <= 0:
        yield from (data.get_batch(b) for b in batches)
        return
    with ThreadPoolExecutor(workers) as pool:
        pending = [pool.submit(data.get_batch, b) for b in batches[:2 * workers]]
        for i in range(len(batches)):
            result = pending.pop(0).result()
            if i + 2 * workers < len(batches):
                pending.append(pool.submit(data.get_batch, batches[i + 2 * workers]))
            yield result


def _to_device(batch: dict, device: torch.device) -> dict:
    return {k: torch.from_numpy(v).to(device, non_blocking=True) for k, v in batch.items()}


def _autocast(device: torch.device, enabled: bool):
    dtype = torch.float16 if device.type == "cuda" else torch.bfloat16
    return torch.autocast(device.type, dtype=dtype, enabled=enabled)


@torch.no_grad()
def evaluate_loss(model: torch.nn.Module, data: DrivingDataset, batch: int, device: torch.device, amp: bool = False,
                  workers: int = 1) -> float:
    """Mean validation loss over every sample (each batch weighted by its size)."""
    model.eval()
    total, count = 0.0, 0
    batches = [np.arange(i, min(i + batch, len(data))) for i in range(0, len(data), batch)]
    for b, arrays in zip(batches, _prefetch(data, batches, workers)):
        inputs = _to_device(arrays, device)
        with _autocast(device, amp):
            loss = model.loss(model(inputs), inputs)
        total += float(loss) * len(b)
        count += len(b)
    return total / max(count, 1)


def train(cfg: TrainConfig, echo: Callable[[str], None] = print, show_progress: bool = True) -> dict:
    """Train ``cfg.model`` and write the checkpoint folder; returns the final summary."""
    from tqdm import tqdm

    from mmfn.models import build_model, preprocess_config

    device = _device(cfg.device)
    d = init_distributed(device)
    if device.type == "cuda" and d.active:
        device = torch.device("cuda", d.local_rank)
        torch.cuda.set_device(device)
    if cfg.threads:
        torch.set_num_threads(cfg.threads)
    if cfg.batch % d.world:
        raise TrainingError(f"--batch {cfg.batch} does not divide among {d.world} processes")
    out = Path(cfg.out)
    resuming = cfg.resume and ckpt.state_exists(out)
    if not cfg.resume and (out / ckpt.CONFIG).exists():
        raise TrainingError("the output folder already holds a checkpoint", file=str(out),
                            hint="use --resume to continue it, or another --out")

    random.seed(cfg.seed)                 # the seeding of python / numpy / torch; our own draws
    np.random.seed(cfg.seed)  # noqa: NPY002   use Generators of (seed, epoch)
    torch.manual_seed(cfg.seed)
    model = build_model(cfg.model, cfg.preset, **cfg.overrides)
    if cfg.pretrained_backbones:
        loaded = _load_pretrained(model, cfg.pretrained_backbones)
        echo(f"ImageNet weights loaded into: {', '.join(loaded)}") if d.main else None
    model.to(device)
    pcfg = preprocess_config(cfg.model, cfg.preset).with_lidar_grid(cfg.lidar_grid)
    data = open_data(cfg, pcfg, model.inputs, d, show_progress and d.main)
    if data.skipped_frames and d.main:
        echo(f"{data.skipped_frames} undecodable frame file(s) skipped with the samples that need them")
    opt = torch.optim.AdamW(model.parameters(), lr=cfg.lr, weight_decay=cfg.weight_decay)

    start, best_val, best_epoch, rows = 1, math.inf, None, []
    if resuming:
        progress = ckpt.load_state(out, model, opt)
        if progress["settings"] != cfg.settings():
            differs = sorted(k for k in cfg.settings() if progress["settings"].get(k) != cfg.settings()[k])
            raise TrainingError(f"--resume with other settings than the run's ({', '.join(differs)})", file=str(out))
        start, best_val, best_epoch = progress["epoch"] + 1, progress["best_val"], progress["best_epoch"]
        rows = [r for r in read_log(out / "log.csv") if r["epoch"] < start]
        echo(f"resuming after epoch {progress['epoch']} of {cfg.epochs}") if d.main else None
    net = wrap_model(model, d, device)
    scaler = torch.amp.GradScaler("cuda", enabled=cfg.amp and device.type == "cuda")

    n_train = len(data.train)
    per_epoch = epoch_batches(n_train, cfg.batch, cfg.seed, 1)
    steps = min(len(per_epoch), cfg.max_batches or len(per_epoch))
    bar = tqdm(total=max(0, cfg.epochs - start + 1) * steps * len(per_epoch[0]), unit="sample", dynamic_ncols=True,
               disable=not (show_progress and d.main), desc=f"{cfg.model}/{cfg.preset}")
    config = _config(cfg, data, model, pcfg, d)
    for epoch in range(start, cfg.epochs + 1):
        torch.manual_seed(_epoch_seed(cfg.seed, epoch))
        batches = epoch_batches(n_train, cfg.batch, cfg.seed, epoch)[:steps]
        net.train()
        t0, total, count = time.perf_counter(), 0.0, 0
        for step, arrays in enumerate(_prefetch(data.train, [shard(b, d) for b in batches], cfg.workers)):
            inputs = _to_device(arrays, device)
            with _autocast(device, cfg.amp):
                loss = model.loss(net(inputs), inputs)
            if not torch.isfinite(loss):
                kept = f"the best checkpoint (epoch {best_epoch}) is kept" if best_epoch else "nothing was saved"
                raise TrainingError(f"the loss became {loss.item()} at epoch {epoch}, batch {step + 1}: "
                                    f"training stopped; {kept}", file=str(out))
            opt.zero_grad(set_to_none=True)
            scaler.scale(loss).backward()
            scaler.step(opt)
            scaler.update()
            total += loss.item() * len(batches[step])
            count += len(batches[step])
            bar.update(len(batches[step]))
            bar.set_postfix(epoch=epoch, loss=f"{total / count:.3f}",
                            best=f"{best_val:.3f}" if best_epoch else "-", refresh=False)
        seconds = time.perf_counter() - t0
        val_loss = None
        if data.val and (epoch % cfg.val_every == 0 or epoch == cfg.epochs) and d.main:
            val_loss = evaluate_loss(model, data.val, cfg.batch, device, cfg.amp, cfg.workers)
        if d.active:
            torch.distributed.barrier()
        if not d.main:
            continue
        rows.append({"epoch": epoch, "train_loss": total / max(count, 1), "val_loss": val_loss,
                     "samples_per_s": count / max(seconds, 1e-9), "lr": cfg.lr, "seconds": round(seconds, 3),
                     "skipped_frames": data.skipped_frames})
        score = val_loss if data.val else rows[-1]["train_loss"]
        if score is not None and score < best_val:
            best_val, best_epoch = score, epoch
            ckpt.save_best(out, model, {**config, "epoch": epoch, "val_loss": val_loss,
                                        "train_loss": rows[-1]["train_loss"]})
        write_log(out / "log.csv", rows)
        write_curves(out / "curves.png", rows, f"{cfg.model} ({cfg.preset}), {n_train} training samples")
        ckpt.save_state(out, model, opt, {"epoch": epoch, "best_val": best_val, "best_epoch": best_epoch,
                                          "settings": cfg.settings()})
    bar.close()
    return {"checkpoint": str(out), "best_epoch": best_epoch, "best_loss": None if best_epoch is None else best_val,
            "epochs": cfg.epochs, "train_samples": n_train, "val_samples": len(data.val) if data.val else 0,
            "skipped_frames": data.skipped_frames, "log": rows}


def _load_pretrained(model: torch.nn.Module, folder: str) -> list[str]:
    """torchvision's ``resnet18*`` / ``resnet34*`` files (.pth or .safetensors) of ``folder`` into the branches."""
    from mmfn.models import load_pretrained

    branches = model.pretrained_backbones()
    if not branches:
        raise TrainingError("this preset's narrowed ResNets cannot take ImageNet weights",
                            hint="--pretrained-backbones needs --preset paper")
    files = {}
    for arch in {a for a, _ in branches.values()}:
        found = sorted(p for p in Path(folder).glob(f"{arch}*") if p.suffix in (".pth", ".safetensors"))
        if not found:
            raise TrainingError(f"no {arch}*.pth or {arch}*.safetensors weight file", file=folder)
        files[arch] = found[0]
    load_pretrained(model, files)
    return sorted(branches)


def _config(cfg: TrainConfig, data: TrainData, model: torch.nn.Module, pcfg, d: Dist) -> dict:
    """config.json without epoch and loss: everything the agent needs to rebuild model and preprocessing."""
    return {"model": cfg.model, "preset": cfg.preset, "overrides": dict(cfg.overrides),
            "model_config": asdict(model.config), "inputs": list(model.inputs), "preprocess": pcfg.to_dict(),
            "dataset": data.describe(), "code_version": code_version(),
            "train": {**cfg.settings(), "epochs": cfg.epochs, "world_size": d.world, "device": cfg.device,
                      "params": sum(p.numel() for p in model.parameters() if p.requires_grad)}}
