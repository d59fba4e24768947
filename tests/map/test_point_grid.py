import numpy as np
import pytest
from scipy.spatial import cKDTree

from mmfnsim.map.point_grid import PointGrid


@pytest.mark.parametrize("k", [1, 4, 8])
def test_same_neighbours_as_the_kd_tree(k):
    rng = np.random.default_rng(5)
    # lane-like samples: points along a few lines plus scattered ones, and queries near and far
    t = np.linspace(0, 200, 400)
    pts = np.concatenate([np.column_stack([t, 3.5 * j + 0.0 * t]) for j in range(4)] + [rng.random((300, 2)) * 200])
    grid, tree = PointGrid(pts, cell=4.0), cKDTree(pts)
    queries = np.concatenate([rng.random((400, 2)) * 200, rng.random((50, 2)) * 600 - 200])  # some far outside
    for x, y in queries:
        d, i = grid.query(float(x), float(y), k)
        d_ref, i_ref = tree.query([x, y], k)
        assert np.array_equal(i, np.atleast_1d(i_ref))
        assert np.array_equal(d, np.atleast_1d(d_ref))   # bit for bit


def test_fewer_points_in_the_cells_than_asked_falls_back_to_the_tree():
    pts = np.array([[0.0, 0.0], [100.0, 0.0], [0.0, 100.0]])
    d, i = PointGrid(pts, cell=4.0).query(1.0, 2.0, 3)
    assert i.tolist() == [0, 2, 1] and d[0] == pytest.approx(5 ** 0.5)


@pytest.mark.parametrize("n, k", [(0, 1), (1, 1), (3, 1), (3, 4), (10, 1), (10, 4)])
def test_query_points_is_shaped_and_valued_like_the_kd_tree(n, k):
    rng = np.random.default_rng(n + k)
    pts = rng.random((500, 2)) * 100
    grid, tree = PointGrid(pts), cKDTree(pts)
    q = rng.random((n, 2)) * 100
    d, i = grid.query_points(q[:, 0], q[:, 1], k)
    d_ref, i_ref = tree.query(q, k)
    assert d.shape == np.shape(d_ref) and np.array_equal(i, i_ref) and np.array_equal(d, d_ref)


@pytest.mark.parametrize("k", [1, 4])
def test_several_points_break_ties_as_the_kd_tree(k):
    rng = np.random.default_rng(7)
    base = rng.random((200, 2)) * 50
    pts = np.concatenate([base, base[:80], base[:40]])          # coincident points, as lanes that start together
    grid, tree = PointGrid(pts), cKDTree(pts)
    q = np.concatenate([base[:80] + rng.normal(0, 0.3, (80, 2)), rng.random((80, 2)) * 50])
    d, i = grid.query_points(q[:, 0], q[:, 1], k)
    d_ref, i_ref = tree.query(q, k)
    assert np.array_equal(i, i_ref) and np.array_equal(d, d_ref)
