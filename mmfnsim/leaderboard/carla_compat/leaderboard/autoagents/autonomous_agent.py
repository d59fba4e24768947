"""Stand-in for ``leaderboard.autoagents.autonomous_agent``: the evaluator's own AutonomousAgent and Track."""

from mmfnsim.leaderboard.agent import AutonomousAgent, Track

__all__ = ["AutonomousAgent", "Track"]
