"""Camera image -> the network's RGB input (mmfn-spec 2.3 ``scale_and_crop_image(scale=1, crop=256)``)."""

from __future__ import annotations

import cv2
import numpy as np

__all__ = ["CROP", "bgra_to_rgb", "camera_input", "resize_chw"]

CROP = 256


def resize_chw(image: np.ndarray, size: int) -> np.ndarray:
    """(size, size) HWC uint8 image -> (3, size, size) CHW; cv2.INTER_AREA when the size differs."""
    if image.shape[0] != size or image.shape[1] != size:
        image = cv2.resize(image, (size, size), interpolation=cv2.INTER_AREA)
    return np.ascontiguousarray(image.transpose(2, 0, 1))


def camera_input(rgb: np.ndarray, size: int = CROP) -> np.ndarray:
    """(3, size, size) uint8: the central 256 x 256 window of an (H, W, 3) RGB image, resized to ``size``.

    Rows h // 2 - 128 .. h // 2 + 128, columns w // 2 - 128 .. w // 2 + 128 (400 x 300: rows 22..278,
    columns 72..328).
    """
    h, w = rgb.shape[:2]
    if h < CROP or w < CROP or rgb.ndim != 3 or rgb.shape[2] != 3:
        raise ValueError(f"camera image of shape {rgb.shape}: (H >= {CROP}, W >= {CROP}, 3) expected")
    r, c = h // 2 - CROP // 2, w // 2 - CROP // 2
    return resize_chw(rgb[r:r + CROP, c:c + CROP], size)


def bgra_to_rgb(bgra: np.ndarray) -> np.ndarray:
    """(H, W, 3) RGB from the leaderboard camera layout (H, W, 4) BGRA uint8."""
    return np.ascontiguousarray(bgra[..., 2::-1])
