"""Frames and geometric tests of the experts (mmfn-spec 0.2, 1.1.4, 1.1.6, 1.2).

The simulator's internal frame is right-handed (x east, y north, yaw CCW radians).  The expert
formulas of the spec are written in two *clockwise* frames:

* W, CARLA's world frame: x east, y south, yaw clockwise (``to_world``);
* G, the "GPS" frame: x north, y east, compass theta clockwise from north (``to_gps``).

Both are mirror images of the internal frame, so a signed angle computed with the same formula in
W or G is positive when the target is to the RIGHT (:func:`angle_to`), as CARLA's steering.
Distances, dot products, unsigned angles and the time-to-collision are invariant under the mirror,
so the hazard tests compute them directly on internal-frame arrays.  All functions accept scalars
or arrays (vectorised over the leading axis of the "other" argument).
"""

from __future__ import annotations

import math

import numpy as np

NO_COLLISION = 999.0        # TTC_Time's "never" (MMFN common/utils.py)
LEVEL_DISTANCE = 999.0      # cal_distance for actors on different levels


# -- frames -------------------------------------------------------------------------------------
def to_world(xy):
    """Internal (x, y) -> CARLA W (x, y): ``y_w = -y``.  ``xy`` is (..., >=2); returns (..., 2)."""
    a = np.asarray(xy, dtype=float)
    return np.stack([a[..., 0], -a[..., 1]], axis=-1)


def from_world(xy):
    """CARLA W (x, y) -> internal (x, y) (the mirror is its own inverse)."""
    return to_world(xy)


def yaw_to_world(yaw):
    """Internal yaw (rad, CCW) -> W yaw in radians (clockwise): ``-yaw``."""
    return -np.asarray(yaw, dtype=float)


def to_gps(xy):
    """Internal (x, y) -> G (x_g, y_g) = (north, east) = (y, x) (spec 0.2: x_g = -y_w, y_g = x_w)."""
    a = np.asarray(xy, dtype=float)
    return np.stack([a[..., 1], a[..., 0]], axis=-1)


def world_to_gps(xy_w):
    """CARLA W (x, y) -> G: ``x_g = -y_w``, ``y_g = x_w``."""
    a = np.asarray(xy_w, dtype=float)
    return np.stack([-a[..., 1], a[..., 0]], axis=-1)


def compass(yaw):
    """Internal yaw -> IMU compass theta in [0, 2 pi): clockwise from north (``pi/2 - yaw``)."""
    return np.mod(math.pi / 2 - np.asarray(yaw, dtype=float), 2 * math.pi)


def compass_to_carla_yaw_deg(theta):
    """MMFN ``from_imu``: psi = theta_deg - 90 if theta_deg < 270 else theta_deg - 450."""
    d = np.degrees(np.asarray(theta, dtype=float))
    return np.where(d < 270.0, d - 90.0, d - 450.0)


def unit(angle):
    """(cos a, sin a): the heading vector of angle ``a`` in its own frame (W, G or internal)."""
    a = np.asarray(angle, dtype=float)
    return np.stack([np.cos(a), np.sin(a)], axis=-1)


# -- angles (spec 1.1.4) ------------------------------------------------------------------------
def angle_to(pos, heading, target):
    """Signed bearing of ``target`` in degrees, positive to the RIGHT, in a clockwise frame (W or G).

    ``(target - pos)`` in the ego frame (forward, right) with right = (-sin h, cos h) (clockwise
    frames turn x toward y when turning right); returns atan2(right, forward).
    """
    d = np.asarray(target, dtype=float)[..., :2] - np.asarray(pos, dtype=float)[:2]
    c, s = math.cos(heading), math.sin(heading)
    fwd = d[..., 0] * c + d[..., 1] * s
    right = -d[..., 0] * s + d[..., 1] * c
    out = np.degrees(np.arctan2(right, fwd))
    return float(out) if np.ndim(out) == 0 else out


def angle_to_internal(pos, yaw, target):
    """The same bearing from internal-frame inputs (right = (sin yaw, -cos yaw) in the CCW frame)."""
    d = np.asarray(target, dtype=float)[..., :2] - np.asarray(pos, dtype=float)[:2]
    c, s = math.cos(yaw), math.sin(yaw)
    fwd = d[..., 0] * c + d[..., 1] * s
    right = d[..., 0] * s - d[..., 1] * c
    out = np.degrees(np.arctan2(right, fwd))
    return float(out) if np.ndim(out) == 0 else out


def angle2heading(o1, o2):
    """``arccos(o1 . o2)`` in degrees, in [0, 180], for unit heading vectors (vectorised over o2)."""
    dot = np.sum(np.asarray(o1, float)[..., :2] * np.asarray(o2, float)[..., :2], axis=-1)
    return np.degrees(np.arccos(np.clip(dot, -1.0, 1.0)))


def angle_to_car(o1, p1, p2):
    """Unsigned bearing of p2 from p1 relative to heading o1, degrees (LBC: distance + 1e-4 guard)."""
    d = np.asarray(p2, float)[..., :2] - np.asarray(p1, float)[:2]
    dist = np.linalg.norm(d, axis=-1)
    hat = d / (dist[..., None] + 1e-4)
    return np.degrees(np.arccos(np.clip(hat @ np.asarray(o1, float)[:2], -1.0, 1.0)))


