"""The immutable Town: a carla.Map equivalent built from an OpenDRIVE file.

Build once (``Town.load``), share freely: nothing in a Town changes after construction, so one
instance serves any number of Worlds and threads.  Queries are vectorised over points.
"""

from __future__ import annotations

import math
import time
from bisect import bisect_left
from dataclasses import dataclass
from functools import cached_property
from pathlib import Path

import numpy as np
from scipy.spatial import cKDTree

from mmfnsim.errors import MapError
from mmfnsim.geometry.frames import GeoReference
from mmfnsim.jit import kernel, py_hypot
from mmfnsim.map import cache
from mmfnsim.map.build import build_lanes
from mmfnsim.map.features import FeatureBuilder, Signal, StaticObject
from mmfnsim.map.point_grid import PointGrid
from mmfnsim.map.types import LaneType, MarkingType
from mmfnsim.map.waypoint import Waypoint
from mmfnsim.opendrive.parser import parse_string, read_text

_REQUIRED = ("points", "heading", "s", "width", "along", "lane_start", "lane_count", "succ_ptr", "pred_ptr")
_MAX_BRANCH_DEPTH = 256
_SAME_LEVEL_DZ = 3.0   # metres: a lane this much above or below a point is on another level
GRID_CELL = 4.0        # metres: bucket size of the single-point lookup grid


@dataclass(frozen=True)
class Junction:
    id: int
    lanes: tuple[int, ...]          # lane indices of the connecting lanes
    incoming: tuple[int, ...]       # lane indices that lead into the junction
    center: np.ndarray              # (2,) bounding-box centre
    extent: np.ndarray              # (2,) bounding-box half size


@dataclass(frozen=True)
class Marking:
    points: np.ndarray              # (K, 2)
    type: MarkingType
    color: str                      # "white" or "yellow"
    lane_change: int                # raw laneChange code of the mark (1 increase, 2 decrease, 3 both)


class LaneTable:
    """Per-lane arrays (index = lane index), read-only views into the Town's arrays."""

    def __init__(self, a: dict[str, np.ndarray]):
        self.road = a["lane_road"]
        self.section = a["lane_section"]
        self.lane_id = a["lane_lane_id"]
        self.type = a["lane_type"]
        self.junction = a["lane_junction"]
        self.start = a["lane_start"]
        self.count = a["lane_count"]
        self.length = a["lane_length"]
        self.speed = a["lane_speed"]
        self.left = a["lane_left"]
        self.right = a["lane_right"]
        self.succ_ptr, self.succ_idx = a["succ_ptr"], a["succ_idx"]
        self.pred_ptr, self.pred_idx = a["pred_ptr"], a["pred_idx"]

    def __len__(self) -> int:
        return len(self.road)

    def successors(self, lane: int) -> np.ndarray:
        return self.succ_idx[self.succ_ptr[lane]:self.succ_ptr[lane + 1]]

    def predecessors(self, lane: int) -> np.ndarray:
        return self.pred_idx[self.pred_ptr[lane]:self.pred_ptr[lane + 1]]


@dataclass(frozen=True)
class WaypointBatch:
    """Vectorised result of :meth:`Town.get_waypoints` (one row per query point; lane -1 = none)."""

    lane: np.ndarray
    along: np.ndarray
    x: np.ndarray
    y: np.ndarray
    z: np.ndarray
    yaw: np.ndarray
    lane_width: np.ndarray
    distance: np.ndarray           # distance from the query point to the lane centre line
    lateral: np.ndarray            # signed lateral offset of the query point (+ = left of the lane)
    road_id: np.ndarray
    lane_id: np.ndarray
    is_junction: np.ndarray
    junction_id: np.ndarray
    inside: np.ndarray             # the point lies within the lane's width


_SHARED: dict[str, Town] = {}


