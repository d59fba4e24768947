"""Waypoint and route geometry the scenario behaviours share (leaderboard-1.0 spec section 8.5).

The helpers reproduce the semantics of scenario_runner's ``tools/scenario_helper.py`` and trigger
conditions as the spec states them; everything is in the internal frame (x east, y north, yaw CCW
radians) except where a name says ``carla``.  "Right" is CARLA's yaw + 90 degrees, i.e. internal
yaw - 90 degrees.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

from mmfnsim.geometry.frames import internal_yaw_to_carla
from mmfnsim.jit import kernel
from mmfnsim.map import LaneType, RoadOption

if TYPE_CHECKING:
    from mmfnsim.leaderboard.dense_route import DenseRoute
    from mmfnsim.map import Town, Waypoint

TURNS = (int(RoadOption.LEFT), int(RoadOption.RIGHT), int(RoadOption.STRAIGHT))


class ScenarioSetupError(RuntimeError):
    """A scenario cannot be placed here (the evaluator then skips it, as LB1 does on a setup error)."""


def advance(wp: Waypoint, distance: float, stop_at_junction: bool = True) -> tuple[Waypoint, float]:
    """Spec 8.5 ``advance(wp, d)``: follow ``next(1.0)`` (last branch) for ``distance`` metres.

    Stops at the first junction waypoint when ``stop_at_junction`` (SR1 ``get_waypoint_in_distance`` /
    ``get_location_in_distance_from_wp``); returns the waypoint and the distance actually travelled.
    (A micrometre of tolerance keeps float sums of 1 m steps from taking one step too many.)
    """
    travelled = 0.0
    while travelled < distance - 1e-6 and not (stop_at_junction and wp.is_junction):
        nxt = wp.next(1.0)
        if not nxt:
            break
        new = nxt[-1]
        travelled += wp.distance(new)
        wp = new
    return wp, travelled


def first_junction_waypoint(wp: Waypoint, step: float = 1.0, branch: int = -1,
                            limit: float = 2000.0) -> Waypoint | None:
    """The first junction waypoint reached by ``next(step)[branch]`` (SR1 "next intersection"); None at a dead end."""
    walked = 0.0
    while not wp.is_junction:
        nxt = wp.next(step)
        if not nxt or walked > limit:
            return None
        wp = nxt[branch]
        walked += step
    return wp


def offset_right(wp: Waypoint, k: float) -> tuple[float, float]:
    """The point ``k`` lane widths to the right of ``wp`` (CARLA yaw + 90)."""
    d = k * wp.lane_width
    return wp.x + d * math.sin(wp.yaw), wp.y - d * math.cos(wp.yaw)


def carla_yaw(yaw: float) -> float:
    """Internal yaw (rad) -> CARLA yaw (deg)."""
    return float(internal_yaw_to_carla(yaw))


def is_junction_at(town: Town, x: float, y: float) -> bool:
    """``map.get_waypoint(location).is_junction`` for a point (the nearest driving lane)."""
    return bool(town.get_waypoint(x, y).is_junction)


def _same_side_lanes(wp: Waypoint, left: bool) -> list[Waypoint]:
    """Neighbours of ``wp`` on one side whose lane id has the same sign (any lane type)."""
    out = []
    cur = wp.get_left_lane() if left else wp.get_right_lane()
    while cur is not None and np.sign(cur.lane_id) == np.sign(wp.lane_id) and len(out) < 8:
        out.append(cur)
        cur = cur.get_left_lane() if left else cur.get_right_lane()
    return out


class RouteDistance:
    """SR1 ``get_distance_along_route``: arc length along the dense route to a point's lane projection.

    The point is first snapped to its driving-lane centre; within 20 m of a route interval a parallel lane
    of the same direction closer to the route is used instead; the first interval whose length exceeds
    the distance to its start point, on a matching road and lane side, ends the walk.  Returns
    ``(distance, found)``.
    """

    def __init__(self, route: DenseRoute, town: Town):
        self.town = town
        p = np.asarray(route.positions, float)[:, :2]
        self.prev = p[:-1]
        d = p[1:] - p[:-1]
        self.interval2 = d[:, 0] ** 2 + d[:, 1] ** 2
        lengths = np.sqrt(self.interval2)
        self.before = np.r_[0.0, np.cumsum(lengths)[:-1]]      # covered distance when interval i starts
        self.total = float(lengths.sum())
        wps = route.waypoints
        self.road = np.array([w.road_id for w in wps], np.int64)
        self.side = np.sign(np.array([w.lane_id for w in wps], np.int64))

    def __call__(self, xy) -> tuple[float, bool]:
        start = self.town.get_waypoint(float(xy[0]), float(xy[1]))
        loc = np.array([start.x, start.y])
        d2, end, stopped, candidates = _route_candidates(self.prev, self.interval2, start.x, start.y)
        lefts = rights = None
        for i in candidates.tolist():
            best, where = float(d2[i]), loc
            if best < 400.0 and best >= self.interval2[i]:
                if lefts is None:
                    lefts = _same_side_lanes(start, True)
                    rights = _same_side_lanes(start, False)
                for side in (lefts, rights):
                    for wp in side:
                        nd2 = float((wp.x - self.prev[i, 0]) ** 2 + (wp.y - self.prev[i, 1]) ** 2)
                        if nd2 >= best:
                            break
                        best, where = nd2, np.array([wp.x, wp.y])
            if best < self.interval2[i]:
                wp = self.town.get_waypoint(float(where[0]), float(where[1]))
                roads = (self.road[i], self.road[i + 1])
                sides = (self.side[i], self.side[i + 1])
                if wp.road_id in roads and np.sign(wp.lane_id) in sides:
                    return float(self.before[i] + math.sqrt(best)), True
        if stopped:
            return float(self.before[end]), False
        return self.total, False


@kernel
def _route_candidates(prev, interval2, x, y):
    """Squared distances from (x, y) to the route interval starts, the first interval starting on the point
    (< 0.1 m; the count when none), whether there is one, and the intervals before it within 20 m or within
    their own length."""
    n = len(prev)
    d2 = np.empty(n)
    end, stopped = n, False
    for i in range(n):
        d2[i] = (prev[i, 0] - x) ** 2 + (prev[i, 1] - y) ** 2
        if d2[i] < 0.01:
            end, stopped = i, True
            break
    out = [i for i in range(end) if d2[i] < max(400.0, interval2[i])]
    return d2, end, stopped, np.array(out, np.int64)


class AlongRouteTrigger:
    """SR1 ``InTriggerDistanceToLocationAlongRoute`` (spec 8.5 "along-route trigger").

    True when the ego is within ``d + 20`` m (3D) of ``target`` and its route distance lies in
    ``(s_target - d, s_target)``, or when ``s_target < 1``.  ``s_target`` is computed once, at construction.
    """

    def __init__(self, dist: RouteDistance, target_xyz, d: float):
        self.dist = dist
        self.target = np.asarray(target_xyz, float)
        self.d = float(d)
        self.s_target, _ = dist(self.target[:2])

    def update(self, ego_xyz) -> bool:
        ego = np.asarray(ego_xyz, float)
        if float(np.linalg.norm(ego[:3] - self.target[:3])) >= self.d + 20.0:
            return False
        s, _ = self.dist(ego[:2])
        return bool((self.s_target < s + self.d and s < self.s_target) or self.s_target < 1.0)


class JunctionPassage:
    """SR1 ``WaitEndIntersection``: True once the actor has entered a junction and left it again."""

    def __init__(self, town: Town):
        self.town = town
        self.inside = False

    def update(self, x: float, y: float) -> bool:
        here = is_junction_at(self.town, x, y)
        if not self.inside and here:
            self.inside = True
        return self.inside and not here


def closest_route_index(route: DenseRoute, xyz, last: bool = True) -> int:
    """Index of the dense point nearest ``xyz`` (3D); ``last``: the last of equal minima (SR1 ``<=``)."""
    d = np.linalg.norm(np.asarray(route.positions, float) - np.asarray(xyz, float)[:3], axis=1)
    hits = np.flatnonzero(d == d.min())
    return int(hits[-1] if last else hits[0])


def after_turn_index(route: DenseRoute, xyz) -> int:
    """SR1 ``generate_target_waypoint_in_route``: the first dense index after the next turn section."""
    idx = closest_route_index(route, xyz)
    reached = False
    options = np.asarray(route.options, np.int64)
    while True:
        if idx >= len(options) - 1:
            raise ScenarioSetupError("the route has no turn section after the trigger")
        idx += 1
        turn = int(options[idx]) in TURNS
        if not reached and turn:
            reached = True
        if reached and not turn:
            return idx


def step_right(wp: Waypoint, take_shoulder) -> tuple[Waypoint, int, int]:
    """SR1's walk to the right (S3, S4): step right until a sidewalk, a shoulder or nothing.

    Other lane types are stepped over like driving lanes; a shoulder ends the walk, stepped onto when
    ``take_shoulder(shoulder)``.  Returns (the last lane stepped onto, steps tried, lanes stepped onto).
    """
    steps = taken = 0
    while True:
        nxt = wp.get_right_lane()
        steps += 1
        if nxt is None or nxt.lane_type == LaneType.SIDEWALK:
            return wp, steps, taken
        if nxt.lane_type == LaneType.SHOULDER:
            return (nxt, steps, taken + 1) if take_shoulder(nxt) else (wp, steps, taken)
        wp, taken = nxt, taken + 1


def rightmost_lane_s4(wp: Waypoint) -> tuple[Waypoint, int]:
    """SR1 ``get_right_driving_lane`` (S4): the right walk, counting one lane change per step; a
    parking-like shoulder (wider than 2 m, then a shoulder, then a sidewalk) is taken and counts one more."""
    wp, steps, _ = step_right(wp, _parking_like)
    return wp, steps + int(wp.lane_type == LaneType.SHOULDER)


def _parking_like(wp: Waypoint) -> bool:
    if wp.lane_width <= 2.0:
        return False
    nxt = wp.get_right_lane()
    if nxt is None or nxt.lane_type != LaneType.SHOULDER:
        return False
    after = nxt.get_right_lane()
    return after is not None and after.lane_type == LaneType.SIDEWALK


def junction_approaches(town: Town, junction_id: int) -> list[Waypoint]:
    """The end waypoint of every driving lane that leads into ``junction_id`` (one per incoming lane)."""
    lanes = town.lanes
    out = []
    for lane in np.flatnonzero((lanes.junction == junction_id) & (lanes.type == int(LaneType.DRIVING))):
        for pred in lanes.predecessors(int(lane)):
            pred = int(pred)
            if lanes.junction[pred] < 0 and lanes.type[pred] == int(LaneType.DRIVING):
                end = town.lane_end(pred)
                if all(w.lane != end.lane for w in out):
                    out.append(end)
    return out


def classify_direction(ref_yaw: float, other_yaw: float) -> str | None:
    """SR1 ``annotate_trafficlight_in_group`` on CARLA yaws: left / opposite / right, or None (ignored)."""
    diff = (carla_yaw(other_yaw) - carla_yaw(ref_yaw)) % 360.0
    if diff > 330.0:
        return None
    if diff > 225.0:
        return "right"
    if diff > 135.0:
        return "opposite"
    if diff > 30.0:
        return "left"
    return None
