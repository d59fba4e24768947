"""A collected dataset's files: index.json and route.json give ``open_dataset`` (mmfn-train), ``dataset_stats`` and
``mmfn-collect --stats`` a result or one clear error; a corrupt frame file is a skipped sample of the cache."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest
from click.testing import CliRunner
from hypothesis import given, settings
from hypothesis import strategies as st

from mmfn.cli_collect import collect_main
from mmfn.data import formats as F
from mmfn.data.dataset_index import INDEX, ROUTE_FILE
from mmfn.data.stats import dataset_stats
from mmfn.preprocess import CPU
from mmfn.train.cache import CACHE_DIR, get_cache, open_dataset, sample_frames
from mmfnsim.errors import MmfnError
from tests.fuzz.strategies import FUZZ, JSON_VALUES, expect_clear, mutated_json


@pytest.fixture(scope="module")
def original(brookside) -> dict[str, dict]:
    """The index and the route summary of the session's one-route Brookside dataset."""
    index = json.loads((brookside / INDEX).read_text())
    return {"index": index, "route": json.loads((brookside / index["routes"][0]["folder"] / ROUTE_FILE).read_text())}


@pytest.fixture(scope="module")
def copy(brookside, tmp_path_factory) -> Path:
    """A copy of the dataset whose index and route.json the examples overwrite."""
    out = tmp_path_factory.mktemp("fuzzed") / "data"
    shutil.copytree(brookside, out)
    return out


def _consumers(root: Path) -> None:
    for read in (open_dataset, dataset_stats):
        out = expect_clear(read, root)
        assert not isinstance(out, Exception) or isinstance(out, MmfnError)
    res = CliRunner().invoke(collect_main, ["--stats", str(root)])
    assert res.exit_code in (0, 2), res.output
    if res.exit_code == 2:
        lines = res.stderr.splitlines()
        assert len(lines) == 1 and lines[0].startswith("error: "), res.stderr


def test_the_copy_is_a_dataset(copy, original):
    assert len(open_dataset(copy).routes) == 1 and dataset_stats(copy)["frames"] == original["index"]["frames"]


@FUZZ
@given(data=st.data())
def test_mutated_index_and_route_files(copy, original, data):
    index = data.draw(st.one_of(mutated_json(original["index"]), st.just(original["index"])))
    route = data.draw(mutated_json(original["route"]) if index == original["index"] else st.just(original["route"]))
    (copy / INDEX).write_text(json.dumps(index))
    (copy / original["index"]["routes"][0]["folder"] / ROUTE_FILE).write_text(json.dumps(route))
    _consumers(copy)


@FUZZ
@given(index=st.one_of(JSON_VALUES.map(json.dumps), st.text(max_size=50)))
def test_any_index_text(copy, original, index):
    (copy / INDEX).write_text(index, encoding="utf-8", errors="surrogatepass")
    (copy / original["index"]["routes"][0]["folder"] / ROUTE_FILE).write_text(json.dumps(original["route"]))
    _consumers(copy)


@settings(FUZZ, max_examples=FUZZ.max_examples // 4)   # a cache build per example
@given(data=st.data())
def test_a_corrupt_frame_file_is_a_skipped_sample(brookside, copy, original, data):
    for name in (INDEX, f"{original['index']['routes'][0]['folder']}/{ROUTE_FILE}"):
        shutil.copyfile(brookside / name, copy / name)
    route = original["index"]["routes"][0]
    folder = data.draw(st.sampled_from(F.FOLDERS))
    frame = data.draw(st.integers(1, route["frames"]))
    path = copy / route["folder"] / folder / (F.frame_name(frame) + F.EXTENSIONS[folder])
    good = path.read_bytes()
    cut = st.integers(0, len(good) - 1).map(lambda n: good[:n])
    path.write_bytes(data.draw(st.one_of(st.binary(max_size=64), cut)))
    try:
        shutil.rmtree(copy / CACHE_DIR, ignore_errors=True)
        cache = get_cache(copy, CPU, progress=False)
        assert len(cache) + cache.skipped_samples == len(sample_frames(route["frames"]))
        assert all(s["reason"] and "\n" not in s["reason"] for s in cache.skipped_frames)
    finally:
        path.write_bytes(good)
