"""Datasets over mmfn-collect folders: validation, shapes / dtypes, labels, route-level splits, batches."""

from __future__ import annotations

import json
import shutil

import numpy as np
import pytest
import torch

from mmfn.data import formats as F
from mmfn.data.labels import target_point, waypoint_labels
from mmfn.preprocess import CPU, INPUT_NAMES, PAPER, input_spec
from mmfn.train.cache import get_cache, open_dataset
from mmfn.train.dataset import LABEL_NAMES, DatasetError, DrivingDataset, load_datasets, split_routes
from mmfnsim.errors import MmfnError


def test_bad_folders_raise_one_line_errors(tmp_path, meadowvale):
    cases = {"missing": tmp_path / "nope", "empty": tmp_path / "empty", "noindex": tmp_path / "noindex",
             "foreign": tmp_path / "foreign", "broken": tmp_path / "broken"}
    cases["empty"].mkdir()
    cases["noindex"].mkdir()
    (cases["noindex"] / "rgb").mkdir()
    cases["foreign"].mkdir()
    (cases["foreign"] / "index.json").write_text(json.dumps({"format": "transfuser/1", "routes": []}))
    cases["broken"].mkdir()
    (cases["broken"] / "index.json").write_text("{")
    cases["malformed"] = tmp_path / "malformed"
    cases["malformed"].mkdir()
    (cases["malformed"] / "index.json").write_text(json.dumps({"format": "mmfn-dataset/1", "routes": [{"key": 1}]}))
    messages = {"missing": "no such dataset folder", "empty": "empty folder", "noindex": "no index.json",
                "foreign": "format 'transfuser/1'", "broken": "unreadable JSON", "malformed": "malformed route entry"}
    for name, path in cases.items():
        with pytest.raises(DatasetError, match=messages[name]) as err:
            load_datasets([path], CPU, progress=False)
        assert isinstance(err.value, MmfnError) and "\n" not in str(err.value) and str(path) in str(err.value)
    with pytest.raises(DatasetError, match="no training dataset"):
        load_datasets([], CPU)


def test_half_written_routes_are_ignored(tmp_path, meadowvale):
    ds = tmp_path / "ds"
    shutil.copytree(meadowvale, ds, ignore=shutil.ignore_patterns(".cache"))
    index = json.loads((ds / "index.json").read_text())
    (ds / index["routes"][2]["folder"] / "route.json").unlink()
    assert [r.key for r in open_dataset(ds).routes] == ["routes_meadowvale_short/0", "routes_meadowvale_short/1"]
    train, val = load_datasets([ds], CPU, progress=False)
    assert len(train) == 10 and val is None
    for r in index["routes"][:2]:
        (ds / r["folder"] / "route.json").unlink()
    with pytest.raises(DatasetError, match="no finished route"):
        open_dataset(ds)


@pytest.mark.parametrize("cfg", [CPU, PAPER], ids=["cpu", "paper"])
def test_shapes_and_dtypes_of_both_configs(meadowvale, cfg, cpu_cache):
    train, _ = load_datasets([meadowvale], cfg, progress=False)
    spec = input_spec(cfg)
    item = train[3]
    assert tuple(item) == (*INPUT_NAMES, "waypoints", "steer", "throttle", "brake")
    for name in INPUT_NAMES:
        assert isinstance(item[name], torch.Tensor)
        assert (tuple(item[name].shape), item[name].numpy().dtype) == spec[name], name
    assert item["waypoints"].shape == (4, 2) and item["waypoints"].dtype == torch.float32
    for name in ("steer", "throttle", "brake", "speed"):
        assert item[name].shape == () and item[name].dtype == torch.float32
    batch = train.get_batch([4, 0, 9])
    assert all(isinstance(v, np.ndarray) and v.shape[0] == 3 for v in batch.values())
    assert (batch["rgb"].shape, batch["rgb"].dtype) == ((3, *spec["rgb"][0]), np.uint8)
    assert np.array_equal(batch["radar_adj"][1], train[0]["radar_adj"].numpy())
    assert np.array_equal(batch["lidar"][2], train[9]["lidar"].numpy())


