"""``--agent-config`` of the learned agents (AgentConfig) and the experts (ExpertConfig): a config or one AgentError."""

from __future__ import annotations

import json

import pytest
from hypothesis import given
from hypothesis import strategies as st

from mmfn.agents.model_agent import AgentConfig
from mmfn.experts.base import ExpertConfig
from mmfnsim.errors import AgentError
from tests.fuzz.strategies import FUZZ, JSON_VALUES, ODD_TEXT, expect_clear, mutated_json

MODEL = {"checkpoint": "ckpt/aim", "device": "cpu", "backend": "onnx", "threads": 2}
EXPERT = {"sensors": "mmfn", "track": "MAP", "seed": 3, "steer_noise": False}


def _configs(seed: dict):
    inline = st.one_of(mutated_json(seed), JSON_VALUES).map(json.dumps)
    return st.one_of(inline, ODD_TEXT, st.text(max_size=30))


def _load_both(text: str, path) -> None:
    for conf in (text, str(path)):
        for load in (lambda c: AgentConfig.load(c, "aim"), ExpertConfig.load):
            out = expect_clear(load, conf)
            assert not isinstance(out, Exception) or isinstance(out, AgentError)


@pytest.fixture(scope="module")
def path(tmp_path_factory):
    return tmp_path_factory.mktemp("conf") / "agent.json"


def test_the_seeds_load():
    assert AgentConfig.load(json.dumps(MODEL), "aim").threads == 2
    assert ExpertConfig.load(json.dumps(EXPERT)).seed == 3


@FUZZ
@given(text=st.one_of(_configs(MODEL), _configs(EXPERT)))
def test_inline_and_file_configs(path, text):
    path.write_text(text, encoding="utf-8", errors="surrogatepass")
    _load_both(text, path)


@FUZZ
@given(data=st.binary(max_size=100))
def test_config_files_of_any_bytes(path, data):
    path.write_bytes(data)
    _load_both("", path)
