"""Scenario actors: a lane-following driver, obstacle and spawn-spot tests, crossing-traffic spawning.

``LaneFollower`` stands in for SR1's ``WaypointFollower`` (a CARLA ``LocalPlanner`` per actor): it
drives a controlled vehicle of the World along its lane (a branch drawn from the scenario's
Generator at every fork) at a target speed, with throttle <= 0.75, brake <= 0.3 and steer <= 0.8 as
the 0.9.10 LocalPlanner's PID limits, and, with ``avoid_collision``, a full brake whenever
``lane_obstacle`` (SR1 ``detect_lane_obstacle``) sees a vehicle in its extended box.
"""

from __future__ import annotations

import math
import weakref
from typing import TYPE_CHECKING

import numpy as np
import shapely

from mmfnsim.jit import interp, kernel, maximum
from mmfnsim.leaderboard.scenarios.paths import ScenarioSetupError
from mmfnsim.world.blueprints import get_blueprint
from mmfnsim.world.control import VehicleControl
from mmfnsim.world.dynamics import VehicleParams
from mmfnsim.world.overlaps import box_overlap_scalar
from mmfnsim.world.setup import solid_objects
from mmfnsim.world.snapshot import ActorKind

if TYPE_CHECKING:
    from mmfnsim.map import Town, Waypoint
    from mmfnsim.world.snapshot import Snapshot
    from mmfnsim.world.world import World

MAX_THROTTLE, MAX_BRAKE, MAX_STEER = 0.75, 0.3, 0.8     # CARLA 0.9.10 LocalPlanner / VehiclePIDController
KP, KI = 0.5, 0.3          # speed PI on the m/s error
LATERAL_ACCEL = 6.0      # m/s^2: curve speed cap (an adaptation, see docs/scenarios.md)
CROSSING_CARS = ("vehicle.tesla.model3", "vehicle.audi.tt", "vehicle.nissan.micra", "vehicle.toyota.prius")


def row_of(snap: Snapshot, actor_id: int) -> int | None:
    """The snapshot row of an actor, or None when it is gone."""
    hits = np.flatnonzero(snap.ids == actor_id)
    return int(hits[0]) if hits.size else None


def speed_of(snap: Snapshot, row: int) -> float:
    return float(math.hypot(snap.velocity[row, 0], snap.velocity[row, 1]))


def lane_obstacle(snap: Snapshot, row: int, extension: float = 3.0, margin: float = 1.02,
                  radius: float = 50.0) -> bool:
    """SR1 ``detect_lane_obstacle``: another vehicle overlaps this vehicle's box stretched ``extension`` times.

    The box is moved forward by ``(extension - 1) * extent_x`` and both boxes grow by ``margin``.
    """
    return _lane_obstacle(snap.position, snap.yaw, snap.extent, snap.kinds, row, int(ActorKind.VEHICLE), extension,
                          margin, radius)


@kernel
def _lane_obstacle(position, yaw, extent, kinds, row, vehicle, extension, margin, radius):
    x, y, h = position[row, 0], position[row, 1], yaw[row]
    ex, ey = extent[row, 0], extent[row, 1]
    cx = x + math.cos(h) * (extension - 1.0) * ex
    cy = y + math.sin(h) * (extension - 1.0) * ex
    for k in range(len(kinds)):
        if k == row or kinds[k] != vehicle or not np.hypot(position[k, 0] - x, position[k, 1] - y) < radius:
            continue
        if box_overlap_scalar(cx, cy, h, margin * ex * extension, margin * ey, position[k, 0], position[k, 1],
                              yaw[k], margin * extent[k, 0], margin * extent[k, 1]):
            return True
    return False


_SOLIDS: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()


def _solid_objects(town: Town):
    """(polygons, bounding boxes) of the map objects the World makes solid, cached per Town."""
    got = _SOLIDS.get(town)
    if got is None:
        polys = [poly for _, poly in solid_objects(town)]
        got = (polys, np.array([p.bounds for p in polys], float).reshape(-1, 4))
        _SOLIDS[town] = got
    return got


def _box(x, y, yaw, ex, ey) -> shapely.Polygon:
    c, s = math.cos(yaw), math.sin(yaw)
    pts = [(x + c * dx - s * dy, y + s * dx + c * dy) for dx, dy in ((ex, ey), (-ex, ey), (-ex, -ey), (ex, -ey))]
    return shapely.Polygon(pts)


