"""ONNX export of a checkpoint and an ONNX Runtime runner with the network's dict interface.

``export_onnx(CKPT_DIR)`` writes ``CKPT_DIR/model.onnx`` (torch's dynamo exporter, opset 18) with
one named input per tensor the model reads (the compact dtypes of the preprocessing: uint8 images,
float32 vectors) and one output ``pred_<name>`` per result (CILRS reads ``speed`` and predicts it
too; ONNX names must be unique), batch dimension dynamic, then checks ONNX Runtime's
outputs against PyTorch's on a random batch.  :class:`OnnxModel` runs it on ``n`` threads; it is
the inference path that keeps a learned agent under 10 ms per frame on one CPU thread.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import torch

from mmfn.preprocess import PreprocessConfig, input_spec
from mmfn.train.checkpoint import load_model
from mmfnsim.errors import CheckpointError

__all__ = ["ONNX_FILE", "OnnxModel", "example_inputs", "export_onnx"]

ONNX_FILE = "model.onnx"
_PRED = "pred_"


class _Positional(torch.nn.Module):
    """The model with positional inputs and a tuple of outputs (what the exporter traces)."""

    def __init__(self, model: torch.nn.Module, names: tuple[str, ...], outputs: tuple[str, ...]):
        super().__init__()
        self.model, self.names, self.outputs = model, names, outputs

    def forward(self, *tensors):
        out = self.model(dict(zip(self.names, tensors)))
        return tuple(out[k] for k in self.outputs)


def example_inputs(model: torch.nn.Module, pcfg, batch: int = 1, seed: int = 0) -> dict[str, np.ndarray]:
    """Random arrays of every input the model reads, with the preprocessing's shapes and dtypes."""
    rng = np.random.default_rng(seed)
    spec = input_spec(pcfg)
    out = {}
    for name in model.inputs:
        shape, dtype = (batch, *spec[name][0]), spec[name][1]
        if dtype == np.uint8:
            out[name] = rng.integers(0, 6 if name == "lidar" else 256, shape, dtype=np.uint8)
        elif name == "command":
            out[name] = rng.integers(1, 7, shape).astype(dtype)
        elif name == "lane_count":
            out[name] = rng.integers(1, pcfg.max_lanes + 1, shape).astype(dtype)
        else:
            out[name] = rng.normal(0, 3, shape).astype(dtype)
    return out


def export_onnx(ckpt_dir: str | Path, check_tol: float = 1e-4) -> dict:
    """Export the checkpoint's best weights to ``model.onnx``; returns {path, max_abs_diff}."""
    import onnxruntime  # noqa: F401  (fail early with the extra's name when missing)

    model, config = load_model(ckpt_dir)
    names = tuple(model.inputs)
    sample = example_inputs(model, PreprocessConfig.from_dict(config["preprocess"]), batch=2)
    with torch.no_grad():
        ref = model({k: torch.from_numpy(v) for k, v in sample.items()})
    outputs = tuple(ref)
    wrapper = _Positional(model, names, outputs).eval()
    args = tuple(torch.from_numpy(sample[n]) for n in names)
    batch = torch.export.Dim("batch", min=1, max=4096)
    path = Path(ckpt_dir) / ONNX_FILE
    tmp = path.with_name(f".{path.name}.tmp")
    program = torch.onnx.export(wrapper, args, dynamo=True, input_names=list(names),
                                output_names=[_PRED + k for k in outputs],
                                dynamic_shapes=(tuple({0: batch} for _ in names),), opset_version=18,
                                verbose=False)
    program.save(str(tmp))
    tmp.replace(path)
    runner = OnnxModel(path)
    got = runner(sample)
    diff = max(float(np.max(np.abs(got[k] - ref[k].numpy()))) for k in outputs)
    if not diff <= check_tol:
        raise CheckpointError(f"ONNX outputs differ from PyTorch's by {diff:.2e} (> {check_tol:g})", file=str(path))
    return {"path": str(path), "max_abs_diff": diff, "model": config["model"], "preset": config["preset"]}


class OnnxModel:
    """ONNX Runtime session with the model's interface: dict of arrays in, dict of arrays out."""

    def __init__(self, path: str | Path, threads: int = 1):
        import onnxruntime as ort

        if not Path(path).is_file():
            raise CheckpointError("no ONNX model (run mmfn-train --export-onnx CKPT_DIR)", file=str(path))
        opts = ort.SessionOptions()
        opts.intra_op_num_threads = threads
        opts.inter_op_num_threads = 1
        opts.graph_optimization_level = ort.GraphOptimizationLevel.ORT_ENABLE_ALL
        self.session = ort.InferenceSession(str(path), opts, providers=["CPUExecutionProvider"])
        self.inputs = tuple(i.name for i in self.session.get_inputs())
        self._onnx_outputs = [o.name for o in self.session.get_outputs()]
        self.outputs = tuple(n.removeprefix(_PRED) for n in self._onnx_outputs)

    def __call__(self, inputs: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
        result = self.session.run(self._onnx_outputs, {k: np.ascontiguousarray(inputs[k]) for k in self.inputs})
        return dict(zip(self.outputs, result))
