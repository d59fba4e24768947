"""``expert-forecast``: a privileged forecast-propose-simulate-score expert (PDM-Closed / PDM-Lite style).

Not one of the paper's experts: an upper bound for learned drivers without the rule experts' blind
spots (docs/experts.md).  Every ``PLAN_EVERY`` ticks it

1. forecasts every actor near the ego (:mod:`mmfn.experts.forecast`),
2. proposes IDM speed profiles along the dense route (several desired speeds, a comfortable stop,
   full braking) and, behind a static obstacle in the ego lane, passes through the adjacent or the
   oncoming lane (:mod:`mmfn.experts.proposals`),
3. simulates them with the ego's acceleration and braking limits on a 0.25 s grid,
4. scores them: no overlap with a forecast box (margins grow with speed), stop lines of lights
   that are not green, progress, comfort; takes the best, brakes hard when none is safe.

Every tick the base class's turn and speed PIDs track the chosen path and profile.  Traffic lights:
stop before the line when the light is red or yellow and the stop is possible at ``LIGHT_DECEL``;
once the front is past the line the ego never lets its tail cross it on red (the criterion's test).
Stop signs: the MMFN stop-sign state machine on the nearby signs (spec 1.4).  Dead-lock rule: after
``DEADLOCK_S`` of standstill with no light or stop sign holding the ego, a creep at ``CREEP_SPEED``
is taken when no forecast box is in its way within ``CREEP_HORIZON``.
"""

from __future__ import annotations

import math

import numpy as np

from mmfn.experts import proposals as P
from mmfn.experts.base import ExpertAgent
from mmfn.experts.forecast import forecast
from mmfn.experts.geometry import angle_to, compass, to_gps
from mmfn.experts.hazards import nearby_signals
from mmfnsim.world.snapshot import ActorKind, LightState

PLAN_EVERY = 2                     # ticks between plans (the PIDs run every tick)
TIMES = np.arange(0.0, 4.01, 0.25)  # s, planning grid
FACTORS = (1.0, 0.6, 0.3)          # desired speed / allowed speed of the IDM proposals
PASS_FACTORS = (1.0, 0.5)
MAX_SPEED = 12.0                   # m/s
LIMIT_FACTOR = 0.8                 # of the lane speed limit
LATERAL_ACCEL = 2.0                # m/s2 in curves
CURVE_BASE = 4                     # route nodes either side of the curvature estimate
PASS_SPEED = 8.0                   # m/s while out of the lane
PATH_LENGTH = 90                   # route nodes (1 m) ahead
RADIUS = (100.0, 3.0)              # m + s * v: actors forecast (oncoming traffic for a pass, 15 s away)
PARKED_S = 15.0                    # s a non-traffic vehicle stands before it counts as an obstacle to pass
QUEUE_GAP = 25.0                   # m: a standing car with a vehicle this close ahead of it is queuing
BLOCK_AHEAD = 40.0                 # m, static obstacles this close are passed
BLOCK_GAP = 10.0                   # m, static obstacles closer to each other are passed at once
PASS_CLEARANCE = 1.5               # s an oncoming actor must arrive after the ego is back in its lane
PASS_RAMP = 10.0                   # m over which the ego swings out before the first obstacle
RETURN_RAMP = (3.0, 8.0)           # m over which an ego off its lane returns (1.5 s x v, clipped)
LIGHT_DECEL = 5.0                  # m/s2: a light that is not green is stopped for when this suffices
YELLOW_TRUST = 2.0                 # s of yellow the ego counts on to clear the line
TAIL_GAP = 0.05                    # m the tail keeps from the line when it stops across it
SPEED_DELTA, MAX_THROTTLE = 0.8, 0.8
BRAKE_ABOVE = 0.5                  # m/s over the target speed: brake
LOOKAHEAD = (4.0, 0.3)             # steering target on the path: m + s * v
DEADLOCK_S = 8.0
STOP_WATCH = 40.0                  # m: stop signs closer than this are handed to the stop-sign monitor
CREEP_SPEED = 2.0
CREEP_HORIZON = 1.5                # s


def get_entry_point() -> str:
    return "ForecastPilot"


