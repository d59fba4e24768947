"""Why MMFN-Radar's validation L1 stays at its epoch-1 value: the 4-modal GPT's embedding dropout.

The radar GAT ends in a log-softmax, so its tokens carry a large common offset (about -5 at the cpu
preset).  The GPT's embedding dropout zeroes 10 % of each token's values and scales the rest by
1/0.9, which on such an offset more than doubles the tokens' spread; the pre-LN blocks normalise by
that spread, so at test time, without dropout, the radar tokens enter 2-3x as large as in training.
This script measures it on a trained checkpoint, without retraining: the L1 loss in eval mode (the
number training reports) beside the same network with the dropout kept on the radar tokens alone
(seeded), and the radar tokens' per-token spread at the first block's input in both cases.

    python benchmarks/table2_radar_probe.py [--checkpoint DIR] [--samples N]
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np
import torch
from torch import nn

from mmfn.models.registry import preprocess_config
from mmfn.train.checkpoint import load_model
from mmfn.train.dataset import load_datasets

ROOT = Path(__file__).resolve().parents[1]
DEFAULT_CKPT = Path.home() / ".cache" / "mmfn" / "table2" / "ckpt" / "mmfn" / "mmfn-radar"
OUT = ROOT / "benchmarks" / "results" / "table2" / "radar_probe.json"


class RadarTokenDropout(nn.Module):
    """The GPT's embedding dropout applied to the last modality's tokens only, from its own generator."""

    def __init__(self, p: float, tokens: int, seed: int):
        super().__init__()
        self.p, self.tokens, self.gen = p, tokens, torch.Generator().manual_seed(seed)

    def forward(self, x):
        keep = torch.rand(x[:, -self.tokens:].shape, generator=self.gen) >= self.p
        return torch.cat([x[:, :-self.tokens], x[:, -self.tokens:] * keep / (1 - self.p)], 1)


def measure(net, gpt, data, indices: np.ndarray, batch: int) -> dict:
    """Mean L1 loss over the samples ``indices`` of ``data`` and the radar tokens' mean per-token std at the
    first block's input."""
    spread = []
    hook = gpt.blocks[0].ln1.register_forward_hook(
        lambda m, inputs, out: spread.append(float(inputs[0][:, -tokens:].std(-1).mean())))
    tokens = gpt.anchors[0] * gpt.anchors[1]
    total = 0.0
    with torch.no_grad():
        for i in range(0, len(indices), batch):
            b = {k: torch.as_tensor(v) for k, v in data.get_batch(indices[i:i + batch]).items()}
            total += float(net.loss(net(b), b)) * len(b["speed"])
    hook.remove()
    return {"l1": round(total / len(indices), 4), "radar_token_std": round(float(np.mean(spread)), 3)}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--checkpoint", default=str(DEFAULT_CKPT))
    ap.add_argument("--samples", type=int, default=1005, help="training samples measured (the validation split: all)")
    args = ap.parse_args()
    torch.set_num_threads(1)
    net, cfg = load_model(args.checkpoint, model="mmfn-radar")
    train_cfg = cfg["train"]
    train, val = load_datasets(train_cfg["data"], preprocess_config("mmfn-radar", cfg["preset"]),
                               val_fraction=train_cfg["val_fraction"], seed=train_cfg["seed"], names=cfg["inputs"],
                               progress=False)
    pick = np.sort(np.random.default_rng(0).choice(len(train), min(args.samples, len(train)), replace=False))
    gpt = net.transformers[-1]
    as_trained = gpt.drop
    result = {"checkpoint": args.checkpoint.replace(str(Path.home()), "~"), "epoch": cfg.get("epoch"), "embd_pdrop": as_trained.p}
    for split, data, indices in (("train", train, pick), ("val", val, np.arange(len(val)))):
        gpt.drop = nn.Identity()
        plain = measure(net, gpt, data, indices, train_cfg["batch"])
        gpt.drop = RadarTokenDropout(as_trained.p, gpt.anchors[0] * gpt.anchors[1], seed=0)
        dropped = measure(net, gpt, data, indices, train_cfg["batch"])
        result[split] = {"samples": len(indices), "eval_mode": plain, "radar_token_dropout": dropped}
        print(f"{split:5s} ({len(indices)} samples): L1 {plain['l1']:.3f} in eval mode, {dropped['l1']:.3f} with the "
              f"dropout kept on the radar tokens; their per-token std {plain['radar_token_std']:.2f} vs "
              f"{dropped['radar_token_std']:.2f}")
    gpt.drop = as_trained
    OUT.parent.mkdir(parents=True, exist_ok=True)
    OUT.write_text(json.dumps(result, indent=2) + "\n")


if __name__ == "__main__":
    main()
