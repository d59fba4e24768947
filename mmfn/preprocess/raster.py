"""Raster map -> the MMFN-Image map input (mmfn-spec 3.4: CHW, values fed unnormalised)."""

from __future__ import annotations

import numpy as np

from mmfn.preprocess.camera import resize_chw

__all__ = ["map_input"]


def map_input(map_hwc: np.ndarray, size: int = 256) -> np.ndarray:
    """(3, size, size) uint8 from the (256, 256, 3) RGB raster; cv2.INTER_AREA when ``size`` != 256.

    INTER_AREA averages the 1 px centre lines and markings into the smaller image instead of
    dropping every other one (nearest neighbour would), so the small map keeps them as blends.
    """
    if map_hwc.ndim != 3 or map_hwc.shape[2] != 3:
        raise ValueError(f"raster map of shape {map_hwc.shape}: (H, W, 3) expected")
    return resize_chw(map_hwc, size)
