"""A scripted route follower: pure pursuit on the dense route at a fixed speed, blind to traffic.

PRIVILEGED (it reads the dense route and its own pose from the World); a baseline that shows what
a car that only follows the route scores, not a driving policy.  ``--agent-config`` may name a
JSON file ``{"sensors": "mmfn", "speed": 6.0}`` to carry the MMFN sensor rig (for benchmarks).
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np

from mmfnsim.jit import kernel
from mmfnsim.leaderboard.agent import AutonomousAgent
from mmfnsim.sensors.rig import MMFN_SENSORS
from mmfnsim.world.control import VehicleControl

LOOKAHEAD = 5.0          # m
TARGET_SPEED = 6.0       # m/s
MAX_STEER_ANGLE = math.radians(70.0)   # MKZ 2017 front wheels at steer = 1 (mmfnsim.world.dynamics)
WHEELBASE = 2.85


def get_entry_point():
    return "RouteFollower"


class RouteFollower(AutonomousAgent):
    def setup(self, path_to_conf_file):
        self._cur = 0
        cfg = json.loads(Path(path_to_conf_file).read_text()) if str(path_to_conf_file).endswith(".json") else {}
        self.target_speed = float(cfg.get("speed", TARGET_SPEED))
        self._sensors = MMFN_SENSORS if cfg.get("sensors") == "mmfn" else []

    def sensors(self):
        return list(self._sensors)

    def run_step(self, input_data, timestamp):
        p = self.privileged
        snap = p.world.snapshot()
        row = snap.index_of(p.ego_id)
        pos, yaw = snap.position[row, :2], float(snap.yaw[row])
        speed = float(np.hypot(*snap.velocity[row, :2]))
        route = p.route.positions
        self._cur, k = _pursuit_target(route, self._cur, float(pos[0]), float(pos[1]), LOOKAHEAD)
        dx, dy = route[k, 0] - pos[0], route[k, 1] - pos[1]
        alpha = math.atan2(dy, dx) - yaw
        alpha = math.atan2(math.sin(alpha), math.cos(alpha))
        wheel = math.atan2(2.0 * WHEELBASE * math.sin(alpha), max(LOOKAHEAD, 1e-3))
        steer = min(max(-wheel / MAX_STEER_ANGLE, -1.0), 1.0)   # CARLA: positive steer turns right
        error = self.target_speed - speed
        throttle = min(max(0.3 * error + 0.3, 0.0), 0.75) if error > 0 else 0.0
        brake = min(max(-0.5 * error, 0.0), 1.0) if error < -1.0 else 0.0
        return VehicleControl(throttle=throttle, steer=steer, brake=brake)


@kernel
def _pursuit_target(route, cur, x, y, lookahead):
    """The route index nearest (x, y) among the 30 from ``cur`` on, and the first index from there whose
    point lies beyond ``lookahead`` (the last one when none does)."""
    n = len(route)
    best, best_d = cur, np.inf
    for i in range(cur, min(cur + 30, n)):
        dx, dy = route[i, 0] - x, route[i, 1] - y
        d = np.sqrt(dx * dx + dy * dy)
        if d < best_d:
            best, best_d = i, d
    for i in range(best, n):
        dx, dy = route[i, 0] - x, route[i, 1] - y
        if np.sqrt(dx * dx + dy * dy) > lookahead:
            return best, i
    return best, n - 1
