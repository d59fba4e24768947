"""The AUTO expert: the LBC autopilot in its TransFuser/NEAT form (mmfn-spec 1.2).

The original reads its pose from GNSS (converted to G metres), the compass and the speedometer;
here the same G-frame quantities come from the privileged ground truth (x_g = north, y_g = east,
theta = compass, speed = forward speed), so the arithmetic is the original's without sensor noise
and the expert also runs with no sensors.  Hazards (vehicle cone, walker segments, red/yellow
light, stop sign) use the privileged World state; brake = any of the four (TF/NEAT).
"""

from __future__ import annotations

import numpy as np

from mmfn.experts.base import ExpertAgent
from mmfn.experts.geometry import angle_to, compass, to_gps
from mmfn.experts.hazards import (
    affecting_light,
    auto_vehicle_hazard,
    auto_walker_hazard,
    nearby_signals,
    red_light_hazard,
)

MAX_THROTTLE = 0.75
SPEED_DELTA = 0.25
SLOW_SPEED, FAST_SPEED = 4.0, 7.0      # m/s


def get_entry_point() -> str:
    return "AutoPilot"


class AutoPilot(ExpertAgent):
    """mmfn-spec 1.2 AUTO expert; ``last_step`` holds the labels of the step (see docs/experts.md)."""

    def _init(self) -> None:
        super()._init()
        self._init_followers(to_gps)

    def hazards(self, snap, ego, vehicles, walkers) -> dict:
        """``_should_brake``'s four tests, every one evaluated each step (the stop-sign state machine runs)."""
        town = self.privileged.town
        lights, stops = self.signals()
        return {
            "vehicle": auto_vehicle_hazard(ego, vehicles),
            "light": red_light_hazard(snap, affecting_light(ego, lights), nearby_signals(ego, lights)),
            "walker": auto_walker_hazard(ego, walkers),
            "stop": self.stop_monitor.step(town, ego, stops),
        }

    def _control(self, snap, ego, vehicles, walkers):
        pos = to_gps(ego.pos[:2])
        theta = float(compass(ego.yaw))
        speed = ego.forward_speed
        near, near_cmd = self.waypoint_planner.run_step(pos)
        far, far_cmd = self.command_planner.run_step(pos)

        a_near = angle_to(pos, theta, near)
        steer = round(float(np.clip(self.turn_controller.step(a_near / 90.0), -1.0, 1.0)), 3)
        a_far = angle_to(pos, theta, far)
        slow = abs(a_far) > 45.0 or abs(a_near) > 5.0
        target_speed = SLOW_SPEED if slow else FAST_SPEED

        found = self.hazards(snap, ego, vehicles, walkers)
        brake = any(h is not None for h in found.values())
        if brake:
            target_speed = 0.0
        delta = float(np.clip(target_speed - speed, 0.0, SPEED_DELTA))
        throttle = float(np.clip(self.speed_controller.step(delta), 0.0, MAX_THROTTLE))
        if brake:
            steer *= 0.5
            throttle = 0.0

        self.last_step = {
            "step": self.step, "x": float(pos[0]), "y": float(pos[1]), "theta": theta, "speed": float(speed),
            "target_speed": float(target_speed), "x_command": float(far[0]), "y_command": float(far[1]),
            "command": int(near_cmd), "far_command": int(far_cmd),
            "near": np.asarray(near).tolist(), "far": np.asarray(far).tolist(), "frame": "G",
            "angle_near": float(a_near), "angle_far": float(a_far),
            "steer": float(steer), "throttle": float(throttle), "brake": bool(brake), "reverse": False,
            "hazards": {k: (None if h is None else int(h if isinstance(h, (int, np.integer)) else h.id))
                        for k, h in found.items()},
        }
        return steer, throttle, brake, False