def cal_distance(p1, p2, level_dz: float = 2.0):
    """MMFN ``cal_distance``: planar distance, 999 when the heights differ by more than 2 m.

    The original also requires |pitch| < 5 deg for both actors; the snapshot carries no pitch, and a
    level road (pitch 0) is assumed.
    """
    p1 = np.asarray(p1, float)
    p2 = np.asarray(p2, float)
    d = np.hypot(p2[..., 0] - p1[0], p2[..., 1] - p1[1])
    if p1.shape[-1] >= 3 and p2.shape[-1] >= 3:
        d = np.where(np.abs(p2[..., 2] - p1[2]) > level_dz, LEVEL_DISTANCE, d)
    return d


# -- time to collision (spec 1.1.6) -------------------------------------------------------------
def ttc(pa, pb, va, vb, close_dis):
    """MMFN ``TTC_Time``: seconds until A reaches B on straight relative motion, else 999.

    ``pa``/``va`` are A's position/velocity (2,), ``pb``/``vb`` B's, (N, 2) or (2,).  999 when the
    two separate, move with the same velocity, or the perpendicular miss distance exceeds
    ``close_dis`` (scalar or per B).  Always returns an (N,) array.
    """
    pa, va = np.asarray(pa, float)[:2], np.asarray(va, float)[:2]
    pb, vb = np.atleast_2d(np.asarray(pb, float))[:, :2], np.atleast_2d(np.asarray(vb, float))[:, :2]
    rv = va - vb                                   # closing velocity of A relative to B
    rp = pb - pa                                   # B relative to A
    dot = np.sum(rp * rv, axis=1)
    nrv = np.linalg.norm(rv, axis=1)
    nrp = np.linalg.norm(rp, axis=1)
    safe_rv = np.where(nrv > 0, nrv, 1.0)
    miss = np.abs(rp[:, 0] * rv[:, 1] - rp[:, 1] * rv[:, 0]) / safe_rv   # |rp - proj_rv(rp)|
    closing = np.abs(dot) / np.where(nrp > 0, nrp, 1.0)                  # |proj_rp(rv)|
    with np.errstate(over="ignore"):           # a tiny closing speed: inf, as good as never
        out = nrp / np.where(closing > 0, closing, 1.0)
    never = (dot < 0) | (nrv < 1e-4) | (miss > close_dis) | (closing <= 0)
    out = np.where(never, NO_COLLISION, out)
    return out


# -- segments and boxes -------------------------------------------------------------------------
def segments_intersect(p1, v1, p2, v2, eps: float = 1e-3):
    """LBC ``get_collision``: does p1 + t1 v1 meet p2 + t2 v2 with t1, t2 in [0, 1]?

    ``p1``, ``v1`` (2,); ``p2``, ``v2`` (N, 2).  |det| < eps counts as parallel (no hit).
    """
    p1, v1 = np.asarray(p1, float)[:2], np.asarray(v1, float)[:2]
    p2, v2 = np.atleast_2d(np.asarray(p2, float))[:, :2], np.atleast_2d(np.asarray(v2, float))[:, :2]
    # [v1 | -v2] [t1, t2]^T = p2 - p1  (Cramer's rule)
    det = v1[0] * (-v2[:, 1]) - (-v2[:, 0]) * v1[1]
    b = p2 - p1
    ok = np.abs(det) >= eps
    sd = np.where(ok, det, 1.0)
    t1 = (b[:, 0] * (-v2[:, 1]) - (-v2[:, 0]) * b[:, 1]) / sd
    t2 = (v1[0] * b[:, 1] - v1[1] * b[:, 0]) / sd
    return ok & (t1 >= 0) & (t1 <= 1) & (t2 >= 0) & (t2 <= 1)


def inside_axis_aligned(points, center, extent):
    """Strictly inside the axis-aligned rectangle centre +- extent (x, y) (CARLA ``point_inside_boundingbox``).

    Axis-aligned in W is axis-aligned in the internal frame too (the mirror keeps the axes).
    """
    p = np.atleast_2d(np.asarray(points, float))[:, :2]
    c = np.asarray(center, float)[:2]
    e = np.asarray(extent, float)[:2]
    d = p - c
    return (np.abs(d[:, 0]) < e[0]) & (np.abs(d[:, 1]) < e[1])


def box_corners(center, yaw, half):
    """(4, 2) corners of an oriented rectangle (internal frame)."""
    c, s = math.cos(yaw), math.sin(yaw)
    ax = np.array([c, s]) * half[0]
    ay = np.array([-s, c]) * half[1]
    ctr = np.asarray(center, float)[:2]
    return np.array([ctr + ax + ay, ctr - ax + ay, ctr - ax - ay, ctr + ax - ay])


def boxes_overlap(c1, yaw1, half1, c2, yaw2, half2) -> bool:
    """2D separating-axis test of two oriented rectangles (half sizes (x, y))."""
    a, b = box_corners(c1, yaw1, half1), box_corners(c2, yaw2, half2)
    for yaw in (yaw1, yaw2):
        for axis in (np.array([math.cos(yaw), math.sin(yaw)]), np.array([-math.sin(yaw), math.cos(yaw)])):
            pa, pb = a @ axis, b @ axis
            if pa.max() < pb.min() or pb.max() < pa.min():
                return False
    return True
