"""carla.VehicleControl equivalent."""

from __future__ import annotations

import math
from dataclasses import dataclass


@dataclass
class VehicleControl:
    """Throttle and brake in [0, 1], steer in [-1, 1] (positive = right, as CARLA)."""

    throttle: float = 0.0
    steer: float = 0.0
    brake: float = 0.0
    hand_brake: bool = False
    reverse: bool = False
    manual_gear_shift: bool = False
    gear: int = 0

    @classmethod
    def coerce(cls, control):
        """``control`` itself, or a copy of an object with these fields (a real ``carla.VehicleControl``)."""
        names = cls.__dataclass_fields__
        if isinstance(control, cls) or not all(hasattr(control, name) for name in names):
            return control
        return cls(**{name: getattr(control, name) for name in names})

    def is_valid(self) -> bool:
        """True when every value is finite and within CARLA's ranges."""
        vals = (self.throttle, self.steer, self.brake)
        if not all(isinstance(v, (int, float)) and math.isfinite(v) for v in vals):
            return False
        return 0.0 <= self.throttle <= 1.0 and -1.0 <= self.steer <= 1.0 and 0.0 <= self.brake <= 1.0
