"""Vehicle dynamics: a kinematic bicycle model with a CARLA-like longitudinal model.

Controls follow ``carla.VehicleControl``: throttle / brake in [0, 1], steer in [-1, 1] with positive
= turn right (so a positive steer gives a negative, clockwise, yaw rate in the internal frame),
``hand_brake`` and ``reverse``.  Every function is vectorised over K vehicles.

Parameters (``VehicleParams``; defaults describe CARLA's ``vehicle.lincoln.mkz2017``):

=================== ======== ===================================================================
parameter            value    source
=================== ======== ===================================================================
wheelbase            2.85 m   Lincoln MKZ 2017 spec sheet, 112.2 in (Apollo's MKZ calibration
                              file uses 2.8448 m)
max_steer_deg        70 deg   CARLA ``WheelPhysicsControl.max_steer_angle`` of the front wheels
steering_curve       see code CARLA's default ``VehiclePhysicsControl.steering_curve``
                              (km/h -> factor: 0->1.0, 20->0.9, 60->0.8, 120->0.7)
mass                 1696 kg  CARLA ``get_physics_control().mass`` of the MKZ 2017
drag_coefficient     0.3      CARLA ``get_physics_control().drag_coefficient`` of the MKZ 2017
frontal_area         2.2 m^2  estimate (1.6 m height x 1.86 m width x 0.74 fill)
max_power            183 kW   MKZ 2017 2.0 L EcoBoost, 245 hp
max_drive_accel      3.8 m/s2 traction / first-gear limit: MKZ 0-60 mph in about 7 s
rolling_resistance   0.015    typical passenger-car tyre on asphalt
engine_brake_decel   0.5 m/s2 coast-down with CARLA's damping_rate_zero_throttle_clutch_engaged
brake_decel          8.0 m/s2 full braking, about 0.8 g (MKZ 60-0 mph in about 37 m)
hand_brake_decel     4.0 m/s2 rear axle only, about half the full braking
top_speed            58 m/s   MKZ 2017 governed top speed, about 130 mph
reverse_top_speed    8.0 m/s  estimate of CARLA's reverse gear
mu_lateral           1.0      lateral friction limit (g); CARLA tyre friction 3.5 grips hard
steer_rise/fall      2.5/5 /s UE4 UWheeledVehicleMovementComponent ``SteeringInputRate`` defaults
throttle_rise/fall   6/10 /s  UE4 ``ThrottleInputRate`` defaults
brake_rise/fall      6/10 /s  UE4 ``BrakeInputRate`` defaults
=================== ======== ===================================================================
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from mmfnsim.jit import interp, kernel, maximum, minimum

GRAVITY = 9.81
AIR_DENSITY = 1.225


@dataclass(frozen=True)
class VehicleParams:
    """Physical parameters of one vehicle model (defaults: CARLA Lincoln MKZ 2017, see module doc)."""

    wheelbase: float = 2.85
    rear_axle_offset: float = 1.425          # reference point (box centre) to rear axle
    max_steer_deg: float = 70.0
    steering_curve: tuple[tuple[float, float], ...] = ((0.0, 1.0), (20.0, 0.9), (60.0, 0.8), (120.0, 0.7))
    mass: float = 1696.0
    drag_coefficient: float = 0.3
    frontal_area: float = 2.2
    max_power: float = 183_000.0
    max_drive_accel: float = 3.8
    rolling_resistance: float = 0.015
    engine_brake_decel: float = 0.5
    brake_decel: float = 8.0
    hand_brake_decel: float = 4.0
    top_speed: float = 58.0
    reverse_top_speed: float = 8.0
    mu_lateral: float = 1.0
    steer_rate: tuple[float, float] = (2.5, 5.0)       # (rise, fall) per second
    throttle_rate: tuple[float, float] = (6.0, 10.0)
    brake_rate: tuple[float, float] = (6.0, 10.0)
    extra: dict = field(default_factory=dict, compare=False)

    @classmethod
    def for_blueprint(cls, bp) -> VehicleParams:
        """Scale the MKZ parameters to another blueprint's size and mass."""
        if bp.type_id == "vehicle.lincoln.mkz2017":
            return cls()
        wb = bp.wheelbase
        two = bp.number_of_wheels == 2
        power = 183_000.0 * bp.mass / 1696.0
        if bp.category == "bicycle":
            power, top = 400.0, 9.0
        elif bp.category == "motorcycle":
            power, top = 60_000.0, 50.0
        else:
            top = 50.0
        return cls(wheelbase=wb, rear_axle_offset=wb / 2.0, max_steer_deg=45.0 if two else 70.0,
                   mass=bp.mass, frontal_area=0.6 if two else 2.2 * (bp.width * bp.height) / (2.13 * 1.51),
                   max_power=power, max_drive_accel=2.0 if bp.category == "bicycle" else 3.8, top_speed=top,
                   drag_coefficient=0.9 if two else 0.3)


