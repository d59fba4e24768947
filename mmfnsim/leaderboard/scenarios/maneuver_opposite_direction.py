"""Scenario6 ManeuverOppositeDirection, barrier variant (spec 8.5 S6; SR1 ``maneuver_opposite_direction.py``).

Two ``static.prop.streetbarrier`` at advance(trigger, 50 m) turned by CARLA yaw + 90, the second one 2 m
further on and half a lane width to the right, and a ``vehicle.audi.tt`` at advance(trigger, 110 m) in
``get_left_lane()`` (the oncoming lane; it must be a driving lane, else the scenario is skipped, as
is one whose spots overlap a solid map object).

Once triggered, the oncoming car follows its lane at 5.56 m/s with collision avoidance; an actor
source at its spawn point adds up to 7 more (``vehicle.audi.tt`` / ``tesla.model3`` / ``nissan.micra``,
drawn from the scenario's Generator) whenever no actor is within 40 m of it, each following the lane
the same way; a sink at the first junction waypoint along the oncoming lane removes vehicles within
10 m of it (the scenario's and background NPCs, never the ego).  The scenario ends after the ego
drives 220 m; everything it spawned is destroyed.

Adaptations (docs/scenarios.md): LB1 spawns the barriers and the car at setup; here they appear at the
trigger (the ego is then 50 m before the barriers), and background NPCs in the ego lane between the
trigger and the barriers, and on the car's spot, are removed, so that no background vehicle queues
behind the barriers or is trapped between them and the ego.  An oncoming car that has stood still
for 10 s is removed.  SR1's barriers simulate physics, so a car that drives into one shoves it aside
and goes on (the collision is still an infraction); props here are static, so a barrier the ego has
pressed on for ``PUSHED_ASIDE`` s is removed, which is where the push would have moved it.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

from mmfnsim.leaderboard.scenarios.actors import (
    LaneFollower,
    StillClock,
    lane_path,
    map_blocked,
    row_of,
    spawn_clear,
    speed_of,
    vehicles_on_path,
)
from mmfnsim.leaderboard.scenarios.base import ScenarioBehavior, ScenarioTick, register
from mmfnsim.leaderboard.scenarios.paths import ScenarioSetupError, advance, first_junction_waypoint
from mmfnsim.map import LaneType
from mmfnsim.world.snapshot import ActorKind

if TYPE_CHECKING:
    from mmfnsim.map import Waypoint

BARRIER = "static.prop.streetbarrier"
ONCOMING = "vehicle.audi.tt"
SOURCE_MODELS = ("vehicle.audi.tt", "vehicle.tesla.model3", "vehicle.nissan.micra")
BARRIER_DISTANCE = 50.0
ONCOMING_DISTANCE = 110.0
SECOND_BARRIER_AHEAD = 2.0
ONCOMING_SPEED = 5.56
SOURCE_GAP = 40.0
SOURCE_LIMIT = 7
SINK_RADIUS = 10.0
END_DRIVE = 220.0
CLEAR_BACK, CLEAR_FRONT = 8.0, 2.0   # m around the car's spot cleared of background NPCs
STUCK = 10.0               # s an oncoming car may stand still
PUSHED_ASIDE = 1.0         # s of ego contact after which a barrier counts as shoved out of the lane


def placement(ref: Waypoint) -> tuple[list[tuple[float, float, float]], Waypoint]:
    """The two barrier poses (x, y, yaw) and the oncoming car's waypoint for the trigger waypoint ``ref``."""
    first, _ = advance(ref, BARRIER_DISTANCE)
    car_wp, _ = advance(ref, ONCOMING_DISTANCE)
    car_wp = car_wp.get_left_lane()
    if car_wp is None or car_wp.lane_type != LaneType.DRIVING:
        raise ScenarioSetupError("no driving lane on the left for the oncoming traffic")
    yaw = first.yaw - math.pi / 2                 # CARLA yaw + 90
    ahead = first.next(SECOND_BARRIER_AHEAD)
    second = ahead[0] if ahead else first
    off = 0.5 * second.lane_width
    bx, by = second.x + off * math.sin(second.yaw), second.y - off * math.cos(second.yaw)
    return [(first.x, first.y, yaw), (bx, by, yaw)], car_wp


