"""Both experts through the real leaderboard scenarios (S2 leader, S3 walker, S7 red-light runner) on
Meadowvale's east-bound street, each a full route run scored by the evaluator's criteria: no
infraction, except the collision that AUTO's heading filter gives it in S7."""

from __future__ import annotations

import pytest

from mmfn.experts.auto_pilot import AutoPilot
from mmfn.experts.mmfn_pilot import MMFNPilot
from mmfnsim.leaderboard.route_runner import RouteRun, RunOptions
from mmfnsim.map import Town
from tests.leaderboard.scenarios.kit import event, route

Y = 98.25      # east-bound lane centre; the signalised junction is at x = 250
CASES = {      # scenario: (route start x, route end (x, y), trigger x)
    "Scenario2": (100.0, (300.0, Y), 150.0),
    "Scenario3": (100.0, (230.0, Y), 150.0),
    "Scenario7": (180.0, (300.0, Y), 227.0),
}


@pytest.fixture(scope="module")
def meadowvale() -> Town:
    return Town.load("Meadowvale")


@pytest.mark.parametrize("cls", [AutoPilot, MMFNPilot], ids=["auto", "mmfn"])
@pytest.mark.parametrize("kind", sorted(CASES))
def test_expert_passes_the_scenario_without_infractions(meadowvale, kind, cls):
    x0, end, trigger_x = CASES[kind]
    rcfg = route("Meadowvale", meadowvale.get_waypoint(x0, Y), meadowvale.get_waypoint(*end))
    events = (event(kind, meadowvale.get_waypoint(trigger_x, Y)),)
    record, _ = RouteRun(0, 0, rcfg, str(meadowvale.path), events, RunOptions(traffic=False)).run(cls, meadowvale)
    (sc,) = record.meta["scenarios"]
    assert sc["type"] == kind and sc["triggered"] and "skipped" not in sc
    assert record.status == "Completed", record.status
    found = {k: v for k, v in record.infractions.items() if v}
    if kind == "Scenario7" and cls is AutoPilot:
        # AUTO's vehicle test skips cars whose heading differs by > 60 degrees unless they are within
        # 15 degrees straight ahead: the crossing red-light runner hits it (docs/results/expert_table.md)
        (msg,) = found.pop("collisions_vehicle")
        assert f"id={sc['actors'][0]} " in msg
    assert found == {}
    if kind == "Scenario2":     # it ends when the ego has stood within 20 m of the stopped leader
        assert sc["finished"] and "outcome" not in sc
