"""Input names, the sensors behind them, and the in-model conversion of the compact uint8 arrays.

Preprocessing hands over compact arrays (uint8 camera / LiDAR / raster map); every conversion to float
happens inside the model's forward, so training, driving and the ONNX export share it.
"""

from __future__ import annotations

import torch
from torch import Tensor, nn

SENSOR_OF_INPUT = {
    "rgb": "camera",
    "lidar": "lidar",
    "map": "map",
    "lanes": "map",
    "lane_count": "map",
    "radar": "radar",
    "radar_adj": "radar",
    "speed": "speed",
    "target_point": "gnss+imu",  # route target in the ego frame: GNSS position + IMU compass
    "command": "gnss+imu",  # route planner's RoadOption, from the GNSS position
}
SENSORS = ("camera", "lidar", "radar", "map", "speed", "gnss+imu")

IMAGENET_MEAN = (0.485, 0.456, 0.406)  # torchvision / TransFuser normalize_imagenet
IMAGENET_STD = (0.229, 0.224, 0.225)
LIDAR_CLIP = 5.0  # MMFN lidar_to_histogram_features: counts clipped at 5, divided by 5


def sensors_of(inputs: tuple[str, ...]) -> tuple[str, ...]:
    """The sensors the named inputs come from, in :data:`SENSORS` order."""
    used = {SENSOR_OF_INPUT[name] for name in inputs}
    return tuple(s for s in SENSORS if s in used)


class RGBNormalize(nn.Module):
    """uint8 RGB (B, 3, H, W) -> x / 255 then ImageNet mean / std (spec §9 item 7: proper /255)."""

    def __init__(self):
        super().__init__()
        std = torch.tensor(IMAGENET_STD).view(1, 3, 1, 1)
        self.register_buffer("scale", 1.0 / (255.0 * std), persistent=False)
        self.register_buffer("shift", -torch.tensor(IMAGENET_MEAN).view(1, 3, 1, 1) / std, persistent=False)

    def forward(self, rgb: Tensor) -> Tensor:
        return rgb.to(self.scale.dtype) * self.scale + self.shift


def lidar_to_float(lidar: Tensor) -> Tensor:
    """uint8 counts 0..5 (B, 2, H, W) -> [0, 1]."""
    return lidar.to(torch.float32) / LIDAR_CLIP


def map_to_float(raster: Tensor) -> Tensor:
    """uint8 raster map (B, 3, H, W) -> float 0..255, not normalised (spec §3.4)."""
    return raster.to(torch.float32)
