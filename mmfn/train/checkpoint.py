"""The checkpoint folder: best weights, a self-describing config, the resume state.

```
CKPT_DIR/model.safetensors   best weights (by validation loss); safetensors, nothing is unpickled
CKPT_DIR/config.json         model, preset, overrides, every preprocessing constant, dataset hash, code version,
                             epoch and validation loss of the best weights, the training settings
CKPT_DIR/log.csv, curves.png one row per epoch; train / validation loss against epoch
CKPT_DIR/state/              what --resume needs: the last epoch's weights, AdamW moments, progress
```

:func:`load_model` rebuilds the network from ``config.json`` alone and refuses a checkpoint of
another model or preset with a one-line :class:`CheckpointError`.  Every file is written to a
temporary name and renamed; ``state/`` is replaced as a whole (``state.tmp`` -> ``state``).
"""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import torch
from safetensors import SafetensorError
from safetensors.torch import load_file, save_file

from mmfn.data.formats import json_bytes, write_atomic
from mmfnsim.errors import CheckpointError

__all__ = ["CONFIG", "FORMAT", "WEIGHTS", "load_model", "load_state", "read_config", "save_best", "save_state",
           "state_exists"]

FORMAT = "mmfn-checkpoint/1"
WEIGHTS = "model.safetensors"
CONFIG = "config.json"
STATE = "state"


def _save_tensors(tensors: dict[str, torch.Tensor], path: Path, metadata: dict[str, str] | None = None) -> None:
    tmp = path.with_name(f".{path.name}.tmp")
    save_file({k: v.detach().cpu().contiguous() for k, v in tensors.items()}, str(tmp), metadata=metadata)
    tmp.replace(path)


def _load_tensors(path: Path) -> dict[str, torch.Tensor]:
    if not path.is_file():
        raise CheckpointError("missing file", file=str(path))
    try:
        return load_file(str(path))
    except (SafetensorError, OSError, ValueError) as err:
        raise CheckpointError(f"unreadable weights ({err})", file=str(path)) from None


def _plain_state(model: torch.nn.Module) -> dict[str, torch.Tensor]:
    """The state dict of the bare network (under DistributedDataParallel: its ``module``)."""
    return getattr(model, "module", model).state_dict()


def save_best(ckpt_dir: str | Path, model: torch.nn.Module, config: dict) -> None:
    """Write the best weights, then ``config.json`` (which names their epoch)."""
    ckpt_dir = Path(ckpt_dir)
    ckpt_dir.mkdir(parents=True, exist_ok=True)
    _save_tensors(_plain_state(model), ckpt_dir / WEIGHTS, {"format": FORMAT, "epoch": str(config.get("epoch"))})
    write_atomic(ckpt_dir / CONFIG, json_bytes({"format": FORMAT, **config}))


def read_config(ckpt_dir: str | Path) -> dict:
    path = Path(ckpt_dir) / CONFIG
    if not Path(ckpt_dir).is_dir():
        raise CheckpointError("checkpoint folder not found", file=str(ckpt_dir))
    try:
        config = json.loads(path.read_text())
    except FileNotFoundError:
        raise CheckpointError("not an mmfn-train checkpoint (no config.json)", file=str(ckpt_dir)) from None
    except (OSError, json.JSONDecodeError) as err:
        raise CheckpointError(f"unreadable config ({err})", file=str(path)) from None
    if not isinstance(config, dict) or config.get("format") != FORMAT:
        raise CheckpointError(f"not an {FORMAT} config", file=str(path))
    return config


def load_model(ckpt_dir: str | Path, model: str | None = None, preset: str | None = None,
               weights: str = WEIGHTS) -> tuple[torch.nn.Module, dict]:
    """(network in eval mode, config) from a checkpoint folder; ``model``/``preset`` must match when given."""
    from mmfn.models import build_model

    config = read_config(ckpt_dir)
    have = f"{config.get('model')}/{config.get('preset')}"
    if (model is not None and config.get("model") != model) or (preset is not None and config.get("preset") != preset):
        want = f"{model or config.get('model')}/{preset or config.get('preset')}"
        raise CheckpointError(f"the checkpoint holds {have}, not {want}", file=str(ckpt_dir))
    net = build_model(config["model"], config["preset"], **config.get("overrides", {}))
    load_weights(net, Path(ckpt_dir) / weights, have)
    return net.eval(), config


