"""Synthetic batches in the compact dtypes of mmfn.preprocess, for every model input and label."""

from __future__ import annotations

import torch

SIZES = {"paper": {"image": 256, "lidar": 256, "lanes": 12}, "cpu": {"image": 128, "lidar": 128, "lanes": 12}}


def make_batch(preset: str, batch: int = 2, seed: int = 0, lanes: int | None = None) -> dict[str, torch.Tensor]:
    """Every input and label name of the plan's table, random but plausible (``lanes``: Lmax)."""
    g = torch.Generator().manual_seed(seed)
    s = {**SIZES[preset], **({"lanes": lanes} if lanes else {})}
    radar = torch.randn(batch, 81, 5, generator=g)
    lane_count = torch.randint(1, s["lanes"] + 1, (batch,), generator=g)
    lanes = torch.randn(batch, s["lanes"], 10, 5, generator=g) * 10
    lanes[torch.arange(s["lanes"])[None, :] >= lane_count[:, None]] = 0.0
    return {
        "rgb": torch.randint(0, 256, (batch, 3, s["image"], s["image"]), generator=g, dtype=torch.uint8),
        "lidar": torch.randint(0, 6, (batch, 2, s["lidar"], s["lidar"]), generator=g, dtype=torch.uint8),
        "map": torch.randint(0, 256, (batch, 3, s["image"], s["image"]), generator=g, dtype=torch.uint8),
        "lanes": lanes,
        "lane_count": lane_count,
        "radar": radar,
        "radar_adj": radar[:, None, :, 1] - radar[:, :, None, 1],
        "speed": torch.rand(batch, generator=g) * 8,
        "target_point": torch.randn(batch, 2, generator=g) * 10,
        "command": torch.randint(1, 7, (batch,), generator=g),
        "waypoints": torch.randn(batch, 4, 2, generator=g),
        "steer": torch.rand(batch, generator=g) * 2 - 1,
        "throttle": torch.rand(batch, generator=g) * 0.75,
        "brake": (torch.rand(batch, generator=g) > 0.8).float(),
    }
