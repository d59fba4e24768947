"""Lane padding / truncation and the preprocessing configs."""

from __future__ import annotations

import json

import numpy as np
import pytest

from mmfn.preprocess.config import CPU, PAPER, TF_GRID, PreprocessConfig
from mmfn.preprocess.vectormap import lane_input


def _lanes(n: int) -> np.ndarray:
    lanes = np.zeros((n, 10, 5), np.float32)
    lanes[:, :, 0] = np.arange(n)[:, None]          # lane id in x
    lanes[:, :7, 1] = 1.0
    return lanes


def test_padding_keeps_the_lanes_and_counts_them():
    out, count = lane_input(_lanes(3), 5)
    assert out.shape == (5, 10, 5) and out.dtype == np.float32 and count.dtype == np.int64 and count == 3
    assert np.array_equal(out[:3], _lanes(3)) and not out[3:].any()


def test_truncation_keeps_the_first_lanes_in_file_order():
    out, count = lane_input(_lanes(8)[::-1], 4)
    assert count == 4 and out[:, 0, 0].tolist() == [7, 6, 5, 4]


def test_the_recorded_zeros_count_as_one_lane():
    out, count = lane_input(np.zeros((1, 10, 5), np.float32), 4)
    assert count == 1 and not out.any()
    assert lane_input(np.zeros((0, 10, 5), np.float32), 4)[1] == 1
    with pytest.raises(ValueError, match="vector map"):
        lane_input(np.zeros((3, 9, 5)), 4)


def test_configs_round_trip_through_json():
    for cfg in (PAPER, CPU, PreprocessConfig(lidar=TF_GRID, max_lanes=7)):
        assert PreprocessConfig.from_dict(json.loads(json.dumps(cfg.to_dict()))) == cfg
    assert PAPER.image_size == PAPER.map_size == 256 and PAPER.lidar.shape == (2, 256, 256)
    assert CPU.image_size == CPU.map_size == 128 and CPU.lidar.shape == (2, 128, 128)
    # the CPU grid covers the same metres with 0.25 m cells
    assert CPU.lidar.x_edges()[[0, -1]].tolist() == PAPER.lidar.x_edges()[[0, -1]].tolist() == [-16, 16]
    assert np.diff(CPU.lidar.y_edges())[0] == pytest.approx(0.25)
    assert PAPER.radar_points == CPU.radar_points == 81


def test_with_lidar_grid_keeps_the_bins():
    tf = CPU.with_lidar_grid("tf")
    assert (tf.lidar.x_range, tf.lidar.y_range) == (TF_GRID.x_range, TF_GRID.y_range)
    assert tf.lidar.shape == CPU.lidar.shape and tf.image_size == CPU.image_size
    assert PAPER.with_lidar_grid("mmfn") == PAPER
    with pytest.raises(ValueError, match="unknown LiDAR grid 'nope'"):
        CPU.with_lidar_grid("nope")
