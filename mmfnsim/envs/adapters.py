"""Observation and action adapters of :class:`~mmfnsim.envs.route_env.LeaderboardRouteEnv`, and their registry.

An observation adapter turns the episode's tick into an observation, an action adapter an action
into a :class:`VehicleControl`; the env takes a registered name or an adapter instance.  mmfnsim
ships ``"state"`` and ``"bev"`` observations and the ``"box"`` action.  Adapters that need the
driving stack (the ``"mmfn"`` observation, the ``"waypoints"`` action, the ``"mmfn"`` / ``"auto"``
experts) live in the ``mmfn`` package (``mmfn.envs``, which registers them when imported); mmfnsim
never names it: ``mmfn`` declares the module in the ``mmfnsim.envs`` entry-point group, whose
modules are imported the first time a name is not yet registered.
"""

from __future__ import annotations

import math
from importlib.metadata import entry_points

import cv2
import gymnasium as gym
import numpy as np

from mmfnsim.errors import MmfnError
from mmfnsim.leaderboard.criteria.base import route_arrays
from mmfnsim.sensors.bev import PRIVILEGED_PALETTE, BevConfig, render_bev
from mmfnsim.sensors.scene import static_scene_from_town
from mmfnsim.world.control import VehicleControl
from mmfnsim.world.snapshot import ActorKind, LightState

__all__ = ["ActionAdapter", "BevObservation", "ControlAction", "ObservationAdapter", "StateObservation", "lookup",
           "register"]

ENTRY_POINT_GROUP = "mmfnsim.envs"
_REGISTRY: dict[str, dict[str, object]] = {"obs": {}, "action": {}, "expert": {}}
_PLUGINS_LOADED = False


def register(kind: str, name: str, factory) -> None:
    """Make ``name`` available as ``obs=`` / ``action=`` (a zero-argument adapter factory) or ``expert=``
    (a leaderboard agent class or its ``"module:Class"`` path)."""
    if kind not in _REGISTRY:
        raise ValueError(f"unknown adapter kind {kind!r} (choose from {', '.join(_REGISTRY)})")
    _REGISTRY[kind][name] = factory


def lookup(kind: str, name: str):
    """The registered factory of ``name``; loads the entry-point plugins once before giving up."""
    global _PLUGINS_LOADED
    if name not in _REGISTRY[kind] and not _PLUGINS_LOADED:
        _PLUGINS_LOADED = True
        for ep in entry_points(group=ENTRY_POINT_GROUP):
            ep.load()
    if name not in _REGISTRY[kind]:
        known = ", ".join(sorted(_REGISTRY[kind])) or "none"
        raise MmfnError(f"unknown {kind} {name!r} (known: {known})",
                        hint="the mmfn modes register on 'import mmfn.envs' (an entry point after pip install -e .)")
    return _REGISTRY[kind][name]


class ObservationAdapter:
    """Builds the observation space once per env and an observation per tick."""

    def space(self, env) -> gym.Space:
        raise NotImplementedError

    def reset(self, env) -> None:
        """A new episode has started (``env.episode`` holds it)."""

    def observe(self, env):
        raise NotImplementedError


class ActionAdapter:
    """Builds the action space and turns an action into the ego's control."""

    def space(self, env) -> gym.Space:
        raise NotImplementedError

    def reset(self, env) -> None:
        """A new episode has started (controllers forget their state)."""

    def control(self, action, env) -> VehicleControl:
        raise NotImplementedError


def finite_action(action, space: gym.spaces.Box) -> np.ndarray:
    """The action as float64 of the space's shape, clipped to its bounds; non-finite values are an error."""
    a = np.asarray(action, dtype=np.float64)
    if a.shape != space.shape:
        raise ValueError(f"action shape {a.shape}, expected {space.shape}")
    if not np.all(np.isfinite(a)):
        raise ValueError(f"action has non-finite values: {a.tolist()}")
    return np.clip(a, space.low, space.high)


class ControlAction(ActionAdapter):
    """``Box`` (steer in [-1, 1], throttle in [0, 1], brake in [0, 1]), applied as the control."""

    def space(self, env) -> gym.Space:
        return gym.spaces.Box(np.array([-1, 0, 0], np.float32), np.array([1, 1, 1], np.float32), dtype=np.float32)

    def control(self, action, env) -> VehicleControl:
        steer, throttle, brake = finite_action(action, env.action_space)
        return VehicleControl(throttle=float(throttle), steer=float(steer), brake=float(brake))


