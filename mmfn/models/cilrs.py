"""CILRS (spec §4.6; TransFuser cvpr2021 cilrs/model.py): conditional imitation with speed input and prediction.

c = ResNet(ImageNet-normalised camera) + MLP(1 -> hidden -> C)(speed). The speed head MLP(C -> hidden ->
hidden -> 1) reads this speed-augmented c (TransFuser adds the speed embedding in place, so its ``vel_out(c)``
sees it too). Six command branches MLP(C -> hidden -> hidden -> 3) + Sigmoid; the branch of ``command - 1``
is selected by a one-hot mask as TransFuser does (a command outside 1..6 selects none: all three zero).

Outputs, in the units of the labels they are trained against (the expert's measurements, as TransFuser):
steer = 2*s - 1 in [-1, 1], throttle = t * max_throttle in [0, 0.75], brake = b in [0, 1], speed (m/s).
The loss is 0.05 * L1(speed, input speed) + L1(steer) + L1(throttle) + L1(brake); the driving agent uses
the outputs as they are (then brake < 0.05 -> 0 and throttle > brake -> brake 0, spec §4.6).
"""

from __future__ import annotations

import torch
import torch.nn.functional as F
from torch import Tensor, nn

from mmfn.models.fusion import build_resnet, torchvision_arch
from mmfn.models.inputs import RGBNormalize
from mmfn.models.presets import CILRSConfig
from mmfn.models.resnet import ResNet


def _mlp(*dims: int) -> nn.Sequential:
    layers: list[nn.Module] = []
    for d_in, d_out in zip(dims[:-1], dims[1:]):
        layers += [nn.Linear(d_in, d_out), nn.ReLU()]
    return nn.Sequential(*layers[:-1])


class CILRS(nn.Module):
    """batch -> {"steer", "throttle", "brake", "speed"}, each (B,)."""

    inputs = ("rgb", "speed", "command")
    labels = ("steer", "throttle", "brake", "speed")

    def __init__(self, cfg: CILRSConfig):
        super().__init__()
        self.config = cfg
        c, h = cfg.image.widths[-1], cfg.hidden
        self.normalize = RGBNormalize()
        self.image = build_resnet(cfg.image)
        self.vel_in = _mlp(1, h, c)
        self.vel_out = _mlp(c, h, h, 1)
        self.branches = nn.ModuleList(nn.Sequential(*_mlp(c, h, h, 3), nn.Sigmoid()) for _ in range(cfg.n_branches))

    def pretrained_backbones(self) -> dict[str, tuple[str, ResNet]]:
        arch = torchvision_arch(self.config.image)
        return {} if arch is None else {"image": (arch, self.image)}

    def forward(self, batch: dict[str, Tensor]) -> dict[str, Tensor]:
        speed = batch["speed"].to(torch.float32)
        c = self.image(self.normalize(batch["rgb"])) + self.vel_in(speed.view(-1, 1))
        controls = torch.stack([branch(c) for branch in self.branches], 1)  # (B, n_branches, 3)
        index = torch.arange(len(self.branches), device=c.device)
        selected = (index[None, :] == (batch["command"].view(-1, 1) - 1)).to(c.dtype)
        s, t, b = (controls * selected.unsqueeze(-1)).sum(1).unbind(-1)
        return {"steer": 2.0 * s - 1.0, "throttle": t * self.config.max_throttle, "brake": b,
                "speed": self.vel_out(c).squeeze(-1)}

    def loss(self, out: dict[str, Tensor], batch: dict[str, Tensor]) -> Tensor:
        terms = [self.config.speed_weight * F.l1_loss(out["speed"], batch["speed"].to(out["speed"].dtype))]
        terms += [F.l1_loss(out[k], batch[k].to(out[k].dtype)) for k in ("steer", "throttle", "brake")]
        return torch.stack(terms).sum()
