"""The World: mutable per-run state that sensors read, agents drive in and the evaluator scores.

One tick (``World.tick``), in order: traffic lights advance; controlled vehicles integrate their
controls (bicycle model); NPCs plan and move (vectorised traffic manager); walkers move; pymunk
resolves contacts of the dynamic bodies (sub-stepped, no tunnelling); NPC-NPC overlaps are found
geometrically; frame and game time advance; the state goes into the trajectory hash.

Every World owns its pymunk space, its ``numpy.random.Generator`` and its clock, so several Worlds
in one process are independent.
"""

from __future__ import annotations

import dataclasses
import functools
import hashlib
from dataclasses import dataclass

import numpy as np

from mmfnsim.jit import kernel
from mmfnsim.world import blueprints as bps
from mmfnsim.world.control import VehicleControl
from mmfnsim.world.dynamics import VehicleParams, absorb_physics, integrate_free, step_bicycle
from mmfnsim.world.events import CollisionEvent
from mmfnsim.world.fleet import Fleet
from mmfnsim.world.lights import TrafficLightController
from mmfnsim.world.overlaps import contact_pairs
from mmfnsim.world.physics import PhysicsSpace
from mmfnsim.world.snapshot import ActorKind, Snapshot
from mmfnsim.world.walkers import WalkerControl, WalkerManager, WalkerStep

LEVEL_GAP = 2.5        # m: actors further apart in height are on different levels (bridges) and never touch


# GameTime accumulates CARLA's float32 delta_seconds (leaderboard-1.0 spec section 1, "Tick precision")
def float32_delta(dt: float) -> float:
    return float(np.float32(dt))


# leaderboard-1.0 background vehicles per town (spec 8.6) and the driving-lane km of the CARLA
# 0.9.10 / 2019 OpenDRIVE maps they were tuned for (measured with mmfnsim.map on ../shared/carla/maps)
LB1_BACKGROUND = {"Town01": 120, "Town02": 100, "Town03": 120, "Town04": 200, "Town05": 120, "Town06": 150,
                  "Town07": 110, "Town08": 180, "Town09": 300, "Town10": 120}
CARLA_DRIVING_KM = {"Town01": 6.40, "Town02": 2.92, "Town03": 13.24, "Town04": 33.45, "Town05": 23.56,
                    "Town06": 25.51}


def background_vehicle_count(town) -> int:
    """LB1 count for the town (a shipped town counts as its CARLA equivalent), scaled by its driving-lane
    km over CARLA's (never up), capped at the spawn points.

    Towns with an unknown name get the Town01 density (18.75 vehicles per driving km).
    """
    name = str(getattr(town, "name", ""))
    try:
        from mmfnsim.towns import CARLA_EQUIVALENT

        name = CARLA_EQUIVALENT.get(name, name)
    except ImportError:
        pass
    km = float(town.driving_lane_km)
    base = LB1_BACKGROUND.get(name)
    ref = CARLA_DRIVING_KM.get(name)
    if base is None:
        n = 120.0 / CARLA_DRIVING_KM["Town01"] * km
    elif ref is None:
        n = float(base)
    else:
        n = base * min(km / ref, 1.0)
    return int(min(round(n), len(town.spawn_points)))


def _mutates(method):
    """Mark a World method that changes actor state: the cached snapshot is dropped."""
    @functools.wraps(method)
    def wrapper(self, *args, **kwargs):
        self._snapshot_cache = None
        return method(self, *args, **kwargs)
    return wrapper


@dataclass(frozen=True)
class ActorInfo:
    """Static facts about one actor."""

    id: int
    type_id: str
    kind: ActorKind
    role: str                 # "controlled", "npc", "walker", "prop"
    role_name: str = ""
    blueprint: bps.Blueprint | None = None


