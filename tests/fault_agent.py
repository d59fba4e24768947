"""The scripted test agent with two faults for the backend tests (config keys beside ScriptedAgent's).

{"pid_file": PATH}   the first attempt of a route writes its process id there at t = 1 s and then waits
                     (up to 60 s) to be killed; a later attempt (the file exists) drives normally
{"hang": true}       run_step never returns in time (sleeps 60 s)
"""

from __future__ import annotations

import os
import time
from pathlib import Path

from mmfnsim.leaderboard.agent import load_agent_class

# by path, as the evaluator loads agent files: Ray workers need no tests package on their sys.path
ScriptedAgent = load_agent_class(str(Path(__file__).with_name("leaderboard") / "scripted_agent.py"), {})


def get_entry_point():
    return "FaultyAgent"


class FaultyAgent(ScriptedAgent):
    def run_step(self, input_data, timestamp):
        if self.cfg.get("hang"):
            time.sleep(60.0)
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
