"""LiDAR sweep -> 2-channel BEV histogram (mmfn-spec 3.1, MMFN ``lidar_to_histogram_features``)."""

from __future__ import annotations

import numpy as np

from mmfn.preprocess.config import LidarGrid

__all__ = ["lidar_histogram"]


def _bins(v: np.ndarray, edges: np.ndarray) -> np.ndarray:
    """Bin of each value in [edges[0], edges[-1]] as ``np.histogram`` puts it (the last bin closed).

    ``floor((v - lo) / width)`` is off by one only within rounding of an edge, so one comparison
    with the actual ``edges`` on either side makes it exactly ``searchsorted(edges, v, 'right') - 1``.
    """
    n = len(edges) - 1
    i = ((v - edges[0]) * (n / (edges[-1] - edges[0]))).astype(np.intp)     # v >= lo: truncation = floor
    np.clip(i, 0, n - 1, out=i)
    i -= v < edges[i]
    i += v >= edges[i + 1]
    return np.minimum(i, n - 1, out=i)                                        # v == hi: the last bin


def lidar_histogram(points: np.ndarray, grid: LidarGrid) -> np.ndarray:
    """(2, x_bins, y_bins) uint8 point counts clipped at ``grid.clip``, index [c, x_bin, y_bin].

    ``points`` (N, >= 3) in the sensor frame (x left, y forward, z up); y := -y (backward), channel 0
    holds z <= split_z, channel 1 z > split_z.  Equal to ``np.histogram2d(x, -y, (x_edges, y_edges))``
    per channel (points outside the edges or NaN dropped, the last bin closed), with one bincount.
    Comparisons are in float64 as np.histogram2d's; temporaries are kept small (large fresh arrays
    cost page faults that would dominate).
    """
    pts = np.asarray(points)
    xe, ye = grid.x_edges(), grid.y_edges()
    x, y, z = pts[:, 0], -pts[:, 1], pts[:, 2]
    ok = (x >= xe[0]) & (x <= xe[-1]) & (y >= ye[0]) & (y <= ye[-1]) & ~np.isnan(z)
    x, y, above = x[ok], y[ok], z[ok] > grid.split_z
    cell = _bins(x, xe)
    cell += above * grid.x_bins
    cell *= grid.y_bins
    cell += _bins(y, ye)
    counts = np.bincount(cell, minlength=2 * grid.x_bins * grid.y_bins)
    np.minimum(counts, grid.clip, out=counts)
    return counts.astype(np.uint8).reshape(grid.shape)
