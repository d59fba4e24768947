"""Scenario2 FollowLeadingVehicle (spec 8.5 S2; SR1 ``follow_leading_vehicle.py``).

A ``vehicle.nissan.patrol`` at advance(trigger, 25 m).  LB1 keeps it 500 m underground with physics
off until the trigger; the World has no hidden actors, so it is spawned at the trigger instead (the
same tick LB1 teleports it into place).  It follows its lane at 10 m/s until it is within 20 m of the
next intersection (the first junction waypoint ahead of its spawn lane, ``next(1)[-1]`` steps), then
brakes with brake = 1.0 to a stop and stays braked.  The scenario ends when the ego is within 20 m of
it and has stood still (speed <= 0.001 m/s) for more than 1 s; the leader is then destroyed.

Adaptations (docs/scenarios.md), so that the leader never blocks a lane for good:

- it is spawned only when the lane from the trigger to its spot holds no other vehicle (background
  NPCs overlapping its spot, lengthened 1 m behind and 2 m ahead, are removed); otherwise the spawn
  is retried every tick, 25 m ahead of the ego's lane position, for 10 s, then the scenario ends;
- it brakes for vehicles in its lane (SR1 ``detect_lane_obstacle``) instead of running into them;
- the scenario also ends (leader destroyed) when the leader has stood still for 15 s while the ego is
  not within 20 m of it, after 60 s of standing still in any case, and when the ego has passed it.
"""

from __future__ import annotations

import numpy as np

from mmfnsim.leaderboard.scenarios.actors import (
    LaneFollower,
    StillClock,
    behind,
    lane_path,
    row_of,
    spawn_clear,
    speed_of,
    vehicles_on_path,
)
from mmfnsim.leaderboard.scenarios.base import ScenarioBehavior, ScenarioTick, register
from mmfnsim.leaderboard.scenarios.paths import ScenarioSetupError, advance, first_junction_waypoint
from mmfnsim.world.control import VehicleControl

MODEL = "vehicle.nissan.patrol"
LEADER_DISTANCE = 25.0
LEADER_SPEED = 10.0
STOP_BEFORE_INTERSECTION = 20.0
END_DISTANCE = 20.0
STAND_STILL = 1.0
EPSILON = 0.001            # SR1 StandStill
CLEAR_BACK, CLEAR_FRONT = 1.0, 2.0   # m around the spot cleared of background NPCs
WAIT_FOR_EGO = 15.0        # s the stopped leader waits for an ego that is not within END_DISTANCE
MAX_STILL = 60.0           # s the leader may stand still at all
PASSED = 10.0              # m behind the ego: the ego has passed it
RETRY = 10.0               # s after the trigger during which a blocked spawn is retried


@register("Scenario2")
class FollowLeadingVehicle(ScenarioBehavior):
    def setup(self) -> None:
        self.ref = self.s.trigger_waypoint()
        self.start, _ = advance(self.ref, LEADER_DISTANCE)
        self.leader: int | None = None
        self.phase = "idle"
        self.clock = StillClock()

    def _try_spawn(self, snap, ref) -> bool:
        """Spawn the leader 25 m ahead of ``ref`` when the lane up to there is free; True once spawned."""
        w = self.s.world
        start, _ = advance(ref, LEADER_DISTANCE)
        if ref.is_junction or start.is_junction:
            self.outcome = "not spawned: its spot lies in a junction"
            return False
        ext = w.library.find(MODEL).extent
        path = lane_path(ref, max(0.0, LEADER_DISTANCE - ext[0] - CLEAR_BACK))
        if vehicles_on_path(snap, path, 0.5 * ref.lane_width, exclude=(self.s.ego_id,)):
            self.outcome = "not spawned: a vehicle between the ego and the leader's spot"
            return False
        try:
            self.leader = spawn_clear(w, self.s.town, MODEL, start.x, start.y, start.yaw,
                                      back=CLEAR_BACK, front=CLEAR_FRONT)
        except ScenarioSetupError as err:
            self.outcome = f"not spawned: {err}"
            return False
        self.outcome = None
        self.start = start
        junction = first_junction_waypoint(start)
        self.intersection = None if junction is None else np.array([junction.x, junction.y, junction.z])
        self.actors.append(self.leader)
        self.follower = LaneFollower(w, self.leader, start, LEADER_SPEED, self.s.rng, avoid_collision=True)
        self.phase = "drive"
        return True

    def on_trigger(self, tick: ScenarioTick) -> None:
        self.phase, self.t0 = "pending", tick.game_time
        self._try_spawn(tick.snapshot, self.ref)

    def _retry(self, tick: ScenarioTick) -> bool:
        """Spawn attempts 25 m ahead of the ego for RETRY s after the trigger; True when given up."""
        if tick.game_time - self.t0 > RETRY:
            return True
        snap = tick.snapshot
        ego = snap.position[snap.index_of(self.s.ego_id)]
        self._try_spawn(snap, self.s.town.get_waypoint(float(ego[0]), float(ego[1])))
        return False

    def tick(self, tick: ScenarioTick) -> bool:
        if self.phase == "pending":
            return self._retry(tick)
        snap = tick.snapshot
        row = row_of(snap, self.leader) if self.leader is not None else None
        if row is None:            # the spawn tick (not in this snapshot yet) or destroyed by someone else
            return self.leader is not None and self.leader not in self.s.world.actors
        pos = snap.position[row]
        if self.phase == "drive" and self.intersection is not None \
                and float(np.linalg.norm(pos - self.intersection)) < STOP_BEFORE_INTERSECTION:
            self.follower.hold(VehicleControl(brake=1.0))
            self.phase = "stopped"
            self.still_since = tick.game_time
        self.follower.step(snap)
        ego = snap.index_of(self.s.ego_id)
        close = float(np.linalg.norm(snap.position[ego] - pos)) < END_DISTANCE
        still = self.clock.update(speed_of(snap, row), tick.game_time)
        if (still > WAIT_FOR_EGO and not close) or still > MAX_STILL:
            self.outcome = f"timeout: the leader stood still {still:.1f} s"
            return True
        if behind(snap, ego, pos[:2], PASSED):
            self.outcome = "the ego passed the leader"
            return True
        if self.phase != "stopped":
            return False
        if speed_of(snap, ego) > EPSILON:
            self.still_since = tick.game_time
        return close and tick.game_time - self.still_since > STAND_STILL
