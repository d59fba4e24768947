"""Compiled loops of the ``expert-forecast`` planner: lane walks of the forecasts, proposal rollouts
and their overlap tests against the forecast boxes (numba, :func:`mmfnsim.jit.kernel`)."""

from __future__ import annotations

import math

import numpy as np

from mmfnsim.jit import kernel
from mmfnsim.world.overlaps import separated_sat


@kernel
def lane_walk(s0, dist, seq, length):
    """(lane, arc) of each row after ``dist[n, t]`` m along its lane sequence ``seq[n]`` (-1 = end)."""
    n, t = dist.shape
    lane = np.empty((n, t), np.int64)
    s = np.empty((n, t))
    for i in range(n):
        for k in range(t):
            j = 0
            sk = s0[i] + dist[i, k]
            while j + 1 < seq.shape[1] and seq[i, j + 1] >= 0 and sk > length[i, j]:
                sk -= length[i, j]
                j += 1
            lane[i, k] = seq[i, j]
            s[i, k] = sk
    return lane, s


@kernel
def project(path_s, path_xy, path_yaw, pts):
    """(arc, lateral (+ = left), path yaw) of points (N, 2) on their nearest path point."""
    n, m = len(pts), len(path_s)
    s = np.empty(n)
    lat = np.empty(n)
    yaw = np.empty(n)
    for i in range(n):
        best, k = np.inf, 0
        for j in range(m):
            dx, dy = pts[i, 0] - path_xy[j, 0], pts[i, 1] - path_xy[j, 1]
            d = dx * dx + dy * dy
            if d < best:
                best, k = d, j
        c, sn = math.cos(path_yaw[k]), math.sin(path_yaw[k])
        rx, ry = pts[i, 0] - path_xy[k, 0], pts[i, 1] - path_xy[k, 1]
        s[i] = path_s[k] + rx * c + ry * sn
        lat[i] = -rx * sn + ry * c
        yaw[i] = path_yaw[k]
    return s, lat, yaw


@kernel
def pose(path_s, xy, yaw, s):
    """(x, y, yaw) on a path at arc ``s`` (clipped to the path)."""
    m = len(path_s)
    if s <= path_s[0]:
        return xy[0, 0], xy[0, 1], yaw[0]
    if s >= path_s[m - 1]:
        return xy[m - 1, 0], xy[m - 1, 1], yaw[m - 1]
    j = np.searchsorted(path_s, s) - 1
    u = (s - path_s[j]) / (path_s[j + 1] - path_s[j])
    return xy[j, 0] + u * (xy[j + 1, 0] - xy[j, 0]), xy[j, 1] + u * (xy[j + 1, 1] - xy[j, 1]), yaw[j]


@kernel
def rollouts(v0, factor, which, path_s, path_xy, path_yaw, v_allow, lead, n_lead, times, half_x, half_y,
             accel_max, brake_max, idm):
    """IDM rollouts of P proposals on their paths (``which[p]``), every step clipped to the ego's limits.

    ``factor[p]``: desired speed / allowed speed; 0 = a comfortable stop, < 0 = full braking, > 50:
    desired speed ``factor - 100`` m/s.  ``lead[q, j]`` = (arc now, speed, standstill gap) of path q's
    leaders.  ``idm`` = (max accel, comfortable decel, headway).  Returns (s, v, a) of shape (P, T).
    """
    n_p, n_t = len(factor), len(times)
    s = np.zeros((n_p, n_t))
    v = np.zeros((n_p, n_t))
    a = np.zeros((n_p, n_t))
    a_idm, b_idm, headway = idm[0], idm[1], idm[2]
    root = 2.0 * math.sqrt(a_idm * b_idm)
    for p in range(n_p):
        q = which[p]
        f = factor[p]
        v[p, 0] = max(v0, 0.0)
        for k in range(n_t - 1):
            vk, sk = v[p, k], s[p, k]
            if f < 0:
                acc = -brake_max
            elif f == 0:
                acc = -b_idm
            else:
                if f > 50.0:
                    want = f - 100.0
                else:
                    want = f * np.interp(sk, path_s, v_allow[q])
                want = max(want, 0.5)
                free = 1.0 - (vk / want) ** 4
                acc = a_idm * free
                for j in range(n_lead[q]):
                    gap = max(lead[q, j, 0] + lead[q, j, 1] * times[k] - (sk + half_x), 0.05)
                    star = lead[q, j, 2] + max(0.0, vk * headway + vk * (vk - lead[q, j, 1]) / root)
                    acc = min(acc, a_idm * (free - (star / gap) ** 2))
            acc = min(max(acc, -brake_max), min(a_idm, accel_max))
            dt = times[k + 1] - times[k]
            nv = max(vk + acc * dt, 0.0)
            a[p, k] = (nv - vk) / dt
            v[p, k + 1] = nv
            s[p, k + 1] = sk + 0.5 * (vk + nv) * dt
        a[p, n_t - 1] = a[p, n_t - 2]
    return s, v, a


@kernel
def first_overlap(which, s, v, path_s, path_xy, path_yaw, half_x, half_y, margin, box_xy, box_yaw, box_half):
    """First time index at which each proposal's ego box overlaps a forecast box (T = never) and the box.

    The ego box grows ``margin[0] + margin[1] v`` ahead of the front and ``margin[2] + margin[3] v``
    on either side; t = 0 is not tested (a contact now is not a forecast).
    """
    n_p, n_t = s.shape
    n_b = box_xy.shape[0]
    first = np.full(n_p, n_t, np.int64)
    who = np.full(n_p, -1, np.int64)
    for p in range(n_p):
        q = which[p]
        for k in range(1, n_t):
            x, y, yaw = pose(path_s, path_xy[q], path_yaw[q], s[p, k])
            front = margin[0] + margin[1] * v[p, k]
            hx = half_x + 0.5 * front
            hy = half_y + margin[2] + margin[3] * v[p, k]
            c1, s1 = math.cos(yaw), math.sin(yaw)
            cx, cy = x + 0.5 * front * c1, y + 0.5 * front * s1
            reach = math.sqrt(hx * hx + hy * hy)
            hit = -1
            for b in range(n_b):
                dx, dy = box_xy[b, k, 0] - cx, box_xy[b, k, 1] - cy
                hx2, hy2 = box_half[b, 0], box_half[b, 1]
                r = reach + math.sqrt(hx2 * hx2 + hy2 * hy2)
                if dx * dx + dy * dy > r * r:
                    continue
                yb = box_yaw[b, k]
                if not separated_sat(dx, dy, c1, s1, hx, hy, math.cos(yb), math.sin(yb), hx2, hy2):
                    hit = b
                    break
            if hit >= 0:
                first[p] = k
                who[p] = hit
                break
    return first, who