def _overlapping_actors(world: World, snap: Snapshot, x, y, yaw, ex, ey) -> list[int]:
    """Ids of the solid actors of ``snap`` whose boxes overlap the box (x, y, yaw, ex, ey)."""
    out = []
    d = np.hypot(snap.position[:, 0] - x, snap.position[:, 1] - y)
    reach = math.hypot(ex, ey) + np.hypot(snap.extent[:, 0], snap.extent[:, 1])
    for k in np.flatnonzero(d < reach).tolist():
        aid = int(snap.ids[k])
        info = world.actors.get(aid)
        if info is not None and info.blueprint is not None and not info.blueprint.collides:
            continue
        if box_overlap_scalar(x, y, yaw, ex, ey, float(snap.position[k, 0]), float(snap.position[k, 1]),
                              float(snap.yaw[k]), float(snap.extent[k, 0]), float(snap.extent[k, 1])):
            out.append(aid)
    return out


def _hits_map(town: Town, x, y, yaw, ex, ey) -> bool:
    polys, boxes = _solid_objects(town)
    r = math.hypot(ex, ey)
    near = np.flatnonzero((boxes[:, 0] <= x + r) & (boxes[:, 2] >= x - r) & (boxes[:, 1] <= y + r)
                          & (boxes[:, 3] >= y - r))
    if not near.size:
        return False
    me = _box(x, y, yaw, ex, ey)
    return any(me.intersects(polys[i]) for i in near.tolist())


def spot_blocked(world: World, town: Town, x: float, y: float, yaw: float, extent, snap: Snapshot | None = None
                 ) -> bool:
    """True when a box at (x, y, yaw) with half sizes ``extent`` overlaps a solid map object or a non-NPC actor.

    Stands in for a failed CARLA spawn (the location collides), which SR1 answers by moving on.  LB1
    builds the scenarios before it spawns the background traffic, so background NPCs never block.
    """
    ex, ey = float(extent[0]), float(extent[1])
    if _hits_map(town, x, y, yaw, ex, ey):
        return True
    snap = snap if snap is not None else world.snapshot()
    return any(world.actors[a].role != "npc" for a in _overlapping_actors(world, snap, x, y, yaw, ex, ey))


def map_blocked(town: Town, type_id: str, x: float, y: float, yaw: float) -> bool:
    """True when the box of blueprint ``type_id`` at (x, y, yaw) overlaps a solid map object."""
    ext = get_blueprint(type_id).extent
    return _hits_map(town, x, y, yaw, float(ext[0]), float(ext[1]))


def spawn_clear(world: World, town: Town, type_id: str, x: float, y: float, yaw: float, *, prop: bool = False,
                back: float = 0.0, front: float = 0.0) -> int:
    """Spawn a scenario actor where background traffic may stand: fail (ScenarioSetupError) on a solid map
    object or a non-NPC actor; background NPCs overlapping its box lengthened by ``back`` m behind and
    ``front`` m ahead are removed (LB1 spawns the scenario actors before the background traffic, so none
    would stand there; the margins keep an NPC from running into an actor that appears in front of it)."""
    ext = world.library.find(type_id).extent
    if _hits_map(town, x, y, yaw, ext[0], ext[1]):
        raise ScenarioSetupError(f"the spawn point of {type_id} is blocked by the map")
    snap = world.snapshot()
    for aid in _overlapping_actors(world, snap, x, y, yaw, ext[0], ext[1]):
        if world.actors[aid].role != "npc":
            raise ScenarioSetupError(f"the spawn point of {type_id} is taken by actor {aid}")
    shift = 0.5 * (front - back)
    cx, cy = x + shift * math.cos(yaw), y + shift * math.sin(yaw)
    for aid in _overlapping_actors(world, snap, cx, cy, yaw, ext[0] + 0.5 * (front + back), ext[1]):
        if world.actors[aid].role == "npc":
            world.destroy(aid)
    if prop:
        return world.spawn_prop(type_id, x, y, yaw)
    return world.spawn_vehicle(type_id, x, y, yaw, role_name="scenario")