def load_weights(net: torch.nn.Module, path: Path, what: str) -> None:
    tensors = _load_tensors(path)
    own = net.state_dict()
    missing = sorted(set(own) - set(tensors))
    extra = sorted(set(tensors) - set(own))
    shapes = sorted(k for k in set(own) & set(tensors) if own[k].shape != tensors[k].shape)
    if missing or extra or shapes:
        first = (missing or extra or shapes)[0]
        raise CheckpointError(f"weights do not fit {what}: {len(missing)} missing, {len(extra)} unexpected, "
                              f"{len(shapes)} of another shape (first: {first})", file=str(path))
    net.load_state_dict(tensors)


# -- resume state --------------------------------------------------------------------------------
def _optimizer_tensors(opt: torch.optim.Optimizer) -> tuple[dict[str, torch.Tensor], dict]:
    sd = opt.state_dict()
    tensors = {f"{i}.{k}": (v if torch.is_tensor(v) else torch.tensor(v))
               for i, st in sd["state"].items() for k, v in st.items()}
    return tensors, {"param_groups": sd["param_groups"]}


def save_state(ckpt_dir: str | Path, model: torch.nn.Module, opt: torch.optim.Optimizer, progress: dict) -> None:
    """The resume state after a finished epoch: written into ``state.tmp`` and swapped in whole."""
    ckpt_dir = Path(ckpt_dir)
    tmp, final, old = ckpt_dir / f"{STATE}.tmp", ckpt_dir / STATE, ckpt_dir / f"{STATE}.old"
    shutil.rmtree(tmp, ignore_errors=True)
    tmp.mkdir(parents=True)
    _save_tensors(_plain_state(model), tmp / "weights.safetensors")
    opt_tensors, opt_meta = _optimizer_tensors(opt)
    _save_tensors(opt_tensors, tmp / "optimizer.safetensors")
    write_atomic(tmp / "progress.json", json_bytes({**progress, "optimizer": opt_meta}))
    if final.exists():
        shutil.rmtree(old, ignore_errors=True)
        final.rename(old)
    tmp.rename(final)
    shutil.rmtree(old, ignore_errors=True)


def state_exists(ckpt_dir: str | Path) -> bool:
    return any((Path(ckpt_dir) / name / "progress.json").is_file() for name in (STATE, f"{STATE}.old"))


def load_state(ckpt_dir: str | Path, model: torch.nn.Module, opt: torch.optim.Optimizer) -> dict:
    """Restore weights and AdamW moments in place; returns the progress record."""
    ckpt_dir = Path(ckpt_dir)
    folder = next((ckpt_dir / n for n in (STATE, f"{STATE}.old") if (ckpt_dir / n / "progress.json").is_file()),
                  None)
    if folder is None:
        raise CheckpointError("nothing to resume (no state/ folder)", file=str(ckpt_dir))
    try:
        progress = json.loads((folder / "progress.json").read_text())
    except (OSError, json.JSONDecodeError) as err:
        raise CheckpointError(f"unreadable resume state ({err})", file=str(folder)) from None
    load_weights(getattr(model, "module", model), folder / "weights.safetensors", "this model")
    tensors = _load_tensors(folder / "optimizer.safetensors")
    state: dict[int, dict] = {}
    for key, value in tensors.items():
        i, name = key.split(".", 1)
        state.setdefault(int(i), {})[name] = value
    try:
        opt.load_state_dict({"state": state, "param_groups": progress.pop("optimizer")["param_groups"]})
    except (KeyError, ValueError) as err:
        raise CheckpointError(f"optimizer state does not fit ({err})", file=str(folder)) from None
    return progress
