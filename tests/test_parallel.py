"""fork_pool: workers forked while OpenCV's thread pool is alive in the parent do not deadlock."""

from __future__ import annotations

import cv2
import numpy as np

from mmfnsim.parallel import fork_pool


def _blur_sum(seed: int) -> float:
    img = np.random.default_rng(seed).integers(0, 255, (600, 600, 3), dtype=np.uint8)
    return float(cv2.GaussianBlur(img, (15, 15), 0).sum()) + cv2.getNumThreads() * 0.0


def test_workers_start_after_the_parent_ran_opencv_in_parallel():
    before = cv2.getNumThreads()
    cv2.setNumThreads(2)
    try:
        _blur_sum(0)                                   # the parent's OpenCV pool is up and waiting
        with fork_pool(2) as pool:
            got = [r.get(timeout=60) for r in [pool.apply_async(_blur_sum, (s,)) for s in range(4)]]
        assert got == [_blur_sum(s) for s in range(4)]
        assert cv2.getNumThreads() == 2                # restored in the parent
    finally:
        cv2.setNumThreads(before)
