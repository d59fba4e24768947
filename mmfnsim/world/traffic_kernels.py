"""Compiled inner loops of the traffic manager (see :mod:`mmfnsim.jit`): the same arithmetic, in the same
order, as the numpy formulation they replaced."""

from __future__ import annotations

import numpy as np

from mmfnsim.jit import kernel, maximum, minimum


@kernel
def probe_pairs(x, y, z, c, sn, curv, lat, half_w, half_len, radius, ox, oy, oz, oyaw, oex, oey, ovx, ovy,
                walker, probe_range, still_speed, tan_lc, level_gap, margin, step):
    """Every (NPC, non-NPC road user) pair closer than ``probe_range``, in row-major order, with

    * ``hit``: a moving road user or a walker on the NPC's predicted path (a parabola along its heading and
      curvature, converging to the lane centre by ``tan_lc`` while it changes lanes), ahead of it;
    * ``gap``: the distance from the NPC's front to the road user's near side along the NPC's heading;
    * ``sweep``: a stationary one (not a walker) on its level not behind it, for the swept-path test,
      with ``reach``: how far along the path that test must look (distance, both radii, ``margin`` and ``step``).
    """
    n, m = len(x), len(ox)
    r2 = probe_range * probe_range
    count = 0
    for i in range(n):
        for j in range(m):
            rx, ry = ox[j] - x[i], oy[j] - y[i]
            if rx * rx + ry * ry < r2:
                count += 1
    pi, pj = np.empty(count, np.int64), np.empty(count, np.int64)
    hit, sweep = np.zeros(count, np.bool_), np.zeros(count, np.bool_)
    gap, reach = np.empty(count), np.empty(count)
    k = 0
    for i in range(n):
        for j in range(m):
            rx, ry = ox[j] - x[i], oy[j] - y[i]
            if not rx * rx + ry * ry < r2:
                continue
            cp, sp = c[i], sn[i]
            dx = rx * cp + ry * sp
            dy = ry * cp - rx * sp
            dyaw = oyaw[j] - np.arctan2(sp, cp)
            cd, sd = abs(np.cos(dyaw)), abs(np.sin(dyaw))
            lat_ext = oex[j] * sd + oey[j] * cd
            lon_ext = oex[j] * cd + oey[j] * sd
            level = abs(oz[j] - z[i]) < level_gap
            still = abs(ovx[j]) + abs(ovy[j]) < still_speed and not walker[j]
            pred = 0.5 * curv[i] * dx * dx
            if lat[i] != 0.0:
                pred = pred - np.sign(lat[i]) * minimum(abs(lat[i]), maximum(dx, 0.0) * tan_lc)
            pi[k], pj[k] = i, j
            hit[k] = not still and dx > 0 and level and abs(dy - pred) < half_w[i] + lat_ext + 0.4
            gap[k] = dx - half_len[i] - lon_ext
            sweep[k] = still and level and dx > -half_len[i] - lon_ext
            reach[k] = np.sqrt(rx * rx + ry * ry) + radius[i] + np.hypot(oex[j], oey[j]) + margin + step
            k += 1
    return pi, pj, hit, gap, sweep, reach


@kernel
def nearest_hits(pi, pj, hit, gap, ovx, ovy, kind, c, sn, g_row, v_row, kind_out):
    """For each NPC, the hit pair with the smallest gap (the first such pair on ties): its gap into
    ``g_row``, the road user's speed along the NPC's heading into ``v_row`` and its kind into ``kind_out``."""
    best = np.full(len(g_row), -1, np.int64)
    for k in range(len(pi)):
        if hit[k] and (best[pi[k]] < 0 or gap[k] < gap[best[pi[k]]]):
            best[pi[k]] = k
    for i in range(len(g_row)):
        k = best[i]
        if k >= 0:
            j = pj[k]
            g_row[i] = gap[k]
            v_row[i] = ovx[j] * c[i] + ovy[j] * sn[i]
            kind_out[i] = kind[j]
