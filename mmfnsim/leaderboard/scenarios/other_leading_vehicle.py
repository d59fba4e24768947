"""Scenario5 OtherLeadingVehicle (spec 8.5 S5; SR1 ``other_leading_vehicle.py``).

A ``vehicle.nissan.patrol`` at advance(trigger, 35 m) in the ego lane and a ``vehicle.audi.tt`` at
advance(trigger, 36 m) in the lane to its left (which must be a driving lane of the same direction,
else the scenario is skipped).  Once triggered both follow their lanes with collision avoidance: the
leader at a nominal 55 m/s until the ego is within 55 m of it, then at 55 / 3.2 = 17.19 m/s (at the
trigger the ego is 35 m behind, so the slower speed applies from the first tick, as in LB1), the other
at a nominal 45 m/s.  The drivers cap their speed in bends (lateral 6 m/s^2) so that they stay on the
road.  The scenario ends after the ego has driven 140 m; both are destroyed.

Adaptations (docs/scenarios.md): LB1 shows both from the route start; here they appear at the trigger
(background NPCs on their spots, lengthened 8 m behind and 2 m ahead, are removed), because two cars
standing side by side from the route start make the background traffic queue behind them in both
lanes, possibly past the trigger.  A car that has stood still for 5 s, that the ego has passed by
10 m or whose lane ends is destroyed, and the scenario also ends 30 s after the trigger.
"""

from __future__ import annotations

import numpy as np

from mmfnsim.leaderboard.scenarios.actors import (
    LaneFollower,
    StillClock,
    behind,
    map_blocked,
    row_of,
    spawn_clear,
    speed_of,
)
from mmfnsim.leaderboard.scenarios.base import ScenarioBehavior, ScenarioTick, register
from mmfnsim.leaderboard.scenarios.paths import ScenarioSetupError, advance
from mmfnsim.map import LaneType

LEADER, OTHER = "vehicle.nissan.patrol", "vehicle.audi.tt"
LEADER_DISTANCE, OTHER_DISTANCE = 35.0, 36.0
LEADER_SPEED, OTHER_SPEED = 55.0, 45.0
SLOW_DOWN_WITHIN = 55.0
SLOW_DOWN_FACTOR = 3.2
END_DRIVE = 140.0
CLEAR_BACK, CLEAR_FRONT = 8.0, 2.0   # m around a spot cleared of background NPCs
STUCK = 5.0                # s standing still: the car is removed
PASSED = 10.0              # m behind the ego: the car is removed
END_TIME = 30.0            # s after the trigger


@register("Scenario5")
class OtherLeadingVehicle(ScenarioBehavior):
    def setup(self) -> None:
        s = self.s
        ref = s.trigger_waypoint()
        lead_wp, _ = advance(ref, LEADER_DISTANCE)
        other_wp, _ = advance(ref, OTHER_DISTANCE)
        other_wp = other_wp.get_left_lane()
        if other_wp is None or other_wp.lane_type != LaneType.DRIVING \
                or np.sign(other_wp.lane_id) != np.sign(lead_wp.lane_id):
            raise ScenarioSetupError("no same-direction driving lane on the left")
        for model, wp in ((LEADER, lead_wp), (OTHER, other_wp)):
            if map_blocked(s.town, model, wp.x, wp.y, wp.yaw):
                raise ScenarioSetupError(f"the spawn point of {model} is blocked by the map")
        self.lead_wp, self.other_wp = lead_wp, other_wp
        self.leader = self.other = None
        self.slowed = False

    def _spawn(self, model: str, wp, speed: float) -> tuple[int | None, LaneFollower | None]:
        w = self.s.world
        try:
            aid = spawn_clear(w, self.s.town, model, wp.x, wp.y, wp.yaw, back=CLEAR_BACK, front=CLEAR_FRONT)
        except ScenarioSetupError as err:
            self.outcome = f"not spawned: {err}"
            return None, None
        self.actors.append(aid)
        return aid, LaneFollower(w, aid, wp, speed, self.s.rng, avoid_collision=True)

    def on_trigger(self, tick: ScenarioTick) -> None:
        self.leader, self.lead = self._spawn(LEADER, self.lead_wp, LEADER_SPEED)
        self.other, self.side = self._spawn(OTHER, self.other_wp, OTHER_SPEED)
        self.clocks = {aid: StillClock() for aid in (self.leader, self.other) if aid is not None}
        self.odo0, self.t0 = tick.odometer, tick.game_time

    def _retire(self, snap, aid: int | None, follower: LaneFollower | None, now: float) -> bool:
        """Destroy a car that is stuck, passed or at the end of its lane; True while it is still there."""
        w = self.s.world
        if aid is None or aid not in w.actors:
            return False
        row = row_of(snap, aid)
        if row is None:
            return True
        ego = snap.index_of(self.s.ego_id)
        stuck = self.clocks[aid].update(speed_of(snap, row), now) > STUCK
        if stuck or follower.ended or behind(snap, ego, snap.position[row, :2], PASSED):
            self.destroy_actor(aid)
            return False
        return True

    def tick(self, tick: ScenarioTick) -> bool:
        snap = tick.snapshot
        ego = snap.position[snap.index_of(self.s.ego_id)]
        row = row_of(snap, self.leader) if self.leader is not None else None
        if not self.slowed and row is not None \
                and float(np.linalg.norm(snap.position[row] - ego)) < SLOW_DOWN_WITHIN:
            self.slowed = True
            self.lead.target_speed = LEADER_SPEED / SLOW_DOWN_FACTOR
        alive = [self._retire(snap, aid, f, tick.game_time)
                 for aid, f in ((self.leader, self.lead), (self.other, self.side))]
        for aid, f in ((self.leader, self.lead), (self.other, self.side)):
            if f is not None and aid in self.s.world.actors:
                f.step(snap)
        if tick.odometer - self.odo0 > END_DRIVE:
            return True
        if tick.game_time - self.t0 > END_TIME:
            self.outcome = "timeout: 30 s after the trigger"
            return True
        if not any(alive):
            self.outcome = self.outcome or "both cars removed (stuck, passed or at a lane end)"
            return True
        return False