def to_ego_frame(points, ego_xy, yaw: float) -> np.ndarray:
    """(K, 2) points in the ego frame: x forward, y left."""
    c, s = math.cos(yaw), math.sin(yaw)
    d = np.asarray(points, float)[:, :2] - ego_xy
    return np.stack([d[:, 0] * c + d[:, 1] * s, -d[:, 0] * s + d[:, 1] * c], 1)


class StateObservation(ObservationAdapter):
    """A fixed-size float32 vector (the fast observation), ego frame (x forward, y left), SI units:

    * ``ego`` (8): forward and lateral speed, yaw rate, forward and lateral acceleration, signed
      lateral offset from the route (+ left), heading error to the route (rad), route completion (0..1);
    * ``route`` (2 x ``route_points``): the dense route every ``route_spacing`` m ahead of the
      criteria's route position (the last point repeats at the end);
    * ``light`` (5): the next traffic light on the route within ``light_range`` m: present, distance
      along the route, red, yellow, green;
    * ``actors`` (10 x ``actors``): the nearest vehicles, walkers and props within ``actor_range`` m,
      nearest first: present, x, y, vx, vy, cos and sin of the relative yaw, half length, half width,
      kind (0 vehicle, 1 walker, 2 prop); absent rows are zeros.
    """

    EGO, LIGHT, ACTOR = 8, 5, 10

    def __init__(self, route_points: int = 10, route_spacing: float = 5.0, actors: int = 8,
                 actor_range: float = 50.0, light_range: float = 60.0):
        self.route_points, self.route_spacing = route_points, route_spacing
        self.actors, self.actor_range, self.light_range = actors, actor_range, light_range
        self.size = self.EGO + 2 * route_points + self.LIGHT + self.ACTOR * actors

    def space(self, env) -> gym.Space:
        return gym.spaces.Box(-np.inf, np.inf, (self.size,), np.float32)

    def reset(self, env) -> None:
        """The route's lights: (dense index of the stop point, light id), in route order."""
        episode = env.episode
        dense, town = episode.dense, episode.town
        route_xy = np.asarray(dense.positions, float)[:, :2]
        stops = []
        for light in episode.world.traffic_lights:
            for lane, along in zip(light.stop_lanes, light.stop_alongs):
                wp = town.waypoint_at(lane, along)
                d = np.hypot(route_xy[:, 0] - wp.x, route_xy[:, 1] - wp.y)
                i = int(np.argmin(d))
                if d[i] < 1.5 and abs(math.remainder(wp.yaw - float(dense.yaw[i]), math.tau)) < math.pi / 4:
                    stops.append((i, int(light.id)))
        stops.sort()
        self._stop_index = np.array([i for i, _ in stops], np.int64)
        self._stop_light = np.array([light for _, light in stops], np.int64)
        self._accum = np.asarray(route_arrays(dense).accum, float)
        self._route_xy = route_xy

    def observe(self, env) -> np.ndarray:
        episode = env.episode
        snap, row = episode.snapshot, episode.ego_row
        ego_xy, yaw = snap.position[row, :2], float(snap.yaw[row])
        c, s = math.cos(yaw), math.sin(yaw)
        v, acc = snap.velocity[row], snap.acceleration[row]
        cur = episode.criteria.completion.current_index
        n = len(self._route_xy)
        lateral = to_ego_frame(self._route_xy[cur:cur + 1], ego_xy, yaw)[0, 1]
        heading = math.remainder(float(episode.dense.yaw[cur]) - yaw, math.tau)
        ego = [v[0] * c + v[1] * s, -v[0] * s + v[1] * c, snap.angular_velocity[row, 2], acc[0] * c + acc[1] * s,
               -acc[0] * s + acc[1] * c, -lateral, heading, episode.criteria.route_completion / 100.0]
        ahead = self._accum[cur] + self.route_spacing * np.arange(1, self.route_points + 1)
        idx = np.minimum(np.searchsorted(self._accum, ahead), n - 1)
        route = to_ego_frame(self._route_xy[idx], ego_xy, yaw).ravel()
        return np.concatenate([ego, route, self._light(snap, cur), self._actors(snap, row, ego_xy, yaw)]
                              ).astype(np.float32)

    def _light(self, snap, cur: int) -> np.ndarray:
        out = np.zeros(self.LIGHT)
        k = int(np.searchsorted(self._stop_index, cur))
        if k < len(self._stop_index):
            dist = self._accum[self._stop_index[k]] - self._accum[cur]
            hit = np.flatnonzero(snap.light_ids == self._stop_light[k])
            if dist <= self.light_range and hit.size:
                state = int(snap.light_states[hit[0]])
                out[:] = (1.0, dist, state == LightState.RED, state == LightState.YELLOW, state == LightState.GREEN)
        return out

    def _actors(self, snap, row: int, ego_xy, yaw: float) -> np.ndarray:
        out = np.zeros((self.actors, self.ACTOR))
        rel = to_ego_frame(snap.position, ego_xy, yaw)
        dist = np.hypot(rel[:, 0], rel[:, 1])
        keep = np.flatnonzero((snap.kinds <= ActorKind.PROP) & (dist <= self.actor_range))
        keep = keep[keep != row]
        keep = keep[np.argsort(dist[keep], kind="stable")][:self.actors]
        c, s = math.cos(yaw), math.sin(yaw)
        vel = snap.velocity[keep]
        dyaw = snap.yaw[keep] - yaw
        out[:len(keep)] = np.column_stack([
            np.ones(len(keep)), rel[keep, 0], rel[keep, 1], vel[:, 0] * c + vel[:, 1] * s,
            -vel[:, 0] * s + vel[:, 1] * c, np.cos(dyaw), np.sin(dyaw), snap.extent[keep, 0], snap.extent[keep, 1],
            snap.kinds[keep]])
        return out.ravel()


