"""The leaderboard results / checkpoint file (spec 5) and its companion CSV, written atomically.

Every write replaces the whole file through a temporary file in the same folder (write, fsync,
``os.replace``), so the file on disk is always a complete, valid JSON document.
"""

from __future__ import annotations

import contextlib
import csv
import io
import json
import os
import tempfile
from collections.abc import Sequence
from dataclasses import dataclass, replace
from pathlib import Path

from mmfnsim.errors import CheckpointError
from mmfnsim.leaderboard.statistics import (
    DEFAULT_PER_KM,
    INFRACTION_KEYS,
    STATUS_STARTED,
    RouteRecord,
    compute_global,
)

CSV_COLUMNS = ("index", "route_id", "status", "driving_score", "route_completion", "infraction_penalty",
               *INFRACTION_KEYS, "duration_game", "route_length")


@dataclass
class Checkpoint:
    """A results file as read from disk: raw JSON, parsed records, ``progress`` (None if not set)."""

    path: Path
    data: dict
    records: list[RouteRecord]
    progress: list[int] | None


def _progress(value, path: Path) -> list[int] | None:
    if value in (None, []):
        return None
    if (not isinstance(value, list) or len(value) != 2
            or not all(isinstance(v, int) and not isinstance(v, bool) for v in value)):
        raise CheckpointError(f"_checkpoint.progress must be [next_route, total_routes], got {value!r}",
                              file=str(path))
    return list(value)


def comparable_records(path: str | Path) -> list[dict]:
    """The records of a results file as dicts without their wall time (``meta.duration_system``): what two
    runs of the same evaluation must share bit for bit, whatever the workers or backend."""
    out = []
    for rec in read_checkpoint(path).records:
        d = rec.to_dict()
        d["meta"].pop("duration_system")
        out.append(d)
    return out


def read_checkpoint(path: str | Path) -> Checkpoint:
    """Read and validate a results file (ours or CARLA's); raises :class:`CheckpointError`."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as err:
        reason = getattr(err, "strerror", None) or err
        raise CheckpointError(f"cannot read results file: {reason}", file=str(path)) from None
    try:
        data = json.loads(text)
    except json.JSONDecodeError as err:
        raise CheckpointError(f"not a valid JSON results file ({err.msg})", file=str(path),
                              line=err.lineno) from None
    checkpoint = data.get("_checkpoint") if isinstance(data, dict) else None
    if not isinstance(checkpoint, dict) or not isinstance(checkpoint.get("records", []), list):
        raise CheckpointError("not a leaderboard results file (no '_checkpoint.records' list)",
                              file=str(path))
    records = []
    for i, record in enumerate(checkpoint.get("records", [])):
        try:
            records.append(RouteRecord.from_dict(record, where=f"_checkpoint.records[{i}]"))
        except CheckpointError as err:
            raise CheckpointError(err.message, file=str(path)) from None
    return Checkpoint(path, data, records, _progress(checkpoint.get("progress"), path))


def _fresh(total_routes: int) -> dict:
    return {
        "_checkpoint": {"global_record": {}, "progress": [0, total_routes], "records": []},
        "entry_status": STATUS_STARTED, "eligible": False, "sensors": [], "values": [], "labels": [],
    }


def _atomic_write(path: Path, text: str) -> None:
    """Write ``text`` to ``path`` through a fsync'ed temporary file and ``os.replace``."""
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "w", encoding="utf-8", newline="") as handle:
            os.fchmod(handle.fileno(), 0o644)
            handle.write(text)
            handle.flush()
            os.fsync(handle.fileno())
        os.replace(tmp, path)
    except BaseException:
        with contextlib.suppress(OSError):
            os.unlink(tmp)
        raise
    with contextlib.suppress(OSError):
        dir_fd = os.open(path.parent, os.O_RDONLY)
        try:
            os.fsync(dir_fd)
        finally:
            os.close(dir_fd)


def _csv_row(record: RouteRecord) -> list:
    counts = record.counts()
    return [record.index, record.route_id, record.status, record.driving_score, record.route_completion,
            record.infraction_penalty, *(counts[key] for key in INFRACTION_KEYS),
            record.meta.get("duration_game", ""), record.route_length]


