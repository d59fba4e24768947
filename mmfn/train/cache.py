"""The preprocessed sample cache of one mmfn-collect dataset folder, built once per preprocessing config.

```
DIR/.cache/<key>/cache.json      format, config, dataset, routes, per-sample route and frame, skipped frames
DIR/.cache/<key>/<name>.npy      one array over all samples: rgb, lidar, map (uint8), lanes, radar, ... labels
```

``key`` hashes the bytes of ``DIR/index.json`` and the finished routes it lists,
:data:`~mmfn.preprocess.PREPROCESS_VERSION`, this module's :data:`CACHE_FORMAT` and the config,
so a dataset that grew, new preprocessing code or another config gets a new cache; after a
successful build the dataset's stale caches of the same config (older index or code) are deleted.
A build writes into ``.cache/.tmp-<key>-<pid>`` and renames it, so a killed build never leaves a
cache that is used (its temp folder is removed by the next build).  The arrays are opened as read-only memory maps.

Samples follow mmfn-spec 6.3 (:func:`sample_frames`); a frame file that cannot be decoded
(truncated PNG / npz / JSON, ...) removes the samples that need it, and is listed with its
reason in ``cache.json`` (:attr:`SampleCache.skipped_frames`).  ``workers`` processes share the
work; each sample row is written by exactly one of them, so the bytes do not depend on their number.
"""

from __future__ import annotations

import hashlib
import json
import os
import re
import shutil
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from mmfn.data import formats as F
from mmfn.data.dataset_index import FORMAT, INDEX, ROUTE_FILE
from mmfn.data.labels import PRED_LEN, waypoint_labels
from mmfn.preprocess.config import PREPROCESS_VERSION, PreprocessConfig
from mmfn.preprocess.sample import frame_inputs, input_spec
from mmfnsim.errors import DatasetError
from mmfnsim.parallel import fork_pool

__all__ = ["CACHED_INPUTS", "CACHE_DIR", "CACHE_FORMAT", "LABELS", "DatasetFolder", "Route", "SampleCache",
           "cache_key", "get_cache", "open_dataset", "sample_frames"]

CACHE_DIR = ".cache"
_MEASUREMENT = re.compile(r"(\d+)\.json", re.ASCII)
CACHE_FORMAT = "mmfn-cache/1"
TABLE = "cache.json"
#: inputs stored per sample (``radar_adj`` is computed from ``radar`` when a batch is read)
CACHED_INPUTS = ("rgb", "lidar", "map", "lanes", "lane_count", "radar", "speed", "target_point", "command")
#: labels (mmfn-spec 6.3); ``speed`` (an input) is CILRS's speed target too
LABELS = {"waypoints": ((PRED_LEN, 2), np.float32), "steer": ((), np.float32), "throttle": ((), np.float32),
          "brake": ((), np.float32)}
#: measurements the labels and inputs read
MEASUREMENT_KEYS = ("x", "y", "theta", "speed", "x_command", "y_command", "command", "steer", "throttle", "brake")
SENSOR_FOLDERS = ("rgb", "lidar", "radar", "maps", "vectormap")
LOADERS = {"rgb": F.load_rgb, "lidar": F.load_lidar, "radar": F.load_radar, "maps": F.load_map,
           "vectormap": F.load_vectormap}


# -- the dataset folder --------------------------------------------------------------------------
@dataclass(frozen=True)
class Route:
    """A finished route of a dataset: ``key`` as in the index, ``folder`` relative to the dataset."""

    key: str
    folder: str
    town: str
    frames: int


@dataclass(frozen=True)
class DatasetFolder:
    path: Path
    index_bytes: bytes
    routes: tuple[Route, ...]

    @property
    def sha(self) -> str:
        return hashlib.sha256(self.index_bytes).hexdigest()


