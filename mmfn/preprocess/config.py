"""Preprocessing constants: one frozen config per model preset (mmfn-spec 3), saved into checkpoints.

:data:`PAPER` is MMFN's preprocessing (256 px camera crop and raster map, 256 x 256 LiDAR bins of
0.125 m); :data:`CPU` keeps every metric extent and halves the resolutions (128 px, 0.25 m bins).
:data:`PREPROCESS_VERSION` changes whenever a function of this package changes its output for the
same config, so a cache or checkpoint built before can be told apart.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field, replace

import numpy as np

__all__ = ["CPU", "LIDAR_GRIDS", "MMFN_GRID", "PAPER", "PREPROCESS_VERSION", "TF_GRID", "LidarGrid", "PreprocessConfig"]

PREPROCESS_VERSION = 2                              # 2: command = the target node's (far_command)


@dataclass(frozen=True)
class LidarGrid:
    """The BEV histogram of mmfn-spec 3.1: axis 0 = sensor x (ego left), axis 1 = -sensor y (ego backward)."""

    x_range: tuple[float, float] = (-16.0, 16.0)    # MMFN dataloader: 16 m left / right
    y_range: tuple[float, float] = (-24.0, 8.0)     # after y := -y: 24 m ahead, 8 m behind
    x_bins: int = 256                               # 0.125 m cells (8 px / m)
    y_bins: int = 256
    split_z: float = -2.0                           # channel 0: z <= -2.0 (ground), 1: above
    clip: int = 5                                   # hist_max_per_pixel

    def x_edges(self) -> np.ndarray:
        return np.linspace(self.x_range[0], self.x_range[1], self.x_bins + 1)

    def y_edges(self) -> np.ndarray:
        return np.linspace(self.y_range[0], self.y_range[1], self.y_bins + 1)

    @property
    def shape(self) -> tuple[int, int, int]:
        return (2, self.x_bins, self.y_bins)


MMFN_GRID = LidarGrid()
#: TransFuser cvpr2021 transfuser/data.py: linspace(-32, 33, 257) x linspace(-32, 0, 257) (spec 3.1, 9 item 6)
TF_GRID = LidarGrid(x_range=(-32.0, 33.0), y_range=(-32.0, 0.0))
LIDAR_GRIDS = {"mmfn": MMFN_GRID, "tf": TF_GRID}


@dataclass(frozen=True)
class PreprocessConfig:
    image_size: int = 256                           # 256 x 256 centre crop (spec 2.3), resized when smaller
    lidar: LidarGrid = field(default_factory=LidarGrid)
    map_size: int = 256                             # raster map 256 x 256 px, 8 px / m (spec 3.4)
    max_lanes: int = 256                            # lanes kept (file order); recorded maps hold <= 249, see below
    radar_points: int = 81                          # radar_to_size max_size (81, 5) (spec 3.2)

    def to_dict(self) -> dict:
        d = asdict(self)
        d["lidar"] = {k: list(v) if isinstance(v, tuple) else v for k, v in d["lidar"].items()}
        return d

    def with_lidar_grid(self, name: str) -> PreprocessConfig:
        """The same config on the named grid (``mmfn`` or ``tf``, :data:`LIDAR_GRIDS`), bins kept."""
        if name not in LIDAR_GRIDS:
            raise ValueError(f"unknown LiDAR grid {name!r} (choose from {', '.join(LIDAR_GRIDS)})")
        grid = replace(LIDAR_GRIDS[name], x_bins=self.lidar.x_bins, y_bins=self.lidar.y_bins)
        return replace(self, lidar=grid)

    @classmethod
    def from_dict(cls, d: dict) -> PreprocessConfig:
        lidar = {k: tuple(v) if isinstance(v, list) else v for k, v in d["lidar"].items()}
        return cls(**{**d, "lidar": LidarGrid(**lidar)})


# Lanes per recorded vector map (9102 frames of short routes in the 6 towns): p50 72, p90 127,
# p99 191, p99.9 218, max 249 (Gridford's junctions; a pose every 5 m along every lane of the 6
# towns also peaks at 249).  PAPER keeps 256 (nothing truncated); CPU 192 truncates 1.0 % of the
# frames (4.6 % of Gridford's).
PAPER = PreprocessConfig()
CPU = PreprocessConfig(image_size=128, lidar=LidarGrid(x_bins=128, y_bins=128), map_size=128, max_lanes=192)
