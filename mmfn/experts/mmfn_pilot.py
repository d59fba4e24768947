"""The MMFN expert, "multi-road rules" (mmfn-spec 1.4; MMFN team_code/expert_agent/mmfn_pilot.py).

Ground-truth W pose from the privileged snapshot.  Per step: perception bookkeeping (1.4.1), five
detectors (vehicle, walker, lane change, red light, stop sign; 1.4.2), then the decision of 1.4.3:
steering PID on the near node, 4 / 7 m/s by the turn test, braking, the lane-change dead-lock
breaker, red-light re-alignment and car following.
"""

from __future__ import annotations

import numpy as np

from mmfn.experts.base import ExpertAgent
from mmfn.experts.geometry import (
    angle_to,
    cal_distance,
    compass,
    from_world,
    to_gps,
    to_world,
    world_to_gps,
    yaw_to_world,
)
from mmfn.experts.hazards import (
    affecting_light,
    lane_waypoints,
    nearby_signals,
    red_light_hazard,
)
from mmfn.experts.mmfn_hazards import (
    CLOSE_OBS_SPEED,
    STOP_THRESHOLD,
    lane_change_hazard,
    perceive,
    red_light_misalignment,
    vehicle_hazard,
    walker_hazard,
)

MAX_THROTTLE = 0.8
SPEED_DELTA = 0.8
DEADLOCK_STEPS = 20              # > 1 s blocked by a slow car in the target lane
REALIGN_SPEED = 0.4              # m/s, creeping speed of the red-light re-alignment


def get_entry_point() -> str:
    return "MMFNPilot"