def open_dataset(path: str | Path) -> DatasetFolder:
    """A validated mmfn-collect folder; its finished routes (those listed in the index with a route.json).

    Raises :class:`DatasetError` for a missing or empty folder, a folder without ``index.json``, an
    index of another format, and a dataset without a finished route.
    """
    p = Path(path)
    if not p.is_dir():
        raise DatasetError("no such dataset folder", file=str(p))
    if not any(p.iterdir()):
        raise DatasetError("empty folder, not an mmfn-collect dataset", file=str(p))
    try:
        data = (p / INDEX).read_bytes()
    except OSError:
        raise DatasetError(f"no {INDEX}: not an mmfn-collect dataset", file=str(p),
                           hint="collect one with mmfn-collect --out DIR") from None
    try:
        index = json.loads(data)
    except (json.JSONDecodeError, UnicodeDecodeError):
        raise DatasetError("unreadable JSON", file=str(p / INDEX)) from None
    fmt = index.get("format") if isinstance(index, dict) else None
    if fmt != FORMAT:
        raise DatasetError(f"format {fmt!r}, expected {FORMAT!r}", file=str(p / INDEX))
    try:
        routes = tuple(Route(str(r["key"]), str(r["folder"]), str(r["town"]), int(r["frames"]))
                       for r in index.get("routes", ()) if (p / r["folder"] / ROUTE_FILE).is_file())
    except (KeyError, TypeError, ValueError, OverflowError) as err:   # OverflowError: "frames": 1e400
        raise DatasetError(f"malformed route entry ({type(err).__name__}: {err})", file=str(p / INDEX)) from None
    if not routes:
        raise DatasetError("no finished route in the dataset", file=str(p))
    for route in routes:   # the cache walks frames 1..frames: a corrupt count must not make that endless
        last = _last_frame(p / route.folder)
        if not 0 <= route.frames <= last:
            raise DatasetError(f"route {route.key}: the index says {route.frames} frames, but its measurements/ "
                               f"ends at frame {last}", file=str(p / INDEX))
    return DatasetFolder(p, data, routes)


def _last_frame(route_dir: Path) -> int:
    """The highest frame number among a route's measurement files (0 when it has none)."""
    try:
        names = os.listdir(route_dir / "measurements")
    except OSError:
        return 0
    return max((int(m.group(1)) for m in map(_MEASUREMENT.fullmatch, names) if m), default=0)


def sample_frames(frames: int) -> range:
    """The input frames of a route with ``frames`` frames (mmfn-spec 6.3: F - 6 samples).

    Frame files are numbered from 1 (``0001``).  MMFN's sample s (0-based) reads its inputs from
    file s + 1 and its waypoint labels from files s + 2 .. s + 5, so the input files are
    1 .. F - 6 (file F - 1 is the last label, file F is never used).
    """
    return range(1, max(frames - 5, 1))


def cache_key(folder: DatasetFolder, cfg: PreprocessConfig) -> str:
    h = hashlib.sha256(folder.index_bytes)
    h.update(json.dumps({"format": CACHE_FORMAT, "version": PREPROCESS_VERSION, "config": cfg.to_dict(),
                         "routes": [r.key for r in folder.routes]}, sort_keys=True).encode())
    return h.hexdigest()[:20]


def _specs(cfg: PreprocessConfig) -> dict[str, tuple[tuple[int, ...], np.dtype]]:
    spec = input_spec(cfg)
    return {**{k: spec[k] for k in CACHED_INPUTS}, **{k: (s, np.dtype(d)) for k, (s, d) in LABELS.items()}}


# -- the built cache -----------------------------------------------------------------------------
class SampleCache:
    """A built cache: ``len`` samples, :meth:`array` memory maps, the sample table and the skipped frames."""

    def __init__(self, path: str | Path):
        self.path = Path(path)
        try:
            self.meta = json.loads((self.path / TABLE).read_text())
        except (OSError, json.JSONDecodeError):
            raise DatasetError("unreadable cache table", file=str(self.path / TABLE)) from None
        if self.meta.get("format") != CACHE_FORMAT:
            raise DatasetError(f"cache of format {self.meta.get('format')!r}", file=str(self.path))
        self.config = PreprocessConfig.from_dict(self.meta["config"])
        self.routes = [Route(r["key"], r["folder"], r["town"], r["frames"]) for r in self.meta["routes"]]
        self.sample_route = np.asarray(self.meta["samples"]["route"], np.int64)
        self.sample_frame = np.asarray(self.meta["samples"]["frame"], np.int64)
        self.build_seconds: float | None = None            # set by the build that made it
        self._arrays: dict[str, np.ndarray] = {}
        for name in self.meta["arrays"]:
            self.array(name)                              # open now: a later prune cannot hide them

    def __len__(self) -> int:
        return len(self.sample_route)

    def __getstate__(self):                              # pickled without the maps (DataLoader spawn)
        return {**self.__dict__, "_arrays": {}}

    def array(self, name: str) -> np.ndarray:
        if name not in self._arrays:
            self._arrays[name] = np.load(self.path / f"{name}.npy", mmap_mode="r")
        return self._arrays[name]

    @property
    def dataset(self) -> str:
        return self.meta["dataset"]["path"]

    @property
    def skipped_frames(self) -> list[dict]:
        """``{"route", "frame", "file", "reason", "samples"}`` per undecodable frame file."""
        return self.meta["skipped"]["frames"]

    @property
    def skipped_samples(self) -> int:
        return int(self.meta["skipped"]["samples"])


