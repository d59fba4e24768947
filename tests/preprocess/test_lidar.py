"""The BEV histogram against np.histogram2d (random clouds) and against hand-computed bins (edges)."""

from __future__ import annotations

import time

import numpy as np
import pytest

from mmfn.preprocess.config import CPU, MMFN_GRID, TF_GRID, LidarGrid
from mmfn.preprocess.lidar import lidar_histogram


def _reference(points: np.ndarray, grid: LidarGrid) -> np.ndarray:
    """mmfn-spec 3.1 literally: y := -y, split at z, np.histogram2d per channel, clip."""
    p = np.array(points, np.float64)
    p[:, 1] *= -1
    chans = []
    for mask in (p[:, 2] <= grid.split_z, p[:, 2] > grid.split_z):
        h, _, _ = np.histogram2d(p[mask, 0], p[mask, 1], bins=(grid.x_edges(), grid.y_edges()))
        chans.append(np.minimum(h, grid.clip))
    return np.stack(chans).astype(np.uint8)


@pytest.mark.parametrize("grid", [MMFN_GRID, TF_GRID, CPU.lidar], ids=["mmfn", "tf", "cpu"])
def test_equals_histogram2d_on_random_clouds(grid):
    rng = np.random.default_rng(7)
    n = 40_000
    pts = np.column_stack([rng.uniform(-40, 40, n), rng.uniform(-40, 40, n), rng.uniform(-3, 1, n),
                           rng.uniform(0, 1, n)]).astype(np.float32)
    # points on every edge (interior, first, last; float32 rounds them to either side, float64 keeps
    # them exact) and a dense cluster that hits the clip
    xe, ye = grid.x_edges(), grid.y_edges()
    on_edges = np.column_stack([xe, -ye[rng.integers(0, len(ye), len(xe))], np.full(len(xe), -2.0),
                                np.zeros(len(xe))])
    cluster = np.tile([[0.01, 0.01, 0.0, 0.0]], (9, 1))   # in every grid
    for dtype in (np.float32, np.float64):
        cloud = np.concatenate([pts, on_edges, cluster]).astype(dtype)
        got = lidar_histogram(cloud, grid)
        assert got.shape == grid.shape and got.dtype == np.uint8
        assert np.array_equal(got, _reference(cloud, grid))
        assert got.max() == grid.clip


def test_equals_histogram2d_next_to_the_edges_of_odd_grids():
    # edges whose arithmetic bin (v - lo) / width rounds to the wrong side: values on and one ulp
    # beside every edge, float64
    rng = np.random.default_rng(3)
    for _ in range(20):
        lo, n = rng.uniform(-40, 0), int(rng.integers(10, 300))
        grid = LidarGrid(x_range=(lo, lo + rng.uniform(1, 80)), y_range=(-24.0, 8.0), x_bins=n, y_bins=64)
        e = grid.x_edges()
        x = np.concatenate([e, np.nextafter(e, np.inf), np.nextafter(e, -np.inf)])
        pts = np.column_stack([x, np.zeros_like(x), np.full_like(x, -3.0), np.zeros_like(x)])
        assert np.array_equal(lidar_histogram(pts, grid), _reference(pts, grid))


def test_hand_computed_bins_of_the_mmfn_grid():
    # sensor frame (x left, y forward, z up); BEV axis 1 is -y: y edges -24 (24 m ahead) .. 8 (8 m behind)
    pts = np.float32([
        [-16.0, 24.0, -2.5, 0],      # both first edges -> [0, 0, 0]
        [16.0, -8.0, -2.5, 0],       # both last edges: closed last bin -> [0, 255, 255]
        [0.0, 0.0, -2.0, 0],         # interior edges x = 0, -y = 0 -> bins 128, 192; z = -2.0 -> channel 0
        [0.0, 0.0, -1.99, 0],        # z > -2.0 -> channel 1
        [0.124, -0.126, 0.0, 0],     # x in [0, 0.125) -> 128; -y = 0.126 -> 193
        [-16.001, 0.0, 0.0, 0],      # outside: dropped
        [16.001, 0.0, 0.0, 0],
        [0.0, 24.001, 0.0, 0],
        [0.0, -8.001, 0.0, 0],
        [np.nan, 0.0, 0.0, 0],       # NaN: dropped
        [0.0, 0.0, np.nan, 0],
    ])
    h = lidar_histogram(pts, MMFN_GRID)
    expected = np.zeros((2, 256, 256), np.uint8)
    for c, i, j in [(0, 0, 0), (0, 255, 255), (0, 128, 192), (1, 128, 192), (1, 128, 193)]:
        expected[c, i, j] += 1
    assert np.array_equal(h, expected)
    # clipped at 5
    assert lidar_histogram(np.tile(pts[2], (8, 1)), MMFN_GRID)[0, 128, 192] == 5


def test_tf_grid_edges():
    # TF: x linspace(-32, 33, 257) (0.254 m cells), y linspace(-32, 0, 257): 32 m ahead only
    assert TF_GRID.x_edges()[1] == pytest.approx(-32 + 65 / 256)
    h = lidar_histogram(np.float32([[33.0, 0.0, 0, 0], [-32.0, 32.0, 0, 0], [0.0, -0.1, 0, 0]]), TF_GRID)
    assert h[1, 255, 255] == 1 and h[1, 0, 0] == 1 and h.sum() == 2          # behind the car: dropped


def test_fast_enough_for_a_sweep():
    rng = np.random.default_rng(0)
    pts = np.column_stack([rng.normal(0, 15, (32_000, 3)), np.zeros(32_000)]).astype(np.float32)
    lidar_histogram(pts, MMFN_GRID)
    best = min(_timed(lambda: lidar_histogram(pts, MMFN_GRID)) for _ in range(20))
    assert best < 3e-3                           # ~0.5 ms here; the bound leaves room for a loaded machine


def _timed(fn) -> float:
    t = time.perf_counter()
    fn()
    return time.perf_counter() - t
