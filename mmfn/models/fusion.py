"""The one multi-scale fusion backbone (spec §4.1 ``Encoder.forward``, §4.3) with the waypoint head.

Branches: image ResNet, LiDAR ResNet and an optional map branch (a raster ResNet with stem for MMFN-Image,
or VectorNet injected at the layer-1 resolution and then layers 2-4 of a ResNet for MMFN-VectorNet /
-Radar). After layer 1..4 of every branch its map is pooled to the anchor grid, fused by that scale's GPT,
upsampled back (bilinear) and added residually. An optional radar GAT joins only the last scale's GPT as an
extra modality. The global-average-pooled branch features (and the radar's) are summed and decoded into
waypoints. TransFuser is this backbone without a map branch.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import asdict

import torch
import torch.nn.functional as F
from torch import Tensor, nn

from mmfn.models.errors import ModelError
from mmfn.models.gat import RadarGAT
from mmfn.models.gpt import GPT
from mmfn.models.heads import WaypointHead, waypoint_l1
from mmfn.models.inputs import RGBNormalize, lidar_to_float, map_to_float
from mmfn.models.presets import FusionConfig, ResNetConfig
from mmfn.models.resnet import IMAGENET_WIDTHS, RESNET18_BLOCKS, RESNET34_BLOCKS, ResNet
from mmfn.models.vectornet import VectorNet


def build_resnet(cfg: ResNetConfig, first_stage: int = 1) -> ResNet:
    return ResNet(cfg.blocks, cfg.widths, cfg.in_channels, first_stage=first_stage)


def torchvision_arch(cfg: ResNetConfig) -> str | None:
    """"resnet18" / "resnet34" when an ImageNet file of that name fits the configuration (3-channel stem)."""
    if cfg.widths != IMAGENET_WIDTHS or cfg.in_channels != 3:
        return None
    return {RESNET18_BLOCKS: "resnet18", RESNET34_BLOCKS: "resnet34"}.get(tuple(cfg.blocks))


class ResNetBranch(nn.Module):
    """One input tensor, converted to float, through a ResNet: :meth:`enter` = stem + layer1."""

    def __init__(self, key: str, cfg: ResNetConfig, convert: Callable[[Tensor], Tensor]):
        super().__init__()
        self.inputs = (key,)
        self.arch = torchvision_arch(cfg)
        self.convert = convert
        self.net = build_resnet(cfg)

    def enter(self, batch: dict[str, Tensor]) -> Tensor:
        return self.net.layer1(self.net.stem(self.convert(batch[self.inputs[0]])))

    def stage(self, index: int, x: Tensor) -> Tensor:
        return self.net.stage(index)(x)


class VectorMapBranch(nn.Module):
    """VectorNet's (C, H, W) map stands in for stem + layer1; then layers 2-4 of ``net`` (built without stem)."""

    inputs = ("lanes", "lane_count")

    def __init__(self, vectornet: VectorNet, cfg: ResNetConfig):
        super().__init__()
        self.arch = torchvision_arch(cfg)
        self.vectornet = vectornet
        self.net = build_resnet(cfg, first_stage=2)

    def enter(self, batch: dict[str, Tensor]) -> Tensor:
        return self.vectornet(batch["lanes"], batch["lane_count"])

    def stage(self, index: int, x: Tensor) -> Tensor:
        return self.net.stage(index)(x)


