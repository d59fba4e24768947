"""Frozen model configurations and the two presets: ``paper`` (the spec's exact sizes) and ``cpu``.

``paper``: 256 px inputs, 256 x 256 LiDAR bins, ResNet-34 / ResNet-18 at widths 64-512, 8 transformer
layers per scale on an 8 x 8 anchor grid, VectorNet hidden 64. Its parameter counts equal mmfn-spec
4.8, except that MMFN-VectorNet / -Radar do not build the map ResNet's stem and layer 1 (231,488
parameters MMFN builds but never uses: VectorNet's output enters at the layer-1 resolution).

``cpu`` keeps every model's topology (the same branches, the same four fusion scales, the same heads)
at 128 px inputs / 128 x 128 LiDAR bins with narrower ResNets (widths 16-128, one BasicBlock per stage),
one transformer layer per scale on a 4 x 4 anchor grid, VectorNet hidden 32 and a narrower waypoint
MLP, sized so that the whole Table II protocol fits a 2-core machine (docs/training.md, "The two presets").
"""

from __future__ import annotations

from dataclasses import dataclass, replace

from mmfn.models.resnet import IMAGENET_WIDTHS, RESNET18_BLOCKS, RESNET34_BLOCKS


@dataclass(frozen=True)
class ResNetConfig:
    blocks: tuple[int, int, int, int]
    widths: tuple[int, int, int, int] = IMAGENET_WIDTHS
    in_channels: int = 3


@dataclass(frozen=True)
class GPTConfig:
    n_layer: int = 8  # TransFuser / MMFN GlobalConfig
    n_head: int = 4
    block_exp: int = 4
    anchors: tuple[int, int] = (8, 8)  # vert_anchors, horz_anchors
    embd_pdrop: float = 0.1
    attn_pdrop: float = 0.1
    resid_pdrop: float = 0.1


@dataclass(frozen=True)
class HeadConfig:
    mlp_dims: tuple[int, ...] = (256, 128, 64)  # TransFuser join 512->256->128->64; GRU hidden = last
    pred_len: int = 4  # GlobalConfig pred_len


@dataclass(frozen=True)
class VectorNetConfig:
    lane_channels: int = 7  # MMFN VectornetEncoder(7, 64, 3, 64, 2, 128)
    hidden: int = 64
    subgraph_layers: int = 3
    pos_dim: int = 64
    heads: int = 2
    fusion_dim: int = 128
    out_shape: tuple[int, int, int] = (64, 64, 64)  # the ResNet-34 layer-1 map of a 256 px raster


@dataclass(frozen=True)
class GATConfig:
    n_feat: int = 5  # radar columns [depth, altitude, azimuth, velocity, is_front]
    n_nodes: int = 81  # radar points (spec §3.2)
    n_hidden: int = 81  # MMFN GlobalConfig hidden
    n_heads: int = 2  # nb_heads
    alpha: float = 0.2
    dropout: float = 0.1  # MMFN passes attn_pdrop
    mlp_dim: int = 256  # mlp_1 output; mlp_2 output = C*h*w / mlp_dim (128 in MMFN)
    out_shape: tuple[int, int, int] = (512, 8, 8)


@dataclass(frozen=True)
class FusionConfig:
    """The multi-scale fusion backbone (TransFuser, MMFN-Image / -VectorNet / -Radar) + waypoint head.

    ``map_branch``: "none" (TransFuser), "raster" (MMFN-Image: ``map_resnet`` with stem), "vector"
    (MMFN-VectorNet / -Radar: ``vectornet`` into layers 2-4 of ``map_resnet``). ``radar``: the GAT joining
    the last scale's GPT as a 4th modality (MMFN-Radar), or None.
    """

    image: ResNetConfig = ResNetConfig(RESNET34_BLOCKS)
    lidar: ResNetConfig = ResNetConfig(RESNET18_BLOCKS, in_channels=2)
    map_branch: str = "none"
    map_resnet: ResNetConfig | None = None
    vectornet: VectorNetConfig | None = None
    radar: GATConfig | None = None
    gpt: GPTConfig = GPTConfig()
    head: HeadConfig = HeadConfig()
    align_corners: bool = True  # MMFN F.interpolate(align_corners=True); TransFuser uses the default False


@dataclass(frozen=True)
class AIMConfig:
    image: ResNetConfig = ResNetConfig(RESNET34_BLOCKS)
    head: HeadConfig = HeadConfig()


@dataclass(frozen=True)
class CILRSConfig:
    image: ResNetConfig = ResNetConfig(RESNET18_BLOCKS)
    hidden: int = 256  # TransFuser cilrs Controller hidden_size
    n_branches: int = 6  # one per RoadOption 1..6
    max_throttle: float = 0.75  # TransFuser cilrs config max_throttle
    speed_weight: float = 0.05  # loss weight of the speed L1


@dataclass(frozen=True)
class Preset:
    """One preset's configuration for every model."""

    transfuser: FusionConfig
    mmfn_image: FusionConfig
    mmfn_vectornet: FusionConfig
    mmfn_radar: FusionConfig
    aim: AIMConfig
    cilrs: CILRSConfig


def _fusion_family(image: ResNetConfig, lidar: ResNetConfig, gpt: GPTConfig, head: HeadConfig,
                   vectornet: VectorNetConfig, radar: GATConfig) -> dict[str, FusionConfig]:
    """TransFuser and the three MMFN models from shared parts (the map ResNet is the image ResNet's layout)."""
    vector = FusionConfig(image=image, lidar=lidar, map_branch="vector", map_resnet=image, vectornet=vectornet,
                          gpt=gpt, head=head)
    return {
        "transfuser": FusionConfig(image=image, lidar=lidar, gpt=gpt, head=head, align_corners=False),
        "mmfn_image": FusionConfig(image=image, lidar=lidar, map_branch="raster", map_resnet=image, gpt=gpt,
                                   head=head),
        "mmfn_vectornet": vector,
        "mmfn_radar": replace(vector, radar=radar),
    }


PAPER = Preset(
    **_fusion_family(ResNetConfig(RESNET34_BLOCKS), ResNetConfig(RESNET18_BLOCKS, in_channels=2), GPTConfig(),
                     HeadConfig(), VectorNetConfig(), GATConfig()),
    aim=AIMConfig(),
    cilrs=CILRSConfig(),
)

CPU_WIDTHS = (16, 32, 64, 128)
CPU_BLOCKS = (1, 1, 1, 1)
_CPU_RESNET = ResNetConfig(CPU_BLOCKS, CPU_WIDTHS)
_CPU_HEAD = HeadConfig(mlp_dims=(128, 64, 64))

CPU = Preset(
    **_fusion_family(_CPU_RESNET, ResNetConfig(CPU_BLOCKS, CPU_WIDTHS, in_channels=2),
                     GPTConfig(n_layer=1, anchors=(4, 4)), _CPU_HEAD,
                     VectorNetConfig(hidden=32, pos_dim=32, fusion_dim=64,
                                     out_shape=(CPU_WIDTHS[0], 32, 32)),  # layer-1 map of a 128 px input
                     GATConfig(mlp_dim=64, out_shape=(CPU_WIDTHS[-1], 4, 4))),
    aim=AIMConfig(image=_CPU_RESNET, head=_CPU_HEAD),
    cilrs=CILRSConfig(image=_CPU_RESNET, hidden=128),
)

PRESETS = {"paper": PAPER, "cpu": CPU}
