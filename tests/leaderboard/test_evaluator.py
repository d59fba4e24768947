"""Scripted ego runs through the whole evaluator on a shipped town, each with an exact outcome."""

from __future__ import annotations

import json
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from mmfnsim.leaderboard.agent import Track
from mmfnsim.leaderboard.evaluator import EvalConfig, evaluate
from mmfnsim.leaderboard.results import comparable_records, read_checkpoint
from mmfnsim.leaderboard.route_file import RouteConfig, write_routes
from mmfnsim.leaderboard.route_runner import RouteRun, RunOptions
from mmfnsim.map import Town

AGENT = str(Path(__file__).with_name("scripted_agent.py"))
TOWN = "Meadowvale"


@pytest.fixture(scope="module")
def town() -> Town:
    return Town.load(TOWN)


def _carla(wp) -> list[float]:
    return [wp.x, -wp.y, 0.0]


@pytest.fixture(scope="module")
def light_route(town):
    """A route 40 m before a traffic light's stop line to 60 m past it, and the light's id."""
    light = next(sig for sig in town.traffic_lights if len(sig.stop_lanes) == 1
                 and town.waypoint_at(sig.stop_lanes[0], sig.stop_alongs[0]).previous(40.0))
    stop = town.waypoint_at(light.stop_lanes[0], light.stop_alongs[0])
    start, end = stop.previous(40.0)[0], stop.next(60.0)[0]
    return RouteConfig("7", TOWN, np.array([_carla(start), _carla(end)])), light.id


def _run(route, tmp_path, traffic: bool = False, **cfg):
    conf = tmp_path / "agent.json"
    conf.write_text(json.dumps(cfg))
    run = RouteRun(0, 0, route, str(Town.load(TOWN).path), (), RunOptions(traffic=traffic, agent_config=str(conf)))
    from tests.leaderboard.scripted_agent import ScriptedAgent

    record, _ = run.run(ScriptedAgent)
    return record


def test_red_light_gives_one_infraction_and_penalty_0_7(town, light_route, tmp_path):
    route, light = light_route
    record = _run(route, tmp_path, mode="follow", red_lights=[light])
    assert record.status == "Completed"
    assert record.counts()["red_light"] == 1
    assert sum(record.counts().values()) == 1
    assert record.infraction_penalty == pytest.approx(0.7)
    assert record.driving_score == pytest.approx(70.0)
    assert f"Agent ran a red light {light} at" in record.infractions["red_light"][0]


def test_green_run_is_clean_and_scores_100(light_route, tmp_path):
    route, light = light_route
    record = _run(route, tmp_path, mode="follow", green_lights=[light])
    assert record.status == "Completed" and record.driving_score == pytest.approx(100.0)
    assert sum(record.counts().values()) == 0


def test_parked_car_collision_counted_once(town, light_route, tmp_path):
    route, _ = light_route
    x, y, _ = route.keypoints[0]
    ahead = town.get_waypoint(float(x), float(-y)).next(20.0)[0]
    record = _run(route, tmp_path, mode="follow", speed=4.0, parked=[[ahead.x, ahead.y, ahead.yaw]])
    assert record.counts()["collisions_vehicle"] == 1
    assert "type=vehicle.audi.tt" in record.infractions["collisions_vehicle"][0]
    assert record.infraction_penalty == pytest.approx(0.6)


def test_standing_still_is_blocked_after_180s(town, tmp_path):
    # a long route so that the timeout (0.8 L + 5) is later than 180 s
    sp = town.spawn_points
    start = town.get_waypoint(sp[0, 0], sp[0, 1])
    far = max(sp, key=lambda p: np.hypot(p[0] - sp[0, 0], p[1] - sp[0, 1]))
    route = RouteConfig("9", TOWN, np.array([_carla(start), [far[0], -far[1], 0.0]]))
    record = _run(route, tmp_path, mode="stand")
    assert record.status == "Failed - Agent got blocked"
    assert record.meta["duration_game"] == pytest.approx(180.05, abs=0.06)
    assert record.counts()["vehicle_blocked"] == 1


def test_deviation_ends_the_route(town, light_route, tmp_path):
    route, light = light_route
    sig = next(s for s in town.traffic_lights if s.id == light)
    stop = town.waypoint_at(sig.stop_lanes[0], sig.stop_alongs[0])
    turn = max(stop.next(30.0), key=lambda w: abs(np.remainder(w.yaw - stop.yaw + np.pi, 2 * np.pi) - np.pi))
    turning = RouteConfig("6", TOWN, np.array([route.keypoints[0], _carla(turn.next(30.0)[0])]))
    record = _run(turning, tmp_path, mode="deviate", green_lights=[light])
    assert record.status == "Failed - Agent deviated from the route"
    assert record.counts()["route_dev"] == 1
    assert record.route_completion < 100


