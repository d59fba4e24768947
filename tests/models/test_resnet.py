"""ResNet: torchvision's exact state-dict names and shapes, and loading torchvision weight files."""

from __future__ import annotations

import pytest
import torch
from safetensors.torch import save_file

from mmfn.models import ModelError, build_model, load_backbone_weights, load_pretrained
from mmfn.models.resnet import ResNet, resnet18, resnet34

TORCHVISION_TOTAL = {"resnet18": 11_689_512, "resnet34": 21_797_672}  # torchvision's published parameter counts
BLOCKS = {"resnet18": (2, 2, 2, 2), "resnet34": (3, 4, 6, 3)}


def _bn(name: str, c: int) -> list[tuple[str, tuple[int, ...]]]:
    return [(f"{name}.weight", (c,)), (f"{name}.bias", (c,)), (f"{name}.running_mean", (c,)),
            (f"{name}.running_var", (c,)), (f"{name}.num_batches_tracked", ())]


def torchvision_keys(arch: str, in_channels: int = 3) -> list[tuple[str, tuple[int, ...]]]:
    """torchvision.models.<arch>().state_dict() names and shapes, in order, written out from the architecture."""
    widths = (64, 128, 256, 512)
    keys = [("conv1.weight", (64, in_channels, 7, 7)), *_bn("bn1", 64)]
    inplanes = 64
    for i, (n, w) in enumerate(zip(BLOCKS[arch], widths), 1):
        for j in range(n):
            cin = inplanes if j == 0 else w
            p = f"layer{i}.{j}"
            keys += [(f"{p}.conv1.weight", (w, cin, 3, 3)), *_bn(f"{p}.bn1", w),
                     (f"{p}.conv2.weight", (w, w, 3, 3)), *_bn(f"{p}.bn2", w)]
            if j == 0 and i > 1:
                keys += [(f"{p}.downsample.0.weight", (w, cin, 1, 1)), *_bn(f"{p}.downsample.1", w)]
        inplanes = w
    return keys + [("fc.weight", (1000, 512)), ("fc.bias", (1000,))]


def fake_torchvision_file(tmp_path, arch: str, fmt: str = "pth", drop: tuple[str, ...] = (), extra: bool = False):
    g = torch.Generator().manual_seed(1)
    state = {k: (torch.randn(s, generator=g) if s else torch.tensor(7)) for k, s in torchvision_keys(arch)
             if k not in drop}
    if extra:
        state["layer5.0.conv1.weight"] = torch.zeros(1)
    path = tmp_path / f"{arch}.{fmt}"
    if fmt == "pth":
        torch.save(state, path)
    else:
        save_file(state, str(path))
    return path, state


def _shapes(module) -> list[tuple[str, tuple[int, ...]]]:
    return [(k, tuple(v.shape)) for k, v in module.state_dict().items()]


@pytest.mark.parametrize("arch", ["resnet18", "resnet34"])
def test_hand_written_torchvision_list_has_torchvision_parameter_count(arch):
    params = sum(torch.Size(s).numel() for k, s in torchvision_keys(arch)
                 if not k.endswith(("running_mean", "running_var", "num_batches_tracked")))
    assert params == TORCHVISION_TOTAL[arch]


@pytest.mark.parametrize("arch,build", [("resnet18", resnet18), ("resnet34", resnet34)])
def test_state_dict_names_and_shapes_are_torchvisions(arch, build):
    assert _shapes(build()) == torchvision_keys(arch)[:-2]  # fc removed
    assert _shapes(build(num_classes=1000)) == torchvision_keys(arch)


def test_component_counts_of_spec():
    count = lambda m: sum(p.numel() for p in m.parameters())  # noqa: E731
    assert count(resnet34()) == 21_284_672
    assert count(resnet18()) == 11_176_512
    assert count(resnet18(in_channels=2)) == 11_173_376
    assert resnet18(in_channels=2).conv1.bias is None


@pytest.mark.parametrize("fmt", ["pth", "safetensors"])
def test_torchvision_file_round_trips(tmp_path, fmt):
    path, state = fake_torchvision_file(tmp_path, "resnet34", fmt)
    net = resnet34()
    skipped = load_backbone_weights(net, path)
    assert skipped == ("fc.bias", "fc.weight")
    own = net.state_dict()
    assert all(torch.equal(own[k], v) for k, v in state.items() if not k.startswith("fc."))
    saved = tmp_path / "again.pth"
    torch.save(net.state_dict(), saved)
    other = resnet34()
    assert load_backbone_weights(other, saved) == ()
    assert all(torch.equal(a, b) for a, b in zip(other.state_dict().values(), own.values()))


