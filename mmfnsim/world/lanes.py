"""The driving-lane graph the traffic manager runs on: sampled centre lines and vectorised lookups.

Built once per Town (``LaneNetwork.for_town``, cached per Town object) or from plain polylines for
tests.  Everything an NPC needs per tick is an array lookup:

* ``sample(lane, s)``: position / heading at arc length ``s`` of many lanes at once;
* successors in CSR form, lanes that lead only to dead ends (``doomed``) excluded from routing;
* per junction lane: the lanes it conflicts with (their centre lines come closer than
  ``CONFLICT_RADIUS``) and its *siblings* (lanes that leave the same incoming lane and overlap at
  their start, where a vehicle on one blocks the other);
* curvature speed caps (lateral acceleration ``A_LAT`` on the tightest part of each lane);
* per conflicting junction-lane pair, where the conflict zone ends on each lane (``conflict_end``:
  a vehicle whose rear is past it no longer conflicts);
* same-direction neighbour lanes (``side_lanes``: the lane beside a point, left or right, for lane
  changes), found geometrically so that synthetic networks need no road / lane ids.
"""

from __future__ import annotations

import weakref
from dataclasses import dataclass

import numpy as np
from scipy.spatial import cKDTree

from mmfnsim.jit import kernel, maximum, minimum
from mmfnsim.map.point_grid import PointGrid

CONFLICT_RADIUS = 2.0     # m: closer centre lines than this conflict inside a junction
A_LAT = 2.5               # m/s^2: lateral acceleration NPCs accept in curves
KEY_GAP = 16.0            # m of unused key space between lanes in the global arc-length key
SIDE_HEADING = 0.94       # cos of the largest heading difference (about 20 degrees) of neighbour lanes

_CACHE: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()


