"""Exact k nearest neighbours of points among fixed 2D points, cheaper per call than a k-d tree.

scipy's ``cKDTree.query`` costs about 50 us per call whatever the tree size, and simulation code asks
for single points every tick.  :class:`PointGrid` buckets the points in square cells (a dense grid in
CSR form): the 3 x 3 cells around a query hold its answer whenever its k-th distance does not reach
past them, which a compiled kernel checks; the k-d tree answers the rest.  Same neighbours and
distances as the tree, bit for bit (ties between equal distances aside: the grid takes the lowest
index).
"""

from __future__ import annotations

import math

import numpy as np
from scipy.spatial import cKDTree

from mmfnsim.jit import kernel

MAX_CELLS = 1 << 22        # a larger extent gets coarser cells (still exact, just more candidates each)


class PointGrid:
    """Fixed 2D points (N, 2+) bucketed in ``cell``-metre squares."""

    def __init__(self, points: np.ndarray, cell: float = 4.0):
        self.xy = np.ascontiguousarray(np.asarray(points, float)[:, :2])
        self._x, self._y = self.xy[:, 0].copy(), self.xy[:, 1].copy()
        self.cell = float(cell)
        if len(self.xy):
            while True:
                c = np.floor(self.xy / self.cell).astype(np.int64)
                lo, hi = c.min(axis=0), c.max(axis=0)
                if (hi[0] - lo[0] + 1) * (hi[1] - lo[1] + 1) <= MAX_CELLS:
                    break
                self.cell *= 2.0
        else:
            c, lo, hi = np.zeros((0, 2), np.int64), np.zeros(2, np.int64), -np.ones(2, np.int64)
        self._c0 = (int(lo[0]), int(lo[1]))
        self._nx, self._ny = int(hi[0] - lo[0] + 1), int(hi[1] - lo[1] + 1)
        flat = (c[:, 0] - lo[0]) * self._ny + (c[:, 1] - lo[1])
        self._order = np.argsort(flat, kind="stable")       # points cell after cell, each cell in index order
        self._start = np.searchsorted(flat[self._order], np.arange(self._nx * self._ny + 1)).astype(np.int64)
        self._tree: cKDTree | None = None

    @property
    def tree(self) -> cKDTree:
        if self._tree is None:
            self._tree = cKDTree(self.xy)
        return self._tree

    def around(self, x: float, y: float) -> np.ndarray | None:
        """Indices of the points in the 3 x 3 cells around (x, y) (None when they hold none)."""
        (c0x, c0y), ny = self._c0, self._ny
        cx, cy = math.floor(x / self.cell) - c0x, math.floor(y / self.cell) - c0y
        lo, hi = max(cy - 1, 0), min(cy + 1, ny - 1)
        if lo > hi:
            return None
        rows = [self._order[self._start[f]:self._start[f + hi - lo + 1]]
                for f in ((gx * ny + lo) for gx in (cx - 1, cx, cx + 1) if 0 <= gx < self._nx)]
        found = np.concatenate(rows) if rows else np.zeros(0, np.int64)
        return found if found.size else None

    def query(self, x: float, y: float, k: int = 1) -> tuple[np.ndarray, np.ndarray]:
        """Distances (k,) and indices (k,) of the ``k`` points nearest (x, y), nearest first."""
        d, i = self.query_points(np.array([x], float), np.array([y], float), k)
        return (d, i) if k == 1 else (d[0], i[0])

    def query_points(self, x: np.ndarray, y: np.ndarray, k: int = 1) -> tuple[np.ndarray, np.ndarray]:
        """Nearest neighbours of many points, shaped as ``cKDTree.query``: (n,) for k = 1, else (n, k).

        Equal distances (lanes that start at the same point) are broken by the lowest index for one
        point and as the tree does for several (simulation results depend on which lane wins, so the
        grid hands those points to the tree)."""
        x, y = np.atleast_1d(np.asarray(x, float)), np.atleast_1d(np.asarray(y, float))
        d, i, ok = _grid_query(x, y, int(k), self._x, self._y, self._order, self._start, self._c0[0], self._c0[1],
                               self._nx, self._ny, self.cell, len(x) != 1)
        if not ok.all():
            rest = (~ok).nonzero()[0]
            d_t, i_t = self.tree.query(np.column_stack([x[rest], y[rest]]), k)
            d[rest], i[rest] = d_t.reshape(len(rest), k), i_t.reshape(len(rest), k)
        return (d[:, 0], i[:, 0]) if k == 1 else (d, i)


@kernel
def _grid_query(qx, qy, k, px, py, order, start, c0x, c0y, nx, ny, h, ties_to_tree):
    """The k nearest points of each query among its 3 x 3 cells (stable on equal distances), and whether
    that answer is exact (k candidates, the k-th no farther than the cells reach; with ``ties_to_tree``
    also no two equal distances among the k + 1 nearest)."""
    n = len(qx)
    dist, idx = np.empty((n, k)), np.empty((n, k), np.int64)
    ok = np.zeros(n, np.bool_)
    keep = k + 1 if ties_to_tree else k      # one more to see a tie at the k-th place
    bd, bi = np.empty(keep), np.empty(keep, np.int64)
    for q in range(n):
        x, y = qx[q], qy[q]
        if not (np.isfinite(x) and np.isfinite(y)):
            continue
        cx, cy = int(np.floor(x / h)), int(np.floor(y / h))
        lo, hi = max(cy - 1, c0y), min(cy + 1, c0y + ny - 1)
        got = 0
        for gx in range(max(cx - 1, c0x), min(cx + 1, c0x + nx - 1) + 1):
            if lo > hi:
                break
            f = (gx - c0x) * ny + (lo - c0y)
            for t in range(start[f], start[f + hi - lo + 1]):
                p = order[t]
                dx, dy = px[p] - x, py[p] - y
                d2 = dx * dx + dy * dy
                pos = min(got, keep)
                while pos > 0 and bd[pos - 1] > d2:
                    pos -= 1
                if pos < keep:
                    for s in range(min(got, keep - 1), pos, -1):
                        bd[s], bi[s] = bd[s - 1], bi[s - 1]
                    bd[pos], bi[pos] = d2, p
                got += 1
        if got < k:
            continue
        reach = min(x - (cx - 1) * h, (cx + 2) * h - x, y - (cy - 1) * h, (cy + 2) * h - y)
        if ties_to_tree:                        # points outside lie at >= reach: strictly farther
            tied = not bd[k - 1] < reach * reach
            for s in range(1, min(got, keep)):
                tied |= bd[s] == bd[s - 1]
            if tied:
                continue
        if bd[k - 1] <= reach * reach:          # nothing outside the 3 x 3 cells can be nearer
            ok[q] = True
            for s in range(k):
                dist[q, s], idx[q, s] = np.sqrt(bd[s]), bi[s]
    return dist, idx, ok
