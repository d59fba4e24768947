"""Training and validation samples over mmfn-collect folders (mmfn-spec 6.3), split by route.

:func:`load_datasets` opens the folders, builds or reuses each one's preprocessed cache
(:mod:`mmfn.train.cache`) and splits whole routes into training and validation
(:func:`split_routes`); :class:`DrivingDataset` reads samples from the caches' memory maps:
``get_batch(indices)`` is the fast path (numpy arrays, one sorted gather per array), indexing
gives torch tensors (one index or a list of them), :meth:`DrivingDataset.loader` a DataLoader that
reads whole batches.  Each sample holds the requested model inputs (names, shapes, dtypes of
:func:`mmfn.preprocess.input_spec`) and the labels ``waypoints`` (4, 2), ``steer``, ``throttle``,
``brake`` and ``speed``.
"""

from __future__ import annotations

import hashlib
from collections.abc import Sequence
from pathlib import Path

import numpy as np
import torch
from torch.utils.data import BatchSampler, DataLoader, RandomSampler, SequentialSampler

from mmfn.preprocess.config import PreprocessConfig
from mmfn.preprocess.radar import radar_adjacency
from mmfn.preprocess.sample import INPUT_NAMES
from mmfn.train.cache import LABELS, SampleCache, get_cache, open_dataset, sample_frames
from mmfnsim.errors import DatasetError

__all__ = ["LABEL_NAMES", "DatasetError", "DrivingDataset", "load_datasets", "sample_frames", "split_routes"]

LABEL_NAMES = (*LABELS, "speed")
Part = tuple[SampleCache, np.ndarray]          # a cache and the sample rows of it in use


class DrivingDataset(torch.utils.data.Dataset):
    """Samples ``rows`` of one or several caches; ``names``: the model inputs to return (default all)."""

    def __init__(self, parts: Sequence[Part], names: Sequence[str] | None = None):
        names = tuple(INPUT_NAMES if names is None else names)
        unknown = sorted(set(names) - set(INPUT_NAMES))
        if unknown:
            raise ValueError(f"unknown input names {unknown} (known: {', '.join(INPUT_NAMES)})")
        self.parts = [(c, np.asarray(r, np.int64)) for c, r in parts if len(r)]
        self.names = names
        self.keys = tuple(dict.fromkeys((*names, *LABEL_NAMES)))
        self._stored = tuple(dict.fromkeys("radar" if k == "radar_adj" else k for k in self.keys))
        sizes = [len(r) for _, r in self.parts]
        self._ends = np.cumsum(sizes, dtype=np.int64)
        self._starts = self._ends - np.asarray(sizes, np.int64)

    def __len__(self) -> int:
        return int(self._ends[-1]) if len(self._ends) else 0

    def get_batch(self, indices) -> dict[str, np.ndarray]:
        """The samples ``indices`` (in that order) as numpy arrays with a leading batch axis."""
        idx = np.asarray(indices, np.int64).reshape(-1)
        if len(idx) and (idx.min() < 0 or idx.max() >= len(self)):
            raise IndexError(f"sample index out of range 0..{len(self) - 1}")
        part_of = np.searchsorted(self._ends, idx, side="right")
        out: dict[str, np.ndarray] = {}
        for p in np.unique(part_of):
            cache, rows = self.parts[p]
            sel = np.flatnonzero(part_of == p)
            local = rows[idx[sel] - self._starts[p]]
            order = np.argsort(local, kind="stable")
            for name in self._stored:
                src = cache.array(name)
                if name not in out:
                    out[name] = np.empty((len(idx), *src.shape[1:]), src.dtype)
                out[name][sel[order]] = src[local[order]]      # sorted rows: sequential reads of the map
        if "radar_adj" in self.keys:
            out["radar_adj"] = radar_adjacency(out["radar"])
        return {k: out[k] for k in self.keys}

    def __getitem__(self, index) -> dict[str, torch.Tensor]:
        """One sample (an int) or a batch (a sequence of ints) as torch tensors."""
        single = isinstance(index, int | np.integer)
        batch = self.get_batch([index] if single else index)
        return {k: torch.from_numpy(v.reshape(v.shape[1:]) if single else v) for k, v in batch.items()}

    def loader(self, batch_size: int, *, shuffle: bool = True, seed: int = 0, drop_last: bool = True,
               sampler=None, num_workers: int = 0, **kw) -> DataLoader:
        """A DataLoader of whole batches through :meth:`get_batch` (``sampler`` e.g. a DistributedSampler)."""
        if sampler is None:
            sampler = (RandomSampler(self, generator=torch.Generator().manual_seed(seed)) if shuffle
                       else SequentialSampler(self))
        return DataLoader(self, batch_size=None, sampler=BatchSampler(sampler, batch_size, drop_last),
                          num_workers=num_workers, **kw)

    # -- bookkeeping ------------------------------------------------------------------------------
    def routes(self) -> list[tuple[str, str]]:
        """(dataset path, route key) of every route with a sample here."""
        return [(c.dataset, c.routes[r].key) for c, rows in self.parts for r in np.unique(c.sample_route[rows])]

    @property
    def skipped(self) -> list[dict]:
        """The undecodable frame files of this split's routes (cache records plus ``dataset``)."""
        mine = set(self.routes())
        return [{"dataset": c.dataset, **s} for c, _ in self.parts for s in c.skipped_frames
                if (c.dataset, s["route"]) in mine]

    @property
    def skipped_frames(self) -> int:
        return len(self.skipped)

    @property
    def skipped_samples(self) -> int:
        return sum(s["samples"] for s in self.skipped)

    def describe(self) -> dict:
        """Datasets (path, index hash, cache key), route and sample counts: for the checkpoint's config."""
        return {"samples": len(self), "routes": len(self.routes()), "skipped_frames": self.skipped_frames,
                "datasets": [{"path": c.dataset, "index_sha256": c.meta["dataset"]["index_sha256"],
                              "cache": c.path.name, "samples": len(rows)} for c, rows in self.parts]}


