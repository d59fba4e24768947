"""ResNet with BasicBlocks, written with torchvision's module and parameter names.

A torchvision ``resnet18`` / ``resnet34`` ImageNet state dict loads into :func:`resnet18` / :func:`resnet34`
key for key (``conv1``, ``bn1``, ``layer1.0.conv1``, ..., ``layer2.0.downsample.0``); ``fc`` is absent
("fc removed", as TransFuser / MMFN do). Widths, blocks per stage, the input channels and the first built
stage are configurable: the cpu preset narrows the widths, the MMFN-VectorNet map branch builds only
layers 2-4 (its stem and layer 1 would be dead parameters).
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path

import torch
from torch import Tensor, nn

from mmfn.models.errors import ModelError

RESNET18_BLOCKS = (2, 2, 2, 2)  # torchvision resnet18
RESNET34_BLOCKS = (3, 4, 6, 3)  # torchvision resnet34
IMAGENET_WIDTHS = (64, 128, 256, 512)  # torchvision stage widths (stem = widths[0])


class BasicBlock(nn.Module):
    """torchvision's BasicBlock: two 3x3 convs, BN, identity or 1x1-conv+BN shortcut."""

    def __init__(self, inplanes: int, planes: int, stride: int = 1):
        super().__init__()
        self.conv1 = nn.Conv2d(inplanes, planes, 3, stride, 1, bias=False)
        self.bn1 = nn.BatchNorm2d(planes)
        self.relu = nn.ReLU(inplace=True)
        self.conv2 = nn.Conv2d(planes, planes, 3, 1, 1, bias=False)
        self.bn2 = nn.BatchNorm2d(planes)
        self.downsample = None
        if stride != 1 or inplanes != planes:
            self.downsample = nn.Sequential(nn.Conv2d(inplanes, planes, 1, stride, bias=False), nn.BatchNorm2d(planes))

    def forward(self, x: Tensor) -> Tensor:
        out = self.relu(self.bn1(self.conv1(x)))
        out = self.bn2(self.conv2(out))
        identity = x if self.downsample is None else self.downsample(x)
        return self.relu(out + identity)


class ResNet(nn.Module):
    """Stem (conv1 7x7/2 without bias, bn1, relu, maxpool 3x3/2) and stages ``layer1..layer4``.

    ``first_stage`` > 1 leaves out the stem and the stages before it (``forward_from`` then takes a map of
    ``widths[first_stage - 2]`` channels). :meth:`forward` returns the global-average-pooled feature
    (B, widths[-1]); ``fc`` is built only when ``num_classes`` is given.
    """

    def __init__(self, blocks: tuple[int, ...] = RESNET34_BLOCKS, widths: tuple[int, ...] = IMAGENET_WIDTHS,
                 in_channels: int = 3, first_stage: int = 1, num_classes: int | None = None):
        super().__init__()
        if len(blocks) != 4 or len(widths) != 4 or not 1 <= first_stage <= 4:
            raise ModelError(f"ResNet needs 4 stages and first_stage in 1..4, got blocks={blocks}, "
                             f"widths={widths}, first_stage={first_stage}")
        self.first_stage = first_stage
        self.in_channels = in_channels
        if first_stage == 1:
            self.conv1 = nn.Conv2d(in_channels, widths[0], 7, 2, 3, bias=False)
            self.bn1 = nn.BatchNorm2d(widths[0])
            self.relu = nn.ReLU(inplace=True)
            self.maxpool = nn.MaxPool2d(3, 2, 1)
        inplanes = widths[max(first_stage - 2, 0)]
        for i in range(first_stage - 1, 4):
            stride = 1 if i == 0 else 2
            layer = [BasicBlock(inplanes, widths[i], stride)]
            layer += [BasicBlock(widths[i], widths[i]) for _ in range(blocks[i] - 1)]
            self.add_module(f"layer{i + 1}", nn.Sequential(*layer))
            inplanes = widths[i]
        self.avgpool = nn.AdaptiveAvgPool2d(1)
        self.fc = nn.Linear(widths[-1], num_classes) if num_classes else None
        for m in self.modules():  # torchvision's initialisation
            if isinstance(m, nn.Conv2d):
                nn.init.kaiming_normal_(m.weight, mode="fan_out", nonlinearity="relu")
            elif isinstance(m, nn.BatchNorm2d):
                nn.init.ones_(m.weight)
                nn.init.zeros_(m.bias)

    @property
    def omitted_prefixes(self) -> tuple[str, ...]:
        """State-dict prefixes of a full torchvision ResNet that this one does not build."""
        if self.first_stage == 1:
            return ()
        return ("conv1.", "bn1.") + tuple(f"layer{i}." for i in range(1, self.first_stage))

    def stage(self, index: int) -> nn.Sequential:
        """``layer{index}`` (1..4)."""
        return getattr(self, f"layer{index}")

    def stem(self, x: Tensor) -> Tensor:
        """conv1, bn1, relu, maxpool."""
        return self.maxpool(self.relu(self.bn1(self.conv1(x))))

    def forward(self, x: Tensor) -> Tensor:
        x = self.stem(x) if self.first_stage == 1 else x
        for i in range(self.first_stage, 5):
            x = self.stage(i)(x)
        x = torch.flatten(self.avgpool(x), 1)
        return x if self.fc is None else self.fc(x)


