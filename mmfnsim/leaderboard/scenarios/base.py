"""Route scenarios: placement (spec 8.1/8.3) is in scenario_matching; triggering (8.4) and the
behaviour interface are here.  Each scenario type is a small :class:`ScenarioBehavior` registered
in :data:`BEHAVIORS` under its JSON name ("Scenario1" ... "Scenario10")."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np

from mmfnsim.geometry.frames import carla_to_internal, carla_yaw_to_internal
from mmfnsim.jit import kernel
from mmfnsim.leaderboard.scenario_matching import MatchedScenario

if TYPE_CHECKING:
    from mmfnsim.leaderboard.dense_route import DenseRoute
    from mmfnsim.map import Town, Waypoint
    from mmfnsim.world.control import VehicleControl
    from mmfnsim.world.snapshot import Snapshot
    from mmfnsim.world.world import World

TRIGGER_DISTANCE = 1.5     # m, SR1 ScenarioTriggerer


@dataclass(frozen=True)
class ScenarioSetup:
    """What a scenario is built from: the live world, the town, the route and its placement."""

    world: World
    town: Town
    route: DenseRoute
    match: MatchedScenario
    ego_id: int
    rng: np.random.Generator
    options: dict = field(default_factory=dict)   # evaluator options, e.g. {"control_loss_noise": True}

    @property
    def trigger(self) -> tuple[float, float, float, float]:
        """The trigger (x, y, z, yaw) in the internal frame."""
        x, y, z, yaw = self.match.event.trigger
        ix, iy, iz = carla_to_internal(x, y, z)
        return float(ix), float(iy), float(iz), float(carla_yaw_to_internal(yaw))

    def trigger_waypoint(self) -> Waypoint:
        """The driving-lane waypoint at the trigger, where every behaviour places its actors from."""
        x, y, _, _ = self.trigger
        return self.town.get_waypoint(x, y)


@dataclass(frozen=True)
class ScenarioTick:
    """One tick as a behaviour sees it (the snapshot before the agent's control)."""

    snapshot: Snapshot
    game_time: float
    route_index: int        # the triggerer's current dense-route index
    odometer: float         # metres the ego has driven since the route started


class ScenarioBehavior:
    """Base behaviour: does nothing and never finishes (the route goes on regardless)."""

    def __init__(self, setup: ScenarioSetup):
        self.s = setup
        self.actors: list[int] = []
        self.destroyed: list[int] = []      # actors it spawned and has destroyed (kept for the record)
        self.outcome: str | None = None     # how it ended when not the SR1 way (a timeout, nothing spawned)

    def setup(self) -> None:
        """At route start: spawn what must exist before the trigger. Raising skips the scenario."""

    def on_trigger(self, tick: ScenarioTick) -> None:
        """The ego reached the trigger."""

    def tick(self, tick: ScenarioTick) -> bool:
        """Each tick once triggered; True when the scenario has finished."""
        return False

    def modify_control(self, control: VehicleControl) -> VehicleControl:
        """A hook for scenarios that alter the ego's control (S1 noise when enabled)."""
        return control

    def destroy_actor(self, aid: int) -> None:
        """Destroy one actor this scenario spawned."""
        self.s.world.destroy(aid)
        if aid in self.actors:
            self.actors.remove(aid)
            self.destroyed.append(aid)

    def cleanup(self) -> None:
        """Destroy every actor this scenario spawned (called once when it finishes or the route ends)."""
        for aid in list(self.actors):
            self.destroy_actor(aid)


BEHAVIORS: dict[str, type[ScenarioBehavior]] = {}


def register(name: str):
    """Class decorator: ``@register("Scenario3")``."""
    def deco(cls):
        BEHAVIORS[name] = cls
        return cls
    return deco


@dataclass
class ActiveScenario:
    match: MatchedScenario
    behavior: ScenarioBehavior | None
    trigger_xyz: np.ndarray
    triggered: bool = False
    finished: bool = False
    skipped: str | None = None      # why its setup failed (LB1 drops such a scenario)

    def meta(self) -> dict:
        x, y, _, yaw = self.match.event.trigger
        out = {"type": self.match.event.scenario_type, "subtype": self.match.subtype,
               "trigger": {"x": float(x), "y": float(y), "yaw": float(yaw)},
               "triggered": self.triggered, "finished": self.finished}
        if self.skipped:
            out["skipped"] = self.skipped
        if self.behavior is not None:
            if self.behavior.outcome:
                out["outcome"] = self.behavior.outcome
            out["actors"] = sorted(self.behavior.destroyed + self.behavior.actors)
        return out


class ScenarioTriggerer:
    """SR1 ScenarioTriggerer: window [cur, cur+5] on the dense route, 1.5 m, each scenario once."""

    def __init__(self, route: DenseRoute, scenarios: list[ActiveScenario]):
        self.route = route
        self.scenarios = [sc for sc in scenarios if sc.skipped is None]
        self._triggers = np.array([sc.trigger_xyz for sc in self.scenarios], float).reshape(-1, 3)
        self._waiting = np.ones(len(self.scenarios), bool)
        self._any_waiting = bool(len(self.scenarios))
        self.cur = 0

    def update(self, ego_xyz: np.ndarray) -> list[ActiveScenario]:
        """Advance the window; the scenarios that fire at this tick."""
        pos = self.route.positions
        self.cur = _nearest_ahead(pos, self.cur, min(self.cur + 6, len(pos)), np.asarray(ego_xyz, float))
        if not self._any_waiting:
            return []
        fired = []
        for k in _near_triggers(self._triggers, self._waiting, pos[self.cur], TRIGGER_DISTANCE):
            self._waiting[k] = False
            self.scenarios[k].triggered = True
            fired.append(self.scenarios[k])
        self._any_waiting = bool(self._waiting.any())
        return fired


@kernel
def _nearest_ahead(pos, lo, hi, xyz):
    """The index of [lo, hi) whose point is nearest ``xyz`` (3D; the first on ties)."""
    best, best_d = lo, np.inf
    for i in range(lo, hi):
        dx, dy, dz = pos[i, 0] - xyz[0], pos[i, 1] - xyz[1], pos[i, 2] - xyz[2]
        d = np.sqrt(dx * dx + dy * dy + dz * dz)
        if d < best_d:
            best, best_d = i, d
    return best


@kernel
def _near_triggers(triggers, waiting, xyz, radius):
    """Indices of the waiting triggers closer than ``radius`` to ``xyz`` (3D)."""
    out = []
    for k in range(len(triggers)):
        dx, dy, dz = triggers[k, 0] - xyz[0], triggers[k, 1] - xyz[1], triggers[k, 2] - xyz[2]
        if waiting[k] and np.sqrt(dx * dx + dy * dy + dz * dz) < radius:
            out.append(k)
    return np.array(out, np.int64)
