"""Forecasts of every actor near the ego over a short horizon (the ``expert-forecast`` planner).

* Traffic-manager vehicles: along their lane plan (the World's own ``TrafficManager.plan``) at
  their current speed, held at their stop line while their light is not green;
* other vehicles and bicycles (scenario actors): constant speed and yaw rate;
* walkers: constant velocity;
* props (barriers, parked cars) and anything standing: static boxes.

A forecast is a set of oriented boxes per time step, all in the internal frame.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from mmfn.experts.plan_kernels import lane_walk
from mmfnsim.world.snapshot import ActorKind, LightState

MAX_YAW_RATE = 0.8          # rad/s, cap on the constant-yaw-rate forecast
STANDING = 0.2              # m/s, slower actors are forecast as static


@dataclass(frozen=True)
class Forecast:
    """Boxes of N actors at the T times of ``times`` (t = 0 is now)."""

    ids: np.ndarray          # (N,)
    kinds: np.ndarray        # (N,) ActorKind
    xy: np.ndarray           # (N, T, 2) box centres
    yaw: np.ndarray          # (N, T)
    half: np.ndarray         # (N, 2) half length, half width
    speed: np.ndarray        # (N,) planar speed now
    times: np.ndarray        # (T,)

    def __len__(self) -> int:
        return len(self.ids)

    def take(self, mask) -> Forecast:
        m = np.asarray(mask)
        return Forecast(self.ids[m], self.kinds[m], self.xy[m], self.yaw[m], self.half[m], self.speed[m], self.times)


def _lane_forecast(world, rows: np.ndarray, times: np.ndarray):
    """(x, y, yaw) of traffic-manager rows along their lane plans, (n, T) each."""
    tm, net = world.traffic, world.network
    lane0, s0, v = tm.lane[rows], tm.s[rows], np.maximum(tm.v[rows], 0.0)
    seq = np.column_stack([lane0, tm.plan[rows]])                       # (n, 1 + PLAN)
    length = np.where(seq >= 0, net.length[np.maximum(seq, 0)], np.inf)
    dist = v[:, None] * times[None, :]                                  # (n, T)
    # hold at the stop line of a light that is not green (the manager stops its cars there)
    light = tm.light_of_lane[lane0]
    states = world.lights.states
    held = (light >= 0) & (states[np.maximum(light, 0)] != int(LightState.GREEN))
    room = tm.stop_of_lane[lane0] - s0 - tm.half_len[rows]
    held &= room > -0.5
    dist = np.where(held[:, None], np.minimum(dist, np.maximum(room, 0.0)[:, None]), dist)
    lane, s = lane_walk(s0, np.ascontiguousarray(dist), np.ascontiguousarray(seq), np.ascontiguousarray(length))
    x, y, _, yaw, _ = net.sample(lane, s)
    # keep the offset of the actor from its lane centre (lane changes, physics) at t = 0
    dx, dy = tm.x[rows] - x[:, 0], tm.y[rows] - y[:, 0]
    return x + dx[:, None], y + dy[:, None], yaw


def _solid(world, actor_id: int) -> bool:
    """The prop has a collision shape (dirt debris has none)."""
    info = world.actors.get(int(actor_id))
    return info is None or info.blueprint is None or bool(info.blueprint.collides)


def forecast(world, snap, ego_id: int, center: np.ndarray, radius: float, times: np.ndarray) -> Forecast:
    """Forecast every vehicle, walker and solid prop of ``snap`` within ``radius`` of ``center`` (not the ego)."""
    times = np.asarray(times, float)
    kinds = np.asarray(snap.kinds)
    pos = np.asarray(snap.position)[:, :2]
    near = ((kinds == int(ActorKind.VEHICLE)) | (kinds == int(ActorKind.WALKER)) | (kinds == int(ActorKind.PROP)))
    near &= np.asarray(snap.ids) != ego_id
    near &= np.hypot(pos[:, 0] - center[0], pos[:, 1] - center[1]) <= radius
    for i in np.flatnonzero(near & (kinds == int(ActorKind.PROP))).tolist():
        near[i] = _solid(world, snap.ids[i])
    idx = np.flatnonzero(near)
    ids = np.asarray(snap.ids)[idx]
    kind = kinds[idx]
    p = pos[idx]
    yaw0 = np.asarray(snap.yaw)[idx]
    vel = np.asarray(snap.velocity)[idx, :2]
    speed = np.hypot(vel[:, 0], vel[:, 1])
    wz = np.clip(np.asarray(snap.angular_velocity)[idx, 2], -MAX_YAW_RATE, MAX_YAW_RATE)
    n, t = len(idx), len(times)
    moving = (speed >= STANDING) & (kind != int(ActorKind.PROP))
    # constant speed and yaw rate (walkers: constant velocity, wz = 0)
    wz = np.where((kind == int(ActorKind.VEHICLE)) & moving, wz, 0.0)
    heading = np.where(kind == int(ActorKind.WALKER), np.arctan2(vel[:, 1], vel[:, 0]), yaw0)
    heading = np.where(moving, heading, yaw0)
    v = np.where(moving, speed, 0.0)
    th = heading[:, None] + wz[:, None] * times[None, :]
    straight = np.abs(wz) < 1e-3
    safe_wz = np.where(straight, 1.0, wz)[:, None]
    fx = np.where(straight[:, None], v[:, None] * np.cos(heading)[:, None] * times,
                  v[:, None] * (np.sin(th) - np.sin(heading)[:, None]) / safe_wz)
    fy = np.where(straight[:, None], v[:, None] * np.sin(heading)[:, None] * times,
                  -v[:, None] * (np.cos(th) - np.cos(heading)[:, None]) / safe_wz)
    xy = np.empty((n, t, 2))
    xy[..., 0] = p[:, 0:1] + fx
    xy[..., 1] = p[:, 1:2] + fy
    box_yaw = np.where(kind[:, None] == int(ActorKind.WALKER), yaw0[:, None], yaw0[:, None] + (th - heading[:, None]))
    tm = world.traffic
    if tm is not None and len(tm) and n:
        order = np.argsort(tm.ids)
        sorted_ids = tm.ids[order]
        at = np.minimum(np.searchsorted(sorted_ids, ids), len(sorted_ids) - 1)
        on_lane = (sorted_ids[at] == ids) & (kind == int(ActorKind.VEHICLE))
        if on_lane.any():
            rows = order[at[on_lane]]
            lx, ly, lyaw = _lane_forecast(world, rows, times)
            xy[on_lane, :, 0], xy[on_lane, :, 1], box_yaw[on_lane] = lx, ly, lyaw
    half = np.asarray(snap.extent)[idx, :2]
    return Forecast(ids, kind, xy, box_yaw, half, speed, times)
