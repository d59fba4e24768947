"""The autoregressive GRU waypoint head (spec §4.2; AIM's variant §4.6) and the waypoint L1 loss."""

from __future__ import annotations

import torch
import torch.nn.functional as F
from torch import Tensor, nn


class WaypointHead(nn.Module):
    """feature (B, in_dim) + target point (B, 2) -> ``pred_len`` waypoints (B, pred_len, 2), E_wp metres.

    ``join`` = MLP with a ReLU after each layer; its output (``mlp_dims[-1]``) is the GRU's initial hidden
    state. Each step: z = GRUCell(x + target, z) (TransFuser / MMFN: the target point is ADDED to the
    input, GRU input 2) or GRUCell(concat[x, target], z) (AIM: ``concat_target``, GRU input 4); then
    x = x + Linear(z). Names (join / decoder / output) as TransFuser's.
    """

    def __init__(self, in_dim: int, mlp_dims: tuple[int, ...], pred_len: int, concat_target: bool = False):
        super().__init__()
        layers: list[nn.Module] = []
        for d_in, d_out in zip((in_dim, *mlp_dims[:-1]), mlp_dims):
            layers += [nn.Linear(d_in, d_out), nn.ReLU()]
        self.join = nn.Sequential(*layers)
        self.decoder = nn.GRUCell(4 if concat_target else 2, mlp_dims[-1])
        self.output = nn.Linear(mlp_dims[-1], 2)
        self.pred_len = pred_len
        self.concat_target = concat_target

    def forward(self, feature: Tensor, target_point: Tensor) -> Tensor:
        z = self.join(feature)
        x = torch.zeros_like(target_point)
        waypoints = []
        for _ in range(self.pred_len):
            x_in = torch.cat([x, target_point], 1) if self.concat_target else x + target_point
            z = self.decoder(x_in, z)
            x = x + self.output(z)
            waypoints.append(x)
        return torch.stack(waypoints, 1)


def waypoint_l1(out: dict[str, Tensor], batch: dict[str, Tensor]) -> Tensor:
    """Mean L1 over the B x pred_len x 2 waypoint coordinates (TransFuser / MMFN / AIM training loss)."""
    return F.l1_loss(out["waypoints"], batch["waypoints"].to(out["waypoints"].dtype))
