"""AIM (spec §4.6; TransFuser cvpr2021 aim/): camera ResNet -> MLP -> GRU(concat[x, target]) -> waypoints."""

from __future__ import annotations

import torch
from torch import Tensor, nn

from mmfn.models.fusion import build_resnet, torchvision_arch
from mmfn.models.heads import WaypointHead, waypoint_l1
from mmfn.models.inputs import RGBNormalize
from mmfn.models.presets import AIMConfig
from mmfn.models.resnet import ResNet


class AIM(nn.Module):
    """batch -> {"waypoints": (B, pred_len, 2)}; ImageNet-normalised camera through a ResNet (fc removed)."""

    inputs = ("rgb", "target_point")
    labels = ("waypoints",)

    def __init__(self, cfg: AIMConfig):
        super().__init__()
        self.config = cfg
        self.normalize = RGBNormalize()
        self.image = build_resnet(cfg.image)
        self.head = WaypointHead(cfg.image.widths[-1], cfg.head.mlp_dims, cfg.head.pred_len, concat_target=True)

    def pretrained_backbones(self) -> dict[str, tuple[str, ResNet]]:
        arch = torchvision_arch(self.config.image)
        return {} if arch is None else {"image": (arch, self.image)}

    def forward(self, batch: dict[str, Tensor]) -> dict[str, Tensor]:
        feature = self.image(self.normalize(batch["rgb"]))
        return {"waypoints": self.head(feature, batch["target_point"].to(torch.float32))}

    def loss(self, out: dict[str, Tensor], batch: dict[str, Tensor]) -> Tensor:
        return waypoint_l1(out, batch)
