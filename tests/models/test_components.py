"""GPT, waypoint head, VectorNet and the radar GAT: sizes, initialisation and behaviour."""

from __future__ import annotations

import pytest
import torch
import torch.nn.functional as F

from mmfn.models import ModelError
from mmfn.models.gat import RadarGAT
from mmfn.models.gpt import GPT
from mmfn.models.heads import WaypointHead
from mmfn.models.vectornet import VectorNet


def count(module) -> int:
    return sum(p.numel() for p in module.parameters())


def gpt(c: int, n_mod: int, n_layer: int = 8, anchors=(8, 8), p: float = 0.1) -> GPT:
    return GPT(c, n_mod, anchors, n_layer, 4, 4, p, p, p)


def paper_vectornet(out_shape=(64, 64, 64)) -> VectorNet:
    return VectorNet(7, 64, 3, 64, 2, 128, out_shape)


def paper_gat(dropout: float = 0.1) -> RadarGAT:
    return RadarGAT(5, 81, 81, 2, 0.2, dropout, 256, (512, 8, 8))


SPEC_GPT = {(64, 2): 408_320, (128, 2): 1_603_072, (256, 2): 6_351_872, (512, 2): 25_286_656,
            (64, 3): 412_416, (128, 3): 1_611_264, (256, 3): 6_368_256, (512, 3): 25_319_424, (512, 4): 25_352_192}


@pytest.mark.parametrize("c,n_mod", sorted(SPEC_GPT))
def test_gpt_parameter_counts(c, n_mod):
    with torch.device("meta"):
        assert count(gpt(c, n_mod)) == SPEC_GPT[(c, n_mod)]


def test_gpt_initialisation():
    torch.manual_seed(0)
    m = gpt(256, 3)
    assert m.pos_emb.shape == (1, 192, 256) and torch.count_nonzero(m.pos_emb) == 0
    weights = torch.cat([mod.weight.flatten() for mod in m.modules() if isinstance(mod, torch.nn.Linear)])
    assert abs(weights.mean().item()) < 1e-3 and weights.std().item() == pytest.approx(0.02, rel=0.01)
    for mod in m.modules():
        if isinstance(mod, torch.nn.Linear):
            assert torch.count_nonzero(mod.bias) == 0
        if isinstance(mod, torch.nn.LayerNorm):
            assert torch.all(mod.weight == 1) and torch.count_nonzero(mod.bias) == 0


def test_gpt_splits_tokens_back_per_modality():
    """With zero positional embedding the blocks are permutation-equivariant over tokens, so swapping two
    modalities (or two anchor cells of one) swaps exactly the matching outputs; a wrong token layout fails."""
    torch.manual_seed(0)
    m = gpt(32, 3, n_layer=2, anchors=(2, 3), p=0.0).eval()
    maps = [torch.randn(2, 32, 2, 3) for _ in range(3)]
    speed = torch.tensor([1.0, 4.0])
    out = m(maps, speed)
    assert [o.shape for o in out] == [(2, 32, 2, 3)] * 3
    swapped = m([maps[2], maps[1], maps[0]], speed)
    torch.testing.assert_close(swapped[0], out[2])
    torch.testing.assert_close(swapped[2], out[0])
    flipped = m([maps[0].flip(-1), maps[1], maps[2]], speed)
    torch.testing.assert_close(flipped[0], out[0].flip(-1))
    assert not torch.allclose(m(maps, speed.flip(0))[0], out[0])  # the speed embedding is per sample


def test_waypoint_head_adds_the_target_point():
    torch.manual_seed(0)
    head = WaypointHead(512, (256, 128, 64), 4)
    assert count(head) == 185_666 and head.decoder.input_size == 2
    feature, target = torch.randn(3, 512), torch.randn(3, 2)
    out = head(feature, target)
    z, x = head.join(feature), torch.zeros(3, 2)
    for t in range(4):
        z = head.decoder(x + target, z)
        x = x + head.output(z)
        torch.testing.assert_close(out[:, t], x)
    aim = WaypointHead(512, (256, 128, 64), 4, concat_target=True)
    assert aim.decoder.input_size == 4 and count(aim) == 185_666 + 3 * 64 * 2


def test_vectornet_parameter_counts():
    with torch.device("meta"):
        net = paper_vectornet()
    parts = {name: count(getattr(net, name)) for name in ("lane_subgraph", "pos_emb", "L2L", "agent_fusion",
                                                           "generator")}
    assert parts == {"lane_subgraph": 17_408, "pos_emb": 4_480, "L2L": 65_664, "agent_fusion": 41_472,
                     "generator": 17_047_744}
    assert count(net) == 17_176_768


def _lanes(batch: int, n: int, seed: int = 0) -> torch.Tensor:
    g = torch.Generator().manual_seed(seed)
    lanes = torch.randn(batch, n, 10, 5, generator=g) * 8
    lanes[..., 2:] = (lanes[..., 2:] > 0).float()
    return lanes


def test_vectornet_ignores_lanes_past_lane_count():
    torch.manual_seed(0)
    net = paper_vectornet(out_shape=(16, 8, 8)).eval()
    lanes, count_ = _lanes(2, 5), torch.tensor([3, 5])
    lanes[0, 3:] = 0.0
    ref = net(lanes, count_)
    assert ref.shape == (2, 16, 8, 8)
    padded = torch.cat([lanes, torch.zeros(2, 7, 10, 5)], 1)
    torch.testing.assert_close(net(padded, count_), ref, rtol=0, atol=1e-6)
    garbage = padded.clone()
    garbage[0, 3:] = 99.0  # content of masked lanes does not matter either
    torch.testing.assert_close(net(garbage, count_)[0], ref[0], rtol=0, atol=1e-6)
    assert not torch.allclose(net(lanes, torch.tensor([2, 5]))[0], ref[0])  # a real lane does matter


