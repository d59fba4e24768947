"""Table II probes: what a trained checkpoint does wrong, measured on its own dataset (no driving).

``radar``: why MMFN-Radar's validation L1 stays at its epoch-1 value.  The radar GAT ends in a
log-softmax, so its tokens carry a large common offset; the last GPT's embedding dropout zeroes 10 %
of each token's values and scales the rest by 1/0.9, which on such an offset more than doubles the
tokens' spread, and the pre-LN blocks normalise by it.  So at test time, without dropout, the radar
tokens enter several times as large as in training.  Measured: the L1 loss in eval mode (the number
training reports) beside the same weights with that dropout kept on the radar tokens alone (seeded),
and the radar tokens' per-token spread at the first block's input in both cases.

``starts``: the inertia of the waypoint models.  Frames of the expert at a standstill (below
0.1 m/s) are split into those whose label pulls away (label desired speed >= 1 m/s) and those whose
label stays; per group, the desired speed (mmfn-spec §5: 2 |wp0 - wp1|) the model predicts, and how
often it reaches the agent's brake_speed, i.e. how often the PID agent would not brake.

    python benchmarks/table2_probes.py radar [--checkpoint DIR] [--out FILE]
    python benchmarks/table2_probes.py starts [--checkpoint DIR ...] [--out FILE]

Without --checkpoint the Table II checkpoints in ~/.cache/mmfn/table2/ckpt are probed and the result
replaces benchmarks/results/table2/probe_<probe>.json; with it, the result is printed and written
only to --out.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np
import torch
from torch import nn

from mmfn.agents.model_agent import ModelAgent
from mmfn.data.formats import write_atomic
from mmfn.models.registry import preprocess_config
from mmfn.train.checkpoint import load_model
from mmfn.train.dataset import load_datasets
from mmfnsim.errors import CheckpointError, MmfnError

ROOT = Path(__file__).resolve().parents[1]
CKPTS = Path.home() / ".cache" / "mmfn" / "table2" / "ckpt"
OUT = ROOT / "benchmarks" / "results" / "table2"
STILL, GOES, STAYS = 0.1, 1.0, 0.1   # m/s: a standstill; a label that pulls away; a label that stays
PER_GROUP = 200                      # frames measured per group and split (all when fewer)


class RadarTokenDropout(nn.Module):
    """The GPT's embedding dropout applied to the last modality's tokens only, from its own generator."""

    def __init__(self, p: float, tokens: int, seed: int):
        super().__init__()
        self.p, self.tokens, self.gen = p, tokens, torch.Generator().manual_seed(seed)

    def forward(self, x):
        keep = torch.rand(x[:, -self.tokens:].shape, generator=self.gen) >= self.p
        return torch.cat([x[:, :-self.tokens], x[:, -self.tokens:] * keep / (1 - self.p)], 1)


def splits(cfg: dict, names=None):
    """(training, validation) datasets of a checkpoint's config, split as it was trained; ``names``: its inputs."""
    t = cfg["train"]
    return load_datasets(t["data"], preprocess_config(cfg["model"], cfg["preset"]), val_fraction=t["val_fraction"],
                         seed=t["seed"], names=cfg["inputs"] if names is None else names, progress=False)


def shown(path: str | Path) -> str:
    """``path`` with the home folder written as ``~``."""
    return str(path).replace(str(Path.home()), "~")


def desired_speed(waypoints: np.ndarray) -> np.ndarray:
    return 2.0 * np.linalg.norm(waypoints[:, 0] - waypoints[:, 1], axis=-1)


def batches(data, indices: np.ndarray, size: int):
    for i in range(0, len(indices), size):
        yield {k: torch.as_tensor(v) for k, v in data.get_batch(indices[i:i + size]).items()}


def radar_loss(net, gpt, data, indices: np.ndarray, batch: int) -> dict:
    """Mean L1 loss over the samples ``indices`` and the radar tokens' mean per-token std at the first block."""
    tokens = gpt.anchors[0] * gpt.anchors[1]
    spread, total = [], 0.0
    hook = gpt.blocks[0].ln1.register_forward_hook(
        lambda m, inputs, out: spread.append(float(inputs[0][:, -tokens:].std(-1).mean())))
    with torch.no_grad():
        for b in batches(data, indices, batch):
            total += float(net.loss(net(b), b)) * len(b["speed"])
    hook.remove()
    return {"l1": round(total / len(indices), 4), "radar_token_std": round(float(np.mean(spread)), 3)}


