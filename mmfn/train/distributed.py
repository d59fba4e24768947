"""Data-parallel training through torchrun: process group, batch sharding, batch norm across ranks.

``torchrun --nproc-per-node N -m mmfn.train ...`` sets ``RANK`` / ``WORLD_SIZE`` / ``LOCAL_RANK``;
every rank draws the same global batch order and takes its contiguous share of each global batch,
so N processes with batch B/N each compute the gradient of the same global batch of B as one
process does.  Batch statistics are taken over the global batch too: torch's ``SyncBatchNorm`` on
CUDA, :class:`GlobalBatchNorm2d` (differentiable all-reduce, works on gloo) on CPU.
"""

from __future__ import annotations

import os
from dataclasses import dataclass

import torch
import torch.distributed as dist
from torch import nn

__all__ = ["Dist", "GlobalBatchNorm2d", "init_distributed", "shard", "wrap_model"]


@dataclass(frozen=True)
class Dist:
    rank: int = 0
    world: int = 1
    local_rank: int = 0

    @property
    def main(self) -> bool:
        return self.rank == 0

    @property
    def active(self) -> bool:
        return self.world > 1


def init_distributed(device: torch.device) -> Dist:
    """A process group when launched by torchrun (NCCL on CUDA, gloo on CPU); single process otherwise."""
    world = int(os.environ.get("WORLD_SIZE", "1"))
    if world <= 1:
        return Dist()
    if not dist.is_initialized():
        dist.init_process_group("nccl" if device.type == "cuda" else "gloo")
    return Dist(dist.get_rank(), dist.get_world_size(), int(os.environ.get("LOCAL_RANK", "0")))


def shard(batch: list[int] | range, d: Dist) -> list[int]:
    """This rank's contiguous share of a global batch (its size must divide by the world size)."""
    n = len(batch) // d.world
    return list(batch[d.rank * n:(d.rank + 1) * n])


class _SumOverRanks(torch.autograd.Function):
    """all_reduce(SUM) whose backward sums the gradients over the ranks as well."""

    @staticmethod
    def forward(ctx, x: torch.Tensor) -> torch.Tensor:
        x = x.clone()
        dist.all_reduce(x)
        return x

    @staticmethod
    def backward(ctx, grad: torch.Tensor) -> torch.Tensor:
        grad = grad.clone()
        dist.all_reduce(grad)
        return grad


class GlobalBatchNorm2d(nn.BatchNorm2d):
    """BatchNorm2d whose training statistics span every rank's batch (gloo-capable SyncBatchNorm).

    Keeps BatchNorm2d's parameter and buffer names, so weights load either way.
    """

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        if not self.training:
            return super().forward(x)
        n = torch.tensor([x.shape[0] * x.shape[2] * x.shape[3]], dtype=x.dtype, device=x.device)
        sums = torch.cat([x.sum((0, 2, 3)), (x * x).sum((0, 2, 3)), n])
        sums = _SumOverRanks.apply(sums)
        c = x.shape[1]
        count = sums[-1]
        mean = sums[:c] / count
        var = sums[c:2 * c] / count - mean * mean
        with torch.no_grad():
            self.num_batches_tracked += 1
            m = self.momentum
            self.running_mean.mul_(1 - m).add_(m * mean.detach())
            self.running_var.mul_(1 - m).add_(m * var.detach() * count / (count - 1))
        shape = (1, c, 1, 1)
        y = (x - mean.view(shape)) * torch.rsqrt(var.view(shape) + self.eps)
        return y * self.weight.view(shape) + self.bias.view(shape)


def _global_batchnorm(module: nn.Module) -> nn.Module:
    for name, child in module.named_children():
        if type(child) is nn.BatchNorm2d:
            new = GlobalBatchNorm2d(child.num_features, child.eps, child.momentum, child.affine,
                                    child.track_running_stats)
            new.weight, new.bias = child.weight, child.bias        # the same Parameters: the optimiser holds them
            new.running_mean, new.running_var = child.running_mean, child.running_var
            new.num_batches_tracked = child.num_batches_tracked
            setattr(module, name, new)
        else:
            _global_batchnorm(child)
    return module


def wrap_model(model: nn.Module, d: Dist, device: torch.device) -> nn.Module:
    """DistributedDataParallel with global batch norm when the run is distributed; the model otherwise."""
    if not d.active:
        return model
    if device.type == "cuda":
        model = nn.SyncBatchNorm.convert_sync_batchnorm(model)
        return nn.parallel.DistributedDataParallel(model, device_ids=[device.index])
    return nn.parallel.DistributedDataParallel(_global_batchnorm(model))