class LaneFollower:
    """Drive a controlled vehicle along its lane at ``target_speed`` m/s (SR1 WaypointFollower).

    ``start`` is the lane waypoint the vehicle stands on.  Call :meth:`step` once per tick with the
    tick's snapshot; it applies the control and returns it (None once the actor is gone).
    """

    def __init__(self, world: World, actor_id: int, start: Waypoint, target_speed: float,
                 rng: np.random.Generator, avoid_collision: bool = False, lateral_accel: float = LATERAL_ACCEL):
        self.world = world
        self.id = int(actor_id)
        self.target_speed = float(target_speed)
        self.rng = rng
        self.avoid_collision = avoid_collision
        self.lateral_accel = lateral_accel
        bp = world.actors[self.id].blueprint
        params = VehicleParams.for_blueprint(bp)
        self.wheelbase = params.wheelbase
        self.max_steer = math.radians(params.max_steer_deg)
        curve = np.array(params.steering_curve, float)
        self._curve_x, self._curve_y = curve[:, 0], curve[:, 1]
        self._wp = start
        self._pts: list[tuple[float, float, float]] = [(start.x, start.y, start.yaw)]
        self._integral = 0.0
        self.held: VehicleControl | None = None
        self.ended = False            # the lane ran out (dead end)

    def hold(self, control: VehicleControl) -> None:
        """Apply ``control`` from now on instead of following (SR1 ``StopVehicle``: brake = 1.0)."""
        self.held = control

    def _extend(self, horizon: float) -> None:
        while len(self._pts) < horizon:
            nxt = self._wp.next(1.0)
            if not nxt:
                self.ended = True
                return
            self._wp = nxt[int(self.rng.integers(len(nxt)))] if len(nxt) > 1 else nxt[0]
            self._pts.append((self._wp.x, self._wp.y, self._wp.yaw))

    def control(self, snap: Snapshot, dt: float) -> VehicleControl | None:
        row = row_of(snap, self.id)
        if row is None:
            return None
        if self.held is not None:
            return self.held
        x, y = float(snap.position[row, 0]), float(snap.position[row, 1])
        yaw = float(snap.yaw[row])
        v = speed_of(snap, row)
        lookahead = min(max(2.0 + 0.6 * v, 4.0), 15.0)
        self._extend(max(lookahead, v * v / 6.0, 20.0) + 5.0)
        pts = np.array(self._pts, float)
        k, ahead = _follow_target(pts, x, y, lookahead)
        if k > 0:
            del self._pts[:k]
            pts = pts[k:]
        if ahead < 0:
            if self.ended:
                return VehicleControl(brake=1.0)
            ahead = len(pts) - 1
        tx, ty = pts[ahead, 0], pts[ahead, 1]
        alpha = math.atan2(ty - y, tx - x) - yaw
        alpha = math.atan2(math.sin(alpha), math.cos(alpha))
        wheel = math.atan2(2.0 * self.wheelbase * math.sin(alpha), lookahead)
        factor = interp(v * 3.6, self._curve_x, self._curve_y)
        steer = min(max(-wheel / (self.max_steer * factor), -MAX_STEER), MAX_STEER)
        target = min(self.target_speed, self._curve_cap(pts, v))
        if self.avoid_collision and lane_obstacle(snap, row):
            self._integral = 0.0
            return VehicleControl(throttle=0.0, steer=steer, brake=1.0)
        err = target - v
        u = KP * err + KI * self._integral
        if 0.0 < u < MAX_THROTTLE or (u >= MAX_THROTTLE and err < 0) or (u <= 0.0 and err > 0):
            self._integral = min(max(self._integral + err * dt, -2.0), 2.0)   # no wind-up when saturated
        if u >= 0.0:
            return VehicleControl(throttle=float(min(u, MAX_THROTTLE)), steer=steer)
        return VehicleControl(throttle=0.0, steer=steer, brake=float(min(-u, MAX_BRAKE)))

    def _curve_cap(self, pts: np.ndarray, v: float) -> float:
        """The speed at which the sharpest bend ahead stays within ``lateral_accel`` (an adaptation)."""
        horizon = int(min(len(pts), v * v / 6.0 + 6.0))
        if horizon < 3:
            return self.target_speed
        kappa = _max_curvature(pts, horizon)
        if kappa < 1e-4:
            return self.target_speed
        return math.sqrt(self.lateral_accel / kappa)

    def step(self, snap: Snapshot) -> VehicleControl | None:
        c = self.control(snap, self.world.dt)
        if c is not None and int(self.id) in self.world.actors:
            self.world.apply_control(self.id, c)
        return c


@kernel
def _follow_target(pts, x, y, lookahead):
    """The point nearest (x, y) among the first 30 of ``pts`` and, counted from there, the first point at
    least ``lookahead`` away (-1 when none is)."""
    k, best = 0, np.inf
    for i in range(min(len(pts), 30)):
        d = np.hypot(pts[i, 0] - x, pts[i, 1] - y)
        if d < best:
            k, best = i, d
    for i in range(k, len(pts)):
        if np.hypot(pts[i, 0] - x, pts[i, 1] - y) >= lookahead:
            return k, i - k
    return k, -1


@kernel
def _max_curvature(pts, horizon):
    """The largest heading change per metre between consecutive points of ``pts[:horizon]`` (x, y, yaw)."""
    kappa = -np.inf
    for i in range(horizon - 1):
        dyaw = abs(np.remainder(pts[i + 1, 2] - pts[i, 2] + np.pi, 2 * np.pi) - np.pi)
        ds = maximum(np.hypot(pts[i + 1, 0] - pts[i, 0], pts[i + 1, 1] - pts[i, 1]), 1e-3)
        kappa = max(kappa, dyaw / ds)
    return kappa


