"""Radar selection (time to reach) and adjacency against hand-computed values."""

from __future__ import annotations

import warnings

import numpy as np

from mmfn.preprocess.radar import radar_adjacency, select_radar


def _rows(depth_velocity):
    """Rows whose altitude column is the row number (so kept rows are easy to name)."""
    return np.float32([[d, i, 0.1, v, 1.0] for i, (d, v) in enumerate(depth_velocity)])


def test_short_input_is_copied_and_zero_padded():
    pts = _rows([(10, 1), (20, 0)])
    out = select_radar(pts, 5)
    assert out.shape == (5, 5) and out.dtype == np.float32
    assert np.array_equal(out[:2], pts) and not out[2:].any()
    assert select_radar(np.zeros((0, 5), np.float32), 3).shape == (3, 5)


def test_largest_time_to_reach_dropped_order_kept():
    # |depth / velocity|: 10, 2, inf (v = 0), 5, 1, inf (0 / 0), 3
    pts = _rows([(10, 1), (4, -2), (7, 0), (5, 1), (3, 3), (0, 0), (6, 2)])
    out = select_radar(pts, 4)
    assert out[:, 1].tolist() == [1, 3, 4, 6]            # kept rows in their order: ttr 2, 5, 1, 3
    assert np.array_equal(out, pts[[1, 3, 4, 6]])
    # exactly n rows: nothing dropped
    assert np.array_equal(select_radar(pts, 7), pts)


def test_ties_drop_the_later_rows_first():
    # ttr 2, 2, 2, 1, inf, inf -> keep 3: the 1 and the first two 2s; the two infs go first
    pts = _rows([(4, 2), (2, 1), (6, -3), (1, 1), (9, 0), (8, 0)])
    assert select_radar(pts, 3)[:, 1].tolist() == [0, 1, 3]
    # keep 5: of the two infinite rows the later one is dropped
    assert select_radar(pts, 5)[:, 1].tolist() == [0, 1, 2, 3, 4]


def test_a_denormal_velocity_counts_as_infinite_without_a_warning():
    # 50 / 1e-40 overflows float32: an infinite time to reach, dropped like v = 0, and no RuntimeWarning
    pts = _rows([(50, 1e-40), (4, 2), (6, 3)])
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert select_radar(pts, 2)[:, 1].tolist() == [1, 2]


def test_adjacency_is_the_altitude_difference():
    pts = np.zeros((3, 5), np.float32)
    pts[:, 1] = [0.5, -0.25, 1.0]
    adj = radar_adjacency(pts)
    assert adj.dtype == np.float32 and adj.shape == (3, 3)
    # adj[i, j] = p[j, 1] - p[i, 1]
    assert np.array_equal(adj, np.float32([[0, -0.75, 0.5], [0.75, 0, 1.25], [-0.5, -1.25, 0]]))
    batch = np.stack([pts, pts[::-1]])
    assert np.array_equal(radar_adjacency(batch)[1], radar_adjacency(pts[::-1]))
