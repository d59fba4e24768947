"""Mistakes a new user makes, each answered by one clear line and exit code 2 (found by trying as one)."""

from __future__ import annotations

import textwrap
from pathlib import Path

import numpy as np
from click.testing import CliRunner

from mmfn.cli import eval_main
from mmfn.cli_collect import collect_main
from mmfnsim.leaderboard.route_file import RouteConfig, write_routes
from mmfnsim.map import Town

REPO = Path(__file__).resolve().parents[2]


def _error(res, *needles: str, log_lines: int = 0) -> list[str]:
    """Exit code 2, no traceback, ``log_lines`` route log lines and then one ``error:`` line."""
    assert res.exit_code == 2, res.output
    assert "Traceback" not in res.output
    lines = [line for line in res.stderr.splitlines() if line.strip()]
    assert len(lines) == log_lines + 1 and lines[-1].startswith("error: "), res.stderr
    for needle in needles:
        assert needle in lines[-1]
    return lines


def test_collect_into_a_folder_that_cannot_be_created(tmp_path):
    blocker = tmp_path / "a_file"
    blocker.write_text("")
    routes = REPO / "routes" / "training" / "routes_meadowvale_tiny.xml"
    res = CliRunner().invoke(collect_main, ["--routes", str(routes), "--out", str(blocker / "data"), "--quiet"])
    _error(res, "cannot create the output folder", str(blocker / "data"))


def test_a_huge_camera_is_refused_by_sensor_validation(tmp_path):
    agent = tmp_path / "agent.py"
    agent.write_text(textwrap.dedent('''
        import carla
        from leaderboard.autoagents import autonomous_agent

        def get_entry_point():
            return 'Huge'

        class Huge(autonomous_agent.AutonomousAgent):
            def sensors(self):
                return [{'type': 'sensor.camera.rgb', 'id': 'rgb', 'x': 1.3, 'z': 2.3, 'width': 99999,
                         'height': 99999, 'fov': 100}]

            def run_step(self, input_data, timestamp):
                return carla.VehicleControl()
        '''))
    town = Town.load("Meadowvale")
    start = town.get_waypoint(*town.spawn_points[0, :2])
    end = start.next(30.0)[0]
    routes = tmp_path / "routes.xml"
    write_routes(routes, [RouteConfig("0", "Meadowvale", np.array([[start.x, -start.y, 0], [end.x, -end.y, 0]]))])
    res = CliRunner().invoke(eval_main, ["--routes", str(routes), "--agent", str(agent), "--checkpoint",
                                         str(tmp_path / "r.json"), "--scenarios", "none", "--no-traffic", "--quiet"])
    log = _error(res, "sensors are invalid", log_lines=1)
    assert "sensor 'rgb': camera 99999x99999 is larger than 4096 px on a side" in log[0]


def test_a_waypoint_with_a_bad_number_is_named(tmp_path):
    routes = tmp_path / "routes.xml"
    routes.write_text('<routes>\n  <route id="0" town="Meadowvale">\n    <waypoint x="abc" y="1" z="0"/>\n'
                      '  </route>\n</routes>\n')
    res = CliRunner().invoke(eval_main, ["--routes", str(routes), "--agent", "expert-auto", "--checkpoint",
                                         str(tmp_path / "r.json"), "--scenarios", "none", "--quiet"])
    _error(res, f"{routes}:3:", "attribute x='abc' is not a finite number")


def test_a_town_name_too_long_for_a_file_name(tmp_path):   # OSError from Path.exists()
    routes = tmp_path / "routes.xml"
    write_routes(routes, [RouteConfig("0", "x" * 5000, np.array([[0.0, 0.0, 0.0], [10.0, 0.0, 0.0]]))])
    res = CliRunner().invoke(eval_main, ["--routes", str(routes), "--agent", "expert-auto", "--checkpoint",
                                         str(tmp_path / "r.json"), "--scenarios", "none", "--quiet"])
    _error(res, "unknown town 'xxxx", "File name too long")
