"""VectorNet encoder of MMFN's vector map (spec §4.4; model_vec.py ``VectornetEncoder``), names as MMFN's.

Lanes (B, L, 10, 5) in E_vec [x, y, is_junction, can_left, can_right] -> 9 vectors per lane
[x_k, y_k, x_k+1, y_k+1, attrs_k+1] -> 3-layer polyline subgraph -> one masked multi-head self-attention
over the lanes (keys of lanes past ``lane_count`` masked) -> fusion with a positional MLP of a zero vector ->
the token of lane 0 -> generator to a (C, H, W) map at the map branch's layer-1 resolution.
Zero-padded nodes make spurious vectors to (0, 0); as in MMFN they take part in the max-pools.
"""

from __future__ import annotations

import torch
import torch.nn.functional as F
from torch import Tensor, nn

MASKED = -1e9  # MMFN MaskSelfAttention masked_fill value


class SubgraphLayer(nn.Module):
    """Linear -> LayerNorm -> ReLU (MMFN ``MLP``)."""

    def __init__(self, d_in: int, d_out: int):
        super().__init__()
        self.mlp = nn.Sequential(nn.Linear(d_in, d_out), nn.LayerNorm(d_out), nn.ReLU())

    def forward(self, x: Tensor) -> Tensor:
        return self.mlp(x)


class Subgraph(nn.Module):
    """MMFN: per layer h = layer(h); h = concat(h, max over vectors); finally max over vectors -> (B, L, 2*hidden).

    Computed in an equivalent cheaper form: a layer's Linear on concat(h, max) is W_h h + W_m max, the max
    term once per lane instead of once per vector; and the final max of concat(h, max h) is concat(max h, max h).
    """

    def __init__(self, d_in: int, hidden: int, n_layers: int):
        super().__init__()
        self.hidden = hidden
        self.layers = nn.Sequential()
        for i in range(n_layers):
            self.layers.add_module(f"mlp_{i}", SubgraphLayer(d_in, hidden))
            d_in = 2 * hidden

    def forward(self, x: Tensor) -> Tensor:
        first, *rest = self.layers
        h = first(x)
        for layer in rest:
            linear, norm, act = layer.mlp
            pooled = h.max(-2, keepdim=True).values
            w = linear.weight
            h = act(norm(F.linear(h, w[:, :self.hidden]) + F.linear(pooled, w[:, self.hidden:], linear.bias)))
        pooled = h.max(-2).values
        return torch.cat([pooled, pooled], -1)


class MaskSelfAttention(nn.Module):
    """Multi-head attention (q/k/v without bias, output Linear); keys past ``lane_count`` masked with -1e9.

    Only the queries named by the caller are projected and evaluated (the encoder reads lane 0 alone); each
    query's result is the same as in the full L x L attention.
    """

    def __init__(self, dim: int, heads: int):
        super().__init__()
        self.heads = heads
        self.scale = (dim // heads) ** -0.5
        self.to_qkv = nn.Linear(dim, 3 * dim, bias=False)
        self.to_out = nn.Sequential(nn.Linear(dim, dim))

    def forward(self, x: Tensor, key_mask: Tensor, queries: slice) -> Tensor:
        b, n, d = x.shape
        w = self.to_qkv.weight  # rows: q, k, v
        q = F.linear(x[:, queries], w[:d])
        k, v = F.linear(x, w[d:]).chunk(2, -1)
        q, k, v = (t.reshape(b, -1, self.heads, d // self.heads).transpose(1, 2) for t in (q, k, v))
        dots = (q @ k.transpose(-1, -2)) * self.scale
        dots = dots.masked_fill(~key_mask[:, None, None, :], MASKED)
        y = dots.softmax(-1) @ v
        return self.to_out(y.transpose(1, 2).reshape(b, -1, d))


class VectorNet(nn.Module):
    """lanes (B, L, 10, 5), lane_count (B,) -> (B, *out_shape)."""

    def __init__(self, lane_channels: int, hidden: int, subgraph_layers: int, pos_dim: int, heads: int,
                 fusion_dim: int, out_shape: tuple[int, int, int]):
        super().__init__()
        self.out_shape = tuple(out_shape)
        self.lane_subgraph = Subgraph(lane_channels, hidden, subgraph_layers)
        self.pos_emb = nn.Sequential(nn.Linear(2, pos_dim), nn.LayerNorm(pos_dim), nn.GELU(),
                                     nn.Linear(pos_dim, pos_dim))
        self.L2L = MaskSelfAttention(2 * hidden, heads)
        self.agent_fusion = nn.Sequential(nn.Linear(pos_dim + 2 * hidden, fusion_dim), nn.LayerNorm(fusion_dim),
                                          nn.GELU(), nn.Linear(fusion_dim, 2 * hidden))
        c, h, w = self.out_shape
        self.generator = nn.Sequential(nn.Linear(2 * hidden, hidden), nn.LayerNorm(hidden), nn.GELU(),
                                       nn.Linear(hidden, c * h * w))

    def forward(self, lanes: Tensor, lane_count: Tensor) -> Tensor:
        lanes = lanes.to(torch.float32)
        vectors = torch.cat([lanes[:, :, :-1, 0:2], lanes[:, :, 1:, 0:2], lanes[:, :, 1:, 2:]], -1)
        tokens = self.lane_subgraph(vectors)  # (B, L, 2*hidden)
        key_mask = torch.arange(lanes.shape[1], device=lanes.device)[None, :] < lane_count.view(-1, 1)
        lane0 = self.L2L(tokens, key_mask, slice(0, 1))[:, 0]  # (B, 2*hidden): the token of lane 0
        pos = self.pos_emb(lane0.new_zeros(lane0.shape[0], 2))  # MMFN: the pos MLP of a zero vector
        fused = self.agent_fusion(torch.cat([lane0, pos], -1))
        return self.generator(fused).view(-1, *self.out_shape)
