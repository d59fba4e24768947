"""The preprocessed cache: contents = preprocessing of the frames, reuse / rebuild, workers, corrupt files."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import numpy as np
import pytest

from mmfn.data import formats as F
from mmfn.data.labels import waypoint_labels
from mmfn.preprocess import CPU, PAPER, frame_inputs
from mmfn.train import cache as C
from mmfn.train.cache import CACHED_INPUTS, get_cache, open_dataset


def _copy(src: Path, dst: Path) -> Path:
    shutil.copytree(src, dst, ignore=shutil.ignore_patterns(".cache"))
    return dst


def _measurements(route_dir: Path, frames: int) -> list[dict]:
    return [F.load_measurements(route_dir, k) for k in range(1, frames + 1)]


def test_samples_are_the_frames_preprocessed_with_their_labels(meadowvale, cpu_cache):
    cache = cpu_cache
    assert len(cache) == 15 and cache.skipped_samples == 0 and cache.skipped_frames == []
    assert [(r.key, r.town, r.frames) for r in cache.routes] == [
        (f"routes_meadowvale_short/{i}", "Meadowvale", 11) for i in range(3)]
    # F = 11 frames per route -> input frames 1 .. F - 6 = 5 (files numbered from 1)
    assert cache.sample_frame.tolist() == [1, 2, 3, 4, 5] * 3
    assert cache.sample_route.tolist() == [0] * 5 + [1] * 5 + [2] * 5
    assert (cache.path.parent.parent, cache.path.parent.name) == (meadowvale, ".cache")
    for s in (0, 7, 14):
        route = cache.routes[cache.sample_route[s]]
        d, k = meadowvale / route.folder, int(cache.sample_frame[s])
        want = frame_inputs(F.load_frame(d, k), CPU, CACHED_INPUTS)
        for name in CACHED_INPUTS:
            got = cache.array(name)[s]
            assert got.dtype == want[name].dtype and np.array_equal(got, want[name]), name
        meas = _measurements(d, route.frames)
        assert np.allclose(cache.array("waypoints")[s], waypoint_labels(meas, k - 1), atol=1e-5)
        m = meas[k - 1]
        assert cache.array("steer")[s] == np.float32(m["steer"]) and cache.array("brake")[s] == float(m["brake"])
        assert cache.array("throttle")[s] == np.float32(m["throttle"])
    assert isinstance(cache.array("rgb"), np.memmap) and not cache.array("rgb").flags.writeable


def test_reused_then_rebuilt_on_a_new_version_config_or_index(meadowvale, tmp_path, monkeypatch):
    ds = _copy(meadowvale, tmp_path / "ds")
    first = get_cache(ds, CPU, progress=False)
    assert first.build_seconds is not None
    again = get_cache(ds, CPU, progress=False)
    assert again.build_seconds is None and again.path == first.path
    other = get_cache(ds, PAPER, progress=False)                       # another config: its own cache
    assert other.path != first.path and other.array("rgb").shape[1:] == (3, 256, 256)
    monkeypatch.setattr(C, "PREPROCESS_VERSION", C.PREPROCESS_VERSION + 1)
    bumped = get_cache(ds, CPU, progress=False)
    assert bumped.build_seconds is not None and bumped.path != first.path
    assert not first.path.exists() and other.path.exists()             # the stale CPU cache is pruned
    (ds / "index.json").write_bytes((ds / "index.json").read_bytes() + b"\n")
    grown = get_cache(ds, CPU, progress=False)
    assert grown.build_seconds is not None and grown.path not in (first.path, bumped.path)
    assert sorted(p.name for p in (ds / ".cache").iterdir()) == sorted([grown.path.name, other.path.name])


def test_workers_do_not_change_a_byte(meadowvale, cpu_cache, tmp_path):
    two = get_cache(meadowvale, CPU, workers=2, progress=False, cache_root=tmp_path / "c2")
    files = sorted(p.name for p in cpu_cache.path.iterdir())
    assert files == sorted(p.name for p in two.path.iterdir()) and "rgb.npy" in files and "cache.json" in files
    for name in files:
        assert (cpu_cache.path / name).read_bytes() == (two.path / name).read_bytes(), name


def test_corrupt_frame_files_are_skipped_and_counted(meadowvale, cpu_cache, tmp_path):
    ds = _copy(meadowvale, tmp_path / "ds")
    routes = open_dataset(ds).routes
    r0, r1, r2 = (ds / r.folder for r in routes)
    for path, keep in ((r0 / "rgb" / "0003.png", 0.5), (r1 / "measurements" / "0008.json", 0.3),
                       (r2 / "lidar" / "0002.npz", 0.9), (r2 / "vectormap" / "0009.npz", 0.5)):
        data = path.read_bytes()
        path.write_bytes(data[:int(len(data) * keep)])
    cache = get_cache(ds, CPU, progress=False)
    # rgb 3: sample 3 of route 0; measurements 8: the samples whose labels need it (4, 5) of route 1;
    # lidar 2: sample 2 of route 2; vector map 9 is no sample's input (only its measurements are read)
    skipped = [(s["route"][-1], s["frame"], s["file"], s["samples"]) for s in cache.skipped_frames]
    assert skipped == [("0", 3, "rgb/0003.png", 1), ("1", 8, "measurements/0008.json", 2),
                       ("2", 2, "lidar/0002.npz", 1)]
    assert all(s["reason"] for s in cache.skipped_frames)
    assert cache.skipped_samples == 4 and len(cache) == 11
    assert list(zip(cache.sample_route.tolist(), cache.sample_frame.tolist())) == [
        (0, 1), (0, 2), (0, 4), (0, 5), (1, 1), (1, 2), (1, 3), (2, 1), (2, 3), (2, 4), (2, 5)]
    assert [r["samples"] for r in json.loads((cache.path / "cache.json").read_text())["routes"]] == [4, 3, 4]
    # the kept rows are those of the clean cache (the arrays are compacted, not shifted)
    clean = [i for i in range(15) if i not in (2, 8, 9, 11)]
    for name in ("rgb", "lidar", "waypoints", "lanes"):
        assert cache.array(name).shape[0] == 11
        assert np.array_equal(cache.array(name)[:], cpu_cache.array(name)[clean]), name


def test_a_killed_build_leaves_no_cache(meadowvale, tmp_path, monkeypatch):
    ds = _copy(meadowvale, tmp_path / "ds")
    calls = []

    def interrupted(task):
        calls.append(task)
        if len(calls) == 4:
            raise KeyboardInterrupt
        return real(task)

    real = C._frame_task
    monkeypatch.setattr(C, "_frame_task", interrupted)
    with pytest.raises(KeyboardInterrupt):
        get_cache(ds, CPU, progress=False)
    assert list((ds / ".cache").iterdir()) == []
    monkeypatch.setattr(C, "_frame_task", real)
    # the temp folder of a build whose process died (SIGKILL) is removed, never used
    dead = ds / ".cache" / f".tmp-{C.cache_key(open_dataset(ds), CPU)}-{2 ** 22 + 1}"
    (dead / "x").mkdir(parents=True)
    cache = get_cache(ds, CPU, progress=False)
    assert not dead.exists() and len(cache) == 15
    assert [p.name for p in (ds / ".cache").iterdir()] == [cache.path.name]


def test_bytes_per_sample(cpu_cache):
    per_sample = sum(cpu_cache.array(n)[:].nbytes for n in cpu_cache.meta["arrays"]) / len(cpu_cache)
    # rgb + map 2 x 3 x 128 x 128, LiDAR 2 x 128 x 128 (uint8), 192 lanes x 200 B, radar 81 x 20 B, ...
    assert per_sample == 2 * 49152 + 32768 + 192 * 200 + 81 * 20 + 8 + 4 + 8 + 8 + 32 + 3 * 4