def test_lidar_stem_keeps_its_own_conv1(tmp_path):
    path, state = fake_torchvision_file(tmp_path, "resnet18")
    net = resnet18(in_channels=2)
    before = net.conv1.weight.clone()
    assert load_backbone_weights(net, path) == ("conv1.weight", "fc.bias", "fc.weight")
    assert torch.equal(net.conv1.weight, before)
    assert torch.equal(net.layer1[0].conv1.weight, state["layer1.0.conv1.weight"])


def test_partial_resnet_takes_layers_2_to_4(tmp_path):
    path, state = fake_torchvision_file(tmp_path, "resnet34")
    net = ResNet((3, 4, 6, 3), first_stage=2)
    assert not hasattr(net, "conv1") and not hasattr(net, "layer1")
    skipped = load_backbone_weights(net, path)
    assert {k.split(".")[0] for k in skipped} == {"conv1", "bn1", "layer1", "fc"}
    assert torch.equal(net.layer4[2].bn2.running_var, state["layer4.2.bn2.running_var"])


def test_old_files_without_num_batches_tracked_load(tmp_path):
    drop = tuple(k for k, _ in torchvision_keys("resnet18") if k.endswith("num_batches_tracked"))
    path, _ = fake_torchvision_file(tmp_path, "resnet18", drop=drop)
    load_backbone_weights(resnet18(), path)


def test_mismatches_are_errors(tmp_path):
    path, _ = fake_torchvision_file(tmp_path, "resnet34")
    with pytest.raises(ModelError, match="shape mismatch"):
        load_backbone_weights(resnet34(widths=(16, 32, 64, 128)), path)
    with pytest.raises(ModelError, match="unexpected"):  # a resnet34 file into a resnet18
        load_backbone_weights(resnet18(), path)
    missing, _ = fake_torchvision_file(tmp_path, "resnet34", drop=("layer3.1.conv2.weight",))
    with pytest.raises(ModelError, match=r"missing \['layer3.1.conv2.weight'\]"):
        load_backbone_weights(resnet34(), missing)
    extra, _ = fake_torchvision_file(tmp_path, "resnet34", fmt="safetensors", extra=True)
    with pytest.raises(ModelError, match="unexpected"):
        load_backbone_weights(resnet34(), extra)
    with pytest.raises(ModelError, match="not found"):
        load_backbone_weights(resnet34(), tmp_path / "nope.pth")
    torch.save({"conv1.weight": torch.zeros(1), "note": "text"}, tmp_path / "odd.pth")
    with pytest.raises(ModelError, match="state dict of tensors"):
        load_backbone_weights(resnet34(), tmp_path / "odd.pth")


def test_pretrained_branches_of_each_model():
    with torch.device("meta"):
        arches = {name: {k: a for k, (a, _) in build_model(name, "paper").pretrained_backbones().items()}
                  for name in ("transfuser", "mmfn-image", "mmfn-vectornet", "mmfn-radar", "aim", "cilrs")}
        assert build_model("mmfn-radar", "cpu").pretrained_backbones() == {}
    assert arches == {"transfuser": {"image": "resnet34"}, "mmfn-image": {"image": "resnet34", "map": "resnet34"},
                      "mmfn-vectornet": {"image": "resnet34", "map": "resnet34"},
                      "mmfn-radar": {"image": "resnet34", "map": "resnet34"},
                      "aim": {"image": "resnet34"}, "cilrs": {"image": "resnet18"}}


def test_load_pretrained_into_a_model(tmp_path):
    path, state = fake_torchvision_file(tmp_path, "resnet18")
    model = build_model("cilrs", "paper", seed=0)
    with pytest.raises(ModelError, match="no resnet18 weight file"):
        load_pretrained(model, {"resnet34": path})
    assert load_pretrained(model, {"resnet18": path}) == {"image": ("fc.bias", "fc.weight")}
    assert torch.equal(model.image.layer2[0].downsample[0].weight, state["layer2.0.downsample.0.weight"])
    assert load_pretrained(build_model("cilrs", "cpu"), {}) == {}