def test_labels_are_the_recorded_measurements(meadowvale, cpu_cache):
    ds = DrivingDataset([(cpu_cache, np.arange(len(cpu_cache)))], names=("speed", "target_point", "command"))
    assert ds.keys == ("speed", "target_point", "command", "waypoints", "steer", "throttle", "brake")
    batch = ds.get_batch(np.arange(len(ds))[::-1])
    for j, s in enumerate(range(len(ds) - 1, -1, -1)):
        route = cpu_cache.routes[cpu_cache.sample_route[s]]
        k = int(cpu_cache.sample_frame[s])
        meas = [F.load_measurements(meadowvale / route.folder, f) for f in range(1, route.frames + 1)]
        m = meas[k - 1]                                                        # file k = list index k - 1
        assert np.allclose(batch["waypoints"][j], waypoint_labels(meas, k - 1), atol=1e-5)
        assert np.allclose(batch["target_point"][j], target_point(m), atol=1e-5)
        assert (batch["speed"][j], batch["steer"][j], batch["throttle"][j], batch["brake"][j]) == (
            np.float32(m["speed"]), np.float32(m["steer"]), np.float32(m["throttle"]), np.float32(m["brake"]))
        assert batch["command"][j] == m["far_command"]
    # the labels are the next 4 frames' positions: 0.5 s apart, ahead of a moving ego
    moving = batch["speed"] > 1.0
    assert moving.sum() >= 3 and np.all(batch["waypoints"][moving, 0, 1] < 0)


def test_route_splits(meadowvale, brookside):
    def routes(ds):
        return sorted(ds.routes())

    train, val = load_datasets([meadowvale], CPU, val_fraction=0.34, seed=1, progress=False)
    again, val2 = load_datasets([meadowvale], CPU, val_fraction=0.34, seed=1, progress=False)
    assert routes(train) == routes(again) and routes(val) == routes(val2)
    assert len(routes(val)) == 1 and len(routes(train)) == 2 and not set(routes(train)) & set(routes(val))
    assert len(train) + len(val) == 15
    others = {tuple(routes(load_datasets([meadowvale], CPU, val_fraction=0.34, seed=s, progress=False)[1]))
              for s in range(8)}
    assert len(others) > 1                                                    # the seed decides
    # towns: Brookside's route validates
    train, val = load_datasets([meadowvale, brookside], CPU, val_towns=["Brookside"], progress=False)
    assert {r[1].split("/")[0] for r in val.routes()} == {"routes_brookside_short"} and len(train) == 15
    # separate validation datasets
    train, val = load_datasets([meadowvale], CPU, val=[brookside], progress=False)
    assert len(train) == 15 and len(val) == 5 and val.describe()["datasets"][0]["path"] == str(brookside.resolve())
    assert train.describe()["routes"] == 3 and train.skipped_frames == 0
    with pytest.raises(DatasetError, match="no route of town 'Gridford'"):
        load_datasets([meadowvale], CPU, val_towns=["Gridford"], progress=False)
    with pytest.raises(DatasetError, match="leaves no training sample"):
        load_datasets([meadowvale], CPU, val_towns=["Meadowvale"], progress=False)
    with pytest.raises(DatasetError, match="leaves no training route"):
        load_datasets([meadowvale], CPU, val_fraction=0.9, progress=False)
    with pytest.raises(DatasetError, match="given twice"):
        load_datasets([meadowvale], CPU, val=[meadowvale], progress=False)
    cache = get_cache(meadowvale, CPU, progress=False)
    t, v = split_routes([cache], val_fraction=0.5, seed=3)
    rows_t, rows_v = t[0][1], v[0][1]
    assert sorted([*rows_t, *rows_v]) == list(range(15))
    assert not set(cache.sample_route[rows_t]) & set(cache.sample_route[rows_v])


def test_the_loader_delivers_whole_batches(cpu_cache):
    ds = DrivingDataset([(cpu_cache, np.arange(len(cpu_cache)))])
    batches = list(ds.loader(4, seed=5))
    assert len(batches) == 3 and all(b["rgb"].shape == (4, 3, 128, 128) for b in batches)
    assert all(isinstance(v, torch.Tensor) for v in batches[0].values())
    assert set(batches[0]) == {*INPUT_NAMES, *LABEL_NAMES}
    seen = {img.tobytes() for b in batches for img in b["rgb"].numpy()}
    assert len(seen) == 12                                                   # 12 different samples
    first = [b["rgb"].numpy() for b in ds.loader(4, seed=5)]
    assert all(np.array_equal(a, b["rgb"].numpy()) for a, b in zip(first, batches))
    with pytest.raises(IndexError):
        ds.get_batch([15])