def get_cache(dataset: str | Path | DatasetFolder, cfg: PreprocessConfig, *, workers: int = 1,
              progress: bool = True, cache_root: str | Path | None = None, rebuild: bool = False) -> SampleCache:
    """The cache of ``dataset`` under ``cfg``: opened when built before, built (and timed) otherwise.

    ``cache_root`` defaults to ``DIR/.cache`` (pass another folder for a read-only dataset).
    """
    folder = dataset if isinstance(dataset, DatasetFolder) else open_dataset(dataset)
    root = Path(cache_root) if cache_root is not None else folder.path / CACHE_DIR
    key = cache_key(folder, cfg)
    final = root / key
    if not rebuild and (final / TABLE).is_file():
        try:
            return SampleCache(final)
        except (DatasetError, OSError, ValueError, KeyError):
            pass                                         # unreadable: built again below
    root.mkdir(parents=True, exist_ok=True)
    _remove_dead_temps(root)
    tmp = root / f".tmp-{key}-{os.getpid()}"
    shutil.rmtree(tmp, ignore_errors=True)
    t0 = time.perf_counter()
    try:
        _build(folder, cfg, tmp, workers, progress)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    if final.exists():
        old = root / f".old-{key}-{os.getpid()}"
        final.rename(old)
        shutil.rmtree(old, ignore_errors=True)
    tmp.rename(final)
    _prune(root, key, folder, cfg)
    cache = SampleCache(final)
    cache.build_seconds = time.perf_counter() - t0
    return cache


def _remove_dead_temps(root: Path) -> None:
    """Temp folders of builds whose process is gone (killed builds)."""
    for p in [*root.glob(".tmp-*"), *root.glob(".old-*")]:
        try:
            os.kill(int(p.name.rsplit("-", 1)[1]), 0)
        except (ValueError, ProcessLookupError):
            shutil.rmtree(p, ignore_errors=True)
        except PermissionError:
            pass


def _prune(root: Path, key: str, folder: DatasetFolder, cfg: PreprocessConfig) -> None:
    """Delete this dataset's other caches of the same config (older index, version or cache format)."""
    for p in root.iterdir():
        if p.name == key or p.name.startswith("."):
            continue
        try:
            meta = json.loads((p / TABLE).read_text())
        except (OSError, json.JSONDecodeError):
            continue
        if (meta.get("config"), meta.get("dataset", {}).get("path")) == (cfg.to_dict(), str(folder.path.resolve())):
            shutil.rmtree(p, ignore_errors=True)


# -- building ------------------------------------------------------------------------------------
_WORKER: dict = {}


def _open_rows(out: Path, specs: dict, mode: str, n: int | None = None) -> dict[str, np.ndarray]:
    if mode == "w+":
        return {k: np.lib.format.open_memmap(out / f"{k}.npy", mode="w+", dtype=d, shape=(n, *s))
                for k, (s, d) in specs.items()}
    return {k: np.load(out / f"{k}.npy", mmap_mode=mode) for k in specs}


def _init_worker(out: Path, cfg_dict: dict) -> None:
    cfg = PreprocessConfig.from_dict(cfg_dict)
    _WORKER.update(cfg=cfg, arrays=_open_rows(out, _specs(cfg), "r+"))


def _frame_task(task: tuple) -> tuple[int, str | None, str | None]:
    """Decode and preprocess one input frame into row ``row``; (row, None, None) or (row, file, reason)."""
    row, route_dir, k, measurements = task
    frame = {"measurements": measurements}
    for folder in SENSOR_FOLDERS:
        try:
            frame[folder] = LOADERS[folder](route_dir, k)
        except Exception as err:                         # any undecodable file: the sample is skipped
            return row, f"{folder}/{F.frame_name(k)}{F.EXTENSIONS[folder]}", _reason(err)
    try:
        inputs = frame_inputs(frame, _WORKER["cfg"], CACHED_INPUTS)
    except ValueError as err:                            # decoded, but of the wrong shape
        return row, f"{F.frame_name(k)} (decoded)", _reason(err)
    arrays = _WORKER["arrays"]
    for name, value in inputs.items():
        arrays[name][row] = value
    return row, None, None


def _reason(err: Exception) -> str:
    return f"{type(err).__name__}: {err}".splitlines()[0][:200]


def _route_labels(route_dir: Path, route: Route) -> tuple[list, dict[int, str]]:
    """The decoded measurements of frames 1..F (None where unreadable) and the reasons per bad frame."""
    meas, bad = [], {}
    for k in range(1, route.frames + 1):
        try:
            m = F.load_measurements(route_dir, k)
            missing = [key for key in MEASUREMENT_KEYS if key not in m]
            if missing:
                raise KeyError(f"no {', '.join(missing)}")
            meas.append(m)
        except Exception as err:                         # truncated / foreign JSON
            meas.append(None)
            bad[k] = _reason(err)
    return meas, bad