def test_half_a_route_in_the_wrong_lane(light_route, tmp_path):
    route, _ = light_route
    record = _run(route, tmp_path, mode="wrong_lane", speed=5.0)
    assert record.counts()["outside_route_lanes"] == 1
    pct = float(record.infractions["outside_route_lanes"][0].split("(")[1].split("%")[0])
    assert 25.0 < pct < 60.0
    assert record.infraction_penalty == pytest.approx(1 - pct / 100, abs=1e-3)


def test_creeping_agent_times_out(light_route, tmp_path):
    route, _ = light_route
    record = _run(route, tmp_path, mode="creep", speed=0.3)
    assert record.status == "Failed - Agent timed out"
    assert record.counts()["route_timeout"] == 1
    dense_len = record.meta["dense_length"]
    timeout = int(0.8 * dense_len + 5.0)
    assert record.meta["duration_game"] == pytest.approx((20 * timeout + 1) * 0.05000000074505806, abs=1e-6)


@pytest.mark.parametrize("mode,status", [("crash", "Failed - Agent crashed"), ("nan", "Failed - Agent crashed"),
                                         ("bad_setup", "Failed - Agent couldn't be set up")])
def test_agent_failures_fail_the_route(light_route, tmp_path, mode, status):
    route, _ = light_route
    record = _run(route, tmp_path, mode=mode)
    assert record.status == status


def _routes_file(tmp_path, light_route, town) -> Path:
    route, _ = light_route
    sp = town.spawn_points
    other = RouteConfig("8", TOWN, np.array([[sp[5, 0], -sp[5, 1], 0.0], [sp[9, 0], -sp[9, 1], 0.0]]))
    path = tmp_path / "routes.xml"
    write_routes(path, [route, other])
    return path


def _eval(tmp_path, routes, checkpoint, agent_cfg, workers=1, resume=False, traffic=False):
    conf = tmp_path / "agent.json"
    conf.write_text(json.dumps(agent_cfg))
    cfg = EvalConfig(routes=str(routes), agent=AGENT, checkpoint=str(checkpoint), workers=workers, resume=resume,
                     options=RunOptions(traffic=traffic, agent_config=str(conf), track=Track.SENSORS))
    return evaluate(cfg, echo=lambda *_: None, show_progress=False)


def test_crash_goes_on_with_the_next_route_and_workers_agree(tmp_path, light_route, town):
    routes = _routes_file(tmp_path, light_route, town)
    one = tmp_path / "one.json"
    summary = _eval(tmp_path, routes, one, {"mode": "crash", "crash_at": 2.0})
    recs = read_checkpoint(one).records
    assert [r.status for r in recs] == ["Failed - Agent crashed"] * 2
    assert summary["entry_status"] == "Finished with agent errors"
    two = tmp_path / "two.json"
    _eval(tmp_path, routes, tmp_path / "w1.json", {"mode": "follow"}, traffic=True)
    _eval(tmp_path, routes, two, {"mode": "follow"}, workers=2, traffic=True)
    assert comparable_records(tmp_path / "w1.json") == comparable_records(two)
    assert (tmp_path / "two.csv").read_text().count("\n") == 3


def test_resume_after_a_kill_loses_nothing(tmp_path, light_route, town):
    routes = _routes_file(tmp_path, light_route, town)
    full = tmp_path / "full.json"
    _eval(tmp_path, routes, full, {"mode": "follow"})
    killed = tmp_path / "killed.json"
    conf = tmp_path / "agent.json"
    cmd = [sys.executable, "-m", "mmfn.cli", "--routes", str(routes), "--agent", AGENT, "--agent-config", str(conf),
           "--checkpoint", str(killed), "--no-traffic", "--quiet", "--scenarios", "none"]
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.time() + 120
    while time.time() < deadline:
        time.sleep(0.2)
        if killed.exists() and read_checkpoint(killed).records:
            break
    proc.kill()
    proc.wait()
    first = read_checkpoint(killed)
    assert len(first.records) == 1 and first.progress == [1, 2]
    subprocess.run(cmd + ["--resume"], check=True, stdout=subprocess.DEVNULL)
    assert comparable_records(killed) == comparable_records(full)
