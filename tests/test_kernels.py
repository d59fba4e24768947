"""The compiled kernels against the numpy formulations they replace (bit for bit)."""

import math

import numba
import numpy as np
import pytest

from mmfnsim.jit import interp, maximum, minimum, py_hypot
from mmfnsim.map import Town
from mmfnsim.world.lanes import LaneNetwork
from mmfnsim.world.overlaps import box_overlap_scalar, boxes_overlap, contact_pairs

TOWN = "mmfnsim/towns/Brookside.xodr"


@pytest.mark.parametrize("a, b", [(-0.0, 0.0), (0.0, -0.0), (1.0, 2.0), (2.0, 1.0), (np.nan, 1.0), (1.0, np.nan)])
def test_maximum_and_minimum_follow_numpy_with_signed_zeros_and_nan(a, b):
    for ours, ref in ((maximum, np.maximum), (minimum, np.minimum)):
        got, want = ours(a, b), float(ref(np.array([a]), np.array([b]))[0])
        assert (np.isnan(got) and np.isnan(want)) or (got == want and np.signbit(got) == np.signbit(want))


def test_interp_matches_numpy():
    xp = np.array([0.0, 20.0, 60.0, 120.0])
    fp = np.array([1.0, 0.9, 0.8, 0.7])
    xs = np.concatenate([np.random.default_rng(0).uniform(-10, 150, 2000), xp, [np.nan]])
    got = np.array([interp(float(x), xp, fp) for x in xs])
    assert np.array_equal(got, np.interp(xs, xp, fp), equal_nan=True)


@numba.njit
def _hypots(a, b):
    return np.array([py_hypot(a[i], b[i]) for i in range(len(a))])


def test_py_hypot_is_pythons_math_hypot_bit_for_bit():
    rng = np.random.default_rng(4)
    a = rng.normal(0.0, 3.0, 200_000) * rng.choice([1e-4, 1.0, 1e4], 200_000)
    b = rng.normal(0.0, 3.0, 200_000)
    want = np.array([math.hypot(x, y) for x, y in zip(a.tolist(), b.tolist())])
    assert np.array_equal(_hypots(a, b), want)
    assert (want != np.hypot(a, b)).any()          # libm's hypot differs: the reason for py_hypot
    for x, y in ((0.0, 0.0), (-3.0, 4.0), (math.inf, 1.0), (1e308, 1e308)):
        assert py_hypot(x, y) == math.hypot(x, y)
    assert math.isnan(py_hypot(math.nan, 1.0))


def _sample_numpy(net, lane, s):
    """The numpy formulation LaneNetwork.sample had before its kernel."""
    seg = net._seg
    s = np.minimum(np.maximum(s, 0.0), net.length[lane])
    k = net.offset[lane] + s
    i = np.minimum(np.maximum(net.key.searchsorted(k, side="right") - 1, net.start[lane]), net._last_seg[lane])
    f = (k - net.key[i]) * seg[8, i]
    return (seg[0, i] + seg[1, i] * f, seg[2, i] + seg[3, i] * f, seg[4, i] + seg[5, i] * f, seg[6, i] + seg[7, i] * f,
            seg[7, i] * seg[8, i])


def test_lane_sampling_matches_the_numpy_formula():
    net = LaneNetwork.for_town(Town.load(TOWN))
    rng = np.random.default_rng(1)
    lane = rng.integers(0, len(net), 5000)
    s = rng.uniform(-5.0, 1.2, 5000) * net.length[lane]       # beyond both ends too
    for got, want in zip(net.sample(lane, s), _sample_numpy(net, lane, s)):
        assert np.array_equal(got, want)


def _boxes(rng, n):
    return (rng.uniform(0, 20, n), rng.uniform(0, 20, n), rng.uniform(-np.pi, np.pi, n), rng.uniform(0.3, 3.0, n),
            rng.uniform(0.3, 1.5, n))


def _boxes_overlap_numpy(xa, ya, yawa, exa, eya, xb, yb, yawb, exb, eyb):
    """The numpy formulation boxes_overlap had before its kernel."""
    ca, sa, cb, sb = np.cos(yawa), np.sin(yawa), np.cos(yawb), np.sin(yawb)
    dx, dy = xb - xa, yb - ya
    sep = np.zeros(np.shape(dx), bool)
    for ux, uy in ((ca, sa), (-sa, ca), (cb, sb), (-sb, cb)):
        ra = exa * np.abs(ca * ux + sa * uy) + eya * np.abs(-sa * ux + ca * uy)
        rb = exb * np.abs(cb * ux + sb * uy) + eyb * np.abs(-sb * ux + cb * uy)
        sep |= np.abs(dx * ux + dy * uy) > ra + rb
    return ~sep


def test_the_swept_path_box_test_matches_the_numpy_formula():
    rng = np.random.default_rng(2)
    a, b = _boxes(rng, 20000), _boxes(rng, 20000)
    want = _boxes_overlap_numpy(*a, *b)
    assert 1000 < want.sum() < 19000 and np.array_equal(boxes_overlap(*a, *b), want)
    assert boxes_overlap(*(v[:3].reshape(3, 1) for v in a), *(v[:2] for v in b)).shape == (3, 2)   # broadcasts


def test_contact_pairs_are_the_overlapping_npc_pairs():
    rng = np.random.default_rng(3)
    n, walkers = 60, 10
    x, y, yaw, ex, ey = _boxes(rng, n + walkers)
    z = np.where(rng.random(n + walkers) < 0.1, 5.0, 0.0)           # a few on a bridge above
    lane, s = rng.integers(0, 4, n), rng.uniform(0, 30, n)
    half = ex[:n]
    i, j = contact_pairs(x, y, z, np.hypot(ex, ey), yaw, ex, ey, lane, s, half, n, 2.5)
    want = [(a, b) for a in range(n) for b in range(a + 1, n + walkers)
            if abs(z[a] - z[b]) < 2.5 and not (b < n and lane[a] == lane[b] and abs(s[a] - s[b]) >= half[a] + half[b])
            and box_overlap_scalar(x[a], y[a], yaw[a], ex[a], ey[a], x[b], y[b], yaw[b], ex[b], ey[b])]
    assert len(want) > 5 and list(zip(i.tolist(), j.tolist())) == want