@register("Scenario6")
class ManeuverOppositeDirection(ScenarioBehavior):
    def setup(self) -> None:
        s = self.s
        self.ref = ref = s.trigger_waypoint()
        self.barrier_poses, car_wp = placement(ref)
        for x, y, h in self.barrier_poses:
            if map_blocked(s.town, BARRIER, x, y, h):
                raise ScenarioSetupError(f"the spawn point of {BARRIER} is blocked by the map")
        if map_blocked(s.town, ONCOMING, car_wp.x, car_wp.y, car_wp.yaw):
            raise ScenarioSetupError(f"the spawn point of {ONCOMING} is blocked by the map")
        self.ego_lane = lane_path(ref, BARRIER_DISTANCE + SECOND_BARRIER_AHEAD)
        self.source = car_wp
        after = car_wp.next(1.0)
        sink = first_junction_waypoint(after[0], 1.0, branch=0) if after else None
        self.sink = None if sink is None else np.array([sink.x, sink.y, sink.z])
        self.followers: list[LaneFollower] = []
        self.clocks: dict[int, StillClock] = {}
        self.barriers: list[int] = []
        self.spawned: list[int] = []
        self.oncoming: int | None = None
        self.left = SOURCE_LIMIT
        self._contact_since: dict[int, float] = {}
        self._events_seen = 0

    def on_trigger(self, tick: ScenarioTick) -> None:
        w = self.s.world
        self.odo0, self.t0 = tick.odometer, tick.game_time
        for aid in vehicles_on_path(w.snapshot(), self.ego_lane, 0.5 * self.ref.lane_width, (self.s.ego_id,)):
            if w.actors[aid].role == "npc":
                w.destroy(aid)
        try:
            for x, y, h in self.barrier_poses:
                self.barriers.append(spawn_clear(w, self.s.town, BARRIER, x, y, h, prop=True))
                self.actors.append(self.barriers[-1])
        except ScenarioSetupError as err:
            self.outcome = f"not placed: {err}"
            return
        self.oncoming = self._spawn(ONCOMING)

    def _spawn(self, model: str) -> int | None:
        src = self.source
        try:
            aid = spawn_clear(self.s.world, self.s.town, model, src.x, src.y, src.yaw,
                              back=CLEAR_BACK, front=CLEAR_FRONT)
        except ScenarioSetupError:
            return None
        self.actors.append(aid)
        self.spawned.append(aid)
        self.clocks[aid] = StillClock()
        self.followers.append(LaneFollower(self.s.world, aid, src, ONCOMING_SPEED, self.s.rng,
                                           avoid_collision=True))
        return aid

    def _push_aside(self, w, now: float) -> None:
        """Remove a barrier the ego keeps pressing on (it would have been shoved out of the lane)."""
        touching = {e.other_id for e in w.collision_events[self._events_seen:]
                    if e.actor_id == self.s.ego_id and e.other_id in self.barriers}
        self._events_seen = len(w.collision_events)
        for aid in list(self.barriers):
            if aid not in touching:
                self._contact_since.pop(aid, None)
            elif now - self._contact_since.setdefault(aid, now) >= PUSHED_ASIDE:
                self.barriers.remove(aid)
                self.destroy_actor(aid)

    def tick(self, tick: ScenarioTick) -> bool:
        if self.outcome is not None:
            return True
        snap = tick.snapshot
        w = self.s.world
        self._push_aside(w, tick.game_time)
        src = np.array([self.source.x, self.source.y, self.source.z])
        if self.left > 0 and tick.game_time > self.t0:     # the trigger tick's snapshot lacks the first car
            solid = snap.kinds != int(ActorKind.TRAFFIC_LIGHT)
            d = np.linalg.norm(snap.position - src, axis=1)
            if not (solid & (d < SOURCE_GAP)).any():
                model = SOURCE_MODELS[int(self.s.rng.integers(len(SOURCE_MODELS)))]
                if self._spawn(model) is not None:
                    self.left -= 1
        if self.sink is not None:
            d = np.linalg.norm(snap.position - self.sink, axis=1)
            for k in np.flatnonzero((d < SINK_RADIUS) & (snap.kinds == int(ActorKind.VEHICLE))).tolist():
                aid = int(snap.ids[k])
                info = w.actors.get(aid)
                if aid == self.s.ego_id or info is None:
                    continue
                if aid in self.actors or info.role == "npc":
                    self.destroy_actor(aid)
        for f in self.followers:
            row = row_of(snap, f.id)
            if row is not None and self.clocks[f.id].update(speed_of(snap, row), tick.game_time) > STUCK:
                self.destroy_actor(f.id)
        self.followers = [f for f in self.followers if f.id in w.actors]
        for f in self.followers:
            f.step(snap)
        return tick.odometer - self.odo0 > END_DRIVE
