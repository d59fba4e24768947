"""Ego proposals of the ``expert-forecast`` planner: paths, speed profiles, simulation and scores.

A proposal is a path (the dense route ahead, optionally shifted sideways to pass a static obstacle)
and an IDM speed profile along it.  Every proposal is simulated on the planning grid with the ego's
longitudinal limits and checked against the forecast boxes (:mod:`mmfn.experts.forecast`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from mmfn.experts.forecast import Forecast
from mmfnsim.world.snapshot import ActorKind

# IDM (Treiber) of the proposals
IDM_ACCEL = 2.0            # m/s2
IDM_DECEL = 3.0            # m/s2, comfortable
IDM_HEADWAY = 1.0          # s
IDM_GAP = 2.5              # m, standstill gap to a vehicle
STATIC_GAP = 4.5           # m, standstill gap to a static obstacle (room to swing out and pass it)
LINE_GAP = 0.3             # m, standstill gap to a stop line
# safety margins of the ego box (grow with speed)
MARGIN_FRONT = (0.4, 0.3)  # m + s * v: ahead of the ego's front bumper
MARGIN_SIDE = (0.2, 0.03)  # m + s * v: on either side
WALKER_SIDE = 0.5          # m, more on either side for walkers
PASS_PENALTY = 8.0         # m of progress a pass must gain over staying in the lane


@dataclass(frozen=True)
class Path:
    """Points ahead of the ego along a (possibly shifted) route, ``s`` = arc length from the ego."""

    xy: np.ndarray           # (M, 2)
    yaw: np.ndarray          # (M,)
    s: np.ndarray            # (M,)
    v_allow: np.ndarray      # (M,) speed the route allows at each point (limit and curves)
    offset: float = 0.0      # lateral shift where fully out (m, + = left)

    def at(self, s: np.ndarray):
        """(x, y, yaw) at arc lengths ``s`` (any shape; clipped to the path)."""
        x = np.interp(s, self.s, self.xy[:, 0])
        y = np.interp(s, self.s, self.xy[:, 1])
        k = np.clip(np.searchsorted(self.s, s) - 1, 0, len(self.s) - 1)
        return x, y, self.yaw[k]

    def project(self, xy: np.ndarray):
        """(s, lateral (+ = left), path yaw) of points (N, 2) on their nearest path point."""
        d = xy[:, None, :] - self.xy[None, :, :]
        k = np.argmin(np.einsum("nmi,nmi->nm", d, d), axis=1)
        yaw = self.yaw[k]
        rel = xy - self.xy[k]
        c, sn = np.cos(yaw), np.sin(yaw)
        return self.s[k] + rel[:, 0] * c + rel[:, 1] * sn, -rel[:, 0] * sn + rel[:, 1] * c, yaw


def route_path(route_xy: np.ndarray, v_allow: np.ndarray, start: int, ego_xy: np.ndarray, length: int) -> Path:
    """The dense route from node ``start`` on, ``s`` measured from the ego's projection."""
    xy = route_xy[start:start + length]
    va = v_allow[start:start + length]
    if len(xy) < 2:                                       # route end: extend straight on
        d = route_xy[-1] - route_xy[-2]
        xy = np.vstack([xy, route_xy[-1] + d / max(np.hypot(*d), 1e-6)])
        va = np.r_[va, va[-1:]]
    seg = np.diff(xy, axis=0)
    yaw = np.arctan2(seg[:, 1], seg[:, 0])
    yaw = np.r_[yaw, yaw[-1]]
    s = np.r_[0.0, np.cumsum(np.hypot(seg[:, 0], seg[:, 1]))]
    rel = ego_xy - xy[0]
    s = s - (rel[0] * np.cos(yaw[0]) + rel[1] * np.sin(yaw[0]))
    return Path(xy, yaw, s, va)


