"""OpenDRIVE: any file parses (``parse_string``) and builds a Town (``Town.load``), or gives one MapError line."""

from __future__ import annotations

import re
from pathlib import Path

import pytest
from hypothesis import given
from hypothesis import strategies as st

from mmfnsim.errors import MapError
from mmfnsim.map import Town
from mmfnsim.opendrive.parser import parse_string
from tests.fuzz.strategies import FUZZ, expect_clear, mutated_xml
from tests.map.samples import t_junction

TOWNS = Path(__file__).resolve().parents[2] / "mmfnsim" / "towns"


def _snippet(town: str, roads: int = 2) -> str:
    """The header and the first ``roads`` roads of a shipped town (parser input, not a whole map)."""
    text = (TOWNS / f"{town}.xodr").read_text()
    starts = [m.start() for m in re.finditer(r"<road\b", text)]
    return text[:starts[roads]] + "</OpenDRIVE>\n"


MEADOWVALE = _snippet("Meadowvale")
T_JUNCTION = t_junction()


@pytest.fixture(scope="module")
def path(tmp_path_factory) -> Path:
    return tmp_path_factory.mktemp("xodr") / "m.xodr"


def test_the_seeds_are_real(path):
    assert len(parse_string(MEADOWVALE).roads) == 2
    path.write_text(T_JUNCTION)
    assert len(Town.load(path, use_cache=False).traffic_lights) == 1


@FUZZ
@given(text=st.one_of(mutated_xml(MEADOWVALE), st.text(max_size=200)))
def test_mutated_opendrive_parses_or_fails_clearly(text):
    out = expect_clear(lambda: parse_string(text, "m.xodr"))
    assert not isinstance(out, Exception) or isinstance(out, MapError)


@FUZZ
@given(text=mutated_xml(T_JUNCTION))
def test_mutated_map_builds_or_fails_clearly(path, text):
    path.write_text(text, encoding="utf-8", errors="surrogatepass")
    out = expect_clear(lambda: Town.load(path, use_cache=False))
    assert not isinstance(out, Exception) or isinstance(out, MapError)