def _rank(seed: int, key: str) -> str:
    return hashlib.sha256(f"{seed}:{key}".encode()).hexdigest()


def split_routes(caches: Sequence[SampleCache], *, val: Sequence[SampleCache] = (), val_towns: Sequence[str] = (),
                 val_fraction: float | None = None, seed: int = 0) -> tuple[list[Part], list[Part]]:
    """Whole routes into (training, validation) parts; never one route in both.

    Validation gets every route of the ``val`` caches (separate datasets), the routes of
    ``caches`` in ``val_towns``, and ``val_fraction`` of the remaining routes with samples, chosen
    by the hash of (``seed``, route key): deterministic, the same route of two datasets (e.g. two
    experts) lands on the same side, and a grown dataset keeps most of its choice.  An empty
    training split, or a requested validation split that is empty, raises :class:`DatasetError`.
    """
    paths = [c.dataset for c in (*caches, *val)]
    twice = sorted({p for p in paths if paths.count(p) > 1})
    if twice:
        raise DatasetError("dataset given twice (training and validation datasets must differ)", file=twice[0])
    towns = {r.town for c in caches for r in c.routes}
    unknown = sorted(set(val_towns) - towns)
    if unknown:
        raise DatasetError(f"no route of town {unknown[0]!r} in the training datasets",
                           hint=f"towns: {', '.join(sorted(towns))}")
    val_fraction = val_fraction or 0.0
    if not 0.0 <= val_fraction < 1.0:
        raise DatasetError(f"--val-fraction {val_fraction} outside [0, 1)")
    counts = [np.bincount(c.sample_route, minlength=len(c.routes)) for c in caches]
    to_val = [{r for r, rt in enumerate(c.routes) if rt.town in val_towns} for c in caches]
    rest = [(_rank(seed, rt.key), ci, r) for ci, c in enumerate(caches) for r, rt in enumerate(c.routes)
            if counts[ci][r] and r not in to_val[ci]]
    if val_fraction > 0:
        k = max(1, round(val_fraction * len(rest)))
        if k >= len(rest):
            raise DatasetError(f"--val-fraction {val_fraction} of {len(rest)} routes leaves no training route")
        for _, ci, r in sorted(rest)[:k]:
            to_val[ci].add(r)
    train = [(c, np.flatnonzero(~np.isin(c.sample_route, list(v)))) for c, v in zip(caches, to_val)]
    held = [(c, np.flatnonzero(np.isin(c.sample_route, list(v)))) for c, v in zip(caches, to_val)]
    held += [(c, np.arange(len(c))) for c in val]
    if not sum(len(r) for _, r in train):
        raise DatasetError("the split leaves no training sample")
    if (val or val_towns or val_fraction) and not sum(len(r) for _, r in held):
        raise DatasetError("the validation split has no sample")
    return [p for p in train if len(p[1])], [p for p in held if len(p[1])]


def load_datasets(data: Sequence[str | Path], cfg: PreprocessConfig, *, val: Sequence[str | Path] = (),
                  val_towns: Sequence[str] = (), val_fraction: float | None = None, seed: int = 0,
                  names: Sequence[str] | None = None, workers: int = 1, progress: bool = True,
                  cache_root: str | Path | None = None) -> tuple[DrivingDataset, DrivingDataset | None]:
    """(training, validation or None when none was asked for) over the folders ``data`` (+ ``val``).

    Every folder is validated first (:func:`mmfn.train.cache.open_dataset`), then its cache is
    built once (``workers`` processes, a progress bar) or reused.
    """
    if not data:
        raise DatasetError("no training dataset given")
    folders = [open_dataset(p) for p in data]
    val_folders = [open_dataset(p) for p in val]
    opts = {"workers": workers, "progress": progress, "cache_root": cache_root}
    caches = [get_cache(f, cfg, **opts) for f in folders]
    val_caches = [get_cache(f, cfg, **opts) for f in val_folders]
    train, held = split_routes(caches, val=val_caches, val_towns=val_towns, val_fraction=val_fraction, seed=seed)
    return DrivingDataset(train, names), (DrivingDataset(held, names) if held else None)
