"""The six models through the registry: exact paper sizes, shapes in both presets, inputs, losses, options."""

from __future__ import annotations

import sys
import types

import pytest
import torch

from mmfn.models import MODEL_NAMES, PRESET_NAMES, ModelError, build_model, model_config, model_info
from mmfn.models import preprocess_config as model_preprocess_config
from mmfn.models.inputs import RGBNormalize
from tests.models.batches import make_batch

PAPER_PARAMS = {"transfuser": 66_293_634, "mmfn-image": 87_639_746, "mmfn-vectornet": 104_585_026,
                "mmfn-radar": 104_708_250, "aim": 21_470_722, "cilrs": 12_693_331}
INPUTS = {
    "transfuser": ["rgb", "lidar", "speed", "target_point"],
    "mmfn-image": ["rgb", "lidar", "map", "speed", "target_point"],
    "mmfn-vectornet": ["rgb", "lidar", "lanes", "lane_count", "speed", "target_point"],
    "mmfn-radar": ["rgb", "lidar", "lanes", "lane_count", "radar", "radar_adj", "speed", "target_point"],
    "aim": ["rgb", "target_point"],
    "cilrs": ["rgb", "speed", "command"],
}
SENSORS = {
    "transfuser": ["camera", "lidar", "speed", "gnss+imu"],
    "mmfn-image": ["camera", "lidar", "map", "speed", "gnss+imu"],
    "mmfn-vectornet": ["camera", "lidar", "map", "speed", "gnss+imu"],
    "mmfn-radar": ["camera", "lidar", "radar", "map", "speed", "gnss+imu"],
    "aim": ["camera", "gnss+imu"],
    "cilrs": ["camera", "speed", "gnss+imu"],
}


def out_shapes(name: str, batch: int) -> dict[str, tuple[int, ...]]:
    if name == "cilrs":
        return {k: (batch,) for k in ("steer", "throttle", "brake", "speed")}
    return {"waypoints": (batch, 4, 2)}


def only_inputs(model, batch):
    return {k: batch[k] for k in model.inputs}


@pytest.mark.parametrize("name", MODEL_NAMES)
def test_paper_parameter_counts_inputs_and_sensors(name):
    info = model_info(name, "paper")
    assert info == {"params": PAPER_PARAMS[name], "inputs": INPUTS[name], "sensors": SENSORS[name]}
    assert model_info(name, "cpu")["inputs"] == INPUTS[name]


@pytest.mark.parametrize("name", MODEL_NAMES)
def test_paper_output_shapes(name):
    with torch.device("meta"):
        model = build_model(name, "paper")
    batch = {k: v.to("meta") for k, v in make_batch("paper", 2).items()}
    out = model(only_inputs(model, batch))
    assert {k: tuple(v.shape) for k, v in out.items()} == out_shapes(name, 2)


@pytest.mark.parametrize("name", MODEL_NAMES)
def test_cpu_models_train_every_parameter_and_leave_inputs_alone(name):
    model = build_model(name, "cpu", seed=0).train()
    batch = make_batch("cpu", 6)
    batch["command"] = torch.arange(1, 7)  # every CILRS branch once
    before = {k: v.clone() for k, v in batch.items()}
    out = model(only_inputs(model, batch))
    assert {k: tuple(v.shape) for k, v in out.items()} == out_shapes(name, 6)
    assert all(out[k].dtype == torch.float32 for k in out)
    loss = model.loss(out, batch)
    assert loss.shape == () and torch.isfinite(loss)
    loss.backward()
    assert [n for n, p in model.named_parameters() if p.grad is None] == []  # none unused (DDP)
    zero = [n for n, p in model.named_parameters() if not torch.any(p.grad != 0)]
    # MMFN's positional MLP reads a zero vector, so its first weight never learns (its bias does)
    assert zero == (["map.vectornet.pos_emb.0.weight"] if "lanes" in model.inputs else [])
    assert all(torch.equal(batch[k], before[k]) for k in batch)
    model.eval()
    with torch.no_grad():
        eval_out = model(only_inputs(model, make_batch("cpu", 1)))
    assert {k: tuple(v.shape) for k, v in eval_out.items()} == out_shapes(name, 1)


