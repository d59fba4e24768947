"""RunningRedLightTest: the ego's tail crossing a red light's stop line (spec 4.6)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from mmfnsim.jit import kernel
from mmfnsim.leaderboard.criteria.base import Criterion, Status, TickState, carla_location_text
from mmfnsim.leaderboard.statistics import Infraction
from mmfnsim.map import LaneType, Signal, Town
from mmfnsim.world.snapshot import LightState


def segments_intersect(p1, p2, q1, q2) -> np.ndarray:
    """Closed 2D segments p1-p2 and q1-q2 share a point (touching counts, as shapely's intersection).

    Broadcasts over leading dimensions; returns a bool array.
    """
    p1, p2, q1, q2 = np.broadcast_arrays(*(np.asarray(v, dtype=float)[..., :2] for v in (p1, p2, q1, q2)))
    shape = p1.shape[:-1]
    flat = (np.array(v, order="C").reshape(-1, 2) for v in (p1, p2, q1, q2))
    return _segments_intersect(*flat).reshape(shape)


@kernel
def _cross(ox, oy, ax, ay, bx, by):
    return np.sign((ax - ox) * (by - oy) - (ay - oy) * (bx - ox))


@kernel
def _on_box(ax, ay, bx, by, px, py):
    """(px, py) lies in the bounding box of segment a-b (used for collinear points)."""
    return min(ax, bx) <= px <= max(ax, bx) and min(ay, by) <= py <= max(ay, by)


@kernel
def _segments_intersect(p1, p2, q1, q2):
    out = np.zeros(len(p1), np.bool_)
    for i in range(len(p1)):
        a, b, c, d = p1[i], p2[i], q1[i], q2[i]
        d1, d2 = _cross(c[0], c[1], d[0], d[1], a[0], a[1]), _cross(c[0], c[1], d[0], d[1], b[0], b[1])
        d3, d4 = _cross(a[0], a[1], b[0], b[1], c[0], c[1]), _cross(a[0], a[1], b[0], b[1], d[0], d[1])
        out[i] = (d1 * d2 < 0 and d3 * d4 < 0) or (d1 == 0 and _on_box(c[0], c[1], d[0], d[1], a[0], a[1])) \
            or (d2 == 0 and _on_box(c[0], c[1], d[0], d[1], b[0], b[1])) \
            or (d3 == 0 and _on_box(a[0], a[1], b[0], b[1], c[0], c[1])) \
            or (d4 == 0 and _on_box(a[0], a[1], b[0], b[1], d[0], d[1]))
    return out


@dataclass(frozen=True, eq=False)
class _StopLines:
    """A light's stop-line waypoints as arrays (one row per governed lane)."""

    road_id: np.ndarray     # (K,)
    lane_id: np.ndarray     # (K,)
    forward: np.ndarray     # (K, 2)
    left: np.ndarray        # (K, 2) stop-line ends: wp +- 0.4 * lane_width across the lane
    right: np.ndarray       # (K, 2)

    @classmethod
    def of(cls, town: Town, light: Signal) -> _StopLines:
        wps = [town.waypoint_at(lane, along) for lane, along in zip(light.stop_lanes, light.stop_alongs)]
        yaw = np.array([w.yaw for w in wps], dtype=float).reshape(-1)
        fwd = np.stack([np.cos(yaw), np.sin(yaw)], 1)
        across = np.stack([-fwd[:, 1], fwd[:, 0]], 1) * (0.4 * np.array([w.lane_width for w in wps]))[:, None]
        centre = np.array([[w.x, w.y] for w in wps], dtype=float).reshape(-1, 2)
        return cls(np.array([w.road_id for w in wps], dtype=np.int64), np.array([w.lane_id for w in wps], np.int64),
                   fwd, centre + across, centre - across)


class RunningRedLightTest(Criterion):
    """One ``red_light`` event when the ego's tail segment crosses the stop line of a Red light.

    Per tick: the tail runs from ``-0.8 * ext.x`` to ``-(ext.x + 1)`` behind the ego origin along its
    heading.  A light counts when it is not the last light that fired, its trigger centre is within
    15 m (3D) and its state is RED (Yellow never counts); then for each stop-line waypoint: the
    waypoint of the tail's far end has the same (road, lane), ego forward . lane forward > 0, and the
    tail crosses the 0.8 * lane_width stop line.  The stop-line waypoints are the Town's
    ``Signal.stop_lanes/stop_alongs`` (what CARLA's trigger-volume precomputation yields).
    """

    DISTANCE_LIGHT = 15.0

    def __init__(self, town: Town, lights=None, name: str = "RunningRedLightTest"):
        """``lights``: the World's lights (the Town's, or those it inferred on maps without signals)."""
        super().__init__(name=name)
        self.town = town
        lights = list(town.traffic_lights if lights is None else lights)
        self._ids = [int(s.id) for s in lights]
        self._positions = np.array([s.position for s in lights], dtype=float).reshape(-1, 3)
        self._centers = np.array([s.trigger_center for s in lights], dtype=float).reshape(-1, 3)
        self._lines = [_StopLines.of(town, s) for s in lights]
        self.last_red_light_id: int | None = None

    def update(self, tick: TickState) -> Status:
        if not self._ids:
            return self._result(Status.RUNNING)
        loc = np.asarray(tick.ego_location, dtype=float)
        near = _within(self._centers, loc, self.DISTANCE_LIGHT)
        if near.size == 0:
            return self._result(Status.RUNNING)
        fwd = tick.ego_forward[:2]
        ext_x = float(tick.ego_extent[0])
        tail_close = loc[:2] - 0.8 * ext_x * fwd
        tail_far = loc[:2] - (ext_x + 1.0) * fwd
        tail_lane = None
        snap = tick.snapshot
        for j in near:
            light_id = self._ids[j]
            if self.last_red_light_id and self.last_red_light_id == light_id:
                continue
            if snap.light_state(light_id) != LightState.RED:
                continue
            if tail_lane is None:   # the far tail's lane (z = 2 * ego z, as SR1 builds the point)
                batch = self.town.get_waypoints(tail_far[None, :], LaneType.DRIVING, z=[2.0 * loc[2]])
                tail_lane = (int(batch.road_id[0]), int(batch.lane_id[0]))
            lines = self._lines[j]
            ok = ((lines.road_id == tail_lane[0]) & (lines.lane_id == tail_lane[1])
                  & (lines.forward @ fwd > 0))
            if not ok.any():
                continue
            if np.any(segments_intersect(tail_close, tail_far, lines.left[ok], lines.right[ok])):
                self.events.append(Infraction(
                    "red_light", f"Agent ran a red light {light_id} at {carla_location_text(self._positions[j])}"))
                self.last_red_light_id = light_id
        return self._result(Status.RUNNING)


@kernel
def _within(points, loc, radius):
    """Indices of the (N, 3) ``points`` within ``radius`` of ``loc`` (3D)."""
    out = []
    for i in range(len(points)):
        dx, dy, dz = points[i, 0] - loc[0], points[i, 1] - loc[1], points[i, 2] - loc[2]
        if np.sqrt(dx * dx + dy * dy + dz * dz) <= radius:
            out.append(i)
    return np.array(out, np.int64)