class ResultsFile:
    """The checkpoint JSON of one evaluation run plus ``<stem>.csv`` (one row per route)."""

    def __init__(self, path: str | Path):
        self.path = Path(path)
        self.csv_path = self.path.with_suffix(".csv")
        self.records: list[RouteRecord] = []
        self.progress: list[int] = [0, 0]
        self._data: dict = {}

    def load(self) -> Checkpoint:
        """Read the file on disk (does not change this object)."""
        return read_checkpoint(self.path)

    def start(self, total_routes: int, resume: bool = False) -> int:
        """Begin a run of ``total_routes``; returns the index of the next route to run.

        Without ``resume`` the file is replaced by an empty checkpoint. With ``resume`` an existing file is
        continued from ``progress[0]`` keeping all its records (each marked ``resumed``); a missing file
        starts fresh, and an unreadable or mismatching one raises :class:`CheckpointError`.
        """
        if total_routes < 1:
            raise ValueError("total_routes must be at least 1")
        self.path.parent.mkdir(parents=True, exist_ok=True)
        if resume and self.path.exists():
            self._resume(total_routes)
        else:
            self._data = _fresh(total_routes)
            self.records = []
            self.progress = [0, total_routes]
        self._write()
        return self.progress[0]

    def _resume(self, total_routes: int) -> None:
        hint = "fix or remove the file, or run without --resume"
        try:
            checkpoint = self.load()
        except CheckpointError as err:
            raise CheckpointError(f"cannot resume: {err.message}", file=str(self.path), line=err.line,
                                  hint=hint) from None
        progress = checkpoint.progress
        if progress is None or progress[1] != total_routes or not 0 <= progress[0] <= total_routes:
            raise CheckpointError(f"cannot resume: progress {progress} does not fit a run of {total_routes} "
                                  "routes", file=str(self.path), hint=hint)
        self._data = checkpoint.data
        self.records = [replace(record, resumed=True) for record in checkpoint.records]
        self.progress = progress

    def save_record(self, record: RouteRecord, next_index: int | None = None) -> None:
        """Insert ``record`` (or overwrite the one with the same index) and write; entry_status -> Started.

        With ``next_index`` the progress is updated in the same atomic write.
        """
        if next_index is not None:
            self.progress = [next_index, self.progress[1]]
        for position, existing in enumerate(self.records):
            if existing.index >= record.index:
                if existing.index == record.index:
                    self.records[position] = record
                else:
                    self.records.insert(position, record)
                break
        else:
            self.records.append(record)
        self.set_entry_status(STATUS_STARTED, False)

    def set_progress(self, next_index: int) -> None:
        """Record that the next route to run is ``next_index`` and write."""
        self.progress = [next_index, self.progress[1]]
        self._write()

    def set_entry_status(self, status: str, eligible: bool = False) -> None:
        """Set the top-level ``entry_status`` / ``eligible`` (e.g. 'Crashed', 'Rejected') and write."""
        self._data["entry_status"] = status
        self._data["eligible"] = eligible
        self._write()

    def finish(self, per_km: str = DEFAULT_PER_KM, sensors: Sequence[str] | None = None) -> dict:
        """Compute the global statistics, write them (with the per-km variant used) and return them."""
        summary = compute_global(self.records, self.progress[1], per_km=per_km, progress=self.progress)
        summary["global_record"]["meta"]["per_km"] = per_km
        self._data["_checkpoint"]["global_record"] = summary["global_record"]
        for key in ("values", "labels", "entry_status", "eligible"):
            self._data[key] = summary[key]
        self._data["per_km"] = per_km
        if sensors is not None:
            self._data["sensors"] = list(sensors)
        self._write()
        return summary

    def _write(self) -> None:
        if not self._data:
            raise CheckpointError("results file used before start()", file=str(self.path))
        self._data["_checkpoint"]["records"] = [record.to_dict() for record in self.records]
        self._data["_checkpoint"]["progress"] = list(self.progress)
        buffer = io.StringIO()
        writer = csv.writer(buffer, lineterminator="\n")
        writer.writerow(CSV_COLUMNS)
        writer.writerows(_csv_row(record) for record in self.records)
        try:
            _atomic_write(self.path, json.dumps(self._data, indent=4, sort_keys=True))
            _atomic_write(self.csv_path, buffer.getvalue())
        except OSError as err:
            raise CheckpointError(f"cannot write results: {err}", file=str(self.path)) from None
