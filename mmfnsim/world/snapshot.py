"""The immutable per-tick state every reader (sensors, criteria, agents, viz) works from.

All arrays are in the internal frame (x east, y north, z up, yaw CCW radians) and are read-only.
Row ``i`` of every per-actor array describes actor ``ids[i]``.
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import IntEnum

import numpy as np


class ActorKind(IntEnum):
    VEHICLE = 0
    WALKER = 1
    PROP = 2
    TRAFFIC_LIGHT = 3
    TRAFFIC_SIGN = 4


class LightState(IntEnum):
    """Traffic-light states with carla.TrafficLightState's numbering."""

    RED = 0
    YELLOW = 1
    GREEN = 2
    OFF = 3
    UNKNOWN = 4


@dataclass(frozen=True)
class Snapshot:
    """Every actor's state at one tick.

    ``position`` is the actor's origin on the ground (bottom centre of its bounding box), so a box
    spans ``z in [position.z, position.z + 2 * extent.z]``.  ``extent`` holds half sizes
    (length/2, width/2, height/2) as CARLA's ``bounding_box.extent``.
    """

    frame: int
    game_time: float
    ids: np.ndarray            # (N,) int64
    type_ids: tuple[str, ...]  # (N,) CARLA-like blueprint ids, e.g. "vehicle.lincoln.mkz2017"
    kinds: np.ndarray          # (N,) int8 ActorKind
    position: np.ndarray       # (N, 3) float64
    yaw: np.ndarray            # (N,) float64, radians
    velocity: np.ndarray       # (N, 3) float64, m/s
    acceleration: np.ndarray   # (N, 3) float64, m/s^2
    angular_velocity: np.ndarray  # (N, 3) float64, rad/s (z = yaw rate)
    extent: np.ndarray         # (N, 3) float64 half sizes
    light_ids: np.ndarray      # (L,) int64 signal ids of the map's traffic lights
    light_states: np.ndarray   # (L,) int8 LightState
    ego_id: int = -1

    def index_of(self, actor_id: int) -> int:
        """Row of ``actor_id``; raises KeyError when it is not in the snapshot."""
        i = int(self.ids.searchsorted(actor_id))       # the World sorts rows by id (ids are unique)
        if i < len(self.ids) and self.ids[i] == actor_id:
            return i
        hits = (self.ids == actor_id).nonzero()[0]
        if hits.size == 0:
            raise KeyError(actor_id)
        return int(hits[0])

    def light_state(self, light_id: int) -> LightState:
        hits = np.flatnonzero(self.light_ids == light_id)
        return LightState(int(self.light_states[hits[0]])) if hits.size else LightState.UNKNOWN

    @property
    def speed(self) -> np.ndarray:
        """Planar speed of every actor (the leaderboard's ``get_velocity`` norm)."""
        return np.hypot(self.velocity[:, 0], self.velocity[:, 1])

    def corners(self) -> np.ndarray:
        """(N, 4, 2) footprint corners, counter-clockwise, starting front-left."""
        c, s = np.cos(self.yaw), np.sin(self.yaw)
        lx, ly = self.extent[:, 0], self.extent[:, 1]
        local = np.stack([np.stack([lx, ly], 1), np.stack([-lx, ly], 1),
                          np.stack([-lx, -ly], 1), np.stack([lx, -ly], 1)], 1)
        rot = np.stack([np.stack([c, -s], 1), np.stack([s, c], 1)], 1)  # (N, 2, 2)
        return np.einsum("nij,nkj->nki", rot, local) + self.position[:, None, :2]
