"""Stand-in for ``leaderboard.autoagents``."""

from mmfnsim.leaderboard.carla_compat.leaderboard.autoagents import autonomous_agent

__all__ = ["autonomous_agent"]
