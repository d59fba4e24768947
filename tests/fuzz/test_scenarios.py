"""Scenario JSON (``parse_scenarios``): any file gives events or one ScenarioError line."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from hypothesis import given
from hypothesis import strategies as st

from mmfnsim.errors import ScenarioError
from mmfnsim.leaderboard.scenario_file import parse_scenarios
from tests.fuzz.strategies import FUZZ, JSON_VALUES, expect_clear, mutated_json

SCENARIOS = Path(__file__).resolve().parents[2] / "scenarios" / "all_towns_scenarios.json"


def _sample() -> dict:
    """Two scenario blocks of two towns of the shipped file, each cut to two configurations."""
    full = json.loads(SCENARIOS.read_text())
    block = full["available_scenarios"][0]
    out = {}
    for town in list(block)[:2]:
        out[town] = [dict(s, available_event_configurations=s["available_event_configurations"][:2])
                     for s in block[town][:2]]
    return {"available_scenarios": [out]}


SAMPLE = _sample()


@pytest.fixture(scope="module")
def path(tmp_path_factory) -> Path:
    return tmp_path_factory.mktemp("scenarios") / "s.json"


def _parse(path: Path, data: bytes) -> None:
    path.write_bytes(data)
    out = expect_clear(lambda: parse_scenarios(path))
    if isinstance(out, Exception):
        assert isinstance(out, ScenarioError)
    else:
        for events in out.values():
            for event in events:
                assert len(event.trigger) == 4 and event.positions().shape[1] == 3


def test_the_sample_is_real():
    assert sum(len(v) for v in parse_scenarios(SCENARIOS).values()) > 1000
    assert SAMPLE["available_scenarios"][0]


@FUZZ
@given(data=mutated_json(SAMPLE))
def test_mutated_scenario_files(path, data):
    _parse(path, json.dumps(data).encode())


@FUZZ
@given(data=st.one_of(JSON_VALUES.map(lambda v: json.dumps(v).encode()), st.binary(max_size=200)))
def test_any_json_or_bytes(path, data):
    _parse(path, data)
