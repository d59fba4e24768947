"""OutsideRouteLanesTest: route distance driven off the lanes or in the wrong lane (spec 4.8).

A penalty factor, not a route-ender: ``terminate`` emits at most one ``outside_route_lanes`` event
with ``percentage = 100 * wrong_distance / total_distance`` of the route distance progressed.
"""

from __future__ import annotations

import math

import numpy as np

from mmfnsim.leaderboard.criteria.base import Criterion, Status, TickState, route_arrays
from mmfnsim.leaderboard.dense_route import DenseRoute
from mmfnsim.leaderboard.statistics import OUTSIDE_LANES, Infraction, outside_lanes_message
from mmfnsim.map import LaneType, Town


def _carla_yaw_mod(yaw_rad: float) -> float:
    """CARLA ``rotation.yaw % 360`` of an internal yaw."""
    return (-math.degrees(yaw_rad)) % 360


class OutsideRouteLanesTest(Criterion):
    """Outside: distance to the nearest Driving or Parking lane centre (3D, parking wins ties)
    > lane_width / 2 + 1.3 m.  Wrong lane (on the Driving waypoint at the ego): false in a junction;
    on a (road, lane) change, after a junction wrong = (lane yaw - ego yaw) mod 360 in [120, 240],
    otherwise a jump of the lane direction by [150, 210] degrees toggles it and anything else clears it.

    Distance: for i in cur+1 .. cur+3 ascending with (ego - route[i]) . forward[i] > 0, d =
    |route[i] - route[cur]| is added to the total (and to the wrong distance while outside or in the
    wrong lane) and cur = i.  ``start`` is the ego's spawn location (default: the first dense point);
    its lane waypoint is the initial "previous waypoint".
    """

    ALLOWED_OUT_DISTANCE = 1.3
    MAX_ALLOWED_VEHICLE_ANGLE = 120.0
    MAX_ALLOWED_WAYPOINT_ANGLE = 150.0
    WINDOW_SIZE = 3

    def __init__(self, route: DenseRoute, town: Town, start=None, name: str = "OutsideRouteLanesTest"):
        super().__init__(name=name)
        self.town = town
        arrays = route_arrays(route)
        self._pos, self._fwd, self._n = arrays.positions, arrays.forward, len(arrays)
        self._has_parking = bool(np.any((town.lanes.type & int(LaneType.PARKING)) != 0))
        self._parking_anchor = (0.0, 0.0, -math.inf)
        first = route.waypoints[0] if start is None else town.get_waypoint(*np.asarray(start, float)[:3])
        self._pre_junction, self._pre_yaw = bool(first.is_junction), float(first.yaw)
        self._last_lane: tuple[int, int] | None = None
        self.current_index = 0
        self.outside_lane_active = False
        self.wrong_lane_active = False
        self.total_distance = 0.0
        self.wrong_distance = 0.0
        self._terminated = False

    def update(self, tick: TickState) -> Status:
        loc = np.asarray(tick.ego_location, dtype=float)
        driving = tick.ego_lane()
        self._check_outside(loc, driving)
        self._check_wrong_lane(tick, driving)
        off = self.outside_lane_active or self.wrong_lane_active
        cur = self.current_index
        window = np.arange(cur + 1, min(cur + self.WINDOW_SIZE + 1, self._n))
        if window.size:
            passed = window[np.einsum("ij,ij->i", loc - self._pos[window], self._fwd[window]) > 0]
            for i in passed:
                d = float(np.linalg.norm(self._pos[i] - self._pos[self.current_index]))
                self.current_index = int(i)
                self.total_distance += d
                if off:
                    self.wrong_distance += d
        return self._result(Status.RUNNING)

    def _check_outside(self, loc: np.ndarray, driving) -> None:
        d_drive = math.dist(loc, (driving.x[0], driving.y[0], driving.z[0]))
        width = float(driving.lane_width[0])
        # a parking lane counts only when nearer than the driving lane (the bound skips most queries)
        if self._has_parking and self._parking_bound(loc[0], loc[1], d_drive) <= d_drive:
            park = self.town.get_waypoints(loc[None, :2], LaneType.PARKING, z=[loc[2]])
            d_park = math.dist(loc, (park.x[0], park.y[0], park.z[0]))
            if d_drive >= d_park:
                d_drive, width = d_park, float(park.lane_width[0])
        self.outside_lane_active = bool(d_drive > width / 2 + self.ALLOWED_OUT_DISTANCE)

    def _parking_bound(self, x: float, y: float, d_drive: float) -> float:
        """A lower bound of the distance to every parking centre line: ``Town.lane_distance_bound`` at
        the last place it was asked, less the distance moved since (triangle inequality); asked
        anew only when that no longer exceeds ``d_drive``."""
        ax, ay, bound = self._parking_anchor
        bound -= math.hypot(x - ax, y - ay)
        if bound <= d_drive:
            bound = self.town.lane_distance_bound(x, y, LaneType.PARKING)
            self._parking_anchor = (x, y, bound)
        return bound

    def _check_wrong_lane(self, tick: TickState, driving) -> None:
        lane = (int(driving.road_id[0]), int(driving.lane_id[0]))
        yaw = float(driving.yaw[0])
        in_junction = bool(driving.is_junction[0])
        if in_junction:
            self.wrong_lane_active = False
        elif lane != self._last_lane:
            if self._pre_junction:    # just left a junction: compare the ego heading with the lane
                angle = (_carla_yaw_mod(yaw) - _carla_yaw_mod(tick.ego_yaw)) % 360
                limit = self.MAX_ALLOWED_VEHICLE_ANGLE
                self.wrong_lane_active = not (angle < limit or angle > 360 - limit)
            else:                     # a lane direction jump of about 180 degrees toggles the state
                angle = (_carla_yaw_mod(self._pre_yaw) - _carla_yaw_mod(yaw)) % 360
                limit = self.MAX_ALLOWED_WAYPOINT_ANGLE
                self.wrong_lane_active = (not self.wrong_lane_active) if limit <= angle <= 360 - limit else False
        self._last_lane = lane
        self._pre_junction, self._pre_yaw = in_junction, yaw

    @property
    def percentage(self) -> float:
        return 100.0 * self.wrong_distance / self.total_distance if self.total_distance > 0 else 0.0

    def terminate(self, tick: TickState) -> None:
        if self._terminated:
            return
        self._terminated = True
        if self.wrong_distance > 0:
            pct = self.wrong_distance / self.total_distance * 100
            self.events.append(Infraction(OUTSIDE_LANES, outside_lanes_message(self.wrong_distance, pct), pct))
