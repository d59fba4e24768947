"""One frame -> the network inputs: the one path used by the training cache and the driving agents.

``frame`` has the keys of :func:`mmfn.data.formats.load_frame` (``rgb`` (H, W, 3) RGB uint8,
``lidar`` (N, 4), ``radar`` (N, 5), ``maps`` (256, 256, 3) RGB, ``vectormap`` (L, 10, 5),
``measurements`` with ``speed``, ``far_command``, ``x``, ``y``, ``theta``, ``x_command``, ``y_command``);
only the keys the requested inputs need must be there.
"""

from __future__ import annotations

import numpy as np

from mmfn.data.labels import target_point
from mmfn.preprocess.camera import camera_input
from mmfn.preprocess.config import PreprocessConfig
from mmfn.preprocess.lidar import lidar_histogram
from mmfn.preprocess.radar import radar_adjacency, select_radar
from mmfn.preprocess.raster import map_input
from mmfn.preprocess.vectormap import lane_input

__all__ = ["INPUT_NAMES", "frame_inputs", "input_spec"]

#: every model input (names, shapes and dtypes in :func:`input_spec`)
INPUT_NAMES = ("rgb", "lidar", "map", "lanes", "lane_count", "radar", "radar_adj", "speed", "target_point",
               "command")


def input_spec(cfg: PreprocessConfig) -> dict[str, tuple[tuple[int, ...], np.dtype]]:
    """Per input name its per-sample shape and dtype under ``cfg``."""
    s, m, r = cfg.image_size, cfg.map_size, cfg.radar_points
    return {"rgb": ((3, s, s), np.dtype(np.uint8)), "lidar": (cfg.lidar.shape, np.dtype(np.uint8)),
            "map": ((3, m, m), np.dtype(np.uint8)), "lanes": ((cfg.max_lanes, 10, 5), np.dtype(np.float32)),
            "lane_count": ((), np.dtype(np.int64)), "radar": ((r, 5), np.dtype(np.float32)),
            "radar_adj": ((r, r), np.dtype(np.float32)), "speed": ((), np.dtype(np.float32)),
            "target_point": ((2,), np.dtype(np.float32)), "command": ((), np.dtype(np.int64))}


def frame_inputs(frame: dict, cfg: PreprocessConfig, names=INPUT_NAMES) -> dict[str, np.ndarray]:
    """The inputs ``names`` (a subset of :data:`INPUT_NAMES`) of one frame, compact dtypes (uint8 images)."""
    unknown = sorted(set(names) - set(INPUT_NAMES))
    if unknown:
        raise ValueError(f"unknown input names {unknown} (known: {', '.join(INPUT_NAMES)})")
    out: dict[str, np.ndarray] = {}
    if "rgb" in names:
        out["rgb"] = camera_input(frame["rgb"], cfg.image_size)
    if "lidar" in names:
        out["lidar"] = lidar_histogram(frame["lidar"], cfg.lidar)
    if "map" in names:
        out["map"] = map_input(frame["maps"], cfg.map_size)
    if "lanes" in names or "lane_count" in names:
        lanes, count = lane_input(frame["vectormap"], cfg.max_lanes)
        out.update({k: v for k, v in (("lanes", lanes), ("lane_count", count)) if k in names})
    if "radar" in names or "radar_adj" in names:
        radar = select_radar(frame["radar"], cfg.radar_points)
        out.update({k: v for k, v in (("radar", radar), ("radar_adj", radar_adjacency(radar))) if k in names})
    m = frame.get("measurements")
    if "speed" in names:
        out["speed"] = np.float32(m["speed"])
    if "target_point" in names:
        out["target_point"] = target_point(m).astype(np.float32)
    if "command" in names:
        out["command"] = np.int64(m["far_command"])   # the target node's command (mmfn.agents.sensing)
    return {k: np.asarray(v) for k, v in out.items()}