@dataclass
class ParamArrays:
    """``VehicleParams`` of K vehicles as column arrays (built once per set of vehicles)."""

    wheelbase: np.ndarray
    rear_axle_offset: np.ndarray
    max_steer: np.ndarray       # radians
    curve_x: np.ndarray         # (C,) km/h, shared steering curve
    curve_y: np.ndarray
    mass: np.ndarray
    drag_k: np.ndarray          # 0.5 rho Cd A / m
    max_power: np.ndarray
    max_drive_accel: np.ndarray
    roll_decel: np.ndarray
    engine_brake_decel: np.ndarray
    brake_decel: np.ndarray
    hand_brake_decel: np.ndarray
    top_speed: np.ndarray
    reverse_top_speed: np.ndarray
    mu_lateral: np.ndarray
    steer_rate: np.ndarray      # (K, 2)
    throttle_rate: np.ndarray
    brake_rate: np.ndarray

    TABLE = ("wheelbase", "rear_axle_offset", "max_steer", "mass", "drag_k", "max_power", "max_drive_accel",
             "roll_decel", "engine_brake_decel", "brake_decel", "hand_brake_decel", "top_speed", "reverse_top_speed",
             "mu_lateral")

    def __post_init__(self):
        # the per-vehicle columns as one (K, 14) table and the (rise, fall) rates as one (K, 6), for the kernel
        self.table = np.array([getattr(self, name) for name in self.TABLE], float).reshape(14, -1).T.copy()
        self.rates = np.concatenate([self.steer_rate, self.throttle_rate, self.brake_rate], axis=1)

    @classmethod
    def stack(cls, params: list[VehicleParams]) -> ParamArrays:
        def col(name):
            return np.array([getattr(p, name) for p in params], dtype=float)

        curve = np.array(params[0].steering_curve if params else VehicleParams().steering_curve, float)
        return cls(
            wheelbase=col("wheelbase"), rear_axle_offset=col("rear_axle_offset"),
            max_steer=np.radians(col("max_steer_deg")), curve_x=curve[:, 0], curve_y=curve[:, 1],
            mass=col("mass"),
            drag_k=0.5 * AIR_DENSITY * col("drag_coefficient") * col("frontal_area") / col("mass"),
            max_power=col("max_power"), max_drive_accel=col("max_drive_accel"),
            roll_decel=col("rolling_resistance") * GRAVITY, engine_brake_decel=col("engine_brake_decel"),
            brake_decel=col("brake_decel"), hand_brake_decel=col("hand_brake_decel"),
            top_speed=col("top_speed"), reverse_top_speed=col("reverse_top_speed"),
            mu_lateral=col("mu_lateral"),
            steer_rate=np.array([p.steer_rate for p in params], float).reshape(-1, 2),
            throttle_rate=np.array([p.throttle_rate for p in params], float).reshape(-1, 2),
            brake_rate=np.array([p.brake_rate for p in params], float).reshape(-1, 2),
        )


@dataclass
class BicycleState:
    """State of K controlled vehicles: reference point = bounding-box centre on the ground."""

    x: np.ndarray
    y: np.ndarray
    yaw: np.ndarray
    v: np.ndarray               # signed longitudinal speed (m/s, + forward)
    v_lat: np.ndarray           # lateral speed (m/s, + left), non-zero only after impacts
    yaw_rate: np.ndarray
    steer: np.ndarray           # rate-limited steer input actually applied, [-1, 1]
    throttle: np.ndarray
    brake: np.ndarray
    beta: np.ndarray            # kinematic slip angle of the reference point this tick

    @classmethod
    def zeros(cls, k: int) -> BicycleState:
        z = np.zeros(k)
        return cls(*(z.copy() for _ in range(10)))


