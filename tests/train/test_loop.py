"""The training loop on real collected data: overfitting, determinism, resume, NaN stop, checkpoints."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time

import numpy as np
import pytest
import torch
from safetensors.torch import load_file

from mmfn.models import MODEL_NAMES, build_model, preprocess_config
from mmfn.train import checkpoint as ckpt
from mmfn.train.dataset import DrivingDataset, load_datasets
from mmfn.train.loop import TrainConfig, TrainingError, epoch_batches, train
from mmfnsim.errors import CheckpointError

QUIET = {"echo": lambda s: None, "show_progress": False}


def _cfg(data, out, **kw) -> TrainConfig:
    base = {"model": "transfuser", "epochs": 2, "batch": 4, "max_batches": 2, "threads": 1, "workers": 0,
            "val_fraction": 0.34}
    return TrainConfig(data=(str(data),), out=str(out), **{**base, **kw})


@pytest.mark.parametrize("name", MODEL_NAMES)
def test_one_batch_overfits(name, meadowvale):
    """A batch of 4 real samples: the loss falls below a tenth of its start within 300 AdamW steps."""
    torch.set_num_threads(2)
    train_ds, _ = load_datasets([meadowvale], preprocess_config(name, "cpu"), progress=False)
    model = build_model(name, "cpu", seed=0, dropout=0.0)
    batch = {k: torch.from_numpy(v) for k, v in train_ds.get_batch([0, 3, 6, 9]).items()}
    opt = torch.optim.AdamW(model.parameters(), lr=1e-3)
    losses = []
    for _ in range(300):
        loss = model.loss(model(batch), batch)
        losses.append(loss.item())
        if losses[-1] < 0.1 * losses[0]:
            break
        opt.zero_grad()
        loss.backward()
        opt.step()
    assert losses[-1] < 0.1 * losses[0], f"{name}: {losses[0]:.3f} -> {losses[-1]:.3f} after {len(losses)} steps"


def test_epoch_batches_cover_the_split_once():
    batches = epoch_batches(10, 4, seed=42, epoch=1)
    assert [len(b) for b in batches] == [4, 4]
    assert len(set(np.concatenate(batches))) == 8
    assert not np.array_equal(np.concatenate(batches), np.concatenate(epoch_batches(10, 4, 42, 2)))
    assert [len(b) for b in epoch_batches(3, 4, 42, 1)] == [3]      # a split smaller than one batch


def test_checkpoint_folder_and_same_seed_same_weights(meadowvale, tmp_path):
    a = train(_cfg(meadowvale, tmp_path / "a"), **QUIET)
    train(_cfg(meadowvale, tmp_path / "b"), **QUIET)
    wa, wb = (load_file(str(tmp_path / n / ckpt.WEIGHTS)) for n in ("a", "b"))
    assert wa.keys() == wb.keys() and all(torch.equal(wa[k], wb[k]) for k in wa)
    init = build_model("transfuser", "cpu").state_dict()
    assert any(not torch.equal(init[k], wa[k]) for k in wa if wa[k].is_floating_point())   # it did train
    config = json.loads((tmp_path / "a" / ckpt.CONFIG).read_text())
    assert config["model"] == "transfuser" and config["preset"] == "cpu" and config["epoch"] == a["best_epoch"]
    assert config["preprocess"]["image_size"] == 128 and config["preprocess"]["lidar"]["x_bins"] == 128
    assert config["dataset"]["train"]["datasets"][0]["index_sha256"]
    assert config["dataset"]["val"]["routes"] == 1 and config["dataset"]["train"]["routes"] == 2
    rows = (tmp_path / "a" / "log.csv").read_text().splitlines()
    assert rows[0] == "epoch,train_loss,val_loss,samples_per_s,lr,seconds,skipped_frames" and len(rows) == 3
    assert (tmp_path / "a" / "curves.png").read_bytes()[:4] == b"\x89PNG"
    model, _ = ckpt.load_model(tmp_path / "a", "transfuser", "cpu")
    assert all(torch.equal(model.state_dict()[k], wa[k]) for k in wa)


def test_checkpoint_refuses_another_model_or_preset(meadowvale, tmp_path):
    train(_cfg(meadowvale, tmp_path / "c", epochs=1, max_batches=1), **QUIET)
    with pytest.raises(CheckpointError, match="holds transfuser/cpu, not mmfn-image/cpu"):
        ckpt.load_model(tmp_path / "c", "mmfn-image")
    with pytest.raises(CheckpointError, match="not transfuser/paper"):
        ckpt.load_model(tmp_path / "c", "transfuser", "paper")
    config = json.loads((tmp_path / "c" / ckpt.CONFIG).read_text())
    (tmp_path / "c" / ckpt.CONFIG).write_text(json.dumps({**config, "model": "aim"}))
    with pytest.raises(CheckpointError, match="weights do not fit aim/cpu"):
        ckpt.load_model(tmp_path / "c")
    (tmp_path / "c" / ckpt.WEIGHTS).write_bytes(b"garbage")
    with pytest.raises(CheckpointError, match="unreadable weights"):
        ckpt.load_model(tmp_path / "c")
    with pytest.raises(CheckpointError, match="not found"):
        ckpt.load_model(tmp_path / "nowhere")
    with pytest.raises(TrainingError, match="already holds a checkpoint"):
        train(_cfg(meadowvale, tmp_path / "c"), **QUIET)


def _run(args: list[str], **kw) -> subprocess.Popen:
    env = {**os.environ, "OMP_NUM_THREADS": "1"}
    return subprocess.Popen([sys.executable, "-m", "mmfn.train", "--quiet", *args], env=env,
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, **kw)


def test_resume_after_kill_equals_uninterrupted(meadowvale, tmp_path):
    args = ["--model", "transfuser", "--data", str(meadowvale), "--epochs", "12", "--batch", "4", "--threads", "1",
            "--workers", "0", "--val-fraction", "0.34"]
    full = _run([*args, "--out", str(tmp_path / "full")])
    killed = _run([*args, "--out", str(tmp_path / "killed")])
    progress = tmp_path / "killed" / "state" / "progress.json"
    deadline = time.monotonic() + 120
    while killed.poll() is None and time.monotonic() < deadline:
        if progress.is_file() and json.loads(progress.read_text())["epoch"] >= 2:
            killed.send_signal(signal.SIGKILL)
            break
        time.sleep(0.02)
    killed.wait()
    assert killed.returncode == -signal.SIGKILL, "the run ended before it could be killed"
    done = json.loads(progress.read_text())["epoch"]
    assert done < 12
    resumed = _run([*args, "--out", str(tmp_path / "killed"), "--resume"])
    assert resumed.wait() == 0, resumed.stdout.read()
    assert full.wait() == 0, full.stdout.read()
    for name in (ckpt.WEIGHTS, "state/weights.safetensors", "state/optimizer.safetensors"):
        a, b = (load_file(str(tmp_path / run / name)) for run in ("full", "killed"))
        assert a.keys() == b.keys() and all(torch.equal(a[k], b[k]) for k in a), name
    log = (tmp_path / "killed" / "log.csv").read_text().splitlines()
    assert [r.split(",")[0] for r in log[1:]] == [str(e) for e in range(1, 13)]


def test_nan_loss_stops_and_keeps_the_last_good_checkpoint(meadowvale, tmp_path, monkeypatch):
    good = DrivingDataset.get_batch
    calls = {"n": 0}

    def poisoned(self, indices):
        batch = good(self, indices)
        calls["n"] += 1
        if calls["n"] > 4:                     # epoch 1: 2 training + 2 validation batches; then NaN labels
            batch["waypoints"] = np.full_like(batch["waypoints"], np.nan)
        return batch

    monkeypatch.setattr(DrivingDataset, "get_batch", poisoned)
    with pytest.raises(TrainingError, match=r"loss became nan at epoch 2, batch 1.*best checkpoint \(epoch 1\)"):
        train(_cfg(meadowvale, tmp_path / "n", epochs=3), **QUIET)
    model, config = ckpt.load_model(tmp_path / "n")
    assert config["epoch"] == 1 and all(torch.isfinite(p).all() for p in model.state_dict().values()
                                        if p.is_floating_point())


def test_transfuser_lidar_grid_goes_into_the_checkpoint(meadowvale, tmp_path):
    train(_cfg(meadowvale, tmp_path / "g", epochs=1, max_batches=1, lidar_grid="tf"), **QUIET)
    lidar = json.loads((tmp_path / "g" / ckpt.CONFIG).read_text())["preprocess"]["lidar"]
    assert lidar["x_range"] == [-32.0, 33.0] and lidar["y_range"] == [-32.0, 0.0] and lidar["x_bins"] == 128


def test_resume_with_other_settings_is_refused(meadowvale, tmp_path):
    train(_cfg(meadowvale, tmp_path / "r", epochs=1, max_batches=1), **QUIET)
    with pytest.raises(TrainingError, match="other settings.*lr"):
        train(_cfg(meadowvale, tmp_path / "r", epochs=2, max_batches=1, lr=1e-3, resume=True), **QUIET)


def test_corrupt_frame_is_skipped_and_logged(meadowvale, tmp_path):
    import shutil

    data = tmp_path / "data"
    shutil.copytree(meadowvale, data, ignore=shutil.ignore_patterns(".cache"))
    rgb = sorted(data.glob("*/*/rgb/0004.png"))[0]
    rgb.write_bytes(rgb.read_bytes()[:100])
    summary = train(_cfg(data, tmp_path / "k", epochs=1, max_batches=1), **QUIET)
    assert summary["skipped_frames"] == 1
    assert (tmp_path / "k" / "log.csv").read_text().splitlines()[1].endswith(",1")
