"""Scenario1 ControlLoss (spec 8.5 S1; SR1 ``control_loss.py``).

Three ``static.prop.dirtdebris01`` (no collision) at advance(trigger, 12 / 46 / 72 m).  Once
triggered: wait until the ego is within 2 m of debris 1 or has driven 30 m; then the "jitter"
sequence, gated by the ego coming within 2 m of debris 2 and then 3, aborted when the ego is within
10 m of the next intersection; then 30 m more and the scenario ends.

LB1 computes a steer / throttle noise but never applies it (spec 8.5 "Important").  With the
evaluator option ``control_loss_noise`` (``mmfn-eval --control-loss-noise``) the noise of the later
scenario_runner (leaderboard-2.0 branch, "fixed control loss noise") is applied to the ego's control:
while the ego is within 2 m of debris k (each debris once, in order), every tick
``throttle += N(+-0.03, 0.01)`` and ``steer += N(+-0.055, 0.015)``, the sign of each mean drawn per
debris, results clipped to [0, 1] / [-1, 1], and never after the ego has driven 110 m.  All draws come
from the scenario's Generator.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from mmfnsim.leaderboard.scenarios.base import ScenarioBehavior, ScenarioTick, register
from mmfnsim.leaderboard.scenarios.paths import advance, first_junction_waypoint
from mmfnsim.world.control import VehicleControl

DEBRIS = "static.prop.dirtdebris01"
DEBRIS_DISTANCES = (12.0, 46.0, 72.0)     # SR1 [14, 48, 74] minus 2
TRIGGER_DISTANCE = 2.0
START_DRIVE = 30.0
END_DRIVE = 30.0
ABORT_INTERSECTION = 10.0
# the leaderboard-2.0 scenario_runner's ControlLoss noise
THROTTLE_MEAN, THROTTLE_STD = 0.03, 0.01
STEER_MEAN, STEER_STD = 0.055, 0.015
NOISE_END_DRIVE = 110.0


@register("Scenario1")
class ControlLoss(ScenarioBehavior):
    def setup(self) -> None:
        s = self.s
        ref = s.trigger_waypoint()
        self.debris: list[np.ndarray] = []
        for d in DEBRIS_DISTANCES:
            wp, _ = advance(ref, d)
            self.debris.append(np.array([wp.x, wp.y, wp.z]))
            self.actors.append(s.world.spawn_prop(DEBRIS, wp.x, wp.y, 0.0, z=wp.z))
        self.noise = bool(s.options.get("control_loss_noise", False))
        signs = s.rng.choice([-1.0, 1.0], size=(3, 2))
        self._means = [(THROTTLE_MEAN * a, STEER_MEAN * b) for a, b in signs]
        self.phase = "idle"
        self.noise_log: list[tuple[float, float]] = []   # (throttle, steer) noise actually added
        self._noise_k = 0
        self._noise_on = False
        self._odo = 0.0

    def on_trigger(self, tick: ScenarioTick) -> None:
        snap = tick.snapshot
        row = snap.index_of(self.s.ego_id)
        ego_wp = self.s.town.get_waypoint(float(snap.position[row, 0]), float(snap.position[row, 1]))
        junction = first_junction_waypoint(ego_wp)
        self.abort_at = None if junction is None else np.array([junction.x, junction.y, junction.z])
        self.phase = "start"
        self.odo0 = tick.odometer

    def _near(self, ego: np.ndarray, k: int) -> bool:
        return float(np.linalg.norm(ego - self.debris[k])) < TRIGGER_DISTANCE

    def tick(self, tick: ScenarioTick) -> bool:
        snap = tick.snapshot
        ego = snap.position[snap.index_of(self.s.ego_id)]
        self._odo = tick.odometer - self.odo0
        if self.phase == "start" and (self._near(ego, 0) or tick.odometer - self.odo0 > START_DRIVE):
            self.phase = "jitter2"
        if self.phase.startswith("jitter"):
            if self.abort_at is not None and float(np.linalg.norm(ego - self.abort_at)) < ABORT_INTERSECTION:
                self.phase = "end"
            elif self.phase == "jitter2" and self._near(ego, 1):
                self.phase = "jitter3"
            if self.phase == "jitter3" and self._near(ego, 2):
                self.phase = "end"
            if self.phase == "end":
                self.end0 = tick.odometer
        return self.phase == "end" and tick.odometer - self.end0 > END_DRIVE

    def modify_control(self, control: VehicleControl) -> VehicleControl:
        if not self.noise or self._noise_k >= len(self.debris) or self._odo > NOISE_END_DRIVE:
            return control
        snap = self.s.world.snapshot()
        ego = snap.position[snap.index_of(self.s.ego_id)]
        near = self._near(ego, self._noise_k)
        if not self._noise_on:
            if not near:
                return control
            self._noise_on = True
        elif not near:
            self._noise_on = False
            self._noise_k += 1
            return control
        t_mean, s_mean = self._means[self._noise_k]
        dt = float(self.s.rng.normal(t_mean, THROTTLE_STD))
        ds = float(self.s.rng.normal(s_mean, STEER_STD))
        self.noise_log.append((dt, ds))
        throttle = min(max(control.throttle + dt, 0.0), 1.0)
        steer = min(max(control.steer + ds, -1.0), 1.0)
        return dataclasses.replace(control, throttle=throttle, steer=steer)

