"""``mmfnsim/LeaderboardRoute-v0``: one leaderboard route per episode, stepped through the evaluator's core.

Each episode is a :class:`~mmfnsim.leaderboard.route_runner.RouteEpisode`, the stepping core that
``mmfn-eval`` drives too: the same World seed, traffic, scenarios and criteria, so an episode driven
with an agent's controls gives that agent's ``mmfn-eval`` record bit for bit (``info["record"]`` at
the end).  ``reset`` observes the first tick; ``step(action)`` applies the action's control, ticks,
observes and judges the next tick.

Reward per step, in metres: route progress minus the leaderboard's penalties (docs/gym.md)::

    r = d_progress - d_off_lane - L * sum(1 - p_k for each new infraction k)

with ``L`` the dense route length, ``p_k`` the penalty coefficient of ``statistics.PENALTY`` (1.0 for
the route-ending infractions) and ``d_off_lane`` the route metres newly driven outside the route's
lanes (the outside-lanes factor).  The return is the first-order expansion of DS * L / 100.
"""

from __future__ import annotations

import gymnasium as gym
import numpy as np

from mmfnsim.envs.adapters import ActionAdapter, BevObservation, ObservationAdapter, lookup
from mmfnsim.errors import MmfnError
from mmfnsim.leaderboard.agent import AutonomousAgent, PrivilegedAccess, load_agent_class
from mmfnsim.leaderboard.criteria import ROUTE_COMPLETED
from mmfnsim.leaderboard.criteria.base import route_arrays
from mmfnsim.leaderboard.evaluator import default_scenarios, load_scenarios
from mmfnsim.leaderboard.route_file import parse_routes
from mmfnsim.leaderboard.route_runner import RouteEpisode, RouteRun, RunOptions, plan_for_agent
from mmfnsim.leaderboard.statistics import (
    INFRACTION_KEYS,
    OUTSIDE_LANES,
    PENALTY,
    Infraction,
    outside_lanes_message,
    route_scores,
)
from mmfnsim.map import Town
from mmfnsim.map.town import resolve_town_path

__all__ = ["LeaderboardRouteEnv", "TERMINATING", "TRUNCATING"]

#: ``ended_by`` reasons that terminate the episode; the others (timeout, blocked) truncate it
TERMINATING = (ROUTE_COMPLETED, "route_dev")
TRUNCATING = ("route_timeout", "vehicle_blocked")
AUTO = "auto"


