"""Stand-in for the ``leaderboard`` package (leaderboard 1.0): only ``leaderboard.autoagents.autonomous_agent``."""
