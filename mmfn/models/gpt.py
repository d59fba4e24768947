"""The fusion transformer "GPT" of TransFuser / MMFN (spec §4.1), parameter names as theirs.

Each modality's feature map, pooled to the anchor grid, gives h*w tokens of size C; the tokens of all
modalities plus a zero-initialised positional embedding and a speed embedding go through ``n_layer``
pre-LN blocks; the output is split back into one (B, C, h, w) map per modality.
"""

from __future__ import annotations

import torch
import torch.nn.functional as F
from torch import Tensor, nn


class SelfAttention(nn.Module):
    """Multi-head self-attention: key / query / value / proj Linear(C, C) with bias, attention and residual dropout."""

    def __init__(self, n_embd: int, n_head: int, attn_pdrop: float, resid_pdrop: float):
        super().__init__()
        self.key = nn.Linear(n_embd, n_embd)
        self.query = nn.Linear(n_embd, n_embd)
        self.value = nn.Linear(n_embd, n_embd)
        self.proj = nn.Linear(n_embd, n_embd)
        self.resid_drop = nn.Dropout(resid_pdrop)
        self.n_head = n_head
        self.attn_pdrop = attn_pdrop

    def forward(self, x: Tensor) -> Tensor:
        b, t, c = x.shape
        q, k, v = (lin(x).view(b, t, self.n_head, c // self.n_head).transpose(1, 2)
                   for lin in (self.query, self.key, self.value))
        y = F.scaled_dot_product_attention(q, k, v, dropout_p=self.attn_pdrop if self.training else 0.0)
        return self.resid_drop(self.proj(y.transpose(1, 2).reshape(b, t, c)))


class Block(nn.Module):
    """Pre-LN transformer block: x += attn(ln1(x)); x += mlp(ln2(x)), MLP C -> block_exp*C -> C with ReLU."""

    def __init__(self, n_embd: int, n_head: int, block_exp: int, attn_pdrop: float, resid_pdrop: float):
        super().__init__()
        self.ln1 = nn.LayerNorm(n_embd)
        self.ln2 = nn.LayerNorm(n_embd)
        self.attn = SelfAttention(n_embd, n_head, attn_pdrop, resid_pdrop)
        self.mlp = nn.Sequential(nn.Linear(n_embd, block_exp * n_embd), nn.ReLU(),
                                 nn.Linear(block_exp * n_embd, n_embd), nn.Dropout(resid_pdrop))

    def forward(self, x: Tensor) -> Tensor:
        x = x + self.attn(self.ln1(x))
        return x + self.mlp(self.ln2(x))


class GPT(nn.Module):
    """``n_modalities`` maps (B, C, h, w) + speed (B,) -> the same maps after ``n_layer`` blocks and ``ln_f``.

    Initialisation as TransFuser: Linear weights N(0, 0.02), biases 0, LayerNorm (1, 0), ``pos_emb`` zeros.
    """

    def __init__(self, n_embd: int, n_modalities: int, anchors: tuple[int, int], n_layer: int, n_head: int,
                 block_exp: int, embd_pdrop: float, attn_pdrop: float, resid_pdrop: float):
        super().__init__()
        self.n_embd = n_embd
        self.n_modalities = n_modalities
        self.anchors = tuple(anchors)
        self.pos_emb = nn.Parameter(torch.zeros(1, n_modalities * anchors[0] * anchors[1], n_embd))
        self.vel_emb = nn.Linear(1, n_embd)
        self.drop = nn.Dropout(embd_pdrop)
        self.blocks = nn.Sequential(*[Block(n_embd, n_head, block_exp, attn_pdrop, resid_pdrop)
                                      for _ in range(n_layer)])
        self.ln_f = nn.LayerNorm(n_embd)
        self.apply(self._init_weights)

    @staticmethod
    def _init_weights(module: nn.Module) -> None:
        if isinstance(module, nn.Linear):
            nn.init.normal_(module.weight, 0.0, 0.02)
            if module.bias is not None:
                nn.init.zeros_(module.bias)
        elif isinstance(module, nn.LayerNorm):
            nn.init.ones_(module.weight)
            nn.init.zeros_(module.bias)

    def forward(self, maps: list[Tensor], speed: Tensor) -> list[Tensor]:
        b = speed.shape[0]
        h, w = self.anchors
        n, c = self.n_modalities, self.n_embd
        tokens = torch.stack(maps, 1).permute(0, 1, 3, 4, 2).reshape(b, n * h * w, c)
        x = self.drop(self.pos_emb + tokens + self.vel_emb(speed.view(b, 1)).unsqueeze(1))
        x = self.ln_f(self.blocks(x))
        x = x.view(b, n, h, w, c).permute(0, 1, 4, 2, 3)
        return list(x.unbind(1))
