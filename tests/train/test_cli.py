"""``mmfn-train`` on the command line: --list-models, bad input as one ``error:`` line with exit 2, ONNX export."""

from __future__ import annotations

import json

import numpy as np
import pytest
import torch
from click.testing import CliRunner

from mmfn.models import MODEL_NAMES
from mmfn.train.checkpoint import load_model
from mmfn.train.cli import expand_multi, train_main
from mmfn.train.export import OnnxModel, example_inputs
from mmfn.train.loop import TrainConfig, train

PAPER_PARAMS = {"transfuser": 66_293_634, "mmfn-image": 87_639_746, "mmfn-vectornet": 104_585_026,
                "mmfn-radar": 104_708_250, "aim": 21_470_722, "cilrs": 12_693_331}


def _invoke(args: list[str]):
    return CliRunner().invoke(train_main, expand_multi(args))


def test_list_models_json():
    result = _invoke(["--list-models", "--json"])
    assert result.exit_code == 0, result.output
    table = json.loads(result.output)
    assert list(table) == list(MODEL_NAMES)
    for name, presets in table.items():
        assert set(presets) == {"paper", "cpu"}
        assert presets["paper"]["params"] == PAPER_PARAMS[name]
        assert presets["cpu"]["params"] < presets["paper"]["params"] / 8
        assert presets["cpu"]["inputs"] == presets["paper"]["inputs"]
    assert "lanes" in table["mmfn-vectornet"]["cpu"]["inputs"] and "radar" in table["mmfn-radar"]["cpu"]["inputs"]
    assert "map" in table["mmfn-image"]["cpu"]["inputs"] and table["cilrs"]["cpu"]["inputs"][0] == "rgb"
    text = _invoke(["--list-models"])
    assert text.exit_code == 0 and "mmfn-vectornet" in text.output and "104,585,026" in text.output


def test_several_values_after_one_option():
    assert expand_multi(["--data", "a", "b", "--val-towns", "X", "Y", "--out", "o"]) == [
        "--data", "a", "--data", "b", "--val-towns", "X", "--val-towns", "Y", "--out", "o"]


@pytest.mark.parametrize(("args", "message"), [
    (["--model", "mmfn-foo", "--data", "{tmp}", "--out", "{tmp}/o"], "unknown model 'mmfn-foo'"),
    (["--model", "aim", "--preset", "gpu", "--data", "{tmp}", "--out", "{tmp}/o"], "unknown preset 'gpu'"),
    (["--model", "aim", "--data", "{tmp}/missing", "--out", "{tmp}/o"], "missing"),
    (["--model", "aim", "--data", "{tmp}", "--out", "{tmp}/o"], "index.json"),
    (["--model", "aim", "--out", "{tmp}/o"], "missing --data"),
    (["--model", "aim", "--data", "{tmp}/file.txt", "--out", "{tmp}/o"], "file.txt"),
])
def test_bad_input_is_one_error_line(tmp_path, args, message):
    (tmp_path / "file.txt").write_text("not a dataset")
    result = _invoke([a.replace("{tmp}", str(tmp_path)) for a in args])
    assert result.exit_code == 2, result.output
    lines = result.output.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("error: ") and message in lines[0], result.output


def test_export_of_a_missing_checkpoint(tmp_path):
    result = _invoke(["--export-onnx", str(tmp_path / "none")])
    assert result.exit_code == 2 and result.output.startswith("error: ") and "not found" in result.output


def test_empty_dataset_folder_and_unknown_val_town(meadowvale, tmp_path):
    (tmp_path / "empty").mkdir()
    result = _invoke(["--model", "aim", "--data", str(tmp_path / "empty"), "--out", str(tmp_path / "o")])
    assert result.exit_code == 2 and result.output.startswith("error: ")
    result = _invoke(["--model", "aim", "--data", str(meadowvale), "--val-towns", "Atlantis", "--out",
                      str(tmp_path / "o"), "--quiet"])
    assert result.exit_code == 2 and "Atlantis" in result.output


@pytest.mark.parametrize("name", ["mmfn-radar", "cilrs"])
def test_onnx_export_matches_pytorch(name, meadowvale, tmp_path):
    out = tmp_path / name
    train(TrainConfig(model=name, data=(str(meadowvale),), out=str(out), epochs=1, batch=4, max_batches=1,
                      workers=0, val_fraction=0.0), echo=lambda s: None, show_progress=False)
    result = _invoke(["--export-onnx", str(out)])
    assert result.exit_code == 0 and "max |ONNX - PyTorch|" in result.output, result.output
    model, config = load_model(out)
    from mmfn.preprocess import PreprocessConfig

    sample = example_inputs(model, PreprocessConfig.from_dict(config["preprocess"]), batch=3, seed=7)
    with torch.no_grad():
        ref = model({k: torch.from_numpy(v) for k, v in sample.items()})
    got = OnnxModel(out / "model.onnx")(sample)                   # another batch size than the export's
    for k, v in ref.items():
        np.testing.assert_allclose(got[k], v.numpy(), atol=1e-4, rtol=1e-4)