class Town:
    """A town built from an OpenDRIVE file (see docs/architecture.md for the API)."""

    def __init__(self, arrays: dict[str, np.ndarray], meta: dict, path: str, name: str, load_s: float = 0.0):
        self._a = arrays
        self.meta = meta
        self.path = path
        self.name = name
        self.load_s = load_s
        self.lanes = LaneTable(arrays)
        self.points = arrays["points"]
        self.heading = arrays["heading"]
        self.width = arrays["width"]
        self.s = arrays["s"]
        self.along = arrays["along"]
        self.geo = GeoReference.parse(meta.get("geo_reference", ""))
        self.warnings: list[str] = list(meta.get("warnings", []))
        signals = [Signal.from_json(d) for d in meta["signals"]]
        self.traffic_lights: list[Signal] = [s for s in signals if s.kind == "traffic_light"]
        self.stop_signs: list[Signal] = [s for s in signals if s.kind == "stop"]
        self.spawn_points: np.ndarray = arrays["spawn_points"]
        self.junctions: dict[int, Junction] = {
            int(j): Junction(int(j), tuple(d["lanes"]), tuple(d["incoming"]), np.array(d["center"]),
                             np.array(d["extent"])) for j, d in meta["junctions"].items()}
        self._lane_of_point = np.repeat(np.arange(len(self.lanes)), self.lanes.count)
        self._indexes: dict = {}
        self._lane_key = {(int(r), int(sec), int(lid)): i for i, (r, sec, lid) in
                          enumerate(zip(self.lanes.road, self.lanes.section, self.lanes.lane_id))}

    # -- construction -----------------------------------------------------------------------
    @classmethod
    def load(cls, town: str | Path, maps_dir: str | Path | None = None, use_cache: bool = True) -> Town:
        """A shipped town by name, a name found in ``maps_dir``, or a path to an ``.xodr`` file."""
        path = resolve_town_path(town, maps_dir)
        return cls.from_file(path, use_cache=use_cache)

    @classmethod
    def shared(cls, path: str | Path) -> Town:
        """One Town per path and process, so that evaluation and collection workers reuse a town
        (and what sensors and the traffic manager memoise on it) across routes."""
        key = str(path)
        if key not in _SHARED:
            _SHARED[key] = cls.load(key)
        return _SHARED[key]

    @classmethod
    def from_file(cls, path: str | Path, use_cache: bool = True) -> Town:
        start = time.perf_counter()
        path = Path(path)
        try:
            raw = path.read_bytes()
        except FileNotFoundError:
            raise MapError("file not found", file=str(path)) from None
        except OSError as err:
            raise MapError(f"cannot read file: {err.strerror}", file=str(path)) from None
        key = cache.content_key(raw)
        hit = cache.load(key, _REQUIRED) if use_cache else None
        if hit is None:
            arrays, meta = build_town(read_text(path), str(path))
            if use_cache:
                cache.save(key, arrays, meta)
        else:
            arrays, meta = hit
        return cls(arrays, meta, str(path), path.stem, time.perf_counter() - start)

    @classmethod
    def from_string(cls, text: str, name: str = "string", use_cache: bool = False) -> Town:
        """A Town from OpenDRIVE text (e.g. the OpenDRIVE pseudo-sensor's); ``use_cache`` as :meth:`from_file`."""
        key = cache.content_key(text.encode()) if use_cache else None
        hit = cache.load(key, _REQUIRED) if use_cache else None
        if hit is None:
            arrays, meta = build_town(text, f"<{name}>")
            if use_cache:
                cache.save(key, arrays, meta)
        else:
            arrays, meta = hit
        return cls(arrays, meta, "", name)

    @cached_property
    def xodr(self) -> str:
        """The OpenDRIVE text (the ``sensor.opendrive_map`` payload)."""
        return read_text(self.path) if self.path else ""

    @cached_property
    def objects(self) -> list[StaticObject]:
        a = self._a
        ptr, info = a["object_ptr"], self.meta["objects"]
        return [StaticObject(o["id"], o["name"], o["type"], a["object_points"][ptr[i]:ptr[i + 1]], o["z0"],
                             o["height"]) for i, o in enumerate(info)]

    # -- waypoints --------------------------------------------------------------------------
    def waypoint_at(self, lane: int, along: float) -> Waypoint:
        """The waypoint of lane ``lane`` at ``along`` metres (road s) from its start."""
        pose = self._pose_at(lane, along)
        _, _, _, _, _, lane_change, lmark, rmark = self._py_lanes
        jj = pose[-1]
        return Waypoint(self, lane, *pose[:-1], lane_change[jj], lmark[jj], rmark[jj])

    def _pose_at(self, lane: int, along: float) -> tuple[float, float, float, float, float, float, float, int]:
        """(along clipped to the lane, x, y, z, yaw, road s, width, nearer sample) of lane ``lane`` at ``along``."""
        px, py, pz, width, al, _, _ = self._py
        heading, road_s, start, count, length, _, _, _ = self._py_lanes
        st, n = start[lane], count[lane]
        along = min(max(along, 0.0), length[lane])
        if n == 1:
            j, f = st, 0.0
        else:
            k = min(max(bisect_left(al, along, st, st + n) - st, 1), n - 1)
            span = al[st + k] - al[st + k - 1]
            f = (along - al[st + k - 1]) / span if span > 0 else 0.0
            j = st + k - 1
        j1 = j + 1 if n > 1 else j
        jj = j if f < 0.5 or n == 1 else j + 1
        h0 = heading[j]
        yaw = h0 + math.remainder(heading[j1] - h0, 2 * math.pi) * f
        return (along, px[j] + (px[j1] - px[j]) * f, py[j] + (py[j1] - py[j]) * f, pz[j] + (pz[j1] - pz[j]) * f,
                math.remainder(yaw, 2 * math.pi), road_s[j] + (road_s[j1] - road_s[j]) * f,
                width[j] + (width[j1] - width[j]) * f, jj)

    @cached_property
    def _global_key(self) -> np.ndarray:
        """Monotonic key (lane * 1e7 + along) for vectorised per-lane lookups."""
        return self._lane_of_point * 1e7 + self.along

    def waypoints_at(self, lanes, alongs) -> list[Waypoint]:
        """Vectorised :meth:`waypoint_at` for many (lane, along) pairs."""
        lanes = np.asarray(lanes, dtype=np.int64)
        if lanes.size == 0:
            return []
        alongs = np.clip(np.asarray(alongs, dtype=float), 0.0, self.lanes.length[lanes])
        st = self.lanes.start[lanes]
        last = st + self.lanes.count[lanes] - 1
        k = np.searchsorted(self._global_key, lanes * 1e7 + alongs, side="left")
        k = np.minimum(np.maximum(k, st + 1), np.maximum(last, st + 1))
        j = np.minimum(k - 1, last)
        k = np.minimum(k, last)
        span = self.along[k] - self.along[j]
        f = np.where(span > 0, (alongs - self.along[j]) / np.where(span > 0, span, 1.0), 0.0)
        p = self.points[j] + (self.points[k] - self.points[j]) * f[:, None]
        h0 = self.heading[j]
        yaw = h0 + (np.remainder(self.heading[k] - h0 + np.pi, 2 * np.pi) - np.pi) * f
        yaw = np.remainder(yaw + np.pi, 2 * np.pi) - np.pi
        sv = self.s[j] + (self.s[k] - self.s[j]) * f
        wv = self.width[j] + (self.width[k] - self.width[j]) * f
        jj = np.where(f < 0.5, j, k)
        a = self._a
        cols = zip(lanes.tolist(), alongs.tolist(), p[:, 0].tolist(), p[:, 1].tolist(), p[:, 2].tolist(),
                   yaw.tolist(), sv.tolist(), wv.tolist(), a["lane_change"][jj].tolist(), a["lmark"][jj].tolist(),
                   a["rmark"][jj].tolist())
        return [Waypoint(self, *c) for c in cols]

    def waypoint(self, road_id: int, section_id: int, lane_id: int, s: float) -> Waypoint | None:
        """CARLA ``get_waypoint_xodr``: the waypoint of a lane at road coordinate ``s``."""
        lane = self._lane_key.get((road_id, section_id, lane_id))
        if lane is None:
            return None
        return self.waypoint_at(lane, abs(s - float(self.s[self.lanes.start[lane]])))

    def _index(self, lane_type: int) -> tuple[cKDTree, np.ndarray]:
        lane_type = int(lane_type)
        if lane_type not in self._indexes:
            ok = (self.lanes.type & lane_type) != 0
            ids = np.flatnonzero(ok[self._lane_of_point] & (self.width > 1e-3))
            if ids.size == 0:
                ids = np.flatnonzero(ok[self._lane_of_point])
            if ids.size == 0:
                raise MapError(f"the map has no lanes of type {LaneType(lane_type)!r}", file=self.path)
            self._indexes[lane_type] = (cKDTree(self.points[ids, :2]), ids)
        return self._indexes[lane_type]

    def get_waypoints(self, xy, lane_type: int = LaneType.DRIVING, z=None, k: int = 8) -> WaypointBatch:
        """Project points onto the nearest lane of ``lane_type`` (the containing lane when inside one)."""
        xy = np.atleast_2d(np.asarray(xy, dtype=float))[:, :2]
        if len(xy) == 1:
            return self._batch_of_one(float(xy[0, 0]), float(xy[0, 1]), lane_type, z)
        tree, ids = self._index(lane_type)
        k = min(k, len(ids))
        _, nn = tree.query(xy, k)
        nn = nn.reshape(len(xy), k)
        return self._project(xy, ids[nn], z)

    def _batch_of_one(self, x: float, y: float, lane_type: int, z) -> WaypointBatch:
        """One point through the scalar path, as a WaypointBatch of length 1."""
        zz = None if z is None else float(np.asarray(z, float).reshape(-1)[0])
        lane, along, inside = self._project_one(x, y, lane_type, zz, fallback=False)
        if lane < 0:
            tree, ids = self._index(lane_type)
            _, nn = tree.query([[x, y]], min(8, len(ids)))
            return self._project(np.array([[x, y]]), ids[np.reshape(nn, (1, -1))], z)
        _, wx, wy, wz, wyaw, _, width, _ = self._pose_at(lane, along)
        dx, dy = x - wx, y - wy
        lateral = math.cos(wyaw) * dy - math.sin(wyaw) * dx
        junction = int(self.lanes.junction[lane])
        f = np.array([along, wx, wy, wz, wyaw, width, math.hypot(dx, dy), lateral], float)
        i = np.array([lane, self.lanes.road[lane], self.lanes.lane_id[lane], junction], np.int64)
        b = np.array([junction >= 0, inside], bool)
        return WaypointBatch(
            lane=i[0:1], along=f[0:1], x=f[1:2], y=f[2:3], z=f[3:4], yaw=f[4:5], lane_width=f[5:6],
            distance=f[6:7], lateral=f[7:8], road_id=i[1:2], lane_id=i[2:3], is_junction=b[0:1],
            junction_id=i[3:4], inside=b[1:2])

    def _project(self, xy: np.ndarray, p: np.ndarray, z=None) -> WaypointBatch:
        """Project each point ``xy[i]`` onto the lane segments at candidate samples ``p[i]`` (N, k)."""
        lane = self._lane_of_point[p]
        last = self.lanes.start[lane] + self.lanes.count[lane] - 1
        a_idx = np.where(p == last, p - 1, p)
        single = self.lanes.count[lane] == 1
        a_idx = np.where(single, p, a_idx)
        b_idx = np.where(single, p, a_idx + 1)
        pa, pb = self.points[a_idx, :2], self.points[b_idx, :2]
        seg = pb - pa
        seg_len2 = np.einsum("nki,nki->nk", seg, seg)
        q = xy[:, None, :] - pa
        u = np.clip(np.einsum("nki,nki->nk", q, seg) / np.where(seg_len2 > 0, seg_len2, 1.0), 0.0, 1.0)
        u = np.where(seg_len2 > 0, u, 0.0)
        foot = pa + seg * u[..., None]
        d = np.hypot(xy[:, None, 0] - foot[..., 0], xy[:, None, 1] - foot[..., 1])
        width = self.width[a_idx] + (self.width[b_idx] - self.width[a_idx]) * u
        inside = d <= 0.5 * width + 1e-9
        if z is None:
            score = d + np.where(inside, 0.0, 1e6)
        else:  # 3D: prefer the containing lane at about this height (bridges), else the nearest in 3D
            zz = self.points[a_idx, 2] + (self.points[b_idx, 2] - self.points[a_idx, 2]) * u
            dz = np.abs(np.asarray(z, float).reshape(-1, 1) - zz)
            score = np.hypot(d, dz) + np.where(inside & (dz < _SAME_LEVEL_DZ), 0.0, 1e6)
        best = np.argmin(score, axis=1)
        r = np.arange(len(xy))
        ai, bi, uu = a_idx[r, best], b_idx[r, best], u[r, best]
        ln = lane[r, best]
        pos = self.points[ai] + (self.points[bi] - self.points[ai]) * uu[:, None]
        h0, h1 = self.heading[ai], self.heading[bi]
        yaw = h0 + np.remainder(h1 - h0 + np.pi, 2 * np.pi) - np.pi
        yaw = np.remainder(h0 + (yaw - h0) * uu + np.pi, 2 * np.pi) - np.pi
        along = self.along[ai] + (self.along[bi] - self.along[ai]) * uu
        fwd = np.stack([np.cos(yaw), np.sin(yaw)], 1)
        rel = xy - pos[:, :2]
        lateral = fwd[:, 0] * rel[:, 1] - fwd[:, 1] * rel[:, 0]
        junction = self.lanes.junction[ln]
        return WaypointBatch(
            lane=ln, along=along, x=pos[:, 0], y=pos[:, 1], z=pos[:, 2], yaw=yaw,
            lane_width=width[r, best], distance=d[r, best], lateral=lateral,
            road_id=self.lanes.road[ln], lane_id=self.lanes.lane_id[ln], is_junction=junction >= 0,
            junction_id=junction, inside=inside[r, best])

    def get_waypoint(self, x: float, y: float, z: float | None = None, project_to_road: bool = True,
                     lane_type: int = LaneType.DRIVING) -> Waypoint | None:
        """carla.Map.get_waypoint: the lane-centre waypoint nearest (x, y).

        With ``project_to_road=False`` it is None unless the point lies on a lane of ``lane_type``.
        """
        lane, along, inside = self._project_one(float(x), float(y), lane_type, z)
        if not project_to_road and not inside:
            return None
        return self.waypoint_at(lane, along)

    def _grid(self, lane_type: int) -> tuple[PointGrid, np.ndarray]:
        """The points of ``lane_type`` bucketed in GRID_CELL squares (single-point queries) and their ids."""
        key = ("grid", int(lane_type))
        if key not in self._indexes:
            _, ids = self._index(lane_type)
            self._indexes[key] = (PointGrid(self.points[ids], GRID_CELL), ids)
        return self._indexes[key]

    @cached_property
    def _py(self) -> tuple[list, list, list, list, list, list, list]:
        """Plain-Python copies of the per-point arrays for the scalar query path."""
        return (self.points[:, 0].tolist(), self.points[:, 1].tolist(), self.points[:, 2].tolist(),
                self.width.tolist(), self.along.tolist(), self._lane_of_point.tolist(),
                (self.lanes.start + self.lanes.count - 1).tolist())

    @cached_property
    def _py_lanes(self) -> tuple[list, ...]:
        """Plain-Python per-point headings, road s, lane change and markings, and per-lane start,
        count and length, for :meth:`waypoint_at`."""
        a = self._a
        return (self.heading.tolist(), self.s.tolist(), self.lanes.start.tolist(), self.lanes.count.tolist(),
                self.lanes.length.astype(float).tolist(), np.asarray(a["lane_change"]).tolist(),
                np.asarray(a["lmark"]).tolist(), np.asarray(a["rmark"]).tolist())

    def _project_one(self, x: float, y: float, lane_type: int, z: float | None, k: int = 8,
                     fallback: bool = True) -> tuple[int, float, bool]:
        """:meth:`get_waypoints` for one point: the k nearest samples of the grid cells around it
        (the k-d tree when there are none), projected onto their segments by a kernel."""
        grid, ids = self._grid(lane_type)
        near = grid.around(x, y)
        if near is None:
            return self._tree_one(x, y, lane_type, z) if fallback else (-1, 0.0, False)
        cand = ids[near]
        px, py, pz, width, along, lop, last = self._columns
        if len(cand) > k:
            cand = cand[np.argpartition(_squared_distances(cand, px, py, x, y), k)[:k]]
        best = _best_segment(cand, x, y, 0.0 if z is None else z, z is not None, px, py, pz, width, along, lop, last,
                             self.lanes.count, _SAME_LEVEL_DZ)
        if not best[3] and best[0] - 1e6 > GRID_CELL:   # nothing close in the cells: ask the tree
            return self._tree_one(x, y, lane_type, z) if fallback else (-1, 0.0, False)
        return best[1], best[2], best[3]

    @cached_property
    def _columns(self) -> tuple[np.ndarray, ...]:
        """Contiguous per-point x, y, z, width, along, lane and per-lane last point for the kernels."""
        return tuple(np.ascontiguousarray(a) for a in (
            self.points[:, 0], self.points[:, 1], self.points[:, 2], self.width.astype(float), self.along.astype(float),
            self._lane_of_point.astype(np.int64), (self.lanes.start + self.lanes.count - 1).astype(np.int64)))

    def _tree_one(self, x: float, y: float, lane_type: int, z: float | None) -> tuple[int, float, bool]:
        tree, ids = self._index(lane_type)
        _, nn = tree.query([[x, y]], min(8, len(ids)))
        batch = self._project(np.array([[x, y]]), ids[np.reshape(nn, (1, -1))], None if z is None else [z])
        return int(batch.lane[0]), float(batch.along[0]), bool(batch.inside[0])

    def is_on_road(self, xy, lane_type: int = LaneType.DRIVING) -> np.ndarray:
        """True where a point lies within a lane of ``lane_type``."""
        return self.get_waypoints(xy, lane_type).inside

    def lane_distance_bound(self, x: float, y: float, lane_type: int) -> float:
        """A lower bound of the planar distance from (x, y) to every centre line of ``lane_type``
        (inf without such lanes): the nearest sample point's distance less half the longest segment."""
        key = ("bound", int(lane_type))
        if key not in self._indexes:
            lanes = np.flatnonzero((self.lanes.type & int(lane_type)) != 0)
            pts = np.concatenate([self.lane_points(int(k))[:, :2] for k in lanes]) if len(lanes) else None
            half = max((float(np.hypot(*np.diff(self.lane_points(int(k))[:, :2], axis=0).T).max(initial=0.0))
                        for k in lanes), default=0.0) / 2
            self._indexes[key] = (None if pts is None else cKDTree(pts), half)
        tree, half = self._indexes[key]
        return math.inf if tree is None else float(tree.query((x, y))[0]) - half

    def distance_to_lane(self, xy, lane_type: int = LaneType.DRIVING) -> np.ndarray:
        """Distance from each point to the centre line of the nearest lane of ``lane_type``."""
        return self.get_waypoints(xy, lane_type).distance

    # -- graph walking ----------------------------------------------------------------------
    def _advance(self, lane: int, along: float, distance: float, depth: int = 0) -> list[Waypoint]:
        remaining = float(self.lanes.length[lane]) - along
        if distance <= remaining or depth > _MAX_BRANCH_DEPTH:
            return [self.waypoint_at(lane, along + distance)]
        out: list[Waypoint] = []
        for nxt in self.lanes.successors(lane):
            for wp in self._advance(int(nxt), 0.0, distance - remaining, depth + 1):
                if wp not in out:
                    out.append(wp)
        return out

    def _retreat(self, lane: int, along: float, distance: float, depth: int = 0) -> list[Waypoint]:
        if distance <= along or depth > _MAX_BRANCH_DEPTH:
            return [self.waypoint_at(lane, along - distance)]
        out: list[Waypoint] = []
        for prv in self.lanes.predecessors(lane):
            prv = int(prv)
            for wp in self._retreat(prv, float(self.lanes.length[prv]), distance - along, depth + 1):
                if wp not in out:
                    out.append(wp)
        return out

    def _neighbour(self, wp: Waypoint, left: bool) -> Waypoint | None:
        other = int((self.lanes.left if left else self.lanes.right)[wp.lane])
        if other < 0:
            return None
        return self.waypoint_at(other, abs(wp.s - float(self.s[self.lanes.start[other]])))

    def point_index(self, lane: int, along: float) -> int:
        """Index of the lane sample at or just before ``along``."""
        st, n = int(self.lanes.start[lane]), int(self.lanes.count[lane])
        k = int(np.searchsorted(self.along[st:st + n], along, side="right")) - 1
        return st + min(max(k, 0), n - 1)

    def lane_positions(self, lane: int, alongs: np.ndarray) -> np.ndarray:
        """(n, 3) centre-line positions of a lane at distances ``alongs`` (vectorised)."""
        st, n = int(self.lanes.start[lane]), int(self.lanes.count[lane])
        al = self.along[st:st + n]
        pts = self.points[st:st + n]
        return np.stack([np.interp(alongs, al, pts[:, i]) for i in range(3)], 1)

    def lane_yaws(self, lane: int, alongs: np.ndarray) -> np.ndarray:
        """Centre-line headings of a lane at distances ``alongs``."""
        st, n = int(self.lanes.start[lane]), int(self.lanes.count[lane])
        al = self.along[st:st + n]
        h = np.unwrap(self.heading[st:st + n])
        return np.remainder(np.interp(alongs, al, h) + np.pi, 2 * np.pi) - np.pi

    def lane_start(self, lane: int) -> Waypoint:
        return self.waypoint_at(lane, 0.0)

    def lane_end(self, lane: int) -> Waypoint:
        return self.waypoint_at(lane, float(self.lanes.length[lane]))

    def generate_waypoints(self, distance: float, lane_type: int = LaneType.DRIVING) -> list[Waypoint]:
        """Waypoints every ``distance`` metres on every lane of ``lane_type``."""
        out = []
        for lane in np.flatnonzero((self.lanes.type & int(lane_type)) != 0):
            for along in np.arange(0.0, float(self.lanes.length[lane]) + 1e-9, distance):
                out.append(self.waypoint_at(int(lane), float(along)))
        return out

    def get_topology(self) -> list[tuple[Waypoint, Waypoint]]:
        """carla.Map.get_topology: (lane start, successor start) pairs, or (start, end) at dead ends."""
        out = []
        for lane in np.flatnonzero(self.lanes.type == int(LaneType.DRIVING)):
            lane = int(lane)
            start = self.lane_start(lane)
            succ = self.lanes.successors(lane)
            if succ.size == 0:
                out.append((start, self.lane_end(lane)))
            for nxt in succ:
                out.append((start, self.lane_start(int(nxt))))
        return out

    # -- geometry for renderers and sensors ------------------------------------------------
    def lane_points(self, lane: int) -> np.ndarray:
        st, n = int(self.lanes.start[lane]), int(self.lanes.count[lane])
        return self.points[st:st + n]

    def lane_polygon(self, lane: int) -> np.ndarray:
        st, n = int(self.lanes.start[lane]), int(self.lanes.count[lane])
        return np.concatenate([self._a["left_border"][st:st + n], self._a["right_border"][st:st + n][::-1]])

    @cached_property
    def _lane_boxes(self) -> np.ndarray:
        lb, rb = self._a["left_border"], self._a["right_border"]
        both_min = np.minimum(lb, rb)
        both_max = np.maximum(lb, rb)
        starts = self.lanes.start
        lo = np.minimum.reduceat(both_min, starts, axis=0)
        hi = np.maximum.reduceat(both_max, starts, axis=0)
        return np.concatenate([lo, hi], 1)

    def lanes_in_box(self, xmin: float, ymin: float, xmax: float, ymax: float,
                     lane_type: int = LaneType.ANY) -> np.ndarray:
        """Indices of lanes of ``lane_type`` whose bounding box intersects the box."""
        b = self._lane_boxes
        hit = (b[:, 0] <= xmax) & (b[:, 2] >= xmin) & (b[:, 1] <= ymax) & (b[:, 3] >= ymin)
        return np.flatnonzero(hit & ((self.lanes.type & int(lane_type)) != 0))

    @cached_property
    def markings(self) -> list[Marking]:
        """Painted lines: every lane's outer border plus the centre line once per road section."""
        a = self._a
        out: list[Marking] = []
        colors = a["mark_color"]
        for lane in range(len(self.lanes)):
            st, n = int(self.lanes.start[lane]), int(self.lanes.count[lane])
            sides = [("right_border", "rmark", "rmark_change")]
            lid = int(self.lanes.lane_id[lane])
            if lid == -1 or (lid == 1 and int(self.lanes.right[lane]) < 0 and int(self.lanes.left[lane]) < 0):
                sides.append(("left_border", "lmark", "lmark_change"))
            for border, mark, change in sides:
                types = a[mark][st:st + n]
                cuts = np.flatnonzero(np.diff(types) != 0) + 1
                for lo, hi in zip(np.r_[0, cuts], np.r_[cuts, n]):
                    t = int(types[lo])
                    if t == MarkingType.NONE or min(hi + 1, n) - lo < 2:
                        continue
                    color = "yellow" if colors[st + lo] == 1 and border == "left_border" else "white"
                    out.append(Marking(a[border][st + lo:min(hi + 1, n) + st].copy(), MarkingType(t), color,
                                       int(a[change][st + lo])))
        return out

    @property
    def driving_lane_km(self) -> float:
        return float(self.lanes.length[self.lanes.type == int(LaneType.DRIVING)].sum() / 1000.0)

    def link_continuity(self, lane_type: int = LaneType.DRIVING) -> dict:
        """How many successor links were checked and how far successors start from their predecessor's end."""
        gaps = []
        for lane in np.flatnonzero((self.lanes.type & int(lane_type)) != 0):
            end = self.points[self.lanes.start[lane] + self.lanes.count[lane] - 1, :2]
            for nxt in self.lanes.successors(int(lane)):
                gaps.append(float(np.hypot(*(self.points[self.lanes.start[nxt], :2] - end))))
        gaps_a = np.array(gaps)
        return {"links_checked": len(gaps), "link_gaps_over_5cm": int((gaps_a > 0.05).sum()),
                "max_link_gap_m": float(gaps_a.max()) if len(gaps) else 0.0}

    @cached_property
    def planner(self):
        from mmfnsim.map.planner import GlobalRoutePlanner
        return GlobalRoutePlanner(self)

    def __repr__(self) -> str:
        return f"Town({self.name!r}, lanes={len(self.lanes)}, driving_km={self.driving_lane_km:.1f})"


