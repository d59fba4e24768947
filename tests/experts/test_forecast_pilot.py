"""``expert-forecast`` through the real leaderboard scenarios (evaluator route runs, scored by the
criteria) and two closed-loop cases the rule experts fail: a light turning yellow just before the
line, and a car standing across the junction path."""

from __future__ import annotations

import math

import pytest

from mmfn.experts.forecast_pilot import ForecastPilot
from mmfnsim.leaderboard.route_runner import RouteRun, RunOptions
from mmfnsim.map import Town
from mmfnsim.world import LightState, VehicleControl
from tests.experts.harness import Drive
from tests.experts.maps import t_junction_town
from tests.leaderboard.scenarios.kit import event, route

EGO_HALF_LENGTH = 2.4508
STOP_LINE_X = -1.0                      # light 501 of the T-junction map (east-bound)
EAST_THROUGH = [(-45.0, -1.75), (60.0, -1.75)]
# scenario: (town, route start (x, y), route end (x, y), trigger (x, y)); Meadowvale's east-bound
# street (y = 98.25, signalised junction at x = 250), its S6 road (y = -1.75), the stem of its
# T-junction at (0, 100) (y = 101.75) and a Harborview 2+2 arterial (y = -5.25)
CASES = {
    "Scenario2": ("Meadowvale", (100.0, 98.25), (300.0, 98.25), (150.0, 98.25)),
    "Scenario3": ("Meadowvale", (100.0, 98.25), (230.0, 98.25), (150.0, 98.25)),
    "Scenario4": ("Meadowvale", (170.0, 98.25), (251.75, 180.0), (213.0, 98.25)),
    "Scenario5": ("Harborview", (598.8, -5.25), (798.8, -5.25), (623.8, -5.25)),
    "Scenario6": ("Meadowvale", (230.0, -1.75), (421.0, -1.75), (271.0, -1.75)),
    "Scenario10": ("Meadowvale", (80.0, 101.75), (-1.75, 50.0), (23.0, 101.75)),
}


@pytest.mark.parametrize("kind", sorted(CASES))
def test_passes_the_scenario_without_a_collision(kind):
    name, start, end, trigger = CASES[kind]
    town = Town.load(name)
    rcfg = route(name, town.get_waypoint(*start), town.get_waypoint(*end))
    events = (event(kind, town.get_waypoint(*trigger)),)
    record, _ = RouteRun(0, 0, rcfg, str(town.path), events, RunOptions(traffic=False)).run(ForecastPilot, town)
    (sc,) = record.meta["scenarios"]
    assert sc["type"] == kind and sc["triggered"] and "skipped" not in sc
    assert record.status == "Completed", record.status
    found = {k: v for k, v in record.infractions.items() if v}
    if kind == "Scenario6":         # the pass through the oncoming lane is driving outside the route lanes
        (msg,) = found.pop("outside_route_lanes")
        assert float(msg.split("about ")[1].split(" ")[0]) < 40.0
    assert found == {}


@pytest.mark.parametrize("before", [3.6, 8.0])
def test_light_turning_yellow_just_before_the_line(before):
    """Yellow with the front ``before`` m from the line, red 3 s later: stop before the line or pass
    it on yellow, never stop across it and drive on through red."""
    d = Drive(t_junction_town(), EAST_THROUGH, ForecastPilot)
    d.light(501, LightState.GREEN)
    d.run(20.0, until=lambda tk: tk.pos[0] + EGO_HALF_LENGTH >= STOP_LINE_X - before)
    assert d.log[-1].speed > 4.0
    d.light(501, LightState.YELLOW)
    d.run(3.0)
    d.light(501, LightState.RED)
    d.run(10.0)
    red_x = d.log[-1].pos[0]
    d.light(501, LightState.GREEN)
    d.run(20.0)
    assert d.completed and d.infractions() == []
    if before > 5.0:                    # room to stop: it waited before the line
        assert red_x + EGO_HALF_LENGTH < STOP_LINE_X


def test_stops_for_a_car_standing_across_the_junction_path():
    d = Drive(t_junction_town(), EAST_THROUGH, ForecastPilot)
    d.light(501, LightState.GREEN)
    car = d.world.spawn_vehicle("vehicle.audi.a2", 6.0, -1.5, math.radians(130.0))
    d.hooks.append(lambda t: d.world.apply_control(car, VehicleControl(brake=1.0)))
    d.run(15.0)
    assert d.log[-1].speed < 0.05 and d.log[-1].info["hazards"]["vehicle"] == car
    d.world.destroy(car)
    d.hooks.clear()
    d.run(20.0)
    assert d.completed and d.infractions() == []


def test_registered_as_builtin_and_collect_expert():
    from mmfn.data.collector import expert_class
    from mmfn.experts import BUILTIN_AGENTS

    assert BUILTIN_AGENTS["expert-forecast"] == "mmfn.experts.forecast_pilot:ForecastPilot"
    assert expert_class("forecast") is ForecastPilot
