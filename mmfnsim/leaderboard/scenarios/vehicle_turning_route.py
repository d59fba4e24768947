"""Scenario4 VehicleTurningRoute: a cyclist crossing right after the ego's turn (spec 8.5 S4; SR1
``object_crash_intersection.py``).

Placement (at route start): the dense point nearest the trigger, then along the route into the next
LEFT / RIGHT / STRAIGHT section and to its first point after it; that waypoint's ``next(8 m)``; the
rightmost lane (n lane changes, a parking-like shoulder counts one more); ``next(n m)``, one lane
width to the right, facing left (CARLA yaw + 270).  A spot that overlaps a solid map object or an
actor moves on by 0.5 m, up to 6 attempts, then the scenario is skipped.

Behaviour: the ``vehicle.diamondback.century`` appears at the trigger with its hand brake on (LB1 keeps
it at z - 500 until then).  When the ego's route distance to it is below 13 + D, D = lw + 1.10 lw n
(lw: the trigger lane's width), the hand brake is released and it rides at full throttle while slower
than 10 m/s (SR1 KeepVelocity) for 0.3 D, then again for 0.7 D; then it coasts (no throttle, no
brake), and 5 s later it is destroyed and the scenario ends.

Adaptations (docs/scenarios.md), so that the cyclist never stays on the road: it is destroyed (the
scenario ends) when it has crossed and come to a stop before the 5 s are over, when it has not got
across 10 s after it started, and when the ego has not released it 60 s after the trigger.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import TYPE_CHECKING

import numpy as np

from mmfnsim.leaderboard.scenarios.actors import row_of, speed_of, spot_blocked
from mmfnsim.leaderboard.scenarios.base import ScenarioBehavior, ScenarioTick, register
from mmfnsim.leaderboard.scenarios.paths import (
    AlongRouteTrigger,
    RouteDistance,
    ScenarioSetupError,
    after_turn_index,
    rightmost_lane_s4,
)
from mmfnsim.world.control import VehicleControl

if TYPE_CHECKING:
    from mmfnsim.map import Waypoint

MODEL = "vehicle.diamondback.century"
START_DISTANCE = 8.0
RETRY_STEP = 0.5
ATTEMPTS = 6
SPEED = 10.0
BASE_TRIGGER = 13.0
WAIT_END = 5.0
WAIT_LIMIT = 60.0          # s after the trigger: an ego that never comes (an adaptation)
RIDE_LIMIT = 10.0          # s to get across (an adaptation: a cyclist held by an obstacle)
STOPPED, STOPPED_AFTER = 0.1, 0.5   # m/s, s: a cyclist that has crossed and stopped is removed


def cyclist_pose(after_turn: Waypoint, blocked: Callable[[float, float, float], bool]
                 ) -> tuple[tuple[float, float, float], int]:
    """SR1's cyclist spot from the first lane waypoint after the turn: ((x, y, heading), n).

    ``next(8 m)``, the rightmost lane (n), ``next(n m)``, one lane width to the right, facing left;
    a spot for which ``blocked(x, y, heading)`` holds moves on by 0.5 m, up to 6 attempts
    (ScenarioSetupError after that).
    """
    ahead = after_turn.next(START_DISTANCE)
    if not ahead:
        raise ScenarioSetupError("no lane 8 m after the turn")
    wp, n = rightmost_lane_s4(ahead[0])
    added = float(n)
    for _ in range(ATTEMPTS):
        nxt = wp.next(added) if added > 0 else [wp]
        if not nxt:
            raise ScenarioSetupError("cannot get the next waypoint for the cyclist")
        w = nxt[-1]
        d = w.lane_width
        x, y = w.x + d * math.sin(w.yaw), w.y - d * math.cos(w.yaw)
        heading = w.yaw + math.pi / 2
        if not blocked(x, y, heading):
            return (x, y, heading), n
        added += RETRY_STEP
    raise ScenarioSetupError(f"no free spot for the cyclist within {ATTEMPTS} attempts")


@register("Scenario4")
class VehicleTurningRoute(ScenarioBehavior):
    def setup(self) -> None:
        s = self.s
        tx, ty, tz, _ = s.trigger
        ref = s.trigger_waypoint()
        idx = after_turn_index(s.route, np.array([tx, ty, tz]))
        p = s.route.positions[idx]
        wp = s.town.get_waypoint(float(p[0]), float(p[1]))
        ext = s.world.library.find(MODEL).extent
        snap = s.world.snapshot()
        (x, y, heading), n = cyclist_pose(
            wp, lambda x, y, h: spot_blocked(s.world, s.town, x, y, h, ext, snap))
        self.n = n
        self.pose = (x, y, heading)
        self.travel = ref.lane_width + 1.10 * ref.lane_width * n
        self.trigger_distance = BASE_TRIGGER + self.travel
        self.along = AlongRouteTrigger(RouteDistance(s.route, s.town), (x, y, tz), self.trigger_distance)
        self.cyclist: int | None = None
        self.phase = "idle"

    def on_trigger(self, tick: ScenarioTick) -> None:
        x, y, h = self.pose
        w = self.s.world
        self.cyclist = w.spawn_vehicle(MODEL, x, y, h, role_name="scenario")
        self.actors.append(self.cyclist)
        w.apply_control(self.cyclist, VehicleControl(hand_brake=True))
        self.phase, self.t0 = "wait", tick.game_time

    def _remove(self, why: str | None = None) -> bool:
        self.destroy_actor(self.cyclist)
        self.outcome = why
        return True

    def tick(self, tick: ScenarioTick) -> bool:
        snap = tick.snapshot
        w = self.s.world
        now = tick.game_time
        if self.cyclist not in w.actors:
            return self.phase != "idle"
        row = row_of(snap, self.cyclist)
        if row is None:
            return False
        pos = snap.position[row].copy()
        if self.phase == "wait":
            ego = snap.position[snap.index_of(self.s.ego_id)]
            if self.along.update(ego):
                self.phase, self.ridden, self.last, self.ride0 = "ride1", 0.0, pos, now
            elif now - self.t0 > WAIT_LIMIT:
                return self._remove(f"timeout: the ego did not come within {WAIT_LIMIT:.0f} s")
        elif self.phase in ("ride1", "ride2"):
            self.ridden += float(np.linalg.norm(pos - self.last))
            self.last = pos
            if self.phase == "ride1" and self.ridden > 0.3 * self.travel:
                self.phase, self.ridden = "ride2", 0.0
            if self.phase == "ride2" and self.ridden > 0.7 * self.travel:
                self.phase, self.coast0 = "coast", now
                w.apply_control(self.cyclist, VehicleControl())
            elif now - self.ride0 > RIDE_LIMIT:
                return self._remove(f"timeout: the cyclist did not get across in {RIDE_LIMIT:.0f} s")
        if self.phase in ("ride1", "ride2"):
            throttle = 1.0 if speed_of(snap, row) < SPEED else 0.0
            w.apply_control(self.cyclist, VehicleControl(throttle=throttle))
        if self.phase == "coast":
            if now - self.coast0 > WAIT_END:
                return self._remove()
            if now - self.coast0 > STOPPED_AFTER and speed_of(snap, row) < STOPPED:
                return self._remove("the cyclist crossed and stopped")
        return False
