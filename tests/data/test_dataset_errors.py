"""Corrupt dataset files give one DatasetError naming the file (findings of tests/fuzz/test_dataset.py)."""

from __future__ import annotations

import json
import shutil

import pytest

from mmfn.data.dataset_index import INDEX, ROUTE_FILE
from mmfn.data.stats import dataset_stats
from mmfn.train.cache import open_dataset
from mmfnsim.errors import DatasetError


@pytest.fixture
def dataset(brookside, tmp_path):
    out = tmp_path / "data"
    shutil.copytree(brookside, out)
    index = json.loads((out / INDEX).read_text())
    return out, index, out / index["routes"][0]["folder"] / ROUTE_FILE


@pytest.mark.parametrize("edit, message", [
    (lambda r: r.pop("town"), "'town' must be a string"),
    (lambda r: r.update(frames="11"), "'frames' and 'ticks' counts"),
    (lambda r: r["stats"].update(distance_m=[1]), "'distance_m', 'brake_frames', 'speed_sum' must be numbers"),
    (lambda r: r["stats"].update(commands={"LEFT": None}), "must map names to numbers"),
])
def test_stats_of_a_malformed_route_summary(dataset, edit, message):
    root, _, route_file = dataset
    route = json.loads(route_file.read_text())
    edit(route)
    route_file.write_text(json.dumps(route))
    with pytest.raises(DatasetError, match=message) as err:
        dataset_stats(root)
    assert err.value.file == str(route_file)


@pytest.mark.parametrize("index, message", [([], "not a JSON object"), ({"routes": [3]}, "list of objects")])
def test_stats_of_a_malformed_index(dataset, index, message):
    root = dataset[0]
    (root / INDEX).write_text(json.dumps(index))
    with pytest.raises(DatasetError, match=message):
        dataset_stats(root)


@pytest.mark.parametrize("frames, message", [(10 ** 12, "says 1000000000000 frames, but its measurements/ ends at"),
                                             (-1, "says -1 frames"), (float("inf"), "OverflowError")])
def test_a_frame_count_the_folder_does_not_hold(dataset, frames, message):
    root, index, _ = dataset
    index["routes"][0]["frames"] = frames
    (root / INDEX).write_text(json.dumps(index))
    with pytest.raises(DatasetError, match=message):
        open_dataset(root)
