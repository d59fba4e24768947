"""The paths ``expert-forecast`` drives: lane changes of the dense route spread out, the path past the
route's end, the parked-car rule behind a queue, and a real lane change of a neat12 route in traffic."""

from __future__ import annotations

from pathlib import Path
from types import SimpleNamespace

import numpy as np

from mmfn.experts import forecast_pilot as FP
from mmfn.experts import proposals as P
from mmfnsim.leaderboard.evaluator import default_scenarios, load_scenarios
from mmfnsim.leaderboard.route_file import parse_routes
from mmfnsim.leaderboard.route_runner import RouteRun, RunOptions
from mmfnsim.map import Town
from mmfnsim.map.town import resolve_town_path
from mmfnsim.world.snapshot import ActorKind

NEAT12 = Path(__file__).resolve().parents[2] / "routes" / "neat12.xml"


def lane_change_route():
    """30 m east on y = 0, the route planner's jump into the lane 3.5 m to the left 6 m ahead (with a
    duplicated join node, as traces are concatenated), then 40 m on y = 3.5."""
    a = np.column_stack([np.arange(31.0), np.zeros(31)])
    b = np.column_stack([np.arange(36.0, 76.0), np.full(40, 3.5)])
    return np.vstack([a, a[-1:], b])


def test_drivable_route_spreads_a_lane_change_over_its_length():
    raw = lane_change_route()
    out = P.drivable_route(raw)
    seg = np.hypot(*np.diff(out, axis=0).T)
    assert seg.min() > 0.5 and seg.max() < 1.1                  # no duplicate, the jump filled at 1 m
    heading = np.arctan2(np.diff(out[:, 1]), np.diff(out[:, 0]))
    assert np.abs(heading).max() < np.radians(16.0)             # the jump itself is 30 degrees
    np.testing.assert_array_equal(out[:31], raw[:31])           # the lane before the change is kept
    s = np.r_[0.0, np.cumsum(seg)]
    after = s >= 30.0 + P.LANE_CHANGE_LENGTH
    np.testing.assert_allclose(out[after, 1], 3.5)              # in the new lane once the change is done
    np.testing.assert_allclose(out[after], raw[-after.sum():])   # on the route's own nodes there
    assert np.all(np.diff(out[:, 1]) >= -1e-12)                 # one smooth swing, no overshoot


def test_route_path_continues_straight_past_the_route_end():
    xy = np.column_stack([np.arange(10.0), np.zeros(10)])
    path = P.route_path(xy, np.full(10, 5.0), 6, np.array([6.0, 0.0]), 20)
    assert len(path.s) == 20
    np.testing.assert_allclose(path.xy[:, 0], np.arange(6.0, 26.0))
    np.testing.assert_allclose(path.s, np.arange(20.0))
    np.testing.assert_allclose(path.v_allow, 5.0)


def test_a_standing_car_in_a_queue_is_not_parked_until_it_stands_alone():
    """A non-traffic car standing behind another is queuing: its standing clock restarts, so when the
    car ahead leaves, it counts as an obstacle to pass only after ``PARKED_S`` more."""
    pilot = FP.ForecastPilot.__new__(FP.ForecastPilot)
    pilot.standing = {7: 30.0, 8: 30.0}
    world = SimpleNamespace(traffic=None)
    car = int(ActorKind.VEHICLE)
    first = P.Leader(9.0, 0.0, P.STATIC_GAP, 7, car, 13.6)
    ahead = P.Leader(20.5, 0.0, P.STATIC_GAP, 8, car, 25.1)
    assert pilot._static_blockers([first, ahead], None, world) == []
    assert pilot.standing[7] == 0.0
    assert pilot._static_blockers([first], None, world) == []         # the car ahead has gone
    pilot.standing[7] = FP.PARKED_S
    assert pilot._static_blockers([first], None, world) == [first]


def test_drives_a_route_lane_change_in_traffic_without_a_contact():
    """neat12 route 10, seed 1: the lane change out of a junction at (2046, 248) that the raw dense
    route makes as a 7 m diagonal jump (the ego used to steer into a car standing in the next lane)."""
    (rcfg,) = [r for r in parse_routes(NEAT12) if r.id == "10"]
    town_path = str(resolve_town_path(rcfg.town))
    events = tuple(load_scenarios(default_scenarios(str(NEAT12))).get(rcfg.town, ()))
    run = RouteRun(0, 0, rcfg, town_path, events, RunOptions(seed=1, max_ticks=1500))
    record, _ = run.run(FP.ForecastPilot, Town.shared(town_path))
    assert record.infractions["collisions_vehicle"] == []
    assert record.infractions["outside_route_lanes"] == []
    assert record.scores["score_route"] > 15.0