@dataclass
class LaneNetwork:
    """Driving lanes as flat arrays (lane index = row; ``town_lane`` maps to the Town's lane index)."""

    pts: np.ndarray          # (P, 3) centre points of every lane, lane after lane
    heading: np.ndarray      # (P,) unwrapped within each lane
    key: np.ndarray          # (P,) global arc-length key = offset[lane] + s
    start: np.ndarray        # (L,) first point of each lane
    count: np.ndarray        # (L,)
    length: np.ndarray       # (L,)
    offset: np.ndarray       # (L,)
    succ_ptr: np.ndarray
    succ_idx: np.ndarray
    pred_ptr: np.ndarray
    pred_idx: np.ndarray
    junction: np.ndarray     # (L,) junction id or -1
    width: np.ndarray        # (L,) median width
    speed: np.ndarray        # (L,) speed limit, m/s
    curve_speed: np.ndarray  # (L,) curvature cap, m/s
    town_lane: np.ndarray    # (L,) Town lane index (or arange)
    road: np.ndarray
    lane_id: np.ndarray
    town: object = None

    def __post_init__(self):
        n = len(self.length)
        self.n_succ = np.diff(self.succ_ptr)
        self.doomed = self._doomed()
        self.jl = np.full(n, -1, np.int64)                  # junction-lane index
        jlanes = np.flatnonzero(self.junction >= 0)
        self.jl[jlanes] = np.arange(len(jlanes))
        self.jlanes = jlanes
        self.conflict, self.conflict_end, self.sib_ptr, self.sib_idx, self.sib_overlap = self._conflicts()
        # per-point segment data for fast sampling (segment i runs from point i to i + 1): rows x, dx, y, dy,
        # z, dz, heading, d heading, 1 / length
        nxt = np.minimum(np.arange(len(self.key)) + 1, max(len(self.key) - 1, 0))
        span = self.key[nxt] - self.key
        inv = np.where(span > 1e-9, 1.0 / np.where(span > 1e-9, span, 1.0), 0.0)
        d = self.pts[nxt] - self.pts
        self._seg = np.array([self.pts[:, 0], d[:, 0], self.pts[:, 1], d[:, 1], self.pts[:, 2], d[:, 2],
                              self.heading, self.heading[nxt] - self.heading, inv], float).reshape(9, -1)
        self._px, self._py = self._seg[0], self._seg[2]
        self._last_seg = self.start + self.count - 2
        self._grid: PointGrid | None = None                 # the lane samples, built on first query
        self._zgrid = None
        self.town_to_net = None
        self._has_side = None
        if self.town is not None:
            self.town_to_net = np.full(len(self.town.lanes), -1, np.int64)
            self.town_to_net[self.town_lane] = np.arange(n)

    # -- construction -------------------------------------------------------------------------
    @classmethod
    def for_town(cls, town) -> LaneNetwork:
        """The network of a Town's driving lanes (built once per Town object)."""
        net = _CACHE.get(town)
        if net is None:
            net = cls.from_town(town)
            _CACHE[town] = net
        return net

    @classmethod
    def from_town(cls, town) -> LaneNetwork:
        from mmfnsim.map.types import LaneType

        L = town.lanes
        drive = np.flatnonzero((L.type == int(LaneType.DRIVING)) & (L.count >= 2))
        net_of = np.full(len(L), -1, np.int64)
        net_of[drive] = np.arange(len(drive))
        polys = []
        for t in drive:
            st, n = int(L.start[t]), int(L.count[t])
            polys.append((town.points[st:st + n], town.along[st:st + n], town.heading[st:st + n]))
        succ = [[int(net_of[x]) for x in L.successors(int(t)) if net_of[x] >= 0] for t in drive]
        widths = np.array([float(np.median(town.width[L.start[t]:L.start[t] + L.count[t]])) for t in drive])
        return cls._build(polys, succ, L.junction[drive].astype(np.int64), widths,
                          L.speed[drive].astype(float), drive, L.road[drive], L.lane_id[drive], town)

    @classmethod
    def from_polylines(cls, polylines, successors, junction=None, width=3.5, speed=8.33) -> LaneNetwork:
        """A synthetic network: ``polylines[i]`` (K, 2|3) points in driving order, ``successors[i]`` lanes."""
        polys = []
        for p in polylines:
            p = np.asarray(p, float)
            if p.shape[1] == 2:
                p = np.column_stack([p, np.zeros(len(p))])
            d = np.hypot(*np.diff(p[:, :2], axis=0).T)
            s = np.r_[0.0, np.cumsum(d)]
            h = np.arctan2(np.diff(p[:, 1]), np.diff(p[:, 0]))
            polys.append((p, s, np.r_[h, h[-1]]))
        n = len(polys)
        junction = np.full(n, -1, np.int64) if junction is None else np.asarray(junction, np.int64)
        ar = np.arange(n)
        return cls._build(polys, [list(s) for s in successors], junction, np.full(n, float(width)),
                          np.full(n, float(speed)), ar, ar, ar + 1, None)

    @classmethod
    def _build(cls, polys, succ, junction, width, speed, town_lane, road, lane_id, town):
        n = len(polys)
        count = np.array([len(p[0]) for p in polys], np.int64)
        start = np.r_[0, np.cumsum(count)[:-1]].astype(np.int64)
        length = np.array([float(p[1][-1] - p[1][0]) for p in polys])
        offset = np.r_[0.0, np.cumsum(length + KEY_GAP)[:-1]]
        pts = np.concatenate([p[0] for p in polys]) if n else np.zeros((0, 3))
        key = np.concatenate([offset[i] + (p[1] - p[1][0]) for i, p in enumerate(polys)]) if n else np.zeros(0)
        heading = np.concatenate([np.unwrap(p[2]) for p in polys]) if n else np.zeros(0)
        succ_ptr = np.r_[0, np.cumsum([len(s) for s in succ])].astype(np.int64)
        succ_idx = np.array([x for s in succ for x in s], np.int64)
        preds: list[list[int]] = [[] for _ in range(n)]
        for a, ss in enumerate(succ):
            for b in ss:
                preds[b].append(a)
        pred_ptr = np.r_[0, np.cumsum([len(p) for p in preds])].astype(np.int64)
        pred_idx = np.array([x for p in preds for x in p], np.int64)
        curve = np.full(n, np.inf)
        for i, (_p, s, h) in enumerate(polys):
            hh = np.unwrap(h)
            if len(s) >= 3 and s[-1] > 0:
                # heading change over ~3 m windows -> curvature
                w = max(1, int(round(3.0 / max(np.median(np.diff(s)), 1e-3))))
                if len(s) > w:
                    kappa = np.abs(hh[w:] - hh[:-w]) / np.maximum(s[w:] - s[:-w], 1e-3)
                    kmax = float(kappa.max())
                    if kmax > 1e-4:
                        curve[i] = np.sqrt(A_LAT / kmax)
        return cls(pts, heading, key, start, count, length, offset, succ_ptr, succ_idx, pred_ptr, pred_idx,
                   junction, width, speed, curve, np.asarray(town_lane, np.int64),
                   np.asarray(road, np.int64), np.asarray(lane_id, np.int64), town)

    def _doomed(self) -> np.ndarray:
        """Lanes from which every path ends in a dead end (never routed into)."""
        doomed = self.n_succ == 0
        changed = True
        while changed:
            ok_succ = ~doomed[self.succ_idx] if len(self.succ_idx) else np.zeros(0, bool)
            csum = np.r_[0, np.cumsum(ok_succ)]
            alive = csum[self.succ_ptr[1:]] - csum[self.succ_ptr[:-1]]
            new = alive == 0
            changed = bool((new != doomed).any())
            doomed = new
        return doomed

    def _conflicts(self):
        """Dense conflict matrix over junction lanes, where each conflict zone ends (``conflict_end[a, b]``:
        the largest arc length of lane a within ``CONFLICT_RADIUS`` of lane b), sibling lists with
        their overlap lengths."""
        nj = len(self.jlanes)
        conflict = np.zeros((nj, nj), bool)
        conflict_end = np.zeros((nj, nj))
        sib: list[list[tuple[int, float]]] = [[] for _ in range(len(self.length))]
        by_junction: dict[int, list[int]] = {}
        for lane in self.jlanes:
            by_junction.setdefault(int(self.junction[lane]), []).append(int(lane))
        preds = [set(self.pred_idx[self.pred_ptr[i]:self.pred_ptr[i + 1]].tolist()) for i in range(len(self.length))]
        for lanes in by_junction.values():
            if len(lanes) < 2:
                continue
            idx = np.concatenate([np.arange(self.start[ln], self.start[ln] + self.count[ln]) for ln in lanes])
            owner = np.concatenate([np.full(self.count[ln], ln) for ln in lanes])
            s_of = self.key[idx] - self.offset[owner]
            pairs = cKDTree(self.pts[idx, :2]).query_pairs(CONFLICT_RADIUS, output_type="ndarray")
            if pairs.size == 0:
                continue
            a, b = owner[pairs[:, 0]], owner[pairs[:, 1]]
            sa, sb = s_of[pairs[:, 0]], s_of[pairs[:, 1]]
            diff = a != b
            if not diff.any():
                continue
            a, b, sa, sb = a[diff], b[diff], sa[diff], sb[diff]
            lo, hi = np.minimum(a, b), np.maximum(a, b)
            s_lo, s_hi = np.where(a < b, sa, sb), np.where(a < b, sb, sa)
            order = np.lexsort((hi, lo))
            lo, hi, s_lo, s_hi = lo[order], hi[order], s_lo[order], s_hi[order]
            cut = np.flatnonzero((np.diff(lo) != 0) | (np.diff(hi) != 0)) + 1
            for g0, g1 in zip(np.r_[0, cut], np.r_[cut, len(lo)]):
                la, lb = int(lo[g0]), int(hi[g0])
                pa, pb = s_lo[g0:g1], s_hi[g0:g1]
                conflict_end[self.jl[la], self.jl[lb]] = float(pa.max())
                conflict_end[self.jl[lb], self.jl[la]] = float(pb.max())
                if preds[la] & preds[lb]:
                    # siblings: close only near their common start, at similar distances
                    near_start = (np.abs(pa - pb) < 3.0) & (np.minimum(pa, pb) < 12.0)
                    overlap = float(np.maximum(pa, pb)[near_start].max()) if near_start.any() else 0.0
                    if overlap > 0.0:
                        sib[la].append((lb, overlap))
                        sib[lb].append((la, overlap))
                    if (~near_start).any():
                        conflict[self.jl[la], self.jl[lb]] = conflict[self.jl[lb], self.jl[la]] = True
                else:
                    conflict[self.jl[la], self.jl[lb]] = conflict[self.jl[lb], self.jl[la]] = True
        sib_ptr = np.r_[0, np.cumsum([len(s) for s in sib])].astype(np.int64)
        sib_idx = np.array([x for s in sib for x, _ in s], np.int64)
        sib_overlap = np.array([o for s in sib for _, o in s], float)
        return conflict, conflict_end, sib_ptr, sib_idx, sib_overlap

    # -- queries --------------------------------------------------------------------------------
    def __len__(self) -> int:
        return len(self.length)

    def successors(self, lane: int) -> np.ndarray:
        return self.succ_idx[self.succ_ptr[lane]:self.succ_ptr[lane + 1]]

    def predecessors(self, lane: int) -> np.ndarray:
        return self.pred_idx[self.pred_ptr[lane]:self.pred_ptr[lane + 1]]

    def sample(self, lane: np.ndarray, s: np.ndarray):
        """(x, y, z, yaw, curvature) at arc length ``s`` of ``lane`` (vectorised; s clipped to the lane).

        ``yaw`` is unwrapped (continuous along a lane); wrap it before reporting.
        """
        lane, s = np.asarray(lane, np.int64), np.asarray(s, float)
        out = sample_lanes(lane.ravel(), s.ravel(), self.key, self._seg, self.length, self.offset, self.start,
                           self._last_seg)
        return tuple(out) if lane.ndim == 1 else tuple(a.reshape(lane.shape) for a in out)

    def _samples(self) -> PointGrid:
        """The lane samples' nearest-point index (``_owner``: the lane of each sample)."""
        if self._grid is None:
            self._grid = PointGrid(self.pts)
            self._owner = np.repeat(np.arange(len(self.length)), self.count)
        return self._grid

    def project(self, x: np.ndarray, y: np.ndarray):
        """Nearest lane, arc length and distance to the centre line for points (vectorised)."""
        d, i = self._samples().query_points(x, y)
        lane = self._owner[i]
        return lane, self.key[i] - self.offset[lane], d

    def project_heading(self, x: np.ndarray, y: np.ndarray, yaw: np.ndarray):
        """Like :meth:`project` but only onto lanes whose direction is within 90 degrees of ``yaw``."""
        k = min(16, len(self.key))
        d, i = self._samples().tree.query(np.column_stack([x, y]), k)
        i = i.reshape(len(x), k)
        dh = np.cos(self.heading[i] - np.asarray(yaw, float)[:, None])
        score = d.reshape(len(x), k) + np.where(dh > 0.0, 0.0, 1e6)
        best = i[np.arange(len(x)), np.argmin(score, axis=1)]
        lane = self._owner[best]
        return lane, self.key[best] - self.offset[lane]

    def side_lanes(self, lane: np.ndarray, s: np.ndarray, side: np.ndarray):
        """The driving lane beside arc length ``s`` of ``lane`` (``side`` +1 left, -1 right, vectorised).

        Returns (lane, s, separation): the neighbour's index (-1 where there is none), the arc length
        abreast and the signed lateral distance (m, + left) of its centre line.  A neighbour runs in
        the same direction (heading within about 20 degrees), is no junction lane and leads somewhere
        (not doomed); its centre line lies 0.6 to 1.5 lane widths to that side.
        """
        lane, s, side = np.atleast_1d(lane), np.atleast_1d(s), np.atleast_1d(side)
        x, y, _, yaw, _ = self.sample(lane, s)
        w = self.width[lane]
        nx, ny = -np.sin(yaw), np.cos(yaw)
        px, py = x + nx * side * w, y + ny * side * w
        k = min(8, len(self.key))
        d, i = self._samples().tree.query(np.column_stack([px, py]), k)
        d, i = d.reshape(len(px), k), i.reshape(len(px), k)
        owner = self._owner[i]
        sep = (self._px[i] - x[:, None]) * nx[:, None] + (self._py[i] - y[:, None]) * ny[:, None]
        ok = (owner != lane[:, None]) & (self.junction[owner] < 0) & ~self.doomed[owner] & \
            (np.cos(self.heading[i] - yaw[:, None]) > SIDE_HEADING) & (d < 0.4 * w[:, None]) & \
            (sep * side[:, None] > 0.6 * w[:, None]) & (sep * side[:, None] < 1.5 * w[:, None])
        pick = np.argmax(ok, axis=1)
        rows = np.arange(len(px))
        found = ok[rows, pick]
        best = i[rows, pick]
        lane2 = np.where(found, owner[rows, pick], -1)
        # arc length abreast: the sample's own plus the along-lane part of the offset to it
        s2 = self.key[best] - self.offset[owner[rows, pick]] + \
            (x - self._px[best]) * np.cos(self.heading[best]) + (y - self._py[best]) * np.sin(self.heading[best])
        return lane2, np.where(found, s2, 0.0), np.where(found, sep[rows, pick], 0.0)

    @property
    def has_side(self) -> np.ndarray:
        """(L,) lanes with a same-direction neighbour at their middle (no junction lanes)."""
        if self._has_side is None:
            n = len(self.length)
            lanes = np.r_[np.arange(n), np.arange(n)]
            sides = np.r_[np.ones(n), -np.ones(n)]
            found = self.side_lanes(lanes, 0.5 * self.length[lanes], sides)[0] >= 0 if n else np.zeros(0, bool)
            self._has_side = ((found[:n] | found[n:]) & (self.junction < 0)) if n else np.zeros(0, bool)
        return self._has_side

    def ground_z(self, x, y, prev_z=None) -> np.ndarray:
        """Road-surface height under points: nearest lane sample of any type (``prev_z`` picks the level)."""
        x, y = np.atleast_1d(x), np.atleast_1d(y)
        if self.town is None:
            return np.zeros(len(x))
        if self._zgrid is None:
            self._zpts = self.town.points
            self._zgrid = PointGrid(self._zpts)
        k = min(4, len(self._zpts))
        i = self._zgrid.query_points(x, y, k)[1]
        z = self._zpts[i.reshape(len(x), k), 2]
        if prev_z is None:
            return z[:, 0].copy()
        return _nearest_level(z, np.asarray(prev_z, float))


