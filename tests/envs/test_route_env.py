"""mmfnsim/LeaderboardRoute-v0: gymnasium's checks, determinism, vector envs, the evaluator's records, rewards."""

from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest

gym = pytest.importorskip("gymnasium")

from gymnasium.utils.env_checker import check_env  # noqa: E402

import mmfnsim.envs  # noqa: E402,F401  (registers the env id)
from mmfnsim.envs import ENV_ID, LeaderboardRouteEnv  # noqa: E402
from mmfnsim.errors import MmfnError  # noqa: E402
from mmfnsim.leaderboard.agent import AutonomousAgent  # noqa: E402
from mmfnsim.leaderboard.evaluator import load_scenarios  # noqa: E402
from mmfnsim.leaderboard.route_file import parse_routes  # noqa: E402
from mmfnsim.leaderboard.route_runner import RouteRun, RunOptions  # noqa: E402
from mmfnsim.leaderboard.statistics import PENALTY  # noqa: E402
from mmfnsim.world.control import VehicleControl  # noqa: E402
from tests.conftest import REPO_ROOT  # noqa: E402

TINY = str(REPO_ROOT / "routes" / "training" / "routes_meadowvale_tiny.xml")
QUIET = {"traffic": False, "scenarios": None}
THROTTLE = np.array([0.0, 0.6, 0.0], np.float32)


def make(**kw) -> LeaderboardRouteEnv:
    return gym.make(ENV_ID, routes=kw.pop("routes", TINY), route_id=kw.pop("route_id", "1"), **kw).unwrapped


@pytest.mark.parametrize("obs, action", [("state", "box"), ("bev", "box"), ("mmfn", "waypoints")])
def test_check_env_passes(obs, action):
    env = make(obs=obs, action=action, **QUIET)
    check_env(env, skip_render_check=True)
    obs0, _ = env.reset(seed=1)
    assert env.observation_space.contains(obs0)


def test_make_with_the_module_prefix_and_render():
    env = gym.make("mmfnsim.envs:mmfnsim/LeaderboardRoute-v0", routes=TINY, route_id="1", render_mode="rgb_array",
                   **QUIET)
    env.reset(seed=0)
    picture = env.render()
    assert picture.shape == (128, 128, 3) and picture.dtype == np.uint8 and picture.max() > 0


def _rollout(env, seed, steps, actions):
    obs, info = env.reset(seed=seed)
    out = [(obs, 0.0, info["rc"])]
    for a in actions[:steps]:
        obs, reward, terminated, truncated, info = env.step(a)
        out.append((obs, reward, info["rc"]))
        if terminated or truncated:
            break
    return out


def test_reset_seed_determines_the_episode():
    actions = np.random.default_rng(0).uniform([-0.2, 0.3, 0.0], [0.2, 0.8, 0.1], (60, 3)).astype(np.float32)
    runs = [_rollout(make(route_id=None, obs="state"), seed, 60, actions) for seed in (4, 4, 5)]
    a, b, c = runs
    assert len(a) == len(b) == 61
    for (oa, ra, _), (ob, rb, _) in zip(a, b):
        assert np.array_equal(oa, ob) and ra == rb
    assert any(not np.array_equal(oa, oc) for (oa, _, _), (oc, _, _) in zip(a, c))
    assert sum(r for _, r, _ in a) > 0                     # throttle along the route: progress pays


def test_route_id_is_drawn_with_the_seed():
    env = make(route_id=None, **QUIET)
    drawn = {seed: env.reset(seed=seed)[1]["route_id"] for seed in range(6)}
    assert len(set(drawn.values())) > 1
    assert all(env.reset(seed=seed)[1]["route_id"] == rid for seed, rid in drawn.items())


