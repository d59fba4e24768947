"""Oriented-box overlap tests: NPC-NPC contacts that pymunk does not resolve, swept paths, spawn spots."""

from __future__ import annotations

import math

import numpy as np

from mmfnsim.jit import kernel


def boxes_overlap(xa, ya, yawa, exa, eya, xb, yb, yawb, exb, eyb) -> np.ndarray:
    """Separating-axis test for pairs of oriented rectangles (all arguments are arrays of pairs, broadcast)."""
    args = np.broadcast_arrays(*(np.asarray(v, float) for v in (xa, ya, yawa, exa, eya, xb, yb, yawb, exb, eyb)))
    return _boxes_overlap(*(np.array(a).ravel() for a in args)).reshape(args[0].shape)


@kernel
def _boxes_overlap(xa, ya, yawa, exa, eya, xb, yb, yawb, exb, eyb):
    out = np.empty(len(xa), np.bool_)
    for i in range(len(xa)):
        out[i] = box_overlap_sat(xa[i], ya[i], yawa[i], exa[i], eya[i], xb[i], yb[i], yawb[i], exb[i], eyb[i])
    return out


@kernel
def box_overlap_sat(xa, ya, yawa, exa, eya, xb, yb, yawb, exb, eyb):
    """One pair of :func:`boxes_overlap`: the projections on the four axes of both boxes (the swept-path
    test; :func:`box_overlap_scalar` is the cheaper form the contact and spawn tests use)."""
    ca, sa, cb, sb = np.cos(yawa), np.sin(yawa), np.cos(yawb), np.sin(yawb)
    return not separated_sat(xb - xa, yb - ya, ca, sa, exa, eya, cb, sb, exb, eyb)


@kernel
def separated_sat(dx, dy, ca, sa, exa, eya, cb, sb, exb, eyb):
    """Whether one of the four axes of two oriented rectangles separates them: the second box's centre at
    the first's + (dx, dy); each box's cos and sin of its yaw and its half extents."""
    for axis in range(4):
        if axis == 0:
            ux, uy = ca, sa
        elif axis == 1:
            ux, uy = -sa, ca
        elif axis == 2:
            ux, uy = cb, sb
        else:
            ux, uy = -sb, cb
        proj_d = abs(dx * ux + dy * uy)
        ra = exa * abs(ca * ux + sa * uy) + eya * abs(-sa * ux + ca * uy)
        rb = exb * abs(cb * ux + sb * uy) + eyb * abs(-sb * ux + cb * uy)
        if proj_d > ra + rb:
            return True
    return False


@kernel
def box_overlap_scalar(xa, ya, yawa, exa, eya, xb, yb, yawb, exb, eyb) -> bool:
    """Separating-axis test of two oriented rectangles (scalar floats)."""
    dx, dy = xb - xa, yb - ya
    ca, sa, cb, sb = math.cos(yawa), math.sin(yawa), math.cos(yawb), math.sin(yawb)
    c, s = abs(ca * cb + sa * sb), abs(sa * cb - ca * sb)
    if abs(dx * ca + dy * sa) > exa + exb * c + eyb * s:
        return False
    if abs(dy * ca - dx * sa) > eya + exb * s + eyb * c:
        return False
    if abs(dx * cb + dy * sb) > exb + exa * c + eya * s:
        return False
    return abs(dy * cb - dx * sb) <= eyb + exa * s + eya * c


@kernel
def contact_pairs(x, y, z, radius, yaw, ex, ey, lane, s, half_len, n_npc, level_gap):
    """Index pairs (rows i, j; i < j, sorted) of overlapping boxes with i an NPC row (rows below ``n_npc``; the rest are
    walkers, which NPCs hit but which are not tested against each other).

    Sort-and-sweep on x over the bounding circles, then the same level (``level_gap``), then two NPCs on the
    same lane only when their arc-length intervals (``s`` +- ``half_len``) overlap, then the box test.
    """
    n = len(x)
    out_i, out_j = [], []
    if n < 2:
        return np.empty((2, 0), np.int64)
    reach = 2.0 * radius.max()
    order = np.argsort(x, kind="mergesort")
    xs = x[order]
    for a in range(n):
        ia = order[a]
        lim = xs[a] + reach
        b = a + 1
        while b < n and xs[b] <= lim:
            ib = order[b]
            rr = radius[ia] + radius[ib]
            dy = y[ia] - y[ib]
            dx = xs[b] - xs[a]
            b += 1
            if abs(dy) > rr or dx * dx + dy * dy > rr * rr:
                continue
            i, j = min(ia, ib), max(ia, ib)
            if i >= n_npc or abs(z[i] - z[j]) >= level_gap:
                continue
            if j < n_npc and lane[i] == lane[j] and abs(s[i] - s[j]) >= half_len[i] + half_len[j]:
                continue
            if box_overlap_scalar(x[i], y[i], yaw[i], ex[i], ey[i], x[j], y[j], yaw[j], ex[j], ey[j]):
                out_i.append(i)
                out_j.append(j)
    pairs = np.empty((2, len(out_i)), np.int64)
    o = np.argsort(np.array(out_i, np.int64) * n + np.array(out_j, np.int64))
    for q in range(len(o)):
        pairs[0, q], pairs[1, q] = out_i[o[q]], out_j[o[q]]
    return pairs
