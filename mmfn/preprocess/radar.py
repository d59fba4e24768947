"""Radar detections -> the fixed 81 x 5 point set and its adjacency (mmfn-spec 3.2, MMFN ``radar_to_size``)."""

from __future__ import annotations

import numpy as np

__all__ = ["RADAR_POINTS", "radar_adjacency", "select_radar"]

RADAR_POINTS = 81          # max_size (81, 5)


def select_radar(points: np.ndarray, n: int = RADAR_POINTS) -> np.ndarray:
    """(n, 5) float32: ``points`` (N, 5) [depth, altitude, azimuth, velocity, is_front] cut or zero-padded.

    With N > n the N - n rows of the largest "time to reach" |depth / velocity| are dropped
    (velocity 0, 0 / 0 and overflow count as infinite: dropped first); among equal times the later rows
    go first.  The kept rows stay in their order.
    """
    pts = np.asarray(points, np.float32).reshape(-1, 5)
    if len(pts) > n:
        with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
            ttr = np.abs(pts[:, 0] / pts[:, 3])
        ttr[np.isnan(ttr)] = np.inf
        keep = np.sort(np.argsort(ttr, kind="stable")[:n])
        pts = pts[keep]
    out = np.zeros((n, 5), np.float32)
    out[:len(pts)] = pts
    return out


def radar_adjacency(points: np.ndarray) -> np.ndarray:
    """(..., n, n) float32 with adj[i, j] = p[j, 1] - p[i, 1] (altitude column; edge i -> j iff adj > 0)."""
    alt = np.asarray(points, np.float32)[..., 1]
    return alt[..., None, :] - alt[..., :, None]