def test_paper_aim_and_cilrs_run_for_real():
    batch = make_batch("paper", 1)
    for name in ("aim", "cilrs"):
        model = build_model(name, "paper", seed=0).eval()
        with torch.no_grad():
            out = model(only_inputs(model, batch))
        assert {k: tuple(v.shape) for k, v in out.items()} == out_shapes(name, 1)


def test_waypoint_loss_is_the_mean_l1():
    model = build_model("transfuser", "cpu", seed=0)
    batch = make_batch("cpu", 2)
    out = {"waypoints": batch["waypoints"] + torch.tensor([0.5, -1.5])}
    assert model.loss(out, batch).item() == pytest.approx(1.0)


def test_cpu_keeps_the_paper_topology():
    for name in MODEL_NAMES:
        with torch.device("meta"):
            paper, cpu = build_model(name, "paper"), build_model(name, "cpu")
        assert [n for n, _ in paper.named_children()] == [n for n, _ in cpu.named_children()]
        if hasattr(paper, "transformers"):
            modalities = [[t.n_modalities for t in m.transformers] for m in (paper, cpu)]
            assert modalities[0] == modalities[1] == {"transfuser": [2] * 4, "mmfn-radar": [3, 3, 3, 4]}.get(
                name, [3] * 4)
            assert paper.config.map_branch == cpu.config.map_branch


def test_fusion_variants():
    with torch.device("meta"):
        models = {n: build_model(n, "paper") for n in ("transfuser", "mmfn-image", "mmfn-vectornet", "mmfn-radar")}
    assert models["transfuser"].map is None and models["transfuser"].radar is None
    assert models["transfuser"].config.align_corners is False
    assert all(models[n].config.align_corners for n in ("mmfn-image", "mmfn-vectornet", "mmfn-radar"))
    assert hasattr(models["mmfn-image"].map.net, "conv1")
    vector_net = models["mmfn-vectornet"].map.net
    assert not any(hasattr(vector_net, a) for a in ("conv1", "bn1", "layer1"))
    assert models["mmfn-radar"].radar is not None and models["mmfn-vectornet"].radar is None
    assert models["mmfn-radar"].lidar.net.conv1.in_channels == 2


def test_cilrs_selects_the_branch_of_the_command():
    torch.manual_seed(0)
    model = build_model("cilrs", "cpu", seed=0).eval()
    batch = make_batch("cpu", 6)
    batch["command"] = torch.arange(1, 7)
    with torch.no_grad():
        out = model(batch)
        c = model.image(model.normalize(batch["rgb"])) + model.vel_in(batch["speed"].view(-1, 1))
        for i in range(6):
            s, t, b = model.branches[i](c[i:i + 1])[0]
            torch.testing.assert_close(out["steer"][i], 2 * s - 1)
            torch.testing.assert_close(out["throttle"][i], 0.75 * t)
            torch.testing.assert_close(out["brake"][i], b)
        torch.testing.assert_close(out["speed"], model.vel_out(c).squeeze(-1))
        batch["command"] = torch.tensor([2, 2, 2, 2, 2, 0])
        other = model(batch)
    torch.testing.assert_close(other["steer"][1], out["steer"][1])
    assert not torch.isclose(other["steer"][2], out["steer"][2])
    assert (other["steer"][5], other["throttle"][5], other["brake"][5]) == (-1.0, 0.0, 0.0)  # no branch


def test_cilrs_loss():
    model = build_model("cilrs", "cpu", seed=0)
    batch = make_batch("cpu", 2)
    out = {"steer": batch["steer"] + 0.5, "throttle": batch["throttle"] - 0.25, "brake": batch["brake"],
           "speed": batch["speed"] + 2.0}
    assert model.loss(out, batch).item() == pytest.approx(0.05 * 2.0 + 0.5 + 0.25)


