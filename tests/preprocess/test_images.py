"""Camera crop / resize, the BGRA layout, the raster map input."""

from __future__ import annotations

import cv2
import numpy as np
import pytest

from mmfn.preprocess.camera import bgra_to_rgb, camera_input
from mmfn.preprocess.raster import map_input


def _image(h: int, w: int) -> np.ndarray:
    rng = np.random.default_rng(1)
    return rng.integers(0, 256, (h, w, 3), dtype=np.uint8)


def test_centre_crop_of_the_400x300_camera():
    rgb = _image(300, 400)
    out = camera_input(rgb, 256)
    assert out.shape == (3, 256, 256) and out.dtype == np.uint8 and out.flags.c_contiguous
    # rows h/2 - 128 = 22 .., columns w/2 - 128 = 72 ..; CHW
    assert np.array_equal(out, rgb[22:278, 72:328].transpose(2, 0, 1))
    assert out[1, 0, 0] == rgb[22, 72, 1] and out[2, 255, 255] == rgb[277, 327, 2]


def test_resized_with_inter_area():
    rgb = _image(300, 400)
    out = camera_input(rgb, 128)
    assert out.shape == (3, 128, 128)
    # INTER_AREA at exactly half size is the rounded mean of each 2 x 2 block
    crop = rgb[22:278, 72:328].astype(np.float64)
    mean = crop.reshape(128, 2, 128, 2, 3).mean((1, 3))
    assert np.abs(out.transpose(1, 2, 0) - mean).max() <= 0.5 + 1e-9
    assert np.array_equal(out, cv2.resize(rgb[22:278, 72:328], (128, 128), interpolation=cv2.INTER_AREA)
                          .transpose(2, 0, 1))


def test_too_small_image_is_refused():
    with pytest.raises(ValueError, match="camera image"):
        camera_input(_image(200, 400), 256)


def test_bgra_to_rgb():
    bgra = np.zeros((2, 3, 4), np.uint8)
    bgra[..., 0], bgra[..., 1], bgra[..., 2], bgra[..., 3] = 10, 20, 30, 255
    rgb = bgra_to_rgb(bgra)
    assert rgb.shape == (2, 3, 3) and rgb[0, 0].tolist() == [30, 20, 10] and rgb.flags.c_contiguous


def test_map_input_keeps_values_and_halves_with_area():
    m = np.zeros((256, 256, 3), np.uint8)
    m[:, :] = (105, 105, 105)
    m[128:130, 128:130] = (52, 226, 138)
    full = map_input(m, 256)
    assert full.shape == (3, 256, 256) and np.array_equal(full, m.transpose(2, 0, 1))
    half = map_input(m, 128)
    assert half.shape == (3, 128, 128) and half[:, 64, 64].tolist() == [52, 226, 138]
    assert half[:, 0, 0].tolist() == [105, 105, 105]