class FusionModel(nn.Module):
    """batch -> {"waypoints": (B, pred_len, 2)}; reads :attr:`inputs`, trained on :attr:`labels`."""

    labels = ("waypoints",)

    def __init__(self, cfg: FusionConfig):
        super().__init__()
        self.config = cfg
        widths = cfg.image.widths
        self.image = ResNetBranch("rgb", cfg.image, RGBNormalize())
        self.lidar = ResNetBranch("lidar", cfg.lidar, lidar_to_float)
        self.map = self._map_branch(cfg)
        if cfg.lidar.widths != widths or (cfg.map_resnet is not None and cfg.map_resnet.widths != widths):
            raise ModelError(f"fusion branches need the same stage widths, got image {widths}, lidar "
                             f"{cfg.lidar.widths}, map {cfg.map_resnet and cfg.map_resnet.widths}")
        anchors = tuple(cfg.gpt.anchors)
        self.radar = None
        if cfg.radar is not None:
            if tuple(cfg.radar.out_shape) != (widths[3], *anchors):
                raise ModelError(f"radar GAT output {cfg.radar.out_shape} must be (C4, *anchors) = "
                                 f"{(widths[3], *anchors)}")
            self.radar = RadarGAT(**asdict(cfg.radar))
        n_mod = len(self.branches)
        g = cfg.gpt
        self.transformers = nn.ModuleList(
            GPT(widths[s], n_mod + (s == 3 and self.radar is not None), anchors, g.n_layer, g.n_head, g.block_exp,
                g.embd_pdrop, g.attn_pdrop, g.resid_pdrop)
            for s in range(4))
        self.head = WaypointHead(widths[3], cfg.head.mlp_dims, cfg.head.pred_len)
        self.inputs = (tuple(k for b in self.branches for k in b.inputs)
                       + (("radar", "radar_adj") if self.radar is not None else ()) + ("speed", "target_point"))

    @staticmethod
    def _map_branch(cfg: FusionConfig) -> nn.Module | None:
        if cfg.map_branch == "none":
            return None
        if cfg.map_resnet is None:
            raise ModelError(f"map branch {cfg.map_branch!r} needs map_resnet")
        if cfg.map_branch == "raster":
            return ResNetBranch("map", cfg.map_resnet, map_to_float)
        if cfg.map_branch == "vector":
            if cfg.vectornet is None or cfg.vectornet.out_shape[0] != cfg.map_resnet.widths[0]:
                raise ModelError(f"vector map branch needs a VectorNet with {cfg.map_resnet.widths[0]} output "
                                 f"channels (the ResNet's layer-1 width), got {cfg.vectornet}")
            return VectorMapBranch(VectorNet(**asdict(cfg.vectornet)), cfg.map_resnet)
        raise ModelError(f"unknown map branch {cfg.map_branch!r} (known: none, raster, vector)")

    @property
    def branches(self) -> list[nn.Module]:
        return [b for b in (self.image, self.lidar, self.map) if b is not None]

    def pretrained_backbones(self) -> dict[str, tuple[str, ResNet]]:
        """Branch name -> (torchvision file name, ResNet) for the ImageNet-initialised branches (spec §4.3).

        The image and map ResNets; the LiDAR ResNet is trained from scratch (TransFuser / MMFN).
        """
        named = {"image": self.image, "map": self.map}
        return {k: (b.arch, b.net) for k, b in named.items() if b is not None and b.arch is not None}

    def _upsample(self, fused: Tensor, like: Tensor) -> Tensor:
        if fused.shape[-2:] == like.shape[-2:]:
            return fused
        return F.interpolate(fused, size=like.shape[-2:], mode="bilinear", align_corners=self.config.align_corners)

    def encode(self, batch: dict[str, Tensor]) -> Tensor:
        """The fused feature (B, C4): sum of the global-average-pooled branch (and radar) maps."""
        speed = batch["speed"].to(torch.float32)
        anchors = tuple(self.config.gpt.anchors)
        branches = self.branches
        feats = [b.enter(batch) for b in branches]
        radar = None if self.radar is None else self.radar(batch["radar"], batch["radar_adj"])
        for s, gpt in enumerate(self.transformers):
            if s:
                feats = [b.stage(s + 1, f) for b, f in zip(branches, feats)]
            tokens = [F.adaptive_avg_pool2d(f, anchors) for f in feats]
            if gpt.n_modalities > len(feats):
                tokens.append(radar)
            fused = gpt(tokens, speed)
            feats = [f + self._upsample(g, f) for f, g in zip(feats, fused)]
            if gpt.n_modalities > len(feats):
                radar = radar + fused[-1]
        pooled = [f.mean((2, 3)) for f in feats] + ([] if radar is None else [radar.mean((2, 3))])
        return torch.stack(pooled, 0).sum(0)

    def forward(self, batch: dict[str, Tensor]) -> dict[str, Tensor]:
        return {"waypoints": self.head(self.encode(batch), batch["target_point"].to(torch.float32))}

    def loss(self, out: dict[str, Tensor], batch: dict[str, Tensor]) -> Tensor:
        return waypoint_l1(out, batch)
