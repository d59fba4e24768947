"""PID (spec 1.1.1), RoutePlanner (1.1.3), expert configuration, sensor rig and registration."""

from __future__ import annotations

import json

import numpy as np
import pytest

from mmfn.experts import BUILTIN_AGENTS
from mmfn.experts.auto_pilot import AutoPilot
from mmfn.experts.base import ExpertConfig, mmfn_rig
from mmfn.experts.mmfn_pilot import MMFNPilot
from mmfn.experts.pid import PIDController
from mmfn.experts.route_planner import RoutePlanner
from mmfnsim.errors import AgentError
from mmfnsim.leaderboard.agent import Track, load_agent_class
from mmfnsim.sensors.spec import validate_rig


def test_pid_window_mean_and_difference():
    pid = PIDController(2.0, 1.0, 0.5, n=4)
    assert pid.step(1.0) == pytest.approx(2.0 + 1.0 * 0.25 + 0.5 * 1.0)        # window [0, 0, 0, 1]
    assert pid.step(3.0) == pytest.approx(6.0 + 1.0 * 1.0 + 0.5 * 2.0)        # [0, 0, 1, 3]
    for _ in range(3):
        pid.step(2.0)
    assert list(pid.window) == [3.0, 2.0, 2.0, 2.0]                           # FIFO of the last n
    assert pid.step(2.0) == pytest.approx(4.0 + 2.0 + 0.0)
    pid.reset()
    assert list(pid.window) == [0.0] * 4


def _line(n, spacing=1.0):
    return np.column_stack([np.arange(n) * spacing, np.zeros(n)]), list(range(n))


def test_route_planner_pops_to_the_farthest_node_within_min_distance():
    rp = RoutePlanner(4.0, 50.0)
    rp.set_route(*_line(100))
    pos, cmd = rp.run_step([0.0, 0.0])
    # node 4 is the farthest within 4 m: route[0] = node 4, returns route[1] = node 5
    assert pos.tolist() == [5.0, 0.0] and cmd == 5 and len(rp) == 96
    pos, _ = rp.run_step([0.0, 0.0])                       # never moves back
    assert pos.tolist() == [5.0, 0.0]
    pos, _ = rp.run_step([10.2, 0.3])
    assert pos.tolist() == [15.0, 0.0] and rp.node(0)[0].tolist() == [14.0, 0.0]


def test_route_planner_max_distance_and_last_nodes():
    rp = RoutePlanner(7.5, 25.0)
    rp.set_route(*_line(20, spacing=10.0))
    # nodes within 7.5 m exist only far ahead (beyond max_distance): nothing is popped
    pos, _ = rp.run_step([45.0, 0.0])
    assert pos.tolist() == [10.0, 0.0]
    rp.set_route(*_line(3, spacing=2.0))
    pos, _ = rp.run_step([4.0, 0.0])                       # never fewer than 2 nodes
    assert len(rp) == 2 and pos.tolist() == [4.0, 0.0]
    rp.set_route(np.array([[1.0, 2.0]]), ["only"], z=[3.0])
    assert rp.run_step([0, 0])[1] == "only" and rp.node_z(0) == 3.0
    with pytest.raises(ValueError):
        rp.set_route(np.zeros((2, 2)), [1])


def test_config_sources_and_errors(tmp_path):
    assert ExpertConfig.load("") == ExpertConfig()
    f = tmp_path / "expert.json"
    f.write_text(json.dumps({"sensors": "none", "seed": 3, "steer_noise": False}))
    cfg = ExpertConfig.load(str(f))
    assert (cfg.sensors, cfg.seed, cfg.steer_noise, cfg.track) == ("none", 3, False, Track.SENSORS)
    assert ExpertConfig.load('{"track": "map"}').track == Track.MAP
    for bad in ('{"sensors": "lidar"}', '{"colour": 1}', "[1]", "{nope", str(tmp_path / "missing.json"),
                '{"seed": "abc"}', '{"seed": 1e400}', '{"steer_noise": "false"}'):   # the last three: tests/fuzz
        with pytest.raises(AgentError):
            ExpertConfig.load(bad)
    f.write_bytes(b"\xff\xfe{")
    with pytest.raises(AgentError, match="cannot read the expert config"):
        ExpertConfig.load(str(f))
    with pytest.raises(AgentError):
        AutoPilot('{"sensors": "none", "track": "MAP"}')


def test_rigs_pass_the_leaderboard_validation():
    specs = validate_rig(mmfn_rig(Track.SENSORS), "SENSORS")
    kinds = sorted(s.type for s in specs)
    assert kinds.count("sensor.other.radar") == 2 and "sensor.opendrive_map" not in kinds
    cam = next(s for s in specs if s.type == "sensor.camera.rgb")
    assert (cam.width, cam.height, cam.fov, cam.x, cam.z) == (400, 300, 100, 1.3, 2.3)
    lidar = next(s for s in specs if s.type == "sensor.lidar.ray_cast")
    assert (lidar.x, lidar.z, lidar.yaw) == (1.3, 2.5, -90.0)
    assert "sensor.opendrive_map" in [s.type for s in validate_rig(mmfn_rig(Track.MAP), "MAP")]
    for cls in (AutoPilot, MMFNPilot):
        assert cls("").sensors() == [] and cls('{"sensors": "mmfn"}').sensors()
        agent = cls('{"track": "MAP", "sensors": "mmfn"}')
        assert agent.track == Track.MAP and validate_rig(agent.sensors(), "MAP")


def test_builtin_registration():
    assert load_agent_class("expert-auto", BUILTIN_AGENTS) is AutoPilot
    assert load_agent_class("expert-mmfn", BUILTIN_AGENTS) is MMFNPilot
    from mmfn import cli

    names = cli.builtin_agents()
    assert names["expert-auto"] == BUILTIN_AGENTS["expert-auto"]
    assert names["expert-mmfn"] == BUILTIN_AGENTS["expert-mmfn"]