class World:
    """A simulation of one town.

    ``World(town, seed, dt=0.05)``; ``town`` may be ``None`` (an empty plane) for tests of dynamics
    and physics, optionally with a bare ``network`` (a LaneNetwork) for NPCs.  ``infer_lights``: on
    maps without signals, put lights at junctions where three or more roads meet.
    ``physics=False`` skips pymunk (no collisions, faster); ``npc_collisions=False`` skips the
    geometric NPC-NPC overlap test (NPC contacts are then not reported).
    """

    ACTIVE_RADIUS = 12.0      # NPCs / walkers within this distance of a dynamic body enter pymunk
    # (a body more than 8 m away cannot touch it within one tick even at 2 x 30 m/s closing speed)

    def __init__(self, town=None, seed: int = 0, dt: float = 0.05, *, infer_lights: bool = True,
                 physics: bool = True, light_times: tuple[float, float, float] = (10.0, 3.0, 2.0),
                 network=None, npc_collisions: bool = True):
        self.town = town
        self.seed = seed
        self.dt = float(dt)
        self.delta = float32_delta(dt)
        self.rng = np.random.default_rng(seed)
        self.frame = 0
        self.game_time = 0.0
        self._ego_id = -1
        self._next_id = 1
        self.actors: dict[int, ActorInfo] = {}
        self.fleet = Fleet()
        self.walkers = WalkerManager()
        self._props: dict[int, tuple[float, float, float, float, tuple[float, float, float]]] = {}
        self._prop_cache = self._prop_rows = None
        self._lights_changed = False
        self._lights_version = -1
        self.physics = PhysicsSpace() if physics else None
        self.collision_events: list[CollisionEvent] = []
        self._snapshot_cache: Snapshot | None = None
        self._snapshot_lights = None          # the controller's states array the cached snapshot shows
        self._snapshot_layout = None  # (raw ids, sort order, sorted ids, type ids, kinds) while no actor comes or goes
        self._npc_contacts: set[tuple[int, int]] = set()
        self._hasher = hashlib.sha256()
        self.library = bps.BlueprintLibrary()
        self.network = None
        self.traffic = None
        self.traffic_lights: list = []
        self.stop_signs: list = []
        self.npc_collisions = npc_collisions
        if town is not None:
            from mmfnsim.world.setup import build_town_state
            build_town_state(self, infer_lights=infer_lights, light_times=light_times)
        else:
            self.lights = TrafficLightController([], *light_times)
            if network is not None:                  # a bare lane network (tests): NPCs without signals
                from mmfnsim.world.traffic import TrafficManager
                self.network = network
                self.traffic = TrafficManager(network, self.rng)

    # -- spawning -------------------------------------------------------------------------------
    def _new_id(self) -> int:
        aid = self._next_id
        self._next_id += 1
        return aid

    def _ground_z(self, x: float, y: float) -> float:
        if self.network is None:
            return 0.0
        return float(self.network.ground_z(np.array([x]), np.array([y]))[0])

    @_mutates
    def spawn_vehicle(self, type_id: str = "vehicle.lincoln.mkz2017", x: float = 0.0, y: float = 0.0,
                      yaw: float = 0.0, *, z: float | None = None, speed: float = 0.0,
                      autopilot: bool = False, role_name: str = "") -> int:
        """Spawn a vehicle at its ground origin (x, y) with heading ``yaw``; returns its actor id.

        ``autopilot=True`` hands it to the traffic manager (it snaps to the nearest driving lane).
        """
        bp = self.library.find(type_id)
        if bp.kind != ActorKind.VEHICLE:
            raise ValueError(f"{type_id} is not a vehicle blueprint")
        aid = self._new_id()
        if autopilot:
            self._require_traffic().add_at(aid, bp, x, y, yaw, speed)
            self._add_npc_body(aid, bp)
            self.actors[aid] = ActorInfo(aid, type_id, ActorKind.VEHICLE, "npc", role_name, bp)
            return aid
        zz = self._ground_z(x, y) if z is None else float(z)
        params = VehicleParams.for_blueprint(bp)
        self.fleet.add(aid, type_id, params, bp.extent, bp.mass, x, y, zz, yaw, speed)
        if self.physics is not None:
            self.physics.add_box_body(aid, type_id, bp.extent[0], bp.extent[1], bp.mass, x, y, yaw, False)
        self.actors[aid] = ActorInfo(aid, type_id, ActorKind.VEHICLE, "controlled", role_name, bp)
        return aid

    @_mutates
    def spawn_walker(self, type_id: str = "walker.pedestrian.0001", x: float = 0.0, y: float = 0.0,
                     yaw: float = 0.0, *, z: float | None = None, ai: bool = False,
                     speed: float | None = None) -> int:
        """Spawn a walker; ``ai=True`` lets it roam the sidewalks (needs a town)."""
        bp = self.library.find(type_id)
        aid = self._new_id()
        zz = self._ground_z(x, y) if z is None else float(z)
        self.walkers.add(aid, type_id, bp.extent, x, y, zz, yaw)
        if self.physics is not None:
            self.physics.add_box_body(aid, type_id, bp.extent[0], bp.extent[1], bp.mass, x, y, yaw, True)
        self.actors[aid] = ActorInfo(aid, type_id, ActorKind.WALKER, "walker", "", bp)
        if ai:
            self._require_sidewalks().add(aid, self.walkers, speed)
        return aid

    @_mutates
    def spawn_prop(self, type_id: str, x: float, y: float, yaw: float = 0.0, *, z: float | None = None,
                   parked: bool = False) -> int:
        """Spawn a static prop (``parked=True`` with a vehicle type id: a parked car)."""
        bp = bps.parked_car(type_id) if parked else self.library.find(type_id)
        aid = self._new_id()
        zz = self._ground_z(x, y) if z is None else float(z)
        self._props[aid] = (float(x), float(y), zz, float(yaw), tuple(bp.extent))
        self._prop_cache = self._prop_rows = None
        self._hasher.update(np.array([aid, x, y, zz, yaw], np.float64).tobytes())
        if self.physics is not None and bp.collides:
            self.physics.add_static_box(aid, bp.type_id, x, y, yaw, bp.extent[0], bp.extent[1])
        self.actors[aid] = ActorInfo(aid, bp.type_id, ActorKind.PROP, "prop", "", bp)
        return aid

    @_mutates
    def destroy(self, actor_id: int) -> bool:
        """Remove an actor; False when it does not exist (like ``carla.Actor.destroy``)."""
        info = self.actors.pop(int(actor_id), None)
        if info is None:
            return False
        if info.role == "controlled":
            self.fleet.remove(actor_id)
        elif info.role == "npc":
            self.traffic.remove(actor_id)
        elif info.role == "walker":
            self.walkers.remove(actor_id)
        else:
            self._props.pop(actor_id, None)
            self._prop_cache = self._prop_rows = None
            if self.physics is not None:
                self.physics.remove_static(actor_id)
        if self.physics is not None:
            self.physics.remove(actor_id)
        if actor_id == self.ego_id:
            self.ego_id = -1
        return True

    @_mutates
    def spawn_background_traffic(self, count: int | None = None, pattern: str = "vehicle.*",
                                 avoid: list[tuple[float, float]] | None = None) -> list[int]:
        """NPC vehicles at the Town's spawn points, in Generator-shuffled order (leaderboard spec 8.6).

        ``count`` defaults to :func:`background_vehicle_count`; capped at the free spawn points.
        Spawn points within 10 m of ``avoid`` points (and of existing vehicles) are skipped.
        """
        tm = self._require_traffic()
        if count is None:
            count = background_vehicle_count(self.town)
        pts = np.asarray(self.town.spawn_points, float).reshape(-1, 4)
        order = self.rng.permutation(len(pts))
        lanes, s = self.network.project_heading(pts[:, 0], pts[:, 1], pts[:, 3])
        usable = ~self.network.doomed[lanes] & (self.network.junction[lanes] < 0)
        taken = [np.column_stack([tm.x, tm.y]), np.column_stack([self.fleet.s.x, self.fleet.s.y])]
        if avoid:
            taken.append(np.asarray(avoid, float).reshape(-1, 2))
        taken_xy = np.concatenate(taken)
        bps_all = self.library.filter(pattern)
        picks = self.rng.integers(0, len(bps_all), size=len(pts))
        out = []
        for k in order:
            if len(out) >= count:
                break
            if not usable[k]:
                continue
            if len(taken_xy) and (np.hypot(taken_xy[:, 0] - pts[k, 0], taken_xy[:, 1] - pts[k, 1]) < 10.0).any():
                continue
            bp = bps_all[picks[k]]
            aid = self._new_id()
            tm.add(aid, bp, int(lanes[k]), float(s[k]))
            self._add_npc_body(aid, bp)
            self.actors[aid] = ActorInfo(aid, bp.type_id, ActorKind.VEHICLE, "npc", "background", bp)
            taken_xy = np.vstack([taken_xy, pts[k, :2]])
            out.append(aid)
        return out

    @_mutates
    def spawn_walkers(self, count: int, pattern: str = "walker.pedestrian.*") -> list[int]:
        """``count`` AI walkers at random sidewalk points."""
        ai = self._require_sidewalks()
        x, y, yaw = ai.random_points(count)
        bps_all = self.library.filter(pattern)
        picks = self.rng.integers(0, len(bps_all), size=count)
        return [self.spawn_walker(bps_all[picks[k]].type_id, float(x[k]), float(y[k]), float(yaw[k]), ai=True)
                for k in range(count)]

    def _obstacles(self):
        """Non-NPC road users NPCs must not hit: controlled vehicles, walkers, solid props.

        Returns (x, y, z, yaw, extent_x, extent_y, vx, vy) arrays, or None when there are none.
        """
        fl, w = self.fleet, self.walkers
        if not len(fl) and not len(w) and not self._props:
            return None
        if self._prop_cache is None:        # (8, props): the solid props, standing still
            solid = [p for aid, p in self._props.items() if self.actors[aid].blueprint.collides]
            self._prop_cache = np.array([[p[0], p[1], p[2], p[3], p[4][0], p[4][1], 0.0, 0.0] for p in solid],
                                        float).reshape(-1, 8).T.copy()
        vehicles = np.array([fl.s.x, fl.s.y, fl.z, fl.s.yaw, fl.extent[:, 0], fl.extent[:, 1], fl.vx, fl.vy])
        walkers = np.array([w.x, w.y, w.z, w.yaw, w.extent[:, 0], w.extent[:, 1], w.vx, w.vy])
        rows = np.concatenate([vehicles.reshape(8, -1), walkers.reshape(8, -1), self._prop_cache], axis=1)
        return tuple(rows)

    def _add_npc_body(self, aid: int, bp) -> None:
        """A kinematic pymunk body for an NPC (it enters the space only near a dynamic body)."""
        if self.physics is not None:
            r = self.traffic.row(aid)
            tm = self.traffic
            self.physics.add_box_body(aid, bp.type_id, bp.extent[0], bp.extent[1], bp.mass,
                                      float(tm.x[r]), float(tm.y[r]), float(tm.yaw[r]), True)

    def _require_traffic(self):
        if self.traffic is None:
            raise RuntimeError("autopilot needs a World built on a town with driving lanes")
        return self.traffic

    def _require_sidewalks(self):
        if self.walkers.ai is None:
            raise RuntimeError("AI walkers need a World built on a town with sidewalks")
        return self.walkers.ai

    # -- control --------------------------------------------------------------------------------
    def apply_control(self, actor_id: int, control: VehicleControl | WalkerControl) -> None:
        """``carla.Actor.apply_control``: a VehicleControl for a vehicle, a WalkerControl for a walker."""
        info = self.actors[int(actor_id)]
        if info.role == "walker":
            self.walkers.apply_control(actor_id, control)
        elif info.role == "controlled":
            self.fleet.apply_control(actor_id, control)
        elif info.role == "npc":
            raise ValueError(f"actor {actor_id} is on autopilot; call set_autopilot(id, False) first")
        else:
            raise ValueError(f"actor {actor_id} ({info.type_id}) cannot be controlled")

    def get_control(self, actor_id: int) -> VehicleControl:
        return self.fleet.controls[self.fleet.row(actor_id)]

    def set_walker_script(self, actor_id: int, steps: list[WalkerStep]) -> None:
        """Timed walker motion for scenarios: speed and heading from each step's game time on."""
        self.walkers.set_script(actor_id, steps)

    @_mutates
    def set_transform(self, actor_id: int, x: float, y: float, yaw: float, z: float | None = None) -> None:
        """Teleport an actor (keeps its speed along the new heading for vehicles)."""
        info = self.actors[int(actor_id)]
        if info.role == "controlled":
            r = self.fleet.row(actor_id)
            s = self.fleet.s
            s.x[r], s.y[r], s.yaw[r] = x, y, yaw
            self.fleet.z[r] = self._ground_z(x, y) if z is None else z
            if self.physics is not None:
                self.physics.set_pose(actor_id, x, y, yaw)
        elif info.role == "walker":
            r = self.walkers.row(actor_id)
            self.walkers.x[r], self.walkers.y[r], self.walkers.yaw[r] = x, y, yaw
            self.walkers.z[r] = self._ground_z(x, y) if z is None else z
        elif info.role == "npc":
            self.traffic.teleport(actor_id, x, y, yaw)
        else:
            ox, oy, oz, oyaw, ext = self._props[actor_id]
            self._props[actor_id] = (x, y, oz if z is None else z, yaw, ext)
            self._prop_cache = self._prop_rows = None
            if self.physics is not None and info.blueprint.collides:
                self.physics.remove_static(actor_id)
                self.physics.add_static_box(actor_id, info.type_id, x, y, yaw, ext[0], ext[1])

    @_mutates
    def set_target_velocity(self, actor_id: int, vx: float, vy: float) -> None:
        """Set a controlled vehicle's (or walker's) velocity now; dynamics continue from it."""
        info = self.actors[int(actor_id)]
        if info.role == "controlled":
            r = self.fleet.row(actor_id)
            s = self.fleet.s
            c, sn = np.cos(s.yaw[r]), np.sin(s.yaw[r])
            s.v[r] = vx * c + vy * sn
            s.v_lat[r] = -vx * sn + vy * c
        elif info.role == "walker":
            speed = float(np.hypot(vx, vy))
            self.walkers.apply_control(actor_id, WalkerControl((vx, vy, 0.0), speed))
        else:
            raise ValueError(f"cannot set the velocity of actor {actor_id} ({info.role})")

    @_mutates
    def set_autopilot(self, actor_id: int, enabled: bool = True) -> None:
        """Move a vehicle between the traffic manager and direct control, keeping its pose and speed."""
        info = self.actors[int(actor_id)]
        if enabled and info.role == "controlled":
            r = self.fleet.row(actor_id)
            s = self.fleet.s
            x, y, yaw, v = float(s.x[r]), float(s.y[r]), float(s.yaw[r]), float(s.v[r])
            self.fleet.remove(actor_id)
            if self.physics is not None:
                self.physics.remove(actor_id)
            self._require_traffic().add_at(actor_id, info.blueprint, x, y, yaw, max(v, 0.0))
            self._add_npc_body(actor_id, info.blueprint)
            self.actors[actor_id] = ActorInfo(actor_id, info.type_id, info.kind, "npc", info.role_name,
                                              info.blueprint)
        elif not enabled and info.role == "npc":
            x, y, z, yaw, v = self.traffic.pose(actor_id)
            self.traffic.remove(actor_id)
            if self.physics is not None:
                self.physics.remove(actor_id)
            bp = info.blueprint
            self.fleet.add(actor_id, info.type_id, VehicleParams.for_blueprint(bp), bp.extent, bp.mass,
                           x, y, z, yaw, v)
            if self.physics is not None:
                self.physics.add_box_body(actor_id, info.type_id, bp.extent[0], bp.extent[1], bp.mass,
                                          x, y, yaw, False)
            self.actors[actor_id] = ActorInfo(actor_id, info.type_id, info.kind, "controlled",
                                              info.role_name, bp)

    # -- simulation -----------------------------------------------------------------------------
    @_mutates
    def tick(self) -> int:
        """Advance the world by ``dt``; returns the new frame number."""
        dt = self.dt
        self.lights.tick(dt)
        self._lights_changed = self.lights.version != self._lights_version
        self._lights_version = self.lights.version
        fl = self.fleet
        old_vx, old_vy = fl.vx.copy(), fl.vy.copy()
        if len(fl):
            vx, vy, wz = step_bicycle(fl.s, fl.throttle, fl.steer, fl.brake, fl.hand_brake, fl.reverse,
                                      fl.p, dt)
        else:
            vx = vy = wz = np.zeros(0)
        if self.traffic is not None:
            self.traffic.step(dt, self)
        if self.walkers.ai is not None and len(self.walkers):
            vxy = [np.column_stack([fl.s.x, fl.s.y])]
            if self.traffic is not None:
                vxy.append(np.column_stack([self.traffic.x, self.traffic.y]))
            self.walkers.step(dt, self.game_time, np.concatenate(vxy))
        else:
            self.walkers.step(dt, self.game_time)
        if self.physics is not None and len(fl):
            self._physics_step(vx, vy, wz)
        elif len(fl):
            integrate_free(fl.s, vx, vy, wz, dt)
            fl.vx, fl.vy = vx, vy
        if len(fl):
            fl.ax, fl.ay = (fl.vx - old_vx) / dt, (fl.vy - old_vy) / dt
            if self.network is not None:
                fl.z = self.network.ground_z(fl.s.x, fl.s.y, fl.z)      # follows the road surface
        self.frame += 1
        self.game_time += self.delta
        if self.npc_collisions:
            self._npc_overlaps()
        self._hash_tick()
        return self.frame

    def _physics_step(self, vx, vy, wz) -> None:
        fl, ph, dt = self.fleet, self.physics, self.dt
        for r, aid in enumerate(fl.ids):
            ph.set_pose(int(aid), fl.s.x[r], fl.s.y[r], fl.s.yaw[r], vx[r], vy[r], wz[r])
        max_speed = float(np.max(np.hypot(vx, vy))) if len(vx) else 0.0
        max_speed = max(max_speed, self._activate_kinematics())
        contacts = ph.step(dt, max_speed)
        xs = np.empty(len(fl))
        ys, yaws, bvx, bvy = xs.copy(), xs.copy(), xs.copy(), xs.copy()
        for r, aid in enumerate(fl.ids):
            xs[r], ys[r], yaws[r], bvx[r], bvy[r], _ = ph.pose(int(aid))
        absorb_physics(fl.s, xs, ys, yaws, bvx, bvy, dt)
        fl.vx, fl.vy = bvx, bvy
        t = self.game_time + self.delta
        for c in contacts:
            if c.impulse[0] == 0.0 and c.impulse[1] == 0.0:
                continue                     # resting touch without any push
            self.collision_events.append(CollisionEvent(self.frame + 1, t, c.actor_id, c.other_id,
                                                        c.other_type_id, c.impulse, c.location))

    def _activate_kinematics(self) -> float:
        """Put NPCs and walkers near a dynamic body into pymunk, moving over this tick; max speed."""
        fl, ph, dt = self.fleet, self.physics, self.dt
        groups = []
        if self.traffic is not None and len(self.traffic):
            tm = self.traffic
            groups.append((tm, tm.ids, tm.prev_x, tm.prev_y, tm.prev_yaw, tm.x, tm.y, tm.yaw))
        if len(self.walkers):
            w = self.walkers
            groups.append((w, w.ids, w.x - w.vx * dt, w.y - w.vy * dt, w.yaw, w.x, w.y, w.yaw))
        top = 0.0
        for mgr, ids, x0, y0, yaw0, x1, y1, yaw1 in groups:
            near, (vx, vy, wz), fastest = _near_motion(x0, y0, yaw0, x1, y1, yaw1, mgr.z, fl.s.x, fl.s.y, fl.z,
                                                     self.ACTIVE_RADIUS ** 2, LEVEL_GAP, dt)
            for k in (near != mgr.in_physics).nonzero()[0]:     # only actors that cross the radius
                ph.set_active(int(ids[k]), bool(near[k]))
            mgr.in_physics = near
            for k in near.nonzero()[0]:
                ph.set_pose(int(ids[k]), x0[k], y0[k], yaw0[k], vx[k], vy[k], wz[k])
            top = max(top, fastest)
        return top

    def _npc_overlaps(self) -> None:
        """Record NPC-NPC and NPC-walker overlaps (kinematic bodies pymunk does not test)."""
        tm, w = self.traffic, self.walkers
        if tm is None or len(tm) < 1:
            return
        nw = len(w)
        if nw:
            x, y, z, yaw = (np.concatenate([a, b]) for a, b in ((tm.x, w.x), (tm.y, w.y), (tm.z, w.z), (tm.yaw, w.yaw)))
            ext = np.concatenate([tm.extent[:, :2], w.extent[:, :2]])
            rad = np.concatenate([tm.radius, np.hypot(w.extent[:, 0], w.extent[:, 1])])
        else:
            x, y, z, yaw, ext, rad = tm.x, tm.y, tm.z, tm.yaw, tm.extent, tm.radius
        i, j = contact_pairs(x, y, z, rad, yaw, ext[:, 0], ext[:, 1], tm.lane, tm.s, tm.half_len, len(tm.ids),
                             LEVEL_GAP)
        if not i.size and not self._npc_contacts:
            return
        ids = np.concatenate([tm.ids, w.ids]) if nw else tm.ids
        now = {(int(ids[a]), int(ids[b])) for a, b in zip(i, j)}
        for a, b in zip(i, j):
            key = (int(ids[a]), int(ids[b]))
            if key in self._npc_contacts:
                continue
            loc = (float(0.5 * (x[a] + x[b])), float(0.5 * (y[a] + y[b])), float(z[a]))
            for me, other in ((a, b), (b, a)):
                self.collision_events.append(CollisionEvent(
                    self.frame, self.game_time, int(ids[me]), int(ids[other]),
                    self.actors[int(ids[other])].type_id, (0.0, 0.0, 0.0), loc, npc=True))
        self._npc_contacts = now

    # -- state ----------------------------------------------------------------------------------
    def _groups(self, props: bool = True):
        """(ids, type_ids, kinds, x, y, z, yaw, vx, vy, ax, ay, wz, extent) per actor group."""
        fl = self.fleet
        out = []
        if len(fl):
            out.append((fl.ids, fl.type_ids, ActorKind.VEHICLE, fl.s.x, fl.s.y, fl.z, fl.s.yaw, fl.vx, fl.vy,
                        fl.ax, fl.ay, fl.s.yaw_rate, fl.extent))
        tm = self.traffic
        if tm is not None and len(tm):
            out.append((tm.ids, tm.type_ids, ActorKind.VEHICLE, tm.x, tm.y, tm.z, tm.yaw, tm.vx, tm.vy,
                        tm.ax, tm.ay, tm.yaw_rate, tm.extent))
        w = self.walkers
        if len(w):
            z0 = np.zeros(len(w))
            out.append((w.ids, w.type_ids, ActorKind.WALKER, w.x, w.y, w.z, w.yaw, w.vx, w.vy, w.ax, w.ay,
                        z0, w.extent))
        if props and self._props:
            out.append(self._prop_group())
        return out

    def _prop_group(self):
        """The props' row of :meth:`_groups` (rebuilt only when a prop is spawned, moved or destroyed)."""
        if self._prop_rows is None:
            pids = np.array(list(self._props), np.int64)
            vals = list(self._props.values())
            arr = np.array([v[:4] for v in vals], float).reshape(-1, 4)
            ext = np.array([v[4] for v in vals], float).reshape(-1, 3)
            z0 = np.zeros(len(pids))
            self._prop_rows = (pids, [self.actors[int(a)].type_id for a in pids], ActorKind.PROP, arr[:, 0],
                               arr[:, 1], arr[:, 2], arr[:, 3], z0, z0, z0, z0, z0, ext)
        return self._prop_rows

    @property
    def ego_id(self) -> int:
        """The hero vehicle's actor id (-1 when none); snapshots carry it."""
        return self._ego_id

    @ego_id.setter
    def ego_id(self, actor_id: int) -> None:
        self._ego_id = int(actor_id)
        self._snapshot_cache = None

    def snapshot(self) -> Snapshot:
        """Every actor's state now (rows sorted by actor id) plus light states, frame and game time.

        Cached until the next tick or state change (as CARLA's data provider caches a tick's actor
        states); light states are always current.
        """
        cached, states = self._snapshot_cache, self.lights.states
        if cached is not None:
            # the controller replaces its states array on every change, so the same array is the same states
            if states is self._snapshot_lights or np.array_equal(cached.light_states, states):
                self._snapshot_lights = states
                return cached
            light_states = states.copy()
            light_states.setflags(write=False)
            self._snapshot_cache = dataclasses.replace(cached, light_states=light_states)
        else:
            self._snapshot_cache = self._build_snapshot()
        self._snapshot_lights = states
        return self._snapshot_cache

    def _build_snapshot(self) -> Snapshot:
        groups = self._groups()
        if groups:
            raw = np.concatenate([g[0] for g in groups]).astype(np.int64)
            lay = self._snapshot_layout
            if lay is None or len(lay[0]) != len(raw) or not (lay[0] == raw).all():   # actors came or went: sort anew
                order = np.argsort(raw, kind="stable")
                type_ids = [t for g in groups for t in g[1]]
                kinds = np.concatenate([np.full(len(g[0]), int(g[2]), np.int8) for g in groups])[order]
                ids = raw[order]
                for a in (ids, kinds):
                    a.setflags(write=False)
                lay = self._snapshot_layout = (raw, order, ids, tuple(type_ids[i] for i in order), kinds)
            _, order, ids, type_ids, kinds = lay
            state = np.concatenate([np.array(g[3:12]) for g in groups], axis=1)[:, order]  # x y z yaw vx vy ax ay wz
            position, yaw = np.ascontiguousarray(state[0:3].T), state[3]
            velocity, acceleration, angular = np.zeros((3, len(ids), 3))
            velocity[:, :2], acceleration[:, :2], angular[:, 2] = state[4:6].T, state[6:8].T, state[8]
            extent = np.concatenate([g[12] for g in groups])[order]
        else:
            ids = np.zeros(0, np.int64)
            kinds = np.zeros(0, np.int8)
            type_ids = ()
            position = velocity = acceleration = angular = extent = np.zeros((0, 3))
            yaw = np.zeros(0)
        arrays = [ids, kinds, position, yaw, velocity, acceleration, angular, extent]
        light_ids = self.lights.light_ids.copy()
        light_states = self.lights.states.copy()
        for a in arrays + [light_ids, light_states]:
            a.setflags(write=False)
        return Snapshot(self.frame, self.game_time, ids, type_ids, kinds, position, yaw, velocity,
                        acceleration, angular, extent, light_ids, light_states, self.ego_id)

    def _hash_tick(self) -> None:
        parts = [np.int64(self.frame).tobytes()]
        for g in self._groups(props=False):
            parts.append(np.asarray(g[0], np.int64).tobytes())
            parts.extend(np.asarray(g[col], np.float64).tobytes() for col in (3, 4, 5, 6, 7, 8))
        parts.append(self.lights.states.tobytes())
        self._hasher.update(b"".join(parts))      # one update of the same bytes: the same digest

    @property
    def trajectory_hash(self) -> str:
        """sha256 of every actor's state at every tick so far (the determinism fingerprint)."""
        return self._hasher.copy().hexdigest()

    def actor_ids(self, role: str | None = None) -> list[int]:
        return [a for a, info in self.actors.items() if role is None or info.role == role]


@kernel
def _near_motion(x0, y0, yaw0, x1, y1, yaw1, z, fx, fy, fz, r2, level_gap, dt):
    """Which actors start the tick within ``sqrt(r2)`` of a controlled vehicle on its level, the rows vx, vy,
    yaw rate of their motion over the tick (where near) and the highest of those speeds (0 when none)."""
    n = len(x0)
    near = np.zeros(n, np.bool_)
    motion = np.zeros((3, n))
    vx, vy, wz = motion[0], motion[1], motion[2]
    top = 0.0
    for k in range(n):
        for r in range(len(fx)):
            if (x0[k] - fx[r]) ** 2 + (y0[k] - fy[r]) ** 2 <= r2 and abs(z[k] - fz[r]) < level_gap:
                near[k] = True
                break
        if near[k]:
            vx[k], vy[k] = (x1[k] - x0[k]) / dt, (y1[k] - y0[k]) / dt
            wz[k] = (np.mod(yaw1[k] - yaw0[k] + np.pi, 2 * np.pi) - np.pi) / dt
            top = max(top, np.hypot(vx[k], vy[k]))
    return near, motion, top
