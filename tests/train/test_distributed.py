"""torchrun with two gloo processes trains the same weights as one process with the same global batch."""

from __future__ import annotations

import os
import subprocess
import sys

import torch
from safetensors.torch import load_file

from mmfn.models import build_model


def _train(launcher: list[str], data, out, timeout=240) -> None:
    args = ["--model", "transfuser", "--data", str(data), "--out", str(out), "--epochs", "2", "--batch", "8",
            "--lr", "1e-3", "--dropout", "0", "--threads", "1", "--workers", "0", "--val-fraction", "0.34", "--quiet"]
    env = {**os.environ, "OMP_NUM_THREADS": "1"}
    proc = subprocess.run([*launcher, "-m", "mmfn.train", *args], env=env, capture_output=True, text=True,
                          timeout=timeout)
    assert proc.returncode == 0, proc.stdout[-2000:] + proc.stderr[-3000:]


def test_gloo_ddp_equals_single_process(meadowvale, tmp_path):
    _train([sys.executable], meadowvale, tmp_path / "one")
    _train([sys.executable, "-m", "torch.distributed.run", "--standalone", "--nproc-per-node", "2"], meadowvale,
           tmp_path / "two")
    one, two = (load_file(str(tmp_path / n / "state" / "weights.safetensors")) for n in ("one", "two"))
    assert one.keys() == two.keys()
    init = build_model("transfuser", "cpu", seed=42).state_dict()      # mmfn-train seeds torch with 42
    moved = 0
    for k in one:
        if one[k].is_floating_point():
            # AdamW's first steps move a weight by about lr (1e-3) whatever the gradient's size, so where a
            # gradient is ~1e-8 (e.g. attention key biases) float noise shows as up to ~1e-5
            torch.testing.assert_close(two[k], one[k], rtol=1e-4, atol=1e-4, msg=k)
            moved += not torch.allclose(one[k], init[k], atol=1e-4)
        else:
            assert torch.equal(one[k], two[k]), k        # num_batches_tracked: both saw the same steps
    assert moved > len(one) // 4                         # the weights moved away from their initialisation


def test_batch_must_divide_among_processes(meadowvale, tmp_path):
    env = {**os.environ, "OMP_NUM_THREADS": "1"}
    proc = subprocess.run([sys.executable, "-m", "torch.distributed.run", "--standalone", "--nproc-per-node", "2",
                           "-m", "mmfn.train", "--model", "aim", "--data", str(meadowvale), "--out",
                           str(tmp_path / "x"), "--batch", "3", "--quiet"], env=env, capture_output=True,
                          text=True, timeout=120)
    assert proc.returncode != 0 and "error: --batch 3 does not divide among 2 processes" in proc.stderr