def probe_radar(ckpt: Path) -> dict:
    net, cfg = load_model(ckpt)
    if cfg["model"] != "mmfn-radar":
        raise CheckpointError(f"holds {cfg['model']}, not mmfn-radar", file=shown(ckpt))
    train, val = splits(cfg)
    gpt = net.transformers[-1]
    as_trained, batch = gpt.drop, cfg["train"]["batch"]
    pick = np.sort(np.random.default_rng(0).choice(len(train), min(len(val), len(train)), replace=False))
    result = {"checkpoint": shown(ckpt), "epoch": cfg.get("epoch"), "embd_pdrop": as_trained.p}
    for split, data, indices in (("train", train, pick), ("val", val, np.arange(len(val)))):
        gpt.drop = nn.Identity()
        plain = radar_loss(net, gpt, data, indices, batch)
        gpt.drop = RadarTokenDropout(as_trained.p, gpt.anchors[0] * gpt.anchors[1], seed=0)
        dropped = radar_loss(net, gpt, data, indices, batch)
        result[split] = {"samples": len(indices), "eval_mode": plain, "radar_token_dropout": dropped}
        print(f"{split:5s} ({len(indices)} samples): L1 {plain['l1']:.3f} in eval mode, {dropped['l1']:.3f} with the "
              f"dropout kept on the radar tokens; their per-token std {plain['radar_token_std']:.2f} vs "
              f"{dropped['radar_token_std']:.2f}")
    gpt.drop = as_trained
    return result


def probe_starts(ckpt: Path) -> dict:
    net, cfg = load_model(ckpt)
    gains = {c.MODEL: c.GAINS for c in ModelAgent.__subclasses__()}[cfg["model"]]
    if gains is None:
        raise CheckpointError(f"{cfg['model']} drives from its control outputs, not from waypoints", file=shown(ckpt))
    (train, val), (labels_train, labels_val) = splits(cfg), splits(cfg, names=("speed",))
    rng = np.random.default_rng(0)
    result = {"checkpoint": shown(ckpt), "model": cfg["model"], "brake_speed": gains.brake_speed}
    for split, data, labels in (("train", train, labels_train), ("val", val, labels_val)):
        lab = labels.get_batch(np.arange(len(labels)))
        still, label = lab["speed"].reshape(-1) < STILL, desired_speed(lab["waypoints"])
        result[split] = {}
        for group, mask in (("goes", still & (label >= GOES)), ("stays", still & (label < STAYS))):
            idx = np.flatnonzero(mask)
            idx = np.sort(rng.choice(idx, PER_GROUP, replace=False)) if len(idx) > PER_GROUP else idx
            with torch.no_grad():
                pred = np.concatenate([desired_speed(net(b)["waypoints"].numpy()) for b in batches(data, idx, 32)]
                                      or [np.zeros(0)])
            row = {"frames": int(mask.sum()), "measured": len(idx),
                   "label_desired_median": round(float(np.median(label[idx])), 3) if len(idx) else None,
                   "predicted_desired_median": round(float(np.median(pred)), 3) if len(idx) else None,
                   "share_not_braking": round(float(np.mean(pred >= gains.brake_speed)), 3) if len(idx) else None}
            result[split][group] = row
            print(f"{'/'.join(ckpt.parts[-2:]):20s} {split:5s} standstill, label {group:5s}: "
                  f"{row['frames']:5d} frames, "
                  f"label {row['label_desired_median']} m/s, predicted {row['predicted_desired_median']} m/s, "
                  f"{row['share_not_braking']} of {row['measured']} at or above brake_speed {gains.brake_speed}")
    return result


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("probe", choices=("radar", "starts"))
    ap.add_argument("--checkpoint", nargs="+", action="extend", default=[], metavar="DIR",
                    help="checkpoint folder(s); default: the Table II ones in ~/.cache/mmfn/table2/ckpt")
    ap.add_argument("--out", default=None, help="write the result here (default: probe_<probe>.json in "
                                               "benchmarks/results/table2 for the default checkpoints)")
    args = ap.parse_args()
    torch.set_num_threads(1)
    if args.checkpoint:
        ckpts = [Path(p) for p in args.checkpoint]
    elif args.probe == "radar":
        ckpts = [CKPTS / "mmfn" / "mmfn-radar"]
    else:
        ckpts = sorted(p.parent for p in CKPTS.glob("*/*/config.json") if p.parent.name != "cilrs")
    if not ckpts:
        print(f"error: no Table II checkpoint in {shown(CKPTS)} (python benchmarks/table2.py --stage train)",
              file=sys.stderr)
        return 2
    probe = probe_radar if args.probe == "radar" else probe_starts
    try:
        results = [probe(c) for c in ckpts]
    except MmfnError as err:
        print(f"error: {err}", file=sys.stderr)
        return 2
    out = Path(args.out) if args.out else None if args.checkpoint else OUT / f"probe_{args.probe}.json"
    if out is not None:
        out.parent.mkdir(parents=True, exist_ok=True)
        write_atomic(out, (json.dumps(results, indent=2) + "\n").encode())
    return 0

if __name__ == "__main__":
    sys.exit(main())
