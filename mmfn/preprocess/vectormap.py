"""Rough lanes -> the VectorNet input: a fixed number of lanes plus the count (mmfn-spec 3.3, 4.4)."""

from __future__ import annotations

import numpy as np

__all__ = ["lane_input"]


def lane_input(lanes: np.ndarray, max_lanes: int) -> tuple[np.ndarray, np.int64]:
    """((max_lanes, 10, 5) float32, count int64): the first ``max_lanes`` lanes in file order, zero-padded.

    The recorded (1, 10, 5) zeros of a frame without lanes count as one lane, as in MMFN (and so
    does an empty (0, 10, 5) array: the count is at least 1).
    """
    lanes = np.asarray(lanes, np.float32)
    if lanes.ndim != 3 or lanes.shape[1:] != (10, 5):
        raise ValueError(f"vector map of shape {lanes.shape}: (L, 10, 5) expected")
    kept = lanes[:max_lanes]
    out = np.zeros((max_lanes, 10, 5), np.float32)
    out[:len(kept)] = kept
    return out, np.int64(max(len(kept), 1))
