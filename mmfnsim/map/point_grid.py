"""Exact k nearest neighbours of one query point, cheaper per call than a k-d tree.

scipy's ``cKDTree.query`` costs about 50 us per call whatever the tree size; simulation code asks
for one point at a time every tick, which the grid answers in 20-30 us.  :class:`PointGrid`
buckets the points in square cells: the 3 x 3 cells around the query hold the answer whenever its
k-th distance does not reach past them (the k-d tree answers the rest).  Same neighbours and
distances as the tree (ties between equal distances aside).
"""

from __future__ import annotations

import math

import numpy as np
from scipy.spatial import cKDTree


class PointGrid:
    """Fixed 2D points (N, 2+) bucketed in ``cell``-metre squares."""

    def __init__(self, points: np.ndarray, cell: float = 4.0):
        self.xy = np.ascontiguousarray(np.asarray(points, float)[:, :2])
        self._x, self._y = self.xy[:, 0].copy(), self.xy[:, 1].copy()
        self.cell = float(cell)
        c = np.floor(self.xy / self.cell).astype(np.int64)
        order = np.lexsort((c[:, 1], c[:, 0]))
        c = c[order]
        cuts = np.flatnonzero(np.any(np.diff(c, axis=0) != 0, axis=1)) + 1
        bounds = np.r_[0, cuts, len(order)]
        self._cells = {(int(c[i, 0]), int(c[i, 1])): order[i:j] for i, j in zip(bounds[:-1], bounds[1:])}
        self._tree: cKDTree | None = None

    @property
    def tree(self) -> cKDTree:
        if self._tree is None:
            self._tree = cKDTree(self.xy)
        return self._tree

    def around(self, x: float, y: float) -> np.ndarray | None:
        """Indices of the points in the 3 x 3 cells around (x, y) (None when they hold none)."""
        cx, cy = math.floor(x / self.cell), math.floor(y / self.cell)
        cells = self._cells
        found = [cells[key] for key in ((cx + i, cy + j) for i in (-1, 0, 1) for j in (-1, 0, 1)) if key in cells]
        return np.concatenate(found) if found else None

    def query(self, x: float, y: float, k: int = 1) -> tuple[np.ndarray, np.ndarray]:
        """Distances (k,) and indices (k,) of the ``k`` points nearest (x, y), nearest first."""
        h = self.cell
        cand = self.around(x, y)
        if cand is not None and len(cand) >= k:
            cx, cy = math.floor(x / h), math.floor(y / h)
            dx, dy = self._x[cand] - x, self._y[cand] - y
            d2 = dx * dx + dy * dy
            sel = np.argsort(d2, kind="stable")[:k] if k > 1 else d2.argmin(keepdims=True)
            reach = min(x - (cx - 1) * h, (cx + 2) * h - x, y - (cy - 1) * h, (cy + 2) * h - y)
            if d2[sel[-1]] <= reach * reach:      # nothing outside the 3 x 3 cells can be nearer
                return np.sqrt(d2[sel]), cand[sel]
        d, i = self.tree.query([x, y], k)
        return np.atleast_1d(d), np.atleast_1d(i)

    def query_points(self, x: np.ndarray, y: np.ndarray, k: int = 1) -> tuple[np.ndarray, np.ndarray]:
        """Nearest neighbours of many points, shaped as ``cKDTree.query``: (n,) for k = 1, else (n, k).
        One point goes through :meth:`query`; two already cost more that way than one tree call."""
        x, y = np.atleast_1d(x), np.atleast_1d(y)
        if len(x) != 1:
            return self.tree.query(np.column_stack([x, y]), k)
        d, i = self.query(float(x[0]), float(y[0]), k)
        return (d, i) if k == 1 else (d[None, :], i[None, :])