def shifted(path: Path, start: float, offset: float, s_in: float, ramp_in: float, s_out: float = np.inf,
            ramp_out: float = 8.0) -> Path:
    """``path`` moved sideways (+ = left): ``start`` m at the ego, blending to ``offset`` between ``s_in``
    and ``s_in + ramp_in``, back to the path between ``s_out`` and ``s_out + ramp_out`` (smoothstep ramps)."""
    def smooth(u):
        u = np.clip(u, 0.0, 1.0)
        return u * u * (3.0 - 2.0 * u)
    o = start + (offset - start) * smooth((path.s - s_in) / ramp_in)
    o = o * (1.0 - smooth((path.s - s_out) / ramp_out))
    normal = np.column_stack([-np.sin(path.yaw), np.cos(path.yaw)])
    xy = path.xy + o[:, None] * normal
    seg = np.diff(xy, axis=0)
    yaw = np.arctan2(seg[:, 1], seg[:, 0])
    return Path(xy, np.r_[yaw, yaw[-1]], path.s, path.v_allow, offset)


@dataclass(frozen=True)
class Leader:
    """What bounds the ego's front along a path: arc position now, speed along the path, standstill gap."""

    s: float
    v: float
    gap: float
    id: int = -1
    kind: int = -1
    end: float = 0.0         # arc position of its far edge


def leaders(path: Path, fc: Forecast, ego_half: np.ndarray, ignore: np.ndarray) -> list[Leader]:
    """Actors whose box lies in the ego's corridor along ``path`` now, ahead of the ego (nearest first)."""
    keep = ~ignore
    if not keep.any():
        return []
    xy = fc.xy[keep, 0]
    s, lat, pyaw = path.project(xy)
    dyaw = fc.yaw[keep, 0] - pyaw
    h = fc.half[keep]
    across = np.abs(h[:, 0] * np.sin(dyaw)) + np.abs(h[:, 1] * np.cos(dyaw))
    along = np.abs(h[:, 0] * np.cos(dyaw)) + np.abs(h[:, 1] * np.sin(dyaw))
    inside = (np.abs(lat) < across + ego_half[1] + MARGIN_SIDE[0]) & (s - along > ego_half[0] - 1.0)
    inside &= s < path.s[-1]
    out = []
    kinds, ids, speed = fc.kinds[keep], fc.ids[keep], fc.speed[keep]
    for k in np.flatnonzero(inside):
        static = kinds[k] == int(ActorKind.PROP) or speed[k] < 0.2
        out.append(Leader(float(s[k] - along[k]), float(max(speed[k] * np.cos(dyaw[k]), 0.0)),
                          STATIC_GAP if static else IDM_GAP, int(ids[k]), int(kinds[k]), float(s[k] + along[k])))
    return sorted(out, key=lambda ld: ld.s)


@dataclass(frozen=True)
class Rollout:
    """Simulated speed profiles of P proposals on the planning grid."""

    s: np.ndarray            # (P, T) ego centre arc length
    v: np.ndarray            # (P, T)
    a: np.ndarray            # (P, T)


def simulate(v0: float, factors: np.ndarray, paths: list[Path], bounds: list[list[Leader]], times: np.ndarray,
             ego_half_x: float, accel_max: float, brake_max: float) -> Rollout:
    """IDM profiles (desired speed = factor x the path's allowed speed); factor 0 = a comfortable
    stop, factor < 0 = full braking.  Accelerations are clipped to the ego's limits."""
    n_p, n_t = len(paths), len(times)
    dt = np.diff(times)
    s = np.zeros((n_p, n_t))
    v = np.zeros((n_p, n_t))
    a = np.zeros((n_p, n_t))
    v[:, 0] = max(v0, 0.0)
    root = 2.0 * np.sqrt(IDM_ACCEL * IDM_DECEL)
    for p, (path, lead) in enumerate(zip(paths, bounds)):
        f = float(factors[p])
        for k in range(n_t - 1):
            vk, sk = v[p, k], s[p, k]
            if f < 0:
                acc = -brake_max
            elif f == 0:
                acc = -IDM_DECEL
            else:
                want = max(f * float(np.interp(sk, path.s, path.v_allow)), 0.5)
                acc = IDM_ACCEL * (1.0 - (vk / want) ** 4)
                for ld in lead[:3]:
                    gap = max(ld.s + ld.v * times[k] - (sk + ego_half_x), 0.05)
                    star = ld.gap + max(0.0, vk * IDM_HEADWAY + vk * (vk - ld.v) / root)
                    acc = min(acc, IDM_ACCEL * (1.0 - (vk / want) ** 4 - (star / gap) ** 2))
            acc = min(max(acc, -brake_max), min(IDM_ACCEL, accel_max))
            nv = max(vk + acc * dt[k], 0.0)
            a[p, k] = (nv - vk) / dt[k]
            v[p, k + 1] = nv
            s[p, k + 1] = sk + 0.5 * (vk + nv) * dt[k]
        a[p, -1] = a[p, -2] if n_t > 1 else 0.0
    return Rollout(s, v, a)