def allowed_speed(route_xy: np.ndarray, limits: np.ndarray) -> np.ndarray:
    """Speed allowed at each dense-route node: the capped limit, curves (lateral acceleration) and
    the comfortable deceleration towards slower nodes ahead."""
    seg = np.diff(route_xy, axis=0)
    ds = np.maximum(np.hypot(seg[:, 0], seg[:, 1]), 1e-3)
    yaw = np.unwrap(np.arctan2(seg[:, 1], seg[:, 0]))
    s = np.r_[0.0, np.cumsum(ds)][:len(yaw)] if len(yaw) else np.zeros(0)
    # heading change over +- CURVE_BASE nodes (lane joints put kinks into the 1 m route)
    n = len(yaw)
    kappa = np.zeros(len(route_xy))
    if n > 1:
        lo = np.clip(np.arange(len(route_xy)) - CURVE_BASE, 0, n - 1)
        hi = np.clip(np.arange(len(route_xy)) + CURVE_BASE, 0, n - 1)
        kappa = np.abs(yaw[hi] - yaw[lo]) / np.maximum(s[hi] - s[lo], 1.0)
    cap = np.minimum(np.minimum(LIMIT_FACTOR * limits, MAX_SPEED), np.sqrt(LATERAL_ACCEL / np.maximum(kappa, 1e-6)))
    out = cap.copy()
    for i in range(len(out) - 2, -1, -1):
        out[i] = min(out[i], math.sqrt(out[i + 1] ** 2 + 2.0 * P.IDM_DECEL * ds[i]))
    return out


