"""Scenario3 DynamicObjectCrossing, pedestrian variant (spec 8.5 S3; SR1 ``object_crash_vehicle.py``).

Placement (at route start): from the trigger waypoint step right, n = 1 and n += 1 per step, until a
sidewalk or nothing; a driving (or any other non-shoulder) lane adds 1.5 m to the start distance
s = 12 m and the walk goes on; a shoulder wider than 2 m also adds 1.5 m and ends the walk on it, a
narrower one just ends it.  The walker stands at advance(walk lane, s) (not stopping at a junction when
the trigger itself is in one) plus one lane width to the right, facing left across the road; the
``static.prop.vendingmachine`` occluder at trigger + 0.9 (walker - trigger), turned to lane yaw + 90
(CARLA).  A spot that overlaps a solid map object or an actor (CARLA's failed spawn) moves s on by
0.4 m, up to 20 times; then the scenario is skipped.

Behaviour: both actors appear at the trigger (LB1 keeps them 500 m underground until then).  When the
ego's route distance to the walker is below 12 + n (along-route trigger), the walker walks at
v = 3 + 0.4 n m/s for 0.5 W (W = lw + 1.25 lw n), then on at v for W or until the ego has driven 5 m;
it stops and it and the prop are destroyed.  The scenario ends after the ego drives 40 m more.
A walker held up on the road (by a vehicle in its way) is removed 5 s after its walk should have
ended (an adaptation, docs/scenarios.md).
"""

from __future__ import annotations

import math

import numpy as np

from mmfnsim.leaderboard.scenarios.actors import row_of, spot_blocked
from mmfnsim.leaderboard.scenarios.base import ScenarioBehavior, ScenarioTick, register
from mmfnsim.leaderboard.scenarios.paths import (
    AlongRouteTrigger,
    RouteDistance,
    ScenarioSetupError,
    advance,
    step_right,
)
from mmfnsim.world.walkers import WalkerControl

PROP = "static.prop.vendingmachine"
START_DISTANCE = 12.0
LANE_STEP = 1.5
RETRY_STEP = 0.4
ATTEMPTS = 20
SHIFT = 0.9
EGO_PASS = 5.0
END_DRIVE = 40.0
CROSS_SLACK = 5.0          # s beyond the walk's duration after which a held walker is removed (an adaptation)


@register("Scenario3")
class DynamicObjectCrossing(ScenarioBehavior):
    def setup(self) -> None:
        s = self.s
        tz = s.trigger[2]
        ref = s.trigger_waypoint()
        wp, steps, taken = step_right(ref, lambda shoulder: shoulder.lane_width > 2.0)
        n, start = 1 + steps, START_DISTANCE + LANE_STEP * taken
        self.n = n
        self.speed = 3.0 + 0.4 * n
        self.width = ref.lane_width + 1.25 * ref.lane_width * n
        walkers = s.world.library.filter("walker.*")
        self.walker_type = walkers[int(s.rng.integers(len(walkers)))].type_id
        walker_ext = s.world.library.find(self.walker_type).extent
        prop_ext = s.world.library.find(PROP).extent
        snap = s.world.snapshot()
        for _ in range(ATTEMPTS):
            loc, _ = advance(wp, start, stop_at_junction=not ref.is_junction)
            lane = s.town.get_waypoint(loc.x, loc.y)
            d = wp.lane_width
            x = loc.x + d * math.sin(lane.yaw)
            y = loc.y - d * math.cos(lane.yaw)
            heading = lane.yaw + math.pi / 2          # CARLA yaw + 270: across the road, to the left
            px, py = ref.x + SHIFT * (x - ref.x), ref.y + SHIFT * (y - ref.y)
            prop_yaw = heading + math.pi              # CARLA orientation + 180 = lane yaw + 90
            if not (spot_blocked(s.world, s.town, x, y, heading, walker_ext, snap)
                    or spot_blocked(s.world, s.town, px, py, prop_yaw, prop_ext, snap)):
                break
            start += RETRY_STEP
        else:
            raise ScenarioSetupError(f"no free spot for the walker within {ATTEMPTS} attempts")
        self.walker_pose = (x, y, heading)
        self.prop_pose = (px, py, prop_yaw)
        self.start_distance = start
        self.walker_lane = lane
        self.trigger_distance = START_DISTANCE + n
        self.along = AlongRouteTrigger(RouteDistance(s.route, s.town), (x, y, tz + 0.6),
                                       self.trigger_distance)
        self.phase = "idle"
        self.walker = self.prop = None

    def on_trigger(self, tick: ScenarioTick) -> None:
        w = self.s.world
        x, y, h = self.walker_pose
        self.walker = w.spawn_walker(self.walker_type, x, y, h)
        px, py, pyaw = self.prop_pose
        self.prop = w.spawn_prop(PROP, px, py, pyaw)
        self.actors += [self.walker, self.prop]
        self.phase = "wait"

    def _walk(self, speed: float) -> None:
        h = self.walker_pose[2]
        self.s.world.apply_control(self.walker, WalkerControl((math.cos(h), math.sin(h), 0.0), speed))

    def tick(self, tick: ScenarioTick) -> bool:
        snap = tick.snapshot
        ego = snap.position[snap.index_of(self.s.ego_id)]
        if self.phase == "wait" and self.along.update(ego):
            self.phase, self.walked, self.last, self.cross0 = "cross", 0.0, None, tick.game_time
            self._walk(self.speed)
        elif self.phase in ("cross", "continue"):
            row = row_of(snap, self.walker)
            if row is not None:
                pos = snap.position[row].copy()
                if self.last is not None:
                    self.walked += float(np.linalg.norm(pos - self.last))
                self.last = pos
            if self.phase == "cross" and self.walked > 0.5 * self.width:
                self.phase, self.walked, self.ego0 = "continue", 0.0, tick.odometer
            late = tick.game_time - self.cross0 > 1.5 * self.width / self.speed + CROSS_SLACK
            if late:
                self.outcome = "timeout: the walker did not get across"
            if late or (self.phase == "continue"
                        and (self.walked > self.width or tick.odometer - self.ego0 > EGO_PASS)):
                self._walk(0.0)
                for aid in (self.walker, self.prop):
                    self.destroy_actor(aid)
                self.phase, self.end0 = "end", tick.odometer
        return self.phase == "end" and tick.odometer - self.end0 > END_DRIVE