def step_bicycle(s: BicycleState, throttle, steer, brake, hand_brake, reverse, p: ParamArrays,
                 dt: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Advance the speed and heading rate of K vehicles by ``dt`` (positions are left to the physics).

    Returns (velocity_x, velocity_y, yaw_rate) that the physics step should apply this tick; the
    state's ``v``, ``v_lat``, ``steer``, ``throttle``, ``brake``, ``yaw_rate`` and ``beta`` are updated.
    """
    out = _bicycle(s.yaw, s.v, s.v_lat, s.steer, s.throttle, s.brake, np.asarray(throttle, float),
                   np.asarray(steer, float), np.asarray(brake, float), np.asarray(hand_brake, bool),
                   np.asarray(reverse, bool), p.table, p.rates, p.curve_x, p.curve_y, float(dt))
    s.v, s.v_lat, s.steer, s.throttle, s.brake, s.yaw_rate, s.beta, vx, vy = out
    return vx, vy, s.yaw_rate


@kernel
def _rate_limit(current, target, rise, fall, dt):
    """Move ``current`` toward ``target`` at the rise rate (away from 0) or the fall rate (toward 0), per second."""
    rising = abs(target) > abs(current) and np.sign(target) * np.sign(current) >= 0
    step = (rise if rising else fall) * dt
    return current + minimum(maximum(target - current, -step), step)


@kernel
def _bicycle(yaw, v, v_lat, steer_s, throttle_s, brake_s, throttle, steer, brake, hand_brake, reverse, table,
             rates, curve_x, curve_y, dt):
    """:func:`step_bicycle` per vehicle: rate-limited inputs, drive and resistances, the bicycle's yaw rate
    within the friction circle, and the velocity over the tick."""
    k = len(v)
    out = np.empty((9, k))
    for r in range(k):
        wheelbase, rear_axle_offset, max_steer, mass, drag_k = table[r, 0], table[r, 1], table[r, 2], table[r, 3], \
            table[r, 4]
        max_power, max_drive_accel, roll_decel, engine_brake_decel = table[r, 5], table[r, 6], table[r, 7], \
            table[r, 8]
        brake_decel, hand_brake_decel, top_speed, reverse_top_speed, mu_lateral = table[r, 9], table[r, 10], \
            table[r, 11], table[r, 12], table[r, 13]
        st = _rate_limit(steer_s[r], steer[r], rates[r, 0], rates[r, 1], dt)
        th = _rate_limit(throttle_s[r], throttle[r], rates[r, 2], rates[r, 3], dt)
        br = _rate_limit(brake_s[r], brake[r], rates[r, 4], rates[r, 5], dt)
        direction = -1.0 if reverse[r] else 1.0
        speed = abs(v[r])
        power_limited = max_power / (mass * maximum(speed, 1.0))
        drive = th * minimum(max_drive_accel, power_limited) * direction
        top = reverse_top_speed if reverse[r] else top_speed
        if v[r] * direction >= top:                 # no drive beyond the top speed in the driven direction
            drive = 0.0
        resist = (roll_decel + drag_k * v[r] * v[r] + engine_brake_decel * (1.0 - th) + br * brake_decel
                  + (hand_brake_decel if hand_brake[r] else 0.0))
        v_drive = v[r] + drive * dt
        # resistances act toward zero speed and never reverse the motion on their own
        v_new = np.sign(v_drive) * maximum(abs(v_drive) - resist * dt, 0.0)
        # lateral slide left over from impacts decays with tyre friction
        lat = np.sign(v_lat[r]) * maximum(abs(v_lat[r]) - mu_lateral * GRAVITY * dt, 0.0)
        factor = interp(abs(v_new) * 3.6, curve_x, curve_y)
        tan_d = np.tan(-st * max_steer * factor)     # positive steer = right = clockwise
        beta = np.arctan(rear_axle_offset / wheelbase * tan_d)
        yaw_rate = v_new * np.cos(beta) * tan_d / wheelbase
        # friction circle: lateral acceleration v * r limited to mu g (understeer)
        a_lat_max = mu_lateral * GRAVITY
        a_lat = abs(v_new * yaw_rate)
        scale = a_lat_max / maximum(a_lat, 1e-9) if a_lat > a_lat_max else 1.0
        yaw_rate = yaw_rate * scale
        beta = beta * scale
        heading = yaw[r] + 0.5 * yaw_rate * dt + beta      # direction of travel over this tick
        c, sn = np.cos(heading), np.sin(heading)
        out[:, r] = (v_new, lat, st, th, br, yaw_rate, beta, v_new * c - lat * sn, v_new * sn + lat * c)
    return out


def absorb_physics(s: BicycleState, x, y, yaw, vx, vy, dt: float) -> None:
    """Take back the post-step pose and velocity: split it into speed along / across the travel direction."""
    s.x, s.y = np.asarray(x, float), np.asarray(y, float)
    s.yaw, s.v, s.v_lat = _absorb(np.asarray(yaw, float), np.asarray(vx, float), np.asarray(vy, float), s.yaw_rate,
                                  s.beta, dt)


@kernel
def _absorb(yaw, vx, vy, yaw_rate, beta, dt):
    out = np.empty((3, len(yaw)))          # rows: wrapped yaw, v, v_lat
    for r in range(len(yaw)):
        out[0, r] = np.mod(yaw[r] + np.pi, 2 * np.pi) - np.pi
        heading = out[0, r] - 0.5 * yaw_rate[r] * dt + beta[r]
        c, sn = np.cos(heading), np.sin(heading)
        out[1, r] = vx[r] * c + vy[r] * sn
        lat = -vx[r] * sn + vy[r] * c
        out[2, r] = 0.0 if abs(lat) < 1e-9 else lat
    return out


def integrate_free(s: BicycleState, vx, vy, yaw_rate, dt: float) -> None:
    """Move K vehicles with the given velocities when no physics engine is in the loop."""
    s.x = s.x + vx * dt
    s.y = s.y + vy * dt
    s.yaw = np.mod(s.yaw + yaw_rate * dt + np.pi, 2 * np.pi) - np.pi