def build_town(text: str, path: str) -> tuple[dict[str, np.ndarray], dict]:
    """Parse and build: the arrays and metadata a Town (and its cache entry) is made of."""
    odr = parse_string(text, path)
    data, builder = build_lanes(odr)
    arrays = data.arrays
    starts = arrays["lane_start"]
    first_s = np.repeat(arrays["s"][starts], arrays["lane_count"])
    arrays["along"] = np.abs(arrays["s"] - first_s)
    colors = np.zeros(len(arrays["s"]), np.int8)
    arrays["mark_color"] = colors
    features = FeatureBuilder(builder, arrays)
    signals = features.signals()
    objects = features.objects()
    arrays["spawn_points"] = features.spawn_points()
    pts = [o.footprint for o in objects]
    arrays["object_points"] = np.concatenate(pts) if pts else np.zeros((0, 2))
    arrays["object_ptr"] = np.r_[0, np.cumsum([len(p) for p in pts])].astype(np.int64)
    meta = dict(data.meta)
    meta.update(
        geo_reference=odr.header.geo_reference,
        header={"name": odr.header.name, "vendor": odr.header.vendor, "rev": [odr.header.rev_major,
                                                                             odr.header.rev_minor]},
        n_roads=len(odr.roads), n_junctions=len(odr.junctions),
        signals=[s.to_json() for s in signals],
        objects=[{"id": o.id, "name": o.name, "type": o.type, "z0": o.z0, "height": o.height} for o in objects],
        junctions={str(j): d for j, d in features.junctions().items()},
        warnings=builder.warnings,
    )
    return arrays, meta