def test_async_vector_env_with_two_envs():
    fns = [lambda: gym.make("mmfnsim.envs:" + ENV_ID, routes=TINY, route_id="1", **QUIET)] * 2
    envs = gym.vector.AsyncVectorEnv(fns, context="spawn")
    try:
        obs, _ = envs.reset(seed=[7, 8])
        total = np.zeros(2)
        for _ in range(40):
            obs, reward, terminated, truncated, info = envs.step(np.stack([THROTTLE, np.zeros(3, np.float32)]))
            total += reward
        assert obs.shape == (2, 113) and not terminated.any() and not truncated.any()
    finally:
        envs.close()
    single = _rollout(make(**QUIET), 7, 40, [THROTTLE] * 40)
    assert np.array_equal(obs[0], single[-1][0])           # the worker's episode is the in-process one
    assert total[0] > 0 and total[1] == 0                   # standing still makes no progress


class _Replay(AutonomousAgent):
    """Plays back controls recorded from the env, then stands."""

    controls: list = []

    def setup(self, path_to_conf_file):
        self.n = 0

    def run_step(self, input_data, timestamp):
        self.n += 1
        return self.controls[self.n - 1] if self.n <= len(self.controls) else VehicleControl()


def test_episode_gives_the_evaluators_record_and_expert_actions():
    """Traffic and scenarios on: the env driven by the MMFN expert's info actions completes the route,
    and the evaluator replaying those controls writes the record the env ends with, bit for bit."""
    env = make(obs="state", expert="mmfn")
    obs, info = env.reset(seed=3)
    controls, ds, rewards = [], [], []
    terminated = truncated = False
    while not (terminated or truncated):
        action = info["expert_action"]
        assert env.action_space.contains(action)
        controls.append(env.action_adapter.control(action, env))
        obs, reward, terminated, truncated, info = env.step(action)
        rewards.append(reward)
        ds.append(info["ds"])
    record = info["record"]
    assert terminated and not truncated and record["status"] == "Completed"
    assert "expert_action" not in info and info["ended_by"] == ["route_completed"]
    assert info["ds"] == record["scores"]["score_composed"]
    route = next(r for r in parse_routes(TINY) if r.id == "1")
    scenarios = tuple(load_scenarios(str(REPO_ROOT / "scenarios"))[route.town])
    run = RouteRun(1, 0, route, str(env.episode.town.path), scenarios, RunOptions(seed=3))
    _Replay.controls = controls
    evaluated, _ = run.run(_Replay)
    ours, theirs = dict(record), evaluated.to_dict()
    for r in (ours, theirs):
        r["meta"] = {k: v for k, v in r["meta"].items() if k != "duration_system"}
    assert ours == theirs
    assert ours["meta"]["scenarios"]                        # the route has a scenario attached
    length = env.route_length
    infractions = sum(1 - PENALTY.get(k, 1.0) for k, msgs in record["infractions"].items() for _ in msgs)
    assert sum(rewards) == pytest.approx(length * (1 - infractions), abs=1e-6)


def test_collision_penalty_is_the_leaderboard_coefficient_times_the_route_length():
    env = make(obs="state", **QUIET)
    env.reset(seed=0)
    ahead = env.episode.dense.waypoints[25]
    env.episode.world.spawn_prop("vehicle.audi.tt", ahead.x, ahead.y, ahead.yaw, parked=True)
    for _ in range(300):
        obs, reward, terminated, truncated, info = env.step(THROTTLE)
        if info["infractions"]["collisions_vehicle"]:
            break
    assert info["infractions"]["collisions_vehicle"] == 1
    penalty = env.route_length * (1 - PENALTY["collisions_vehicle"])           # 0.4 * 53.5 m
    assert -penalty <= reward < -penalty + 1.0                              # less this step's progress
    assert info["penalty"] == pytest.approx(0.6) and info["ds"] == pytest.approx(0.6 * info["rc"])