class MMFNPilot(ExpertAgent):
    """mmfn-spec 1.4 expert; ``last_step`` holds the labels of the step (see docs/experts.md)."""

    def _init(self) -> None:
        super()._init()
        self._init_followers(to_world)
        self._node_wp: dict = {}       # lane waypoints of route nodes, by (planner, node index)
        self.lane_counter = 0          # steps blocked by a slow car in the target lane
        self.over_time = False

    def _lane_waypoints(self, town, ego):
        """``lane_wp`` of the ego and of the near, far and next route nodes (internal frame).

        Route nodes are fixed points, so their waypoints are cached by node index; the rest goes
        into one batched map query.
        """
        wpl, cpl = self.waypoint_planner, self.command_planner
        kw, kc = min(1, len(wpl) - 1), min(1, len(cpl) - 1)      # run_step's node: route[1] (route[0] if alone)
        keys = [None, ("w", wpl.first + kw), ("c", cpl.first + kc), ("w", wpl.first)]
        pts = [ego.pos, [*from_world(wpl.node(kw)[0]), wpl.node_z(kw)], [*from_world(cpl.node(kc)[0]), cpl.node_z(kc)],
               [*from_world(wpl.node(0)[0]), wpl.node_z(0)]]
        todo = [i for i, key in enumerate(keys) if key is None or key not in self._node_wp]
        found = lane_waypoints(town, np.array([pts[i] for i in todo], float))
        out = [None] * 4
        for i, wp in zip(todo, found):
            out[i] = wp
            if keys[i] is not None:
                self._node_wp[keys[i]] = wp
        return [wp if wp is not None else self._node_wp[key] for wp, key in zip(out, keys)]

    def _control(self, snap, ego, vehicles, walkers):
        town = self.privileged.town
        pos_w = to_world(ego.pos[:2])
        yaw_w = float(yaw_to_world(ego.yaw))
        v = ego.speed
        near, near_cmd = self.waypoint_planner.run_step(pos_w)
        far, far_cmd = self.command_planner.run_step(pos_w)
        ego_wp, near_wp, far_wp, next_wp = self._lane_waypoints(town, ego)

        # 1-2 steering and the turn test
        a_near = angle_to(pos_w, yaw_w, near)
        steer = round(float(np.clip(self.turn_controller.step(a_near / 90.0), -1.0, 1.0)), 3)
        a_far = angle_to(pos_w, yaw_w, far)
        slow = abs(a_far) > 45.0 or abs(a_near) > 5.0

        # 3 detectors
        lights, stops = self.signals()
        p = perceive(town, ego, ego_wp, vehicles, walkers, nearby_signals(ego, lights), nearby_signals(ego, stops))
        junction = town.junctions.get(p.ego_wp.junction_id) if p.ego_wp.is_junction else None
        veh = vehicle_hazard(p, near_wp, junction)
        walk = walker_hazard(p)
        lane = lane_change_hazard(p, town, near_wp, far_wp, next_wp)
        light = red_light_hazard(snap, affecting_light(ego, lights), p.lights)
        stop = self.stop_monitor.step(town, ego, p.stops, ego_wp)
        misaligned = red_light_misalignment(ego, p.ego_wp) if light is not None else None

        # 4-5 brake and target speed
        brake = any(h is not None for h in (veh, walk, lane, light, stop))
        target_speed = 0.0 if brake else (4.0 if slow else 7.0)

        # 6 lane-change dead-lock breaker (target_speed stays 0: the car only creeps on PID memory)
        if lane is not None and light is None and stop is None:
            group, row = lane
            if group.speed[row] < CLOSE_OBS_SPEED:
                self.lane_counter += 1
        elif not self.over_time:
            self.lane_counter = 0
        if self.lane_counter > DEADLOCK_STEPS:
            self.over_time = True
            brake = any(h is not None for h in (veh, walk, light, stop))
            if lane is None:
                self.lane_counter = 0
                self.over_time = False

        # 7 re-align when stopped crooked at a red light (steer from a second PID step, unclipped)
        reverse = False
        if misaligned is not None and walk is None:
            target_speed = REALIGN_SPEED
            reverse = not len(p.behind)
            steer = self.turn_controller.step(((-1.0 if reverse else 1.0) * misaligned) / 90.0)
            brake = False

        # 8 car following (overrides braking)
        following = False
        if (p.car_in_front is not None and not p.ego_wp.is_junction
                # original ``near == (now and next)`` reduces to near == next (spec 9 item 13);
                # implemented as the evident intent: near, ego and next nodes in one lane
                and near_wp.lane_id == p.ego_wp.lane_id == next_wp.lane_id
                and walk is None and lane is None and light is None and stop is None):
            f = p.car_in_front
            if not p.veh_lane.junction[f]:
                vf = float(p.veh.speed[f])
                if float(cal_distance(ego.pos, p.veh.pos[f])) > max(STOP_THRESHOLD, 1.5 * v) and vf > 0.5:
                    target_speed, brake, following = vf, False, True

        # 9-10 throttle
        delta = float(np.clip(target_speed - v, 0.0, SPEED_DELTA))
        throttle = float(np.clip(self.speed_controller.step(delta), 0.0, MAX_THROTTLE))
        if brake:
            steer *= 0.5
            throttle = 0.0

        far_g = world_to_gps(far)
        pos_g = to_gps(ego.pos[:2])
        lane_id = None if lane is None else int(lane[0].ids[lane[1]])
        self.last_step = {
            "step": self.step, "x": float(pos_g[0]), "y": float(pos_g[1]), "theta": float(compass(ego.yaw)),
            "speed": float(v), "target_speed": float(target_speed),
            "x_command": float(far_g[0]), "y_command": float(far_g[1]),
            "command": int(near_cmd), "far_command": int(far_cmd),
            "near": world_to_gps(near).tolist(), "far": far_g.tolist(), "frame": "G",
            "angle_near": float(a_near), "angle_far": float(a_far),
            "steer": float(steer), "throttle": float(throttle), "brake": bool(brake), "reverse": bool(reverse),
            "hazards": {
                "vehicle": None if veh is None else int(p.veh.ids[veh]),
                "walker": None if walk is None else int(p.walkers.ids[walk]),
                "lane": lane_id,
                "light": None if light is None else int(light.id),
                "stop": None if stop is None else int(stop.id),
            },
            "stop_cross_line_at_red": misaligned, "following": following,
            "lane_counter": self.lane_counter, "over_time": self.over_time,
        }
        return steer, throttle, brake, reverse
