"""``mmfn-collect --stats DIR``: frames per town, hours of driving, disk use, label distributions.

Reads the ``route.json`` of every finished route (their per-route counters, so 100 000 frames
cost no JSON parsing per frame) and walks the folder once for the sizes on disk.
"""

from __future__ import annotations

import json
import math
import os
from collections import Counter
from pathlib import Path

from mmfn.data.dataset_index import INDEX, ROUTE_FILE, read_index
from mmfn.data.formats import FOLDERS
from mmfnsim.errors import DatasetError

__all__ = ["dataset_stats", "format_stats"]

DT = 0.05


def _route_files(root: Path, index: dict | None) -> list[Path]:
    if index is None:
        return sorted(root.glob(f"**/{ROUTE_FILE}"))
    routes = index.get("routes", [])
    if not isinstance(routes, list) or not all(isinstance(r, dict) and isinstance(r.get("folder"), str)
                                               for r in routes):
        raise DatasetError("malformed index: 'routes' must be a list of objects with a 'folder'",
                           file=str(root / INDEX))
    return [root / r["folder"] / ROUTE_FILE for r in routes]


def _count(value) -> bool:
    return isinstance(value, int) and not isinstance(value, bool) and value >= 0


def _number(value) -> bool:
    return isinstance(value, int | float) and not isinstance(value, bool) and math.isfinite(value)


def _summary(path: Path) -> dict | None:
    """A route.json with the fields the statistics read, checked; None when unreadable (half-written)."""
    try:
        r = json.loads(path.read_text())
    except (OSError, ValueError):   # ValueError: invalid JSON or not UTF-8
        return None
    st = r.get("stats", {}) if isinstance(r, dict) else None
    problem = None
    if not isinstance(r, dict) or not isinstance(st, dict):
        problem = "not a JSON object with a 'stats' object"
    elif not isinstance(r.get("town"), str) or not _count(r.get("frames")) or not _count(r.get("ticks")):
        problem = "'town' must be a string, 'frames' and 'ticks' counts"
    elif not all(_number(st.get(k, 0)) for k in ("distance_m", "brake_frames", "speed_sum")):
        problem = "stats 'distance_m', 'brake_frames', 'speed_sum' must be numbers"
    elif not all(isinstance(st.get(k, {}), dict) and all(_number(v) for v in st.get(k, {}).values())
                 for k in ("commands", "hazards", "weathers")):
        problem = "stats 'commands', 'hazards', 'weathers' must map names to numbers"
    if problem:
        raise DatasetError(f"malformed route summary: {problem}", file=str(path))
    return r


def _disk(root: Path) -> tuple[int, Counter, int]:
    """(total bytes, bytes per frame folder kind, files)."""
    total, files = 0, 0
    kinds: Counter = Counter()
    for dirpath, _dirs, names in os.walk(root):
        kind = os.path.basename(dirpath)
        for name in names:
            try:
                size = os.stat(os.path.join(dirpath, name)).st_size
            except OSError:
                continue
            total += size
            files += 1
            if kind in FOLDERS:
                kinds[kind] += size
    return total, kinds, files


def dataset_stats(root: str | Path) -> dict:
    """The statistics of a dataset folder; raises :class:`DatasetError` on a malformed index or route.json."""
    root = Path(root)
    if not root.is_dir():
        raise DatasetError("dataset folder not found", file=str(root))
    index = read_index(root)
    if index is not None and not isinstance(index, dict):
        raise DatasetError("malformed index: not a JSON object", file=str(root / INDEX))
    towns: dict[str, dict] = {}
    commands: Counter = Counter()
    hazards: Counter = Counter()
    weathers: Counter = Counter()
    status: Counter = Counter()
    brake = 0
    speed_sum = 0.0
    routes = 0
    for path in _route_files(root, index):
        r = _summary(path)
        if r is None:
            continue
        routes += 1
        st = r.get("stats", {})
        t = towns.setdefault(r["town"], {"routes": 0, "frames": 0, "hours": 0.0, "km": 0.0})
        t["routes"] += 1
        t["frames"] += int(r["frames"])
        t["hours"] += int(r["ticks"]) * DT / 3600.0
        t["km"] += float(st.get("distance_m", 0.0)) / 1000.0
        commands.update(st.get("commands", {}))
        hazards.update(st.get("hazards", {}))
        weathers.update(st.get("weathers", {}))
        brake += int(st.get("brake_frames", 0))
        speed_sum += float(st.get("speed_sum", 0.0))
        status[str(r.get("status", "?"))] += 1
    frames = sum(t["frames"] for t in towns.values())
    total, kinds, files = _disk(root)
    per = (lambda v: v / frames) if frames else (lambda v: 0.0)
    index = index or {}
    return {
        "root": str(root), "expert": index.get("expert"), "seed": index.get("seed"),
        "complete": index.get("complete"), "routes": routes, "frames": frames,
        "hours": sum(t["hours"] for t in towns.values()), "km": sum(t["km"] for t in towns.values()),
        "towns": dict(sorted(towns.items())),
        "disk_bytes": total, "files": files, "bytes_per_frame": per(sum(kinds.values())),
        "bytes_per_frame_by_folder": {k: per(kinds[k]) for k in FOLDERS},
        "commands": {k: v / frames if frames else 0.0 for k, v in sorted(commands.items())},
        "hazards": {k: v / frames if frames else 0.0 for k, v in sorted(hazards.items())},
        "brake": brake / frames if frames else 0.0, "mean_speed": speed_sum / frames if frames else 0.0,
        "weathers": {k: v / frames if frames else 0.0 for k, v in sorted(weathers.items())},
        "status": dict(sorted(status.items())),
    }


def _size(n: float) -> str:
    for unit in ("B", "kB", "MB", "GB", "TB"):
        if abs(n) < 1000 or unit == "TB":
            return f"{n:.1f} {unit}" if unit != "B" else f"{n:.0f} B"
        n /= 1000.0
    return f"{n:.1f} TB"


def format_stats(s: dict) -> str:
    lines = [f"dataset {s['root']}: expert {s['expert']}, seed {s['seed']}, "
             f"{'complete' if s['complete'] else 'incomplete'}",
             f"{'town':<14}{'routes':>8}{'frames':>10}{'hours':>8}{'km':>9}"]
    for name, t in s["towns"].items():
        lines.append(f"{name:<14}{t['routes']:>8}{t['frames']:>10}{t['hours']:>8.2f}{t['km']:>9.2f}")
    lines.append(f"{'total':<14}{s['routes']:>8}{s['frames']:>10}{s['hours']:>8.2f}{s['km']:>9.2f}")
    per = ", ".join(f"{k} {_size(v)}" for k, v in s["bytes_per_frame_by_folder"].items())
    lines.append(f"disk: {_size(s['disk_bytes'])} in {s['files']} files; {_size(s['bytes_per_frame'])} per frame "
                 f"({per})")

    def dist(d: dict) -> str:
        return ", ".join(f"{k} {100 * v:.1f}%" for k, v in d.items()) or "-"

    lines.append(f"commands: {dist(s['commands'])}")
    lines.append(f"hazards (frames with): {dist(s['hazards'])}; brake {100 * s['brake']:.1f}%; "
                 f"mean speed {s['mean_speed']:.2f} m/s")
    lines.append(f"weathers: {dist(s['weathers'])}")
    lines.append("route status: " + ", ".join(f"{k} {v}" for k, v in s["status"].items()))
    return "\n".join(lines)
