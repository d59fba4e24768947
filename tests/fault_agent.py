"""The scripted test agent with faults for the backend and interruption tests, and their short routes.

Config keys beside ScriptedAgent's:
{"pid_file": PATH}   the first attempt of a route writes its process id there at t = 1 s and then waits
                     (up to 60 s) to be killed; a later attempt (the file exists) drives normally
{"hang": true}       run_step never returns in time (sleeps 60 s)
{"step_sleep": s}    every step takes s more seconds of wall time (a slow agent)
"""

from __future__ import annotations

import os
import time
from pathlib import Path

import numpy as np

from mmfnsim.leaderboard.agent import load_agent_class
from mmfnsim.leaderboard.route_file import RouteConfig
from mmfnsim.map import Town

# by path, as the evaluator loads agent files: Ray workers need no tests package on their sys.path
ScriptedAgent = load_agent_class(str(Path(__file__).with_name("leaderboard") / "scripted_agent.py"), {})


def get_entry_point():
    return "FaultyAgent"


class FaultyAgent(ScriptedAgent):
    def run_step(self, input_data, timestamp):
        if self.cfg.get("hang"):
            time.sleep(60.0)
        time.sleep(self.cfg.get("step_sleep", 0.0))
        pid_file = self.cfg.get("pid_file")
        if pid_file and timestamp >= 1.0:
            try:
                fd = os.open(pid_file, os.O_WRONLY | os.O_CREAT | os.O_EXCL)
            except FileExistsError:
                pass
            else:
                os.write(fd, str(os.getpid()).encode())
                os.close(fd)
                time.sleep(60.0)
        return super().run_step(input_data, timestamp)


def short_routes(n: int, length: float = 40.0, town_name: str = "Meadowvale") -> list[RouteConfig]:
    """``n`` straight routes of ``length`` m from the first spawn points with a lane ahead."""
    town = Town.load(town_name)
    out = []
    for sp in town.spawn_points:
        start = town.get_waypoint(float(sp[0]), float(sp[1]))
        ahead = start.next(length) if start is not None and not start.is_junction else []
        if ahead:
            out.append(RouteConfig(str(len(out)), town_name, np.array([[start.x, -start.y, 0.0],
                                                                       [ahead[0].x, -ahead[0].y, 0.0]])))
            if len(out) == n:
                return out
    raise AssertionError("not enough routes")