def test_vectornet_reads_lane_zero_and_the_node_vectors():
    torch.manual_seed(0)
    net = paper_vectornet(out_shape=(4, 2, 2)).eval()
    lanes, count_ = _lanes(1, 4), torch.tensor([4])
    ref = net(lanes, count_)
    swapped_rest = lanes[:, [0, 3, 2, 1]]
    torch.testing.assert_close(net(swapped_rest, count_), ref)  # lanes other than 0 are an unordered set
    assert not torch.allclose(net(lanes[:, [1, 0, 2, 3]], count_), ref)  # lane 0 is the query
    moved = lanes.clone()
    moved[0, 0, 4, :2] += 1.0
    assert not torch.allclose(net(moved, count_), ref)


def test_gat_parameter_count_and_output():
    torch.manual_seed(0)
    gat = paper_gat().eval()
    assert count(gat) == 90_456
    radar = torch.randn(2, 81, 5)
    out = gat(radar, radar[:, None, :, 1] - radar[:, :, None, 1])
    assert out.shape == (2, 512, 8, 8)
    torch.testing.assert_close(out.exp().sum(1), torch.ones(2, 8, 8))  # log_softmax over channels


def test_gat_attends_along_positive_adjacency_only():
    torch.manual_seed(0)
    gat = paper_gat(dropout=0.0).eval()
    head = gat.attention_0
    x = torch.randn(1, 81, 5)
    adj = torch.zeros(1, 81, 81)
    adj[0, 0, 5] = 0.7  # node 0: one outgoing edge, to 5
    adj[0, 1, [5, 9]] = 1.0  # node 1: two edges
    adj[0, 1, 7] = -3.0  # not an edge (adj <= 0); node 2..: none (adj == 0 is no edge either)
    wh = x[0] @ head.W
    out = head(x, adj > 0)[0]
    torch.testing.assert_close(out[0], F.elu(wh[5]))
    e = F.leaky_relu(wh @ head.a, 0.2)[1, [5, 9]].softmax(0)
    torch.testing.assert_close(out[1], F.elu(e[0] * wh[5] + e[1] * wh[9]))
    torch.testing.assert_close(out[2], F.elu(wh.mean(0)))  # no outgoing edge: uniform over all nodes
    full = gat(x, adj)
    adj2 = adj.clone()
    adj2[0, 1, 7] = 0.0  # changing a non-edge between <= 0 values changes nothing
    torch.testing.assert_close(gat(x, adj2), full)
    adj2[0, 1, 7] = 1e-3  # ... but making it positive does
    assert not torch.allclose(gat(x, adj2), full)


def test_gat_rejects_inconsistent_sizes():
    with pytest.raises(ModelError, match="n_hidden == n_nodes"):
        RadarGAT(5, 81, 64, 2, 0.2, 0.1, 256, (512, 8, 8))
    with pytest.raises(ModelError, match="mlp_dim"):
        RadarGAT(5, 81, 81, 2, 0.2, 0.1, 300, (512, 8, 8))


def literal_mmfn_vectornet(net: VectorNet, lanes: torch.Tensor, lane_count: torch.Tensor) -> torch.Tensor:
    """MMFN's VectornetEncoder.forward written out literally (concat subgraph, full L x L attention)."""
    x = torch.cat([lanes[:, :, :-1, 0:2], lanes[:, :, 1:, 0:2], lanes[:, :, 1:, 2:]], -1)
    for layer in net.lane_subgraph.layers:
        x = layer(x)
        x = torch.cat([x, x.max(-2, keepdim=True).values.repeat(1, 1, x.shape[2], 1)], -1)
    tokens = x.max(-2).values
    b, n, d = tokens.shape
    att = net.L2L
    q, k, v = (t.reshape(b, n, att.heads, -1).transpose(1, 2) for t in att.to_qkv(tokens).chunk(3, -1))
    mask = torch.zeros(b, 1, n)
    for i in range(b):
        mask[i, 0, : lane_count[i]] = 1
    dots = (q @ k.transpose(-1, -2)) * att.scale
    dots = dots.masked_fill(mask.unsqueeze(1) == 0, -1e9)
    tokens = att.to_out((dots.softmax(-1) @ v).transpose(1, 2).reshape(b, n, d))
    pos = net.pos_emb(torch.zeros(b, n, 2))
    fused = net.agent_fusion(torch.cat([tokens, pos], -1))
    return net.generator(fused[:, 0]).view(b, *net.out_shape)


def test_vectornet_equals_the_literal_mmfn_formulation():
    torch.manual_seed(0)
    net = paper_vectornet(out_shape=(8, 4, 4)).eval()
    lanes, count_ = _lanes(3, 6), torch.tensor([1, 4, 6])
    lanes[:, :, 7:] = 0.0  # short lanes: zero-padded nodes, ties in the max-pools
    with torch.no_grad():
        torch.testing.assert_close(net(lanes, count_), literal_mmfn_vectornet(net, lanes, count_), rtol=1e-5,
                                   atol=1e-5)