def resolve_town_path(town: str | Path, maps_dir: str | Path | None = None) -> Path:
    """A path to an ``.xodr`` file from a path, a name in ``maps_dir``, or a shipped town name."""
    try:
        return _resolve_town_path(town, maps_dir)
    except OSError as err:   # e.g. a town name longer than a file name may be
        raise MapError(f"unknown town {str(town)[:40]!r}...: {err.strerror or err}") from None


def _resolve_town_path(town: str | Path, maps_dir: str | Path | None) -> Path:
    candidate = Path(town)
    if candidate.suffix.lower() == ".xodr" or candidate.exists():
        if not candidate.exists():
            raise MapError("file not found", file=str(candidate))
        return candidate
    if maps_dir is not None:
        found = Path(maps_dir) / f"{town}.xodr"
        if found.exists():
            return found
    try:
        from mmfnsim.towns import resolve_town
    except ImportError:
        resolve_town = None
    if resolve_town is not None:
        return Path(resolve_town(str(town), maps_dir))
    where = f" in {maps_dir}" if maps_dir else ""
    raise MapError(f"unknown town {town!r}{where}", hint="give a path to an .xodr file or --maps DIR")


@kernel
def _squared_distances(cand, px, py, x, y):
    out = np.empty(len(cand))
    for q in range(len(cand)):
        out[q] = (px[cand[q]] - x) ** 2 + (py[cand[q]] - y) ** 2
    return out


