"""carla.Waypoint equivalent: a point on a lane centre line, in the internal frame."""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

from mmfnsim.map.types import LaneChange, LaneType, MarkingType

if TYPE_CHECKING:
    from mmfnsim.map.town import Town


_LANE_CHANGE = {int(v): v for v in LaneChange.__members__.values()}    # a dict lookup costs less than an enum call
_MARKING = {int(v): v for v in MarkingType.__members__.values()}


class Waypoint:
    """Lane ``lane`` of a Town at distance ``along`` (road-s metres) from the lane's start.

    ``x, y, z`` and ``yaw`` (radians, CCW from east) are in the internal frame.  Distances in
    ``next`` / ``previous`` are measured in road ``s`` as CARLA does.
    """

    __slots__ = ("town", "lane", "along", "x", "y", "z", "yaw", "s", "lane_width", "lane_change",
                 "left_marking", "right_marking")

    def __init__(self, town: Town, lane: int, along: float, x: float, y: float, z: float, yaw: float,
                 s: float, width: float, lane_change: int, left_marking: int, right_marking: int):
        self.town, self.lane, self.along = town, lane, along
        self.x, self.y, self.z, self.yaw, self.s = x, y, z, yaw, s
        self.lane_width = width
        self.lane_change = _LANE_CHANGE[lane_change] if lane_change in _LANE_CHANGE else LaneChange(lane_change)
        self.left_marking = _MARKING[left_marking] if left_marking in _MARKING else MarkingType(left_marking)
        self.right_marking = _MARKING[right_marking] if right_marking in _MARKING else MarkingType(right_marking)

    # -- identity ---------------------------------------------------------------------------
    @property
    def road_id(self) -> int:
        return int(self.town.lanes.road[self.lane])

    @property
    def section_id(self) -> int:
        return int(self.town.lanes.section[self.lane])

    @property
    def lane_id(self) -> int:
        return int(self.town.lanes.lane_id[self.lane])

    @property
    def lane_type(self) -> LaneType:
        return LaneType(int(self.town.lanes.type[self.lane]))

    @property
    def junction_id(self) -> int:
        return int(self.town.lanes.junction[self.lane])

    @property
    def is_junction(self) -> bool:
        return self.junction_id >= 0

    @property
    def id(self) -> tuple[int, int, int]:
        """(road_id, section_id, lane_id): the lane this waypoint is on."""
        return self.road_id, self.section_id, self.lane_id

    @property
    def location(self) -> np.ndarray:
        return np.array([self.x, self.y, self.z])

    @property
    def forward(self) -> np.ndarray:
        return np.array([math.cos(self.yaw), math.sin(self.yaw)])

    @property
    def speed_limit(self) -> float:
        return float(self.town.lanes.speed[self.lane])

    # -- navigation -------------------------------------------------------------------------
    def next(self, distance: float) -> list[Waypoint]:
        """Waypoints ``distance`` ahead, one per branch (empty at a dead end)."""
        return self.town._advance(self.lane, self.along, distance)

    def previous(self, distance: float) -> list[Waypoint]:
        """Waypoints ``distance`` behind, one per branch."""
        return self.town._retreat(self.lane, self.along, distance)

    def next_until_lane_end(self, distance: float) -> list[Waypoint]:
        """Waypoints every ``distance`` to the end of this lane (the end included)."""
        length = float(self.town.lanes.length[self.lane])
        alongs = list(np.arange(self.along + distance, length, distance)) + [length]
        return [self.town.waypoint_at(self.lane, a) for a in alongs]

    def get_left_lane(self) -> Waypoint | None:
        return self.town._neighbour(self, left=True)

    def get_right_lane(self) -> Waypoint | None:
        return self.town._neighbour(self, left=False)

    def distance(self, other: Waypoint) -> float:
        return math.dist((self.x, self.y, self.z), (other.x, other.y, other.z))

    def __repr__(self) -> str:
        return (f"Waypoint(road={self.road_id}, section={self.section_id}, lane={self.lane_id}, "
                f"s={self.s:.2f}, x={self.x:.2f}, y={self.y:.2f}, yaw={math.degrees(self.yaw):.1f}deg)")

    def __eq__(self, other) -> bool:
        return isinstance(other, Waypoint) and other.town is self.town and other.lane == self.lane \
            and abs(other.along - self.along) < 1e-9

    def __hash__(self) -> int:
        return hash((id(self.town), self.lane, round(self.along, 6)))