#: the env's default BEV: 128 x 128 px at 3 px/m (42.7 m), centred 10 m ahead of the ego
DEFAULT_BEV = BevConfig(size=128, px_per_m=3.0, forward_offset=10.0, road_outline_px=1,
                        palette=dict(PRIVILEGED_PALETTE))
ROUTE_COLOUR = (255, 160, 200)


class BevObservation(ObservationAdapter):
    """uint8 (size, size, 3) RGB top-down raster (:func:`mmfnsim.sensors.render_bev`, ego forward up) with
    every actor and light drawn in :data:`PRIVILEGED_PALETTE` and the route ahead as a 1 px pink line."""

    def __init__(self, config: BevConfig = DEFAULT_BEV, route_ahead: float = 60.0):
        self.config, self.route_ahead = config, route_ahead

    def space(self, env) -> gym.Space:
        n = self.config.size
        return gym.spaces.Box(0, 255, (n, n, 3), np.uint8)

    def reset(self, env) -> None:
        self._scene = static_scene_from_town(env.episode.town)
        dense = env.episode.dense
        self._route_xy = np.asarray(dense.positions, float)[:, :2]
        self._accum = np.asarray(route_arrays(dense).accum, float)

    def observe(self, env) -> np.ndarray:
        episode, cfg = env.episode, self.config
        snap, row = episode.snapshot, episode.ego_row
        image = render_bev(self._scene, snap, row, cfg)
        cur = episode.criteria.completion.current_index
        end = int(np.searchsorted(self._accum, self._accum[cur] + self.route_ahead))
        ahead = to_ego_frame(self._route_xy[cur:end + 1], snap.position[row, :2], float(snap.yaw[row]))
        if len(ahead) > 1:
            half = cfg.size / 2.0 - 0.5           # as render_bev: pixel centres on integers, ego forward up
            px = np.stack([half - ahead[:, 1] * cfg.px_per_m,
                           half - (ahead[:, 0] - cfg.forward_offset) * cfg.px_per_m], 1)
            cv2.polylines(image, [np.rint(px * 8).astype(np.int32)], False, ROUTE_COLOUR, 1, cv2.LINE_8, 3)
        return image


register("obs", "state", StateObservation)
register("obs", "bev", BevObservation)
register("action", "box", ControlAction)
