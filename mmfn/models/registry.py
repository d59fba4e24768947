"""Model names -> classes, presets and declared inputs; ``build_model`` and friends.

Overrides replace fields of the model's configuration dataclass by name (e.g. ``align_corners=False``),
and ``dropout`` sets every dropout probability of the model (tests and DDP equality use 0.0).
"""

from __future__ import annotations

from dataclasses import fields, is_dataclass, replace
from typing import Any

import torch
from torch import nn

from mmfn.models.aim import AIM
from mmfn.models.cilrs import CILRS
from mmfn.models.errors import ModelError
from mmfn.models.fusion import FusionModel
from mmfn.models.inputs import sensors_of
from mmfn.models.presets import PRESETS

MODEL_NAMES = ("mmfn-image", "mmfn-vectornet", "mmfn-radar", "transfuser", "aim", "cilrs")
PRESET_NAMES = tuple(PRESETS)
_CLASSES = {"mmfn-image": FusionModel, "mmfn-vectornet": FusionModel, "mmfn-radar": FusionModel,
            "transfuser": FusionModel, "aim": AIM, "cilrs": CILRS}
_DROPOUT_FIELDS = ("embd_pdrop", "attn_pdrop", "resid_pdrop", "dropout")


def _check(name: str, preset: str) -> None:
    if name not in MODEL_NAMES:
        raise ModelError(f"unknown model {name!r}", hint=f"known: {', '.join(MODEL_NAMES)}")
    if preset not in PRESET_NAMES:
        raise ModelError(f"unknown preset {preset!r}", hint=f"known: {', '.join(PRESET_NAMES)}")


def _set_dropout(cfg: Any, p: float) -> Any:
    """``cfg`` with every dropout field of it and its nested configurations set to ``p``."""
    changes = {}
    for f in fields(cfg):
        value = getattr(cfg, f.name)
        if f.name in _DROPOUT_FIELDS:
            changes[f.name] = p
        elif is_dataclass(value):
            changes[f.name] = _set_dropout(value, p)
    return replace(cfg, **changes)


def model_config(name: str, preset: str, **overrides: Any) -> Any:
    """The frozen configuration dataclass of ``name`` in ``preset``, with ``overrides`` applied."""
    _check(name, preset)
    cfg = getattr(PRESETS[preset], name.replace("-", "_"))
    if "dropout" in overrides:
        cfg = _set_dropout(cfg, float(overrides.pop("dropout")))
    known = {f.name for f in fields(cfg)}
    unknown = sorted(set(overrides) - known)
    if unknown:
        raise ModelError(f"unknown override(s) {unknown} for {name!r}",
                         hint=f"known: dropout, {', '.join(sorted(known))}")
    return replace(cfg, **overrides)


def build_model(name: str, preset: str, *, seed: int | None = None, **overrides: Any) -> nn.Module:
    """A freshly initialised model; ``seed`` makes the initialisation reproducible without touching the
    global torch RNG state. The model has ``inputs``, ``labels``, ``config``, ``forward(batch)``, ``loss``."""
    cfg = model_config(name, preset, **overrides)
    if seed is None:
        return _CLASSES[name](cfg)
    with torch.random.fork_rng(devices=[]):
        torch.manual_seed(seed)
        return _CLASSES[name](cfg)


def model_info(name: str, preset: str) -> dict[str, Any]:
    """{"params": trainable parameter count, "inputs": [...], "sensors": [...]} (built on the meta device)."""
    _check(name, preset)
    with torch.device("meta"):
        model = build_model(name, preset)
    params = sum(p.numel() for p in model.parameters() if p.requires_grad)
    return {"params": params, "inputs": list(model.inputs), "sensors": list(sensors_of(model.inputs))}


def preprocess_config(name: str, preset: str):
    """The preprocessing configuration (mmfn.preprocess.config) the model of ``preset`` is trained on.

    All six models of a preset share it (the MMFN benchmark TransFuser / AIM / CILRS train on MMFN's samples).
    """
    _check(name, preset)
    from mmfn.preprocess.config import CPU, PAPER

    return {"paper": PAPER, "cpu": CPU}[preset]
