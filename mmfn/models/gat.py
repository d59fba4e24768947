"""MMFN's radar graph attention network (spec §4.5; model_rad.py ``SpGAT``), parameter names as MMFN's.

Per head: Wh = x W (N, 2*hid); scores e = LeakyReLU(Wh a) (N, hid = N); attention = softmax over j of e[i, j]
where adj[i, j] > 0, else -9e15 (a node without an outgoing edge attends uniformly to all nodes);
out = ELU(attention @ Wh). The heads are concatenated along the node axis (heads*N, 2*hid), then
mlp_1 (2*hid -> d1) on ELU, transpose, mlp_2 (heads*N -> d2), reshape to (C, h, w) with d1*d2 = C*h*w,
log_softmax over the channels.
"""

from __future__ import annotations

import torch
import torch.nn.functional as F
from torch import Tensor, nn

from mmfn.models.errors import ModelError

NO_EDGE = -9e15  # pyGAT / MMFN zero_vec value
XAVIER_GAIN = 1.414  # pyGAT / MMFN init of W and a


class GraphAttentionHead(nn.Module):
    """One attention head (MMFN ``SpGraphAttentionLayer``, dense batched form)."""

    def __init__(self, n_feat: int, n_hidden: int, alpha: float, dropout: float):
        super().__init__()
        self.W = nn.Parameter(torch.empty(n_feat, 2 * n_hidden))
        self.a = nn.Parameter(torch.empty(2 * n_hidden, n_hidden))
        nn.init.xavier_normal_(self.W, gain=XAVIER_GAIN)
        nn.init.xavier_normal_(self.a, gain=XAVIER_GAIN)
        self.alpha = alpha
        self.dropout = nn.Dropout(dropout)

    def forward(self, x: Tensor, edges: Tensor) -> Tensor:
        wh = x @ self.W  # (B, N, 2*hid)
        e = F.leaky_relu(wh @ self.a, self.alpha)  # (B, N, N)
        attention = self.dropout(torch.where(edges, e, torch.full_like(e, NO_EDGE)).softmax(-1))
        return F.elu(attention @ wh)


class RadarGAT(nn.Module):
    """radar (B, N, n_feat), radar_adj (B, N, N) -> log-probabilities over channels (B, C, h, w)."""

    def __init__(self, n_feat: int, n_nodes: int, n_hidden: int, n_heads: int, alpha: float, dropout: float,
                 mlp_dim: int, out_shape: tuple[int, int, int]):
        super().__init__()
        c, h, w = out_shape
        if n_hidden != n_nodes or (c * h * w) % mlp_dim:
            raise ModelError(f"RadarGAT needs n_hidden == n_nodes (scores are N x N) and mlp_dim dividing C*h*w; "
                             f"got n_hidden={n_hidden}, n_nodes={n_nodes}, mlp_dim={mlp_dim}, out_shape={out_shape}")
        self.out_shape = tuple(out_shape)
        for i in range(n_heads):
            self.add_module(f"attention_{i}", GraphAttentionHead(n_feat, n_hidden, alpha, dropout))
        self.n_heads = n_heads
        self.dropout = nn.Dropout(dropout)
        self.mlp_1 = nn.Sequential(nn.Linear(2 * n_hidden, mlp_dim), nn.Dropout(dropout))
        self.mlp_2 = nn.Sequential(nn.Linear(n_heads * n_nodes, c * h * w // mlp_dim), nn.Dropout(dropout))

    def forward(self, radar: Tensor, radar_adj: Tensor) -> Tensor:
        edges = radar_adj > 0  # edge i -> j iff adj[i, j] > 0 (spec §3.2)
        x = self.dropout(radar.to(torch.float32))
        x = torch.cat([getattr(self, f"attention_{i}")(x, edges) for i in range(self.n_heads)], 1)
        x = self.mlp_1(F.elu(self.dropout(x)))  # (B, heads*N, d1)
        x = self.mlp_2(x.transpose(1, 2))  # (B, d1, d2)
        c, h, w = self.out_shape
        x = x.reshape(-1, w, h, c).transpose(1, 3)  # MMFN: view(B, 8, 8, 512).transpose(1, 3)
        return F.log_softmax(x, 1)