def _build(folder: DatasetFolder, cfg: PreprocessConfig, out: Path, workers: int, progress: bool) -> None:
    out.mkdir(parents=True)
    specs = _specs(cfg)
    candidates = [(r, k) for r, route in enumerate(folder.routes) for k in sample_frames(route.frames)]
    tasks, skipped, dead = _write_labels(folder, _open_rows(out, specs, "w+", len(candidates)))
    for row, file, reason in _run(tasks, out, cfg, workers, progress, f"cache {folder.path.name}"):
        dead[row] = True
        r, k = candidates[row]
        skipped.append({"route": folder.routes[r].key, "frame": k, "file": file, "reason": reason, "samples": 1})
    keep = np.flatnonzero(~dead)
    if len(keep) < len(candidates):
        _compact(out, specs, keep)
    route_of = np.array([candidates[i][0] for i in keep], np.int64)
    order = {rt.key: i for i, rt in enumerate(folder.routes)}
    skipped.sort(key=lambda s: (order[s["route"]], s["frame"], s["file"]))
    counts = np.bincount(route_of, minlength=len(folder.routes))
    meta = {"format": CACHE_FORMAT, "version": PREPROCESS_VERSION, "config": cfg.to_dict(),
            "dataset": {"path": str(folder.path.resolve()), "index_sha256": folder.sha},
            "arrays": {k: {"shape": list(s), "dtype": np.dtype(d).name} for k, (s, d) in specs.items()},
            "routes": [{"key": rt.key, "folder": rt.folder, "town": rt.town, "frames": rt.frames, "samples": int(c)}
                       for rt, c in zip(folder.routes, counts)],
            "samples": {"route": route_of.tolist(), "frame": [candidates[i][1] for i in keep]},
            "skipped": {"samples": int(len(candidates) - len(keep)), "frames": skipped}}
    F.write_atomic(out / TABLE, F.json_bytes(meta))


def _write_labels(folder: DatasetFolder, arrays: dict[str, np.ndarray]) -> tuple[list, list, np.ndarray]:
    """Labels of every candidate row from the measurements; the frame tasks, skipped records, dead rows."""
    tasks, skipped, dead = [], [], np.zeros(len(arrays["waypoints"]), bool)
    row = 0
    for route in folder.routes:
        route_dir = folder.path / route.folder
        meas, bad = _route_labels(route_dir, route)
        for k, reason in bad.items():
            lost = sum(1 for i in sample_frames(route.frames) if i <= k <= i + PRED_LEN)
            skipped.append({"route": route.key, "frame": k, "file": f"measurements/{F.frame_name(k)}.json",
                            "reason": reason, "samples": lost})
        for i in sample_frames(route.frames):
            if any(meas[j - 1] is None for j in range(i, i + PRED_LEN + 1)):
                dead[row] = True
            else:
                m = meas[i - 1]                                                 # list index = file number - 1
                arrays["waypoints"][row] = waypoint_labels(meas, i - 1)
                arrays["steer"][row], arrays["throttle"][row] = m["steer"], m["throttle"]
                arrays["brake"][row] = float(m["brake"])
                tasks.append((row, str(route_dir), i, m))
            row += 1
    for a in arrays.values():
        a.flush()
    return tasks, skipped, dead


def _run(tasks: list, out: Path, cfg: PreprocessConfig, workers: int, progress: bool, desc: str) -> list[tuple]:
    """Every frame task, in ``workers`` processes (fork) or here; the failures (row, file, reason) by row."""
    from tqdm import tqdm

    results = []
    with tqdm(total=len(tasks), unit="frame", desc=desc, disable=not progress, dynamic_ncols=True) as bar:
        if workers > 1 and len(tasks) > 1:
            with fork_pool(workers, _init_worker, (out, cfg.to_dict())) as pool:
                for res in pool.imap_unordered(_frame_task, tasks, chunksize=4):
                    results.append(res)
                    bar.update()
        else:
            _init_worker(out, cfg.to_dict())
            try:
                for t in tasks:
                    results.append(_frame_task(t))
                    bar.update()
            finally:
                _WORKER.clear()
    return sorted(r for r in results if r[1] is not None)


def _compact(out: Path, specs: dict, keep: np.ndarray, chunk: int = 256) -> None:
    """Rewrite every array with only the rows ``keep``."""
    for k, (s, d) in specs.items():
        src = np.load(out / f"{k}.npy", mmap_mode="r")
        tmp = out / f".{k}.npy"
        dst = np.lib.format.open_memmap(tmp, mode="w+", dtype=d, shape=(len(keep), *s))
        for a in range(0, len(keep), chunk):
            dst[a:a + chunk] = src[keep[a:a + chunk]]
        dst.flush()
        del src, dst
        os.replace(tmp, out / f"{k}.npy")
