"""The PID agent: predicted waypoints -> steer, throttle, brake (mmfn-spec 5, ``control_pid``).

The same law as TransFuser's and MMFN's ``control_pid``; only the gains differ by model family.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from mmfn.experts.pid import PIDController

__all__ = ["AIM_GAINS", "MMFN_GAINS", "TF_GAINS", "PIDGains", "WaypointController", "finish_control"]


@dataclass(frozen=True)
class PIDGains:
    turn: tuple[float, float, float, int]      # K_P, K_I, K_D, window n
    speed: tuple[float, float, float, int]
    max_throttle: float = 0.75
    brake_speed: float = 0.1                   # m/s: desired speeds below it brake
    brake_ratio: float = 1.1                   # v / desired speed above it brakes
    clip_delta: float = 0.25                   # m/s: the speed error the speed PID sees at most
    zero_angle_when_stopped: bool = True       # TF / MMFN: angle 0 below 0.01 m/s (not AIM)


#: MMFN's GlobalConfig, what the MMFN agents actually use (spec 5; e2e.yaml's gains are never read)
MMFN_GAINS = PIDGains(turn=(1.0, 0.65, 0.2, 30), speed=(4.0, 0.4, 0.8, 30))
#: TransFuser cvpr2021 config.py
TF_GAINS = PIDGains(turn=(1.25, 0.75, 0.3, 40), speed=(5.0, 0.5, 1.0, 40))
#: AIM: TransFuser's gains, brake_speed 0.4, no "angle 0 when stopped"
AIM_GAINS = PIDGains(turn=(1.25, 0.75, 0.3, 40), speed=(5.0, 0.5, 1.0, 40), brake_speed=0.4,
                     zero_angle_when_stopped=False)


class WaypointController:
    """``control_pid`` with its two windowed PIDs (state across steps; :meth:`reset` per route)."""

    def __init__(self, gains: PIDGains):
        self.gains = gains
        self.turn = PIDController(*gains.turn)
        self.speed = PIDController(*gains.speed)

    def reset(self) -> None:
        self.turn.reset()
        self.speed.reset()

    def __call__(self, waypoints, speed: float) -> tuple[float, float, bool, dict]:
        """(steer, throttle, brake, details) from (4, 2) waypoints in E_wp (x right, y backward), m/s."""
        g = self.gains
        wp = np.array(waypoints, dtype=np.float64).reshape(-1, 2)
        wp[:, 1] *= -1.0                                           # -> (right, forward)
        v = float(speed)
        desired = 2.0 * float(np.linalg.norm(wp[0] - wp[1]))       # metres per 0.5 s -> m/s
        brake = desired < g.brake_speed or v / desired > g.brake_ratio
        aim = (wp[0] + wp[1]) / 2.0
        angle = math.degrees(math.pi / 2 - math.atan2(aim[1], aim[0])) / 90.0
        if g.zero_angle_when_stopped and v < 0.01:
            angle = 0.0
        steer = float(np.clip(self.turn.step(angle), -1.0, 1.0))
        delta = float(np.clip(desired - v, 0.0, g.clip_delta))
        throttle = float(np.clip(self.speed.step(delta), 0.0, g.max_throttle))
        if brake:
            throttle = 0.0
        return steer, throttle, bool(brake), {"desired_speed": desired, "angle": angle, "aim": aim.tolist()}


def finish_control(steer: float, throttle: float, brake: float) -> tuple[float, float, float]:
    """The agents' last rules: brake < 0.05 -> 0; throttle > brake -> brake 0 (spec 5, 4.6)."""
    brake = float(brake)
    if brake < 0.05:
        brake = 0.0
    if throttle > brake:
        brake = 0.0
    return float(steer), float(throttle), brake