def test_standing_still_is_truncated_at_the_route_timeout():
    env = make(**QUIET)
    env.reset(seed=0)
    steps = 0
    terminated = truncated = False
    while not (terminated or truncated):
        _, reward, terminated, truncated, info = env.step(np.zeros(3, np.float32))
        assert reward == 0.0
        steps += 1
    assert truncated and not terminated and info["ended_by"] == ["route_timeout"]
    assert info["record"]["status"] == "Failed - Agent timed out" and steps == 940      # int(0.8 * 53.5 m + 5) s
    with pytest.raises(MmfnError, match="call reset"):
        env.step(np.zeros(3, np.float32))


def test_standing_still_on_a_long_route_is_truncated_as_blocked():
    """265 m: the timeout (0.8 s/m + 5 s = 217 s) lies beyond the blocked test's 180 s of standstill."""
    env = make(routes=str(REPO_ROOT / "routes" / "training" / "routes_meadowvale_short.xml"), route_id="2", **QUIET)
    env.reset(seed=0)
    steps = 0
    terminated = truncated = False
    while not (terminated or truncated):
        _, reward, terminated, truncated, info = env.step(np.zeros(3, np.float32))
        steps += 1
    assert truncated and not terminated and info["ended_by"] == ["vehicle_blocked"]
    assert info["record"]["status"] == "Failed - Agent got blocked" and 3600 <= steps < 217 * 20


def test_driving_straight_through_a_turn_is_terminated_as_a_deviation():
    env = make(route_id="0", **QUIET)                       # a right turn at a junction
    env.reset(seed=0)
    rewards, terminated, truncated = [], False, False
    while not (terminated or truncated):
        _, reward, terminated, truncated, info = env.step(THROTTLE)
        rewards.append(reward)
    assert terminated and not truncated and info["ended_by"] == ["route_dev"]
    assert info["record"]["status"] == "Failed - Agent deviated from the route"
    assert min(rewards) >= 0.0                              # a deviation costs the progress it loses, no penalty
    assert sum(rewards) == pytest.approx(info["rc"] / 100 * env.route_length)


def test_waypoints_drive_forward():
    env = make(obs="state", action="waypoints", **QUIET)
    env.reset(seed=0)
    straight = np.array([[0.0, -2.0], [0.0, -4.0], [0.0, -6.0], [0.0, -8.0]], np.float32)    # 4 m/s ahead
    total = sum(env.step(straight)[1] for _ in range(100))
    speed = env.episode.snapshot.velocity[env.episode.ego_row]
    assert total > 10 and np.hypot(*speed[:2]) == pytest.approx(4.0, abs=1.0)


@pytest.mark.parametrize("kwargs, message", [
    ({"obs": "lidar"}, "unknown obs 'lidar' \\(known: bev, mmfn, state\\)"),
    ({"action": "pedals"}, "unknown action 'pedals'"),
    ({"expert": "oracle"}, "unknown expert 'oracle'"),
    ({"route_id": "999"}, "no route with id '999'"),
    ({"scenario_choice": "best"}, "unknown scenario_choice"),
])
def test_bad_arguments_are_one_clear_error(kwargs, message):
    with pytest.raises(MmfnError, match=message):
        make(**{**QUIET, **kwargs})


def test_bad_actions_and_step_before_reset():
    env = make(**QUIET)
    with pytest.raises(MmfnError, match="call reset"):
        env.step(THROTTLE)
    env.reset(seed=0)
    with pytest.raises(ValueError, match="non-finite"):
        env.step(np.array([0.0, np.nan, 0.0], np.float32))
    with pytest.raises(ValueError, match="shape"):
        env.step(np.zeros(2, np.float32))


def test_mmfnsim_imports_without_gymnasium_and_envs_names_the_extra():
    code = ("import sys; sys.modules['gymnasium'] = None\n"
            "import mmfnsim, mmfnsim.leaderboard.route_runner\n"
            "try:\n    import mmfnsim.envs\nexcept ImportError as err:\n    print(err)\n")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True, cwd=REPO_ROOT)
    assert out.stdout.strip() == 'mmfnsim.envs needs gymnasium, the optional extra: pip install -e ".[gym]"'