class ForecastPilot(ExpertAgent):
    """The forecasting expert; ``last_step`` has the MMFN expert's label keys (docs/experts.md)."""

    def _init(self) -> None:
        super()._init()
        priv = self.privileged
        world, town = priv.world, priv.town
        dense_xy, _ = self.dense_route_internal()
        self.route_xy = P.drivable_route(dense_xy[:, :2])
        step = np.diff(self.route_xy, axis=0)
        self.route_s = P.arc_length(self.route_xy)
        yaw = np.arctan2(step[:, 1], step[:, 0])
        yaw = np.r_[yaw, yaw[-1:]] if len(yaw) else np.zeros(len(self.route_xy))
        net = world.network
        if net is not None and len(net):
            lane, _ = net.project_heading(self.route_xy[:, 0], self.route_xy[:, 1], yaw)[:2]
            limits, widths = net.speed[lane], net.width[lane]
        else:
            limits, widths = np.full(len(yaw), MAX_SPEED / LIMIT_FACTOR), np.full(len(yaw), 3.5)
        self.route_width = widths
        self.v_allow = allowed_speed(self.route_xy, limits)
        self.route_lines = self._route_stop_lines(town, yaw)
        self._init_followers(to_gps)
        r = world.fleet.row(priv.ego_id)
        self.accel_max = float(world.fleet.p.max_drive_accel[r])
        self.brake_max = float(world.fleet.p.brake_decel[r])
        self.progress = 0                      # dense-route node nearest the ego
        self.still = 0.0                       # s of standstill
        self.standing: dict[int, float] = {}   # s each non-traffic vehicle has stood
        self.plan = None                       # (path, times, speeds, plan step, labels)
        self.passing = False                   # the last plan passes an obstacle
        self.pass_span: tuple[float, float] | None = None   # route arcs of the obstacles being passed

    def _route_stop_lines(self, town, yaw: np.ndarray) -> list[tuple[float, int]]:
        """(route arc length, light id) of every light's stop line that the route crosses."""
        world = self.privileged.world
        lights = getattr(world, "traffic_lights", None)
        lights = list(town.traffic_lights) if lights is None else list(lights)
        out = []
        for sig in lights:
            for lane, along in zip(sig.stop_lanes, sig.stop_alongs):
                wp = town.waypoint_at(int(lane), float(along))
                d = np.hypot(self.route_xy[:, 0] - wp.x, self.route_xy[:, 1] - wp.y)
                close = np.flatnonzero((d < 1.5) & (np.cos(yaw - wp.yaw) > 0.8))
                # every pass of the route over the line (a route may cross it more than once)
                for run in np.split(close, np.flatnonzero(np.diff(close) > 5) + 1) if len(close) else []:
                    k = int(run[np.argmin(d[run])])
                    dx, dy = wp.x - self.route_xy[k, 0], wp.y - self.route_xy[k, 1]
                    rel = dx * math.cos(yaw[k]) + dy * math.sin(yaw[k])
                    out.append((float(self.route_s[k] + rel), int(sig.id)))
        return sorted(set(out))

    # -- planning ----------------------------------------------------------------------------
    def _update_progress(self, ego) -> None:
        lo, hi = max(self.progress - 5, 0), min(self.progress + 40, len(self.route_xy))
        d = np.hypot(self.route_xy[lo:hi, 0] - ego.pos[0], self.route_xy[lo:hi, 1] - ego.pos[1])
        self.progress = lo + int(np.argmin(d))

    def _line_limits(self, snap, ego, ego_s: float) -> tuple[list[float], int | None]:
        """Front-bumper arc limits (path frame) at the stop lines ahead whose light is not green.

        Stop before the line when ``LIGHT_DECEL`` suffices; else, on red (or on yellow when the tail
        would not clear the line within ``YELLOW_TRUST``), stop before the tail reaches the line (the
        red-light criterion tests the tail) when full braking still can; else drive on.
        """
        ex = float(ego.extent[0])
        v = max(ego.forward_speed, 0.0)
        limits, light = [], None
        for s_route, lid in self.route_lines:
            s_line = s_route - ego_s
            if s_line < -0.8 * ex or s_line > 60.0:        # the tail is at or past the line, or far away
                continue
            state = snap.light_state(lid)
            if state not in (LightState.RED, LightState.YELLOW):
                continue
            room = s_line - ex - P.LINE_GAP
            if room > 0 and v * v <= 2.0 * LIGHT_DECEL * room + 0.25:
                limits.append(s_line - P.LINE_GAP)          # stop before the line
                light = lid
                continue
            hold = s_line + 0.8 * ex - TAIL_GAP             # the ego centre that keeps the tail behind it
            must = state == LightState.RED or (s_line + ex + 1.0) / max(v, 0.1) > YELLOW_TRUST
            if must and hold > 0 and v * v <= 2.0 * self.brake_max * hold:
                limits.append(hold + ex)
                light = lid
        return limits, light

    def _ignored(self, fc, ego) -> np.ndarray:
        """Actors the ego cannot be at fault with: behind it, heading its way (they follow it)."""
        d = fc.xy[:, 0] - ego.pos[:2]
        c, s = math.cos(ego.yaw), math.sin(ego.yaw)
        lon = d[:, 0] * c + d[:, 1] * s
        same = np.cos(fc.yaw[:, 0] - ego.yaw) > 0.5
        return (lon < -float(ego.extent[0])) & same & (fc.kinds != int(ActorKind.PROP))

    def _static_blockers(self, leads, fc, world) -> list:
        """The leading static obstacles in the ego lane to pass: props, and non-traffic vehicles that have
        stood ``PARKED_S`` with no vehicle within ``QUEUE_GAP`` ahead of them."""
        tm_ids = world.traffic.ids if world.traffic is not None else np.zeros(0, np.int64)

        def static(ld):
            return ld.kind == int(ActorKind.PROP) or (ld.kind == int(ActorKind.VEHICLE) and ld.id not in tm_ids
                                                       and self.standing.get(ld.id, 0.0) >= PARKED_S)
        if not leads or leads[0].s > BLOCK_AHEAD or not static(leads[0]):
            return []
        if leads[0].kind == int(ActorKind.VEHICLE) and any(   # a standing car with traffic ahead queues:
                ld.kind == int(ActorKind.VEHICLE) and ld.s - leads[0].end < QUEUE_GAP for ld in leads[1:]):
            self.standing[leads[0].id] = 0.0                   # it is parked only once it stands alone
            return []
        out = [leads[0]]
        for ld in leads[1:]:
            if ld.s > out[-1].end + BLOCK_GAP or not static(ld):
                break
            out.append(ld)
        return out

    def _pass_paths(self, base, lat0: float, first: float, end: float, ego) -> list:
        """Paths from the ego's lateral offset ``lat0`` around obstacles from arc ``first`` to ``end``
        into a drivable neighbour lane, with the arc where the ego is back in its lane."""
        town = self.privileged.town
        ex = float(ego.extent[0])
        width = float(self.route_width[min(self.progress, len(self.route_width) - 1)])
        s_in = max(0.0, first - ex - PASS_RAMP)
        ramp_in = max(first - ex - 0.5 - s_in, 4.0)
        s_out = end + ex + 3.0
        out = []
        for side in (1.0, -1.0):
            if lat0 * side < -1.0:                       # already out on the other side
                continue
            path = P.shifted(base, lat0, side * width, s_in, ramp_in, s_out)
            path = P.Path(path.xy, path.yaw, path.s, np.minimum(path.v_allow, PASS_SPEED), path.offset)
            sel = (path.s >= s_in + ramp_in) & (path.s <= s_out)
            pts = path.xy[sel][::2]
            if len(pts) == 0:
                continue
            b = town.get_waypoints(pts)
            if not (b.inside.all() and (b.distance < 0.35 * width).all()) or b.is_junction.any():
                continue
            out.append((path, s_out + 8.0))
        return out

    def _oncoming_clear(self, route, offset: float, s_back: float, roll_s, roll_v, fc, ignore) -> bool:
        """No actor in the pass lane (``offset`` m beside ``route``) coming towards the ego arrives
        within ``PASS_CLEARANCE`` of the ego's return to its lane (at arc ``s_back``)."""
        if roll_s[-1] >= s_back:
            t_back = float(np.interp(s_back, roll_s, TIMES))
        else:
            t_back = TIMES[-1] + (s_back - roll_s[-1]) / max(roll_v[-1], 1.0)
        keep = ~ignore & (fc.speed > 0.2)
        if not keep.any():
            return True
        s, lat, pyaw = route.project(fc.xy[keep, 0])
        toward = np.cos(fc.yaw[keep, 0] - pyaw) < -0.5
        near = toward & (np.abs(lat - offset) < 2.5) & (s > 0)
        arrive = (s - s_back) / np.maximum(fc.speed[keep], 0.1)
        return not np.any(near & (arrive < t_back + PASS_CLEARANCE))

    def _plan(self, snap, ego):
        world = self.privileged.world
        v = max(ego.forward_speed, 0.0)
        start = max(self.progress - 1, 0)
        route = P.route_path(self.route_xy, self.v_allow, start, ego.pos[:2], PATH_LENGTH)
        ego_s = float(self.route_s[start] - route.s[0])
        lat0 = float(route.project(ego.pos[None, :2])[1][0])
        fc = forecast(world, snap, self.privileged.ego_id, ego.pos[:2], RADIUS[0] + RADIUS[1] * v, TIMES)
        vehicle = fc.kinds == int(ActorKind.VEHICLE)
        for aid, sp in zip(fc.ids[vehicle].tolist(), fc.speed[vehicle].tolist()):
            self.standing[aid] = self.standing.get(aid, 0.0) + PLAN_EVERY * 0.05 if sp < 0.2 else 0.0
        ignore = self._ignored(fc, ego)
        half = np.asarray(ego.extent[:2], float)
        back_in = float(np.clip(1.5 * v, RETURN_RAMP[0], RETURN_RAMP[1]))    # back into the lane
        base = P.cautious(P.shifted(route, lat0, 0.0, 0.0, back_in), fc, float(half[0]), ignore)
        line_limits, light = self._line_limits(snap, ego, ego_s)
        lines = [P.Leader(s, 0.0, 0.0) for s in line_limits]
        leads0 = P.leaders(route, fc, half, ignore)
        paths = [base]                                      # distinct paths, their leaders and return arcs
        bounds = [sorted(leads0 + lines, key=lambda ld: ld.s)]
        backs: list[float | None] = [None]
        factors = list(FACTORS + (0.0, -1.0))
        which = [0] * len(factors)
        blockers = self._static_blockers(leads0, fc, world) if not line_limits else []
        if blockers:
            self.pass_span = (blockers[0].s + ego_s, max(ld.end for ld in blockers) + ego_s)
        elif self.pass_span is not None and (not self.passing or ego_s > self.pass_span[1] + 20.0):
            self.pass_span = None
        span = [] if self.pass_span is None else \
            self._pass_paths(route, lat0, self.pass_span[0] - ego_s, self.pass_span[1] - ego_s, ego)
        for path, back in span:
            path = P.cautious(path, fc, float(half[0]), ignore)
            paths.append(path)
            bounds.append(P.leaders(path, fc, half, ignore))
            backs.append(back)
            factors += PASS_FACTORS
            which += [len(paths) - 1] * len(PASS_FACTORS)
        creep = self.still >= DEADLOCK_S and light is None and self.stop_monitor.target is None
        if creep:
            factors.append(100.0 + CREEP_SPEED)
            which.append(0)
        which = np.array(which)
        stack = P.PathSet.of(paths)
        roll = P.simulate(v, np.array(factors), which, stack, bounds, TIMES, float(half[0]), self.accel_max,
                          self.brake_max)
        first, who = P.first_collision(which, stack, roll, fc, half, ignore)
        front = roll.s + float(half[0])
        line_ok = np.ones(len(which), bool)
        for lim in line_limits:
            line_ok &= front.max(1) <= lim + TAIL_GAP
        for k, q in enumerate(which):
            if backs[q] is not None and first[k] >= len(TIMES):
                line_ok[k] &= self._oncoming_clear(route, paths[q].offset, backs[q], roll.s[k], roll.v[k], fc, ignore)
        offsets = np.array([paths[q].offset for q in which])
        best = P.choose(roll, first, line_ok, offsets, len(TIMES), self.passing)
        if creep and (best < 0 or roll.s[best, -1] < 0.5):
            k = len(which) - 1
            if first[k] > int(CREEP_HORIZON / TIMES[1]) and line_ok[k]:
                best = k
        if best < 0:
            best = len(FACTORS) + 1                         # full braking
        self.passing = bool(offsets[best])
        hazards = self._hazards(fc, first, who, bounds[0], roll, light, blockers, float(half[0]))
        return paths[which[best]], roll.v[best], hazards

    def _hazards(self, fc, first, who, leads, roll, light, blockers, half_x: float) -> dict:
        """Labels in the MMFN expert's keys: the vehicle / walker the free-driving proposal would hit or
        that bounds it, ``lane`` the prop blocking the ego lane, the light being stopped for."""
        props = [ld.id for ld in blockers if ld.kind == int(ActorKind.PROP)]
        out = {"vehicle": None, "walker": None, "lane": props[0] if props else None, "light": light, "stop": None}
        n_t = len(TIMES)
        if first[0] < n_t:
            k = who[0]
            key = "walker" if fc.kinds[k] == int(ActorKind.WALKER) else "vehicle"
            if fc.kinds[k] != int(ActorKind.PROP):
                out[key] = int(fc.ids[k])
        for ld in leads:
            if ld.id >= 0 and ld.kind != int(ActorKind.PROP) and out["vehicle"] is None and \
                    ld.s - half_x < ld.gap + 2.0 + roll.v[0, 0] * (P.IDM_HEADWAY + 1.0):
                out["walker" if ld.kind == int(ActorKind.WALKER) else "vehicle"] = ld.id
                break
        return out

    # -- control -----------------------------------------------------------------------------
    def _control(self, snap, ego, vehicles, walkers):
        town = self.privileged.town
        speed = ego.forward_speed
        self._update_progress(ego)
        self.still = self.still + 0.05 if abs(speed) < 0.1 else 0.0
        _, stops = self.signals()
        stop = None
        near_stop = len(stops) and np.min(np.hypot(*(stops.center[:, :2] - ego.pos[:2]).T)) < STOP_WATCH
        if near_stop or self.stop_monitor.affected:     # the monitor only reacts to signs within 30 m
            stop = self.stop_monitor.step(town, ego, nearby_signals(ego, stops))
        if self.plan is None or self.step - self.plan[3] >= PLAN_EVERY:
            path, speeds, hazards = self._plan(snap, ego)
            self.plan = (path, TIMES, speeds, self.step, hazards)
        path, times, speeds, at, hazards = self.plan
        elapsed = (self.step - at) * 0.05
        target_speed = float(np.interp(elapsed + TIMES[1], times, speeds))
        if stop is not None:
            target_speed = 0.0
        s_now, _, _ = path.project(ego.pos[None, :2])
        tx, ty, _ = path.at(s_now[0] + LOOKAHEAD[0] + LOOKAHEAD[1] * max(speed, 0.0))
        dx, dy = tx - ego.pos[0], ty - ego.pos[1]
        c, s = math.cos(ego.yaw), math.sin(ego.yaw)
        bearing = -math.degrees(math.atan2(-dx * s + dy * c, dx * c + dy * s))   # + = right (CARLA steer)
        steer = round(float(np.clip(self.turn_controller.step(bearing / 90.0), -1.0, 1.0)), 3)
        brake = target_speed < 0.05 or speed > target_speed + BRAKE_ABOVE
        delta = float(np.clip(target_speed - speed, 0.0, SPEED_DELTA))
        throttle = 0.0 if brake else float(np.clip(self.speed_controller.step(delta), 0.0, MAX_THROTTLE))
        if brake:
            self.speed_controller.step(0.0)

        pos = to_gps(ego.pos[:2])
        theta = float(compass(ego.yaw))
        near, near_cmd = self.waypoint_planner.run_step(pos)
        far, far_cmd = self.command_planner.run_step(pos)
        labels = dict(hazards, stop=None if stop is None else int(stop.id))
        self.last_step = {
            "step": self.step, "x": float(pos[0]), "y": float(pos[1]), "theta": theta, "speed": float(speed),
            "target_speed": target_speed, "x_command": float(far[0]), "y_command": float(far[1]),
            "command": int(near_cmd), "far_command": int(far_cmd),
            "near": np.asarray(near).tolist(), "far": np.asarray(far).tolist(), "frame": "G",
            "angle_near": float(angle_to(pos, theta, near)), "angle_far": float(angle_to(pos, theta, far)),
            "steer": float(steer), "throttle": float(throttle), "brake": bool(brake), "reverse": False,
            "hazards": labels, "offset": float(path.offset), "still": round(self.still, 2),
        }
        return steer, throttle, brake, False
