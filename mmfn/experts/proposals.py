"""Ego proposals of the ``expert-forecast`` planner: paths, speed profiles, simulation and scores.

A proposal is a path (the dense route ahead, optionally shifted sideways to pass a static obstacle)
and an IDM speed profile along it.  Every proposal is simulated on the planning grid with the ego's
longitudinal limits and checked against the forecast boxes (:mod:`mmfn.experts.forecast`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from mmfn.experts import plan_kernels as K
from mmfn.experts.forecast import Forecast
from mmfnsim.world.snapshot import ActorKind

# IDM (Treiber) of the proposals
IDM_ACCEL = 2.0            # m/s2
IDM_DECEL = 3.0            # m/s2, comfortable
IDM_HEADWAY = 1.0          # s
IDM_GAP = 2.5              # m, standstill gap to a vehicle
STATIC_GAP = 9.0           # m, standstill gap to a static obstacle (room to swing out and pass it)
LINE_GAP = 0.3             # m, standstill gap to a stop line
# safety margins of the ego box (grow with speed)
MARGIN_FRONT = (0.4, 0.3)  # m + s * v: ahead of the ego's front bumper
MARGIN_SIDE = (0.2, 0.03)  # m + s * v: on either side
WALKER_SIDE = 0.5          # m, more on either side for walkers
PASS_PENALTY = 8.0         # m of progress a pass must gain over staying in the lane
MAX_LEADERS = 4            # nearest leaders that bound a path's IDM
CAUTION_LAT = 6.0          # m from the path: walkers standing or heading for it are watched
CAUTION_SPEED = 4.0        # m/s past such a walker
CAUTION_DECEL = 5.0        # m/s2 the ego can stop with before such a walker
LANE_JUMP = 3.0            # m: a longer step between dense-route nodes is a lane change
LANE_CHANGE_LENGTH = 20.0  # m over which the ego changes lane


@dataclass(frozen=True)
class Path:
    """Points ahead of the ego along a (possibly shifted) route, ``s`` = arc length from the ego."""

    xy: np.ndarray           # (M, 2)
    yaw: np.ndarray          # (M,)
    s: np.ndarray            # (M,)
    v_allow: np.ndarray      # (M,) speed the route allows at each point (limit and curves)
    offset: float = 0.0      # lateral shift where fully out (m, + = left)

    def at(self, s: float) -> tuple[float, float, float]:
        """(x, y, yaw) at arc length ``s`` (clipped to the path)."""
        return K.pose(self.s, self.xy, self.yaw, float(s))

    def project(self, xy: np.ndarray):
        """(s, lateral (+ = left), path yaw) of points (N, 2) on their nearest path point."""
        return K.project(self.s, self.xy, self.yaw, np.ascontiguousarray(xy, dtype=float))


def _with_last(a: np.ndarray) -> np.ndarray:
    """``a`` with its last element repeated (per-segment values to per-point values)."""
    return np.append(a, a[-1:])


def arc_length(xy: np.ndarray) -> np.ndarray:
    """Cumulative arc length of a polyline (0 at its first point)."""
    out = np.zeros(len(xy))
    np.cumsum(np.hypot(*np.diff(xy, axis=0).T), out=out[1:])
    return out


def _smoothstep(u):
    u = np.clip(u, 0.0, 1.0)
    return u * u * (3.0 - 2.0 * u)


def drivable_route(route_xy: np.ndarray, change_length: float = LANE_CHANGE_LENGTH) -> np.ndarray:
    """The dense route as a path a car can follow: the duplicate nodes of the trace joins dropped, and
    every lane change (the route planner's jump of a lane width between two nodes, CARLA's trace too)
    spread over ``change_length`` m from the jump on, with 1 m nodes across the jump."""
    xy = np.asarray(route_xy, float)
    if len(xy) < 2:
        return xy.copy()
    keep = np.append(True, np.hypot(*np.diff(xy, axis=0).T) > 0.05)
    if keep.sum() < 2:                                    # a route of one point: nothing to drive
        return xy.copy()
    xy = xy[keep]
    seg = np.diff(xy, axis=0)
    jumps = np.flatnonzero(np.hypot(seg[:, 0], seg[:, 1]) > LANE_JUMP)
    if not len(jumps):
        return xy
    # lateral part of each jump, relative to the heading of the lane it leaves
    lateral = np.zeros((len(jumps), 2))
    for j, k in enumerate(jumps):
        h = seg[k - 1] if k > 0 else (seg[k + 1] if k + 1 < len(seg) else seg[k])
        h = h / max(np.hypot(*h), 1e-9)
        lateral[j] = seg[k] - np.dot(seg[k], h) * h
    # the route without its lane changes (one lane continued), nodes at most 1 m apart across the jumps
    shift = np.zeros_like(xy)
    for j, k in enumerate(jumps):
        shift[k + 1:] += lateral[j]
    lane = xy - shift
    pieces, starts, done = [], [], 0
    for k in jumps:
        pieces.append(lane[done:k + 1])
        gap = lane[k + 1] - lane[k]
        n = int(np.ceil(np.hypot(*gap)))
        pieces.append(lane[k] + gap * (np.arange(1, n) / n)[:, None])
        starts.append(sum(len(p) for p in pieces[:-1]) - 1)
        done = k + 1
    lane = np.vstack(pieces + [lane[done:]])
    s = arc_length(lane)
    for j, k0 in enumerate(starts):
        lane = lane + lateral[j] * _smoothstep((s - s[k0]) / change_length)[:, None]
    return lane


def route_path(route_xy: np.ndarray, v_allow: np.ndarray, start: int, ego_xy: np.ndarray, length: int) -> Path:
    """``length`` nodes of the dense route from node ``start`` on (continued straight at 1 m past the
    route's end, where the lane and its traffic go on), ``s`` measured from the ego's projection."""
    xy = route_xy[start:start + length]
    va = v_allow[start:start + length]
    if len(xy) < length:
        d = route_xy[-1] - route_xy[-2]
        more = np.arange(1, length - len(xy) + 1)[:, None] * (d / max(np.hypot(*d), 1e-6))
        xy = np.vstack([xy, route_xy[-1] + more])
        va = np.append(va, np.full(len(more), va[-1]))
    seg = np.diff(xy, axis=0)
    yaw = _with_last(np.arctan2(seg[:, 1], seg[:, 0]))
    s = arc_length(xy)
    rel = ego_xy - xy[0]
    s = s - (rel[0] * np.cos(yaw[0]) + rel[1] * np.sin(yaw[0]))
    return Path(xy, yaw, s, va)


def shifted(path: Path, start: float, offset: float, s_in: float, ramp_in: float, s_out: float = np.inf,
            ramp_out: float = 8.0) -> Path:
    """``path`` moved sideways (+ = left): ``start`` m at the ego, blending to ``offset`` between ``s_in``
    and ``s_in + ramp_in``, back to the path between ``s_out`` and ``s_out + ramp_out`` (smoothstep ramps)."""
    o = start + (offset - start) * _smoothstep((path.s - s_in) / ramp_in)
    o = o * (1.0 - _smoothstep((path.s - s_out) / ramp_out))
    normal = np.column_stack([-np.sin(path.yaw), np.cos(path.yaw)])
    xy = path.xy + o[:, None] * normal
    seg = np.diff(xy, axis=0)
    yaw = np.arctan2(seg[:, 1], seg[:, 0])
    return Path(xy, _with_last(yaw), path.s, path.v_allow, offset)


def cautious(path: Path, fc: Forecast, ego_half_x: float, ignore: np.ndarray) -> Path:
    """``path`` with its allowed speed capped near walkers that stand by it or head for it: the ego can
    stop before a walker's arc with ``CAUTION_DECEL``, and passes it at ``CAUTION_SPEED`` at most."""
    w = np.flatnonzero(~ignore & (fc.kinds == int(ActorKind.WALKER)))
    if not len(w):
        return path
    s, lat, _ = path.project(fc.xy[w, 0])
    _, lat1, _ = path.project(fc.xy[w, 1])
    toward = (np.abs(lat1) < np.abs(lat) - 0.05) | (fc.speed[w] < 0.5)
    near = toward & (s > 0) & (s < path.s[-1]) & (np.abs(lat) < CAUTION_LAT)
    if not near.any():
        return path
    cap = path.v_allow.copy()
    for sw in s[near]:
        room = np.maximum(sw - path.s - ego_half_x - 1.0, 0.0)
        slow = np.maximum(CAUTION_SPEED, np.sqrt(2.0 * CAUTION_DECEL * room))
        cap = np.where(path.s < sw, np.minimum(cap, slow), cap)
    return Path(path.xy, path.yaw, path.s, cap, path.offset)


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


@dataclass(frozen=True)
class PathSet:
    """The distinct paths of a plan stacked as (Q, M, ...) arrays for the kernels (one arc grid)."""

    s: np.ndarray            # (M,) arc lengths, shared
    xy: np.ndarray           # (Q, M, 2)
    yaw: np.ndarray          # (Q, M)
    v_allow: np.ndarray      # (Q, M)

    @classmethod
    def of(cls, paths: list[Path]) -> PathSet:
        def stack(key):
            return np.ascontiguousarray(np.stack([getattr(p, key) for p in paths]))
        return cls(np.ascontiguousarray(paths[0].s), stack("xy"), stack("yaw"), stack("v_allow"))


def simulate(v0: float, factors: np.ndarray, which: np.ndarray, paths: PathSet, bounds: list[list[Leader]],
             times: np.ndarray, ego_half_x: float, accel_max: float, brake_max: float) -> Rollout:
    """IDM profiles of proposals on ``paths[which[p]]`` (desired speed = factor x the path's allowed
    speed; factor 0 = a comfortable stop, < 0 = full braking, > 50: ``factor - 100`` m/s), each path
    bounded by its nearest ``MAX_LEADERS`` leaders; accelerations clipped to the ego's limits."""
    lead = np.zeros((len(bounds), MAX_LEADERS, 3))
    n_lead = np.zeros(len(bounds), np.int64)
    for q, lds in enumerate(bounds):
        for j, ld in enumerate(lds[:MAX_LEADERS]):
            lead[q, j] = (ld.s, ld.v, ld.gap)
        n_lead[q] = min(len(lds), MAX_LEADERS)
    s, v, a = K.rollouts(float(v0), np.asarray(factors, float), np.asarray(which, np.int64), paths.s, paths.xy,
                         paths.yaw, paths.v_allow, lead, n_lead, np.asarray(times, float), float(ego_half_x), 0.0,
                         float(accel_max), float(brake_max), np.array([IDM_ACCEL, IDM_DECEL, IDM_HEADWAY]))
    return Rollout(s, v, a)


def first_collision(which: np.ndarray, paths: PathSet, roll: Rollout, fc: Forecast, ego_half: np.ndarray,
                    ignore: np.ndarray):
    """(time index of the first overlap per proposal (T = none), the forecast actor index it overlaps (-1))."""
    keep = np.flatnonzero(~ignore)
    walker = fc.kinds[keep] == int(ActorKind.WALKER)
    half = np.ascontiguousarray(fc.half[keep] + np.where(walker, WALKER_SIDE, 0.0)[:, None])
    margin = np.array([*MARGIN_FRONT, *MARGIN_SIDE])
    first, who = K.first_overlap(np.asarray(which, np.int64), roll.s, roll.v, paths.s, paths.xy, paths.yaw,
                                 float(ego_half[0]), float(ego_half[1]), margin,
                                 np.ascontiguousarray(fc.xy[keep]), np.ascontiguousarray(fc.yaw[keep]), half)
    return first, np.where(who >= 0, keep[np.maximum(who, 0)] if len(keep) else -1, -1)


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
