"""frame_inputs: names, shapes and dtypes of input_spec, scalars from the measurements."""

from __future__ import annotations

import math

import numpy as np
import pytest

from mmfn.preprocess import CPU, INPUT_NAMES, PAPER, frame_inputs, input_spec


def _frame(theta=0.0) -> dict:
    rng = np.random.default_rng(2)
    lidar = np.column_stack([rng.uniform(-20, 20, (5000, 2)), rng.uniform(-3, 1, 5000), np.zeros(5000)])
    return {"rgb": rng.integers(0, 256, (300, 400, 3), dtype=np.uint8), "lidar": lidar.astype(np.float32),
            "radar": rng.uniform(0.1, 50, (100, 5)).astype(np.float32),
            "maps": rng.integers(0, 256, (256, 256, 3), dtype=np.uint8),
            "vectormap": rng.normal(size=(12, 10, 5)).astype(np.float32),
            "measurements": {"x": 10.0, "y": 20.0, "theta": theta, "speed": 3.5, "x_command": 15.0,
                             "y_command": 20.0, "command": 1, "far_command": 4}}


@pytest.mark.parametrize("cfg", [PAPER, CPU], ids=["paper", "cpu"])
def test_every_input_matches_the_spec(cfg):
    out = frame_inputs(_frame(), cfg)
    spec = input_spec(cfg)
    assert tuple(out) == INPUT_NAMES
    for name, value in out.items():
        assert (value.shape, value.dtype) == spec[name], name
    assert out["lane_count"] == 12 and out["command"] == 4 and out["speed"] == np.float32(3.5)
    assert np.array_equal(out["radar_adj"], out["radar"][None, :, 1] - out["radar"][:, None, 1])


def test_target_point_in_ewp_and_nan_compass():
    # heading north (theta 0), the command 5 m north: straight ahead = (0, -5) in E_wp
    assert frame_inputs(_frame(), CPU, ("target_point",))["target_point"] == pytest.approx([0.0, -5.0], abs=1e-6)
    # heading east: the point is to the left (x = -5)
    tp = frame_inputs(_frame(math.pi / 2), CPU, ("target_point",))["target_point"]
    assert tp == pytest.approx([-5.0, 0.0], abs=1e-6)
    nan = frame_inputs(_frame(float("nan")), CPU, ("target_point",))["target_point"]      # compass NaN -> 0
    assert nan == pytest.approx([0.0, -5.0], abs=1e-6)


def test_only_the_asked_inputs_and_their_files():
    frame = {"measurements": _frame()["measurements"], "rgb": _frame()["rgb"]}
    out = frame_inputs(frame, CPU, ("rgb", "speed", "command"))
    assert set(out) == {"rgb", "speed", "command"}
    with pytest.raises(ValueError, match="unknown input names"):
        frame_inputs(frame, CPU, ("rgb", "depth"))
