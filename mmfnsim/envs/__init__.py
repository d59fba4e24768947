"""Gymnasium environments on the leaderboard evaluator (the optional extra: ``pip install -e ".[gym]"``).

``import mmfnsim.envs`` registers ``mmfnsim/LeaderboardRoute-v0``
(:class:`~mmfnsim.envs.route_env.LeaderboardRouteEnv`); ``gymnasium.make("mmfnsim.envs:mmfnsim/LeaderboardRoute-v0",
routes=..., obs=..., action=...)`` imports and registers it in one call.  Observation and action adapters:
:mod:`mmfnsim.envs.adapters`; usage, spaces, reward and info: docs/gym.md.
"""

try:
    import gymnasium
except ImportError:
    raise ImportError('mmfnsim.envs needs gymnasium, the optional extra: pip install -e ".[gym]"') from None

from mmfnsim.envs.adapters import (
    ActionAdapter,
    BevObservation,
    ControlAction,
    ObservationAdapter,
    StateObservation,
    register,
)
from mmfnsim.envs.route_env import LeaderboardRouteEnv

__all__ = ["ENV_ID", "ActionAdapter", "BevObservation", "ControlAction", "LeaderboardRouteEnv", "ObservationAdapter",
           "StateObservation", "register"]

ENV_ID = "mmfnsim/LeaderboardRoute-v0"

if ENV_ID not in gymnasium.registry:
    gymnasium.register(id=ENV_ID, entry_point="mmfnsim.envs.route_env:LeaderboardRouteEnv")