@kernel
def _best_segment(cand, x, y, z, has_z, px, py, pz, width, along, lop, last, count, same_level_dz):
    """(score, lane, along, inside) of the lane segment nearest (x, y) among those at the candidate points
    (each point's segment to the next, the last point's from the one before): planar distance, or with
    ``has_z`` the 3D distance to ``z``, plus 1e6 outside the lane (or on another level); the first of equal
    scores wins."""
    best = (np.inf, -1, 0.0, False)
    for p in cand:
        lane = lop[p]
        if count[lane] == 1:
            a = b = p
        else:
            a = p - 1 if p == last[lane] else p
            b = a + 1
        ax, ay = px[a], py[a]
        sx, sy = px[b] - ax, py[b] - ay
        l2 = sx * sx + sy * sy
        u = 0.0 if l2 <= 0 else min(max(((x - ax) * sx + (y - ay) * sy) / l2, 0.0), 1.0)
        d = py_hypot(x - ax - sx * u, y - ay - sy * u)
        inside = d <= 0.5 * (width[a] + (width[b] - width[a]) * u) + 1e-9
        if has_z:
            dz = abs(z - (pz[a] + (pz[b] - pz[a]) * u))
            score = py_hypot(d, dz) + (0.0 if inside and dz < same_level_dz else 1e6)
        else:
            score = d + (0.0 if inside else 1e6)
        if score < best[0]:
            best = (score, lane, along[a] + (along[b] - along[a]) * u, inside)
    return best