def resnet18(in_channels: int = 3, widths: tuple[int, ...] = IMAGENET_WIDTHS, **kwargs) -> ResNet:
    """torchvision's resnet18 layout without fc (``in_channels=2``: the TransFuser / MMFN LiDAR stem)."""
    return ResNet(RESNET18_BLOCKS, widths, in_channels, **kwargs)


def resnet34(in_channels: int = 3, widths: tuple[int, ...] = IMAGENET_WIDTHS, **kwargs) -> ResNet:
    """torchvision's resnet34 layout without fc."""
    return ResNet(RESNET34_BLOCKS, widths, in_channels, **kwargs)


def read_weights(path: str | Path) -> dict[str, Tensor]:
    """A state dict from a ``.safetensors`` file or a ``.pth`` file (``torch.load(weights_only=True)``)."""
    path = Path(path)
    if not path.is_file():
        raise ModelError("weight file not found", file=str(path))
    try:
        if path.suffix == ".safetensors":
            from safetensors.torch import load_file

            state = load_file(str(path))
        else:
            state = torch.load(path, map_location="cpu", weights_only=True)
    except Exception as err:  # noqa: BLE001 - any reader failure is one clear error
        raise ModelError(f"cannot read weights: {err}", file=str(path)) from err
    if not isinstance(state, Mapping) or not all(isinstance(v, Tensor) for v in state.values()):
        raise ModelError("not a state dict of tensors", file=str(path))
    return dict(state)


def load_backbone_weights(module: ResNet, path: str | Path) -> tuple[str, ...]:
    """Load a torchvision ImageNet ResNet file into ``module``; returns the file keys it did not load, sorted.

    Left out, by rule and listed in the return value: ``fc.*`` (fc removed); the prefixes the module does not
    build (:attr:`ResNet.omitted_prefixes`, e.g. the VectorNet map branch's stem and layer 1); and
    ``conv1.weight`` when the module's stem does not take 3 channels (the 2-channel LiDAR stem keeps its own
    initialisation: TransFuser / MMFN train the LiDAR branch from scratch, and an RGB kernel has no meaning
    for height-split point counts, so nothing is averaged or adapted). ``bn*.num_batches_tracked`` may be
    absent from the file (torchvision's older files predate that buffer); the module keeps its own.
    Everything else must match exactly: any other missing or unexpected key, or a shape mismatch (e.g. the
    narrowed cpu widths), is a :class:`ModelError`.
    """
    state = read_weights(path)
    skip = ("fc.",) + module.omitted_prefixes
    if module.first_stage == 1 and module.in_channels != 3:
        skip += ("conv1.weight",)
    skipped = tuple(sorted(k for k in state if k.startswith(skip)))
    wanted = {k: v for k, v in state.items() if not k.startswith(skip)}
    own = module.state_dict()
    missing = [k for k in own if k not in wanted and not k.endswith("num_batches_tracked") and not k.startswith(skip)]
    unexpected = [k for k in wanted if k not in own]
    shapes = [f"{k}: file {tuple(wanted[k].shape)} vs model {tuple(own[k].shape)}"
              for k in wanted if k in own and wanted[k].shape != own[k].shape]
    if missing or unexpected or shapes:
        parts = [f"missing {missing[:5]}" * bool(missing), f"unexpected {unexpected[:5]}" * bool(unexpected),
                 f"shape mismatch {shapes[:5]}" * bool(shapes)]
        raise ModelError("weights do not fit the ResNet: " + "; ".join(p for p in parts if p), file=str(path))
    with torch.no_grad():
        for key, value in wanted.items():
            own[key].copy_(value)
    return skipped


def load_pretrained(model: nn.Module, files: Mapping[str, str | Path]) -> dict[str, tuple[str, ...]]:
    """Load ImageNet weights into every branch ``model.pretrained_backbones()`` names.

    ``files`` maps a torchvision name ("resnet18", "resnet34") to its weight file. Returns, per branch, the
    file keys not loaded (see :func:`load_backbone_weights`). A model without such branches (the cpu
    preset's narrowed ResNets) loads nothing.
    """
    done = {}
    for branch, (arch, module) in model.pretrained_backbones().items():
        if arch not in files:
            raise ModelError(f"no {arch} weight file given for the {branch} branch",
                             hint=f"given: {', '.join(files) or 'none'}")
        done[branch] = load_backbone_weights(module, files[arch])
    return done