def spawn_crossing_vehicle(world: World, town: Town, pose_xy_yaw, rng: np.random.Generator,
                           speed: float = 0.0) -> int:
    """An NPC (traffic-manager autopilot) at ``pose`` that follows its own plan through the junction."""
    x, y, yaw = pose_xy_yaw
    model = CROSSING_CARS[int(rng.integers(len(CROSSING_CARS)))]
    return world.spawn_vehicle(model, float(x), float(y), float(yaw), speed=float(speed), autopilot=True,
                               role_name="scenario")


def vehicles_near_lane(snap: Snapshot, town: Town, end: Waypoint, back: float, exclude: tuple[int, ...] = ()
                       ) -> list[int]:
    """Vehicles on the approach that ends at ``end``, within ``back`` metres before it, heading along it."""
    out = []
    veh = np.flatnonzero(snap.kinds == int(ActorKind.VEHICLE))
    if not veh.size:
        return out
    samples = []          # the approach every 2 m back (all predecessor branches)
    for d in np.arange(0.0, back + 1e-9, 2.0):
        samples += [(w.x, w.y, w.yaw) for w in (end.previous(float(d)) if d > 0 else [end])]
    s = np.array(samples, float).reshape(-1, 3)
    for k in veh.tolist():
        aid = int(snap.ids[k])
        if aid in exclude:
            continue
        d = np.hypot(s[:, 0] - snap.position[k, 0], s[:, 1] - snap.position[k, 1])
        j = int(np.argmin(d))
        dyaw = abs(math.remainder(float(snap.yaw[k]) - s[j, 2], 2 * math.pi))
        if d[j] < 0.6 * end.lane_width + 0.5 and dyaw < math.radians(45):
            out.append(aid)
    return out


def lane_path(wp: Waypoint, distance: float) -> np.ndarray:
    """(x, y) of ``wp`` and of every 1 m step of advance(wp, distance) (last branch, stops at a junction)."""
    pts = [(wp.x, wp.y)]
    travelled = 0.0
    while travelled < distance - 1e-6 and not wp.is_junction:
        nxt = wp.next(1.0)
        if not nxt:
            break
        travelled += wp.distance(nxt[-1])
        wp = nxt[-1]
        pts.append((wp.x, wp.y))
    return np.array(pts, float)


def vehicles_on_path(snap: Snapshot, path_xy: np.ndarray, half_width: float, exclude: tuple[int, ...] = ()
                     ) -> list[int]:
    """Vehicles whose centre lies within ``half_width`` of a point of ``path_xy`` (1 m samples of a lane)."""
    rows = _rows_near_path(snap.position, snap.kinds, int(ActorKind.VEHICLE), np.asarray(path_xy, float), half_width)
    return [aid for aid in snap.ids[rows].tolist() if aid not in exclude]


@kernel
def _rows_near_path(position, kinds, vehicle, path_xy, half_width):
    out = []
    for k in range(len(kinds)):
        if kinds[k] != vehicle:
            continue
        for i in range(len(path_xy)):
            if np.hypot(path_xy[i, 0] - position[k, 0], path_xy[i, 1] - position[k, 1]) < half_width:
                out.append(k)
                break
    return np.array(out, np.int64)


def behind(snap: Snapshot, row: int, xy, margin: float) -> bool:
    """True when ``xy`` lies more than ``margin`` metres behind the actor of ``row`` along its heading."""
    yaw = float(snap.yaw[row])
    dx, dy = float(xy[0] - snap.position[row, 0]), float(xy[1] - snap.position[row, 1])
    return dx * math.cos(yaw) + dy * math.sin(yaw) < -margin


CROSSING_STUCK = 20.0      # s a scenario's crossing vehicle may stand still once released (an adaptation)


def remove_if_stuck(world: World, actors: list[int], aid: int | None, clock: StillClock, snap: Snapshot,
                    now: float, limit: float = CROSSING_STUCK) -> bool:
    """Destroy scenario actor ``aid`` once it has stood still ``limit`` s; True when it was removed."""
    if aid is None or aid not in world.actors:
        return False
    row = row_of(snap, aid)
    if row is None or clock.update(speed_of(snap, row), now) <= limit:
        return False
    world.destroy(aid)
    if aid in actors:
        actors.remove(aid)
    return True


class StillClock:
    """How long an actor has stood still (speed <= ``eps``) up to the current game time."""

    def __init__(self, eps: float = 0.1):
        self.eps = eps
        self.since: float | None = None

    def update(self, speed: float, now: float) -> float:
        if speed > self.eps:
            self.since = None
            return 0.0
        if self.since is None:
            self.since = now
        return now - self.since
