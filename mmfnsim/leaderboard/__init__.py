"""Leaderboard layer: CARLA leaderboard-1.0 route / scenario files, scenario placement, scoring, results.

Modules: ``route_file`` (route XML), ``scenario_file`` (scenario JSON), ``scenario_matching`` (trigger
placement and sampling), ``statistics`` (per-route and global scores), ``results`` (checkpoint JSON + CSV),
``cli`` (``mmfn-results``), ``agent`` (the agent API, re-exported here), ``carla_compat`` (the
``carla`` / ``leaderboard`` stand-ins for unchanged agent files). See ``docs/results-format.md``,
``docs/leaderboard-agents.md`` and the leaderboard-1.0 spec.
"""

from mmfnsim.leaderboard.agent import AutonomousAgent, Track
from mmfnsim.world.control import VehicleControl

__all__ = ["AutonomousAgent", "Track", "VehicleControl"]