def test_uint8_inputs_are_converted_in_the_model():
    norm = RGBNormalize()
    rgb = torch.tensor([[[[0]], [[255]], [[116]]]], dtype=torch.uint8)
    expected = torch.tensor([-0.485 / 0.229, (1 - 0.456) / 0.224, (116 / 255 - 0.406) / 0.225]).view(1, 3, 1, 1)
    torch.testing.assert_close(norm(rgb), expected)
    model = build_model("mmfn-image", "cpu", seed=0).eval()
    batch = make_batch("cpu", 1)
    as_float = {**batch, **{k: batch[k].float() for k in ("rgb", "lidar", "map")}}
    with torch.no_grad():
        torch.testing.assert_close(model(as_float)["waypoints"], model(batch)["waypoints"])
        changed = {**batch, "map": 255 - batch["map"]}
        assert not torch.allclose(model(changed)["waypoints"], model(batch)["waypoints"])


def test_dropout_override_and_seed():
    batch = make_batch("cpu", 2)
    state = torch.random.get_rng_state()
    a, b = build_model("mmfn-radar", "cpu", seed=3), build_model("mmfn-radar", "cpu", seed=3)
    assert torch.equal(torch.random.get_rng_state(), state)  # the global RNG is left alone
    assert all(torch.equal(x, y) for x, y in zip(a.state_dict().values(), b.state_dict().values()))
    det = build_model("mmfn-radar", "cpu", seed=3, dropout=0.0).train()
    assert det.config.gpt.attn_pdrop == det.config.radar.dropout == 0.0
    torch.testing.assert_close(det(batch)["waypoints"], det(batch)["waypoints"])
    a.train()
    assert not torch.allclose(a(batch)["waypoints"], a(batch)["waypoints"])
    assert build_model("transfuser", "cpu", align_corners=True).config.align_corners is True


def test_unknown_names_are_model_errors():
    with pytest.raises(ModelError, match="known: mmfn-image, mmfn-vectornet"):
        build_model("mmfn", "paper")
    with pytest.raises(ModelError, match="known: paper, cpu"):
        model_info("aim", "gpu")
    with pytest.raises(ModelError, match="unknown override"):
        build_model("aim", "cpu", n_layer=2)
    assert PRESET_NAMES == ("paper", "cpu")


def test_inconsistent_configuration_is_a_model_error():
    from dataclasses import replace

    from mmfn.models.fusion import FusionModel

    cfg = model_config("mmfn-radar", "cpu")
    with pytest.raises(ModelError, match="same stage widths"):
        FusionModel(replace(cfg, lidar=replace(cfg.lidar, widths=(8, 16, 32, 64))))
    with pytest.raises(ModelError, match="radar GAT output"):
        FusionModel(replace(cfg, gpt=replace(cfg.gpt, anchors=(8, 8))))
    with pytest.raises(ModelError, match="unknown map branch"):
        FusionModel(replace(cfg, map_branch="satellite"))


def test_preprocess_config(monkeypatch):
    try:
        from mmfn.preprocess.config import CPU, PAPER
    except ImportError:  # mmfn.preprocess not there yet: a stand-in module for this test only
        stand_in = types.ModuleType("mmfn.preprocess.config")
        stand_in.PAPER, stand_in.CPU = object(), object()
        monkeypatch.setitem(sys.modules, "mmfn.preprocess", types.ModuleType("mmfn.preprocess"))
        monkeypatch.setitem(sys.modules, "mmfn.preprocess.config", stand_in)
        PAPER, CPU = stand_in.PAPER, stand_in.CPU
    for name in MODEL_NAMES:
        assert model_preprocess_config(name, "paper") is PAPER
        assert model_preprocess_config(name, "cpu") is CPU
    with pytest.raises(ModelError):
        model_preprocess_config("cilrs", "tiny")