@kernel
def sample_lanes(lane, s, key, seg, length, offset, start, last):
    """:meth:`LaneNetwork.sample` per point: the lane's segment under ``s``, linearly interpolated."""
    n = len(lane)
    out = np.empty((5, n))             # one block: each returned array costs a boxing
    x, y, z, yaw, curv = out[0], out[1], out[2], out[3], out[4]
    for j in range(n):
        ln = lane[j]
        k = offset[ln] + minimum(maximum(s[j], 0.0), length[ln])
        i = min(max(np.searchsorted(key, k, side="right") - 1, start[ln]), last[ln])
        inv = seg[8, i]
        f = (k - key[i]) * inv
        dh = seg[7, i]
        x[j] = seg[0, i] + seg[1, i] * f
        y[j] = seg[2, i] + seg[3, i] * f
        z[j] = seg[4, i] + seg[5, i] * f
        yaw[j] = seg[6, i] + dh * f
        curv[j] = dh * inv
    return out


@kernel
def _nearest_level(z, prev_z):
    """Per row of candidate heights ``z`` (nearest first), the one closest to ``prev_z`` (1 mm per rank of
    distance breaks ties toward the nearer sample)."""
    out = np.empty(len(z))
    for r in range(len(z)):
        best, pick = np.inf, 0
        for j in range(z.shape[1]):
            score = abs(z[r, j] - prev_z[r]) + j * 1e-3
            if score < best:
                best, pick = score, j
        out[r] = z[r, pick]
    return out