def _overlap(c1, y1, h1, c2, y2, h2) -> np.ndarray:
    """Separating-axis test of oriented rectangles, broadcast over leading axes (c: (..., 2), h: (..., 2))."""
    d = c2 - c1
    u1 = np.stack([np.cos(y1), np.sin(y1)], -1)
    v1 = np.stack([-np.sin(y1), np.cos(y1)], -1)
    u2 = np.stack([np.cos(y2), np.sin(y2)], -1)
    v2 = np.stack([-np.sin(y2), np.cos(y2)], -1)
    sep = np.zeros(np.broadcast(d[..., 0], u2[..., 0], h1[..., 0], h2[..., 0]).shape, bool)
    for ax in (u1, v1, u2, v2):
        r1 = h1[..., 0] * np.abs((u1 * ax).sum(-1)) + h1[..., 1] * np.abs((v1 * ax).sum(-1))
        r2 = h2[..., 0] * np.abs((u2 * ax).sum(-1)) + h2[..., 1] * np.abs((v2 * ax).sum(-1))
        sep |= np.abs((d * ax).sum(-1)) > r1 + r2
    return ~sep


def first_collision(paths: list[Path], roll: Rollout, fc: Forecast, ego_half: np.ndarray, ignore: np.ndarray):
    """(time index of the first overlap per proposal (T = none), the actor index it overlaps (-1))."""
    n_p, n_t = roll.s.shape
    keep = np.flatnonzero(~ignore)
    if not len(keep):
        return np.full(n_p, n_t), np.full(n_p, -1)
    x = np.empty((n_p, n_t))
    y = np.empty((n_p, n_t))
    yaw = np.empty((n_p, n_t))
    for p, path in enumerate(paths):
        x[p], y[p], yaw[p] = path.at(roll.s[p])
    v = roll.v
    front = MARGIN_FRONT[0] + MARGIN_FRONT[1] * v
    side = MARGIN_SIDE[0] + MARGIN_SIDE[1] * v
    c, sn = np.cos(yaw), np.sin(yaw)
    cx, cy = x + 0.5 * front * c, y + 0.5 * front * sn
    hx = ego_half[0] + 0.5 * front
    hy = ego_half[1] + side
    walker = fc.kinds[keep] == int(ActorKind.WALKER)
    ah = fc.half[keep] + np.where(walker, WALKER_SIDE, 0.0)[:, None] * np.array([1.0, 1.0])
    c1 = np.stack([cx, cy], -1)[:, :, None, :]                       # (P, T, 1, 2)
    h1 = np.stack([hx, np.broadcast_to(hy, hx.shape)], -1)[:, :, None, :]
    c2 = np.transpose(fc.xy[keep], (1, 0, 2))[None]                   # (1, T, N, 2)
    y2 = fc.yaw[keep].T[None]                                         # (1, T, N)
    hit = _overlap(c1, yaw[:, :, None], h1, c2, y2, ah[None, None])   # (P, T, N)
    hit[:, 0] = False                                                 # contact now is not a forecast
    any_t = hit.any(-1)
    first = np.where(any_t.any(1), np.argmax(any_t, 1), n_t)
    who = np.array([keep[np.argmax(hit[p, first[p]])] if first[p] < n_t else -1 for p in range(n_p)])
    return first, who


def choose(roll: Rollout, first: np.ndarray, line_ok: np.ndarray, offsets: np.ndarray, n_t: int,
           passing: bool) -> int:
    """Index of the best proposal: collision-free and stop-line abiding, most progress (a pass not yet
    begun must gain ``PASS_PENALTY`` m), fewest hard decelerations; -1 when none is safe."""
    safe = (first >= n_t) & line_ok
    if not safe.any():
        return -1
    penalty = 0.0 if passing else PASS_PENALTY
    score = roll.s[:, -1] - penalty * (np.abs(offsets) > 0) - 2.0 * (roll.a.min(1) < -IDM_DECEL - 0.5)
    return int(np.argmax(np.where(safe, score, -np.inf)))