class LeaderboardRouteEnv(gym.Env):
    """One leaderboard route per episode (see the module docstring and docs/gym.md).

    ``routes``: a route XML file; ``route_id``: one of its ids, or None to draw one with the reset
    seed; ``obs`` / ``action``: a registered name (``"state"``, ``"bev"``, ``"mmfn"`` / ``"box"``,
    ``"waypoints"``) or an adapter instance; ``expert``: None, a registered name (``"mmfn"``,
    ``"auto"``) or a leaderboard agent class, whose control for each observation goes into
    ``info["expert_action"]``; ``scenarios``: a scenario JSON file or folder, None for none, or
    ``"auto"`` for what ``mmfn-eval`` takes (the shipped ``scenarios/``).
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 20}

    def __init__(self, routes: str, route_id: str | None = None, obs: str | ObservationAdapter = "state",
                 action: str | ActionAdapter = "box", expert: str | type[AutonomousAgent] | None = None,
                 expert_config: str = "", scenarios: str | None = AUTO, traffic: bool = True,
                 scenario_choice: str = "highest", maps_dir: str | None = None, render_mode: str | None = None):
        self.routes = parse_routes(routes)
        if not self.routes:
            raise MmfnError("the route file has no routes", file=routes)
        if route_id is not None and str(route_id) not in {r.id for r in self.routes}:
            raise MmfnError(f"no route with id {route_id!r} (ids: {', '.join(r.id for r in self.routes)})",
                            file=routes)
        if render_mode not in (None, "rgb_array"):
            raise MmfnError(f"unknown render_mode {render_mode!r} (choose from rgb_array)")
        if scenario_choice not in ("highest", "random"):
            raise MmfnError(f"unknown scenario_choice {scenario_choice!r} (choose from highest, random)")
        self.route_id = None if route_id is None else str(route_id)
        self.render_mode = render_mode
        self.obs_adapter = lookup("obs", obs)() if isinstance(obs, str) else obs
        self.action_adapter = lookup("action", action)() if isinstance(action, str) else action
        if not isinstance(self.obs_adapter, ObservationAdapter) or not isinstance(self.action_adapter, ActionAdapter):
            raise MmfnError(f"obs and action must be names or adapter instances, got {obs!r} and {action!r}")
        if isinstance(expert, str):
            found = lookup("expert", expert)
            expert = found if isinstance(found, type) else load_agent_class(expert, {expert: found})
        self.expert_class, self.expert_config = expert, expert_config
        scenario_path = default_scenarios(routes) if scenarios == AUTO else scenarios
        self._scenarios = load_scenarios(scenario_path)
        self._options = {"traffic": traffic, "scenario_choice": scenario_choice}
        self._maps_dir = maps_dir
        self._town_paths: dict[str, str] = {}
        self.episode: RouteEpisode | None = None
        self.route_length = 0.0
        self.expert: AutonomousAgent | None = None
        self.record: dict | None = None            # the finished route's leaderboard record
        self._viewer = BevObservation() if render_mode == "rgb_array" else None
        self.observation_space = self.obs_adapter.space(self)
        self.action_space = self.action_adapter.space(self)

    # -- episode ---------------------------------------------------------------------------------
    def reset(self, *, seed: int | None = None, options: dict | None = None):
        super().reset(seed=seed)
        self._close_expert()
        if self.route_id is None:
            position = int(self.np_random.integers(len(self.routes)))
        else:
            position = next(i for i, r in enumerate(self.routes) if r.id == self.route_id)
        route = self.routes[position]
        run_seed = seed if seed is not None else int(self.np_random.integers(2**31))
        if route.town not in self._town_paths:
            self._town_paths[route.town] = str(resolve_town_path(route.town, self._maps_dir))
        path = self._town_paths[route.town]
        run = RouteRun(position, 0, route, path, tuple(self._scenarios.get(route.town, ())),
                       RunOptions(seed=run_seed, **self._options))
        self.episode = episode = RouteEpisode(run, Town.shared(path))
        self.record = None
        self.route_length = float(route_arrays(episode.dense).total)    # L: metres of the dense route
        self._progress = 0.0
        self._off_lane = 0.0
        self._events = 0
        if self.expert_class is not None:
            self.expert = self.expert_class(self.expert_config)
            self.expert._privileged = PrivilegedAccess(episode.world, episode.town, episode.ego_id, episode.dense)
            self.expert.set_global_plan(*plan_for_agent(episode.dense, episode.town))
        for adapter in (self.obs_adapter, self.action_adapter, self._viewer):
            if adapter is not None:
                adapter.reset(self)
        episode.start()
        episode.observe()
        episode.judge()
        self._reward()
        return self.obs_adapter.observe(self), self._info()

    def step(self, action):
        episode = self.episode
        if episode is None or self.record is not None:
            raise MmfnError("the episode has ended (or never started): call reset() first")
        episode.advance(self.action_adapter.control(action, self))
        episode.observe()
        ended = episode.judge()
        reward = self._reward()
        obs = self.obs_adapter.observe(self)
        reasons = episode.criteria.ended_by
        terminated = any(r in TERMINATING for r in reasons)
        truncated = not terminated and any(r in TRUNCATING for r in reasons)
        if ended:
            self.record = episode.finish().to_dict()
            self._close_expert()
        return obs, reward, terminated, truncated, self._info()

    def _reward(self) -> float:
        """Metres of new progress, less new off-lane metres and ``L * (1 - p)`` per new infraction."""
        criteria = self.episode.criteria
        progress = criteria.route_completion / 100.0 * self.route_length
        off_lane = float(criteria.outside_lanes.wrong_distance)
        events = [e for e in criteria.events() if e.key != OUTSIDE_LANES]
        new = events[self._events:]
        reward = (progress - self._progress) - (off_lane - self._off_lane)
        reward -= self.route_length * sum(1.0 - PENALTY.get(e.key, 1.0) for e in new)
        self._progress, self._off_lane, self._events = progress, off_lane, len(events)
        return float(reward)

    def _info(self) -> dict:
        """The running leaderboard record, then the final ``record`` or the expert's action for this tick."""
        episode = self.episode
        criteria = episode.criteria
        events = criteria.events()
        if self.record is None:             # the outside-lanes event of the route so far, as terminate() gives it
            outside = criteria.outside_lanes
            if outside.wrong_distance > 0:
                pct = outside.wrong_distance / outside.total_distance * 100
                events.append(Infraction(OUTSIDE_LANES, outside_lanes_message(outside.wrong_distance, pct), pct))
        scores = route_scores(criteria.route_completion, events)
        counts = dict.fromkeys(INFRACTION_KEYS, 0)
        for e in events:
            counts[e.key] += 1
        info = {"route_id": episode.cfg.route.id, "town": episode.cfg.route.town, "seed": episode.cfg.options.seed,
                "game_time": episode.game_time, "rc": scores["score_route"], "penalty": scores["score_penalty"],
                "ds": scores["score_composed"], "infractions": counts, "ended_by": list(criteria.ended_by)}
        if self.record is not None:
            info["record"] = self.record
        elif self.expert is not None:
            info["expert_action"] = self._expert_action()
        return info

    def _expert_action(self) -> np.ndarray:
        """The expert's control for this tick's observation, (steer, throttle, brake) float32; it reads the
        World through its privileged access, so it gets no sensor data."""
        control = self.expert.run_step({}, self.episode.game_time)
        return np.array([control.steer, control.throttle, control.brake], np.float32)

    def _close_expert(self) -> None:
        if self.expert is not None:
            self.expert.destroy()
            self.expert._privileged = None
            self.expert = None

    # -- gymnasium -------------------------------------------------------------------------------
    def render(self):
        """A top-down picture of the current tick (``render_mode="rgb_array"``)."""
        if self._viewer is None or self.episode is None:
            return None
        return self._viewer.observe(self)

    def close(self) -> None:
        self._close_expert()
        self.episode = None
