"""Results JSON (``read_checkpoint`` and ``mmfn-results``): a summary, or one error line and exit 2."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from click.testing import CliRunner
from hypothesis import given
from hypothesis import strategies as st

from mmfnsim.errors import CheckpointError
from mmfnsim.leaderboard.cli import results_main, summarise
from mmfnsim.leaderboard.results import ResultsFile, read_checkpoint
from mmfnsim.leaderboard.statistics import Infraction, build_record
from tests.fuzz.strategies import FUZZ, JSON_VALUES, expect_clear, mutated_json


@pytest.fixture(scope="module")
def results(tmp_path_factory) -> dict:
    """A finished two-route results file as the evaluator writes it (a collision, a blocked route)."""
    path = tmp_path_factory.mktemp("results") / "r.json"
    out = ResultsFile(path)
    out.start(2)
    meta = {"duration_game": 61.5, "duration_system": 3.0, "route_length": 412.0, "town": "Meadowvale"}
    out.save_record(build_record(0, "RouteScenario_0", [Infraction("collisions_vehicle", "hit a car")], 100.0,
                                 "Completed", meta))
    out.save_record(build_record(1, "RouteScenario_1", [Infraction("vehicle_blocked", "blocked")], 37.5,
                                 "Failed - Agent got blocked", dict(meta, duration_game=180.05)))
    out.finish(sensors=["carla_camera"])
    return json.loads(path.read_text())


@pytest.fixture(scope="module")
def path(tmp_path_factory) -> Path:
    return tmp_path_factory.mktemp("mutated") / "r.json"


def _check(path: Path, data: bytes, as_json: bool = True) -> None:
    path.write_bytes(data)
    out = expect_clear(lambda: read_checkpoint(path))
    if isinstance(out, Exception):
        assert isinstance(out, CheckpointError)
    elif out.records:
        expect_clear(lambda: summarise([path]))
    res = CliRunner().invoke(results_main, [str(path)] + (["--json"] if as_json else []))
    assert res.exit_code in (0, 2), res.output
    if res.exit_code == 2:
        lines = res.stderr.splitlines()
        assert len(lines) == 1 and lines[0].startswith("error: "), res.stderr
    elif as_json:
        json.loads(res.stdout)


def test_the_fixture_is_a_real_results_file(results, path):
    path.write_text(json.dumps(results))
    assert len(read_checkpoint(path).records) == 2 and summarise([path])["global"]["km_driven"] > 0


@FUZZ
@given(data=st.data())
def test_mutated_results_files(results, path, data):
    _check(path, json.dumps(data.draw(mutated_json(results))).encode(), data.draw(st.booleans()))


@FUZZ
@given(data=st.one_of(JSON_VALUES.map(lambda v: json.dumps(v).encode()), st.binary(max_size=200)))
def test_any_json_or_bytes(path, data):
    _check(path, data)
