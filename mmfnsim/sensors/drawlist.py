"""Turn the prisms a camera sees into an ordered list of shaded, projected polygons.

Every drawn object is one node of a painter's order.  Because everything is a vertical prism on a
ground plane, the 2D visibility order of footprints seen from the camera is a valid 3D painter's
order; it comes from a column cast across the view (consecutive intervals of a column give
"near occludes far" pairs) and a topological sort, farthest first.  Each node has parts (vehicles:
body and cabin; walkers: legs, torso, head) whose visible side faces, roofs or undersides and
decals (windows, lights, wheels, traffic-light lamps) become polygons.
"""

from __future__ import annotations

import heapq
import math
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from mmfnsim.sensors import palette as pal
from mmfnsim.sensors.pose import SensorPose
from mmfnsim.sensors.prisms import PrismSet
from mmfnsim.sensors.raycast import _ranges, cast_columns
from mmfnsim.sensors.scene import PRISM_TYPES, StaticScene
from mmfnsim.sensors.weather import Lighting
from mmfnsim.world.snapshot import ActorKind, LightState, Snapshot

__all__ = ["DrawList", "build_drawlist", "clip_near", "painter_order"]

MAT_GENERIC, MAT_BUILDING, MAT_GLASS, MAT_BODY, MAT_HEAD, MAT_FOLIAGE = range(6)
_UNIT = np.array([[1.0, 1.0], [-1.0, 1.0], [-1.0, -1.0], [1.0, -1.0]])  # FL, RL, RR, FR (CCW)


SHIFT = 3  # fillPoly sub-pixel bits; OpenCV puts pixel centres on integers, hence the -0.5 below


@dataclass
class DrawList:
    """Polygons (int32 (k, 2) pixel coordinates x 2**SHIFT) with BGR colours, in drawing order."""

    polys: list
    colors: list
    n_nodes: int = 0
    groups: list = None  # polygons of one face's decals share a group (they never overlap)
    mirror: DrawList | None = None  # side faces reflected in the ground (``build_drawlist(mirror_range=)``)


def clip_near(poly: np.ndarray, near: float) -> np.ndarray | None:
    """Clip a camera-frame polygon (k, 3) (x forward) to ``x >= near``; None when nothing is left."""
    inside = poly[:, 0] >= near
    if inside.all():
        return poly
    if not inside.any():
        return None
    out = []
    k = len(poly)
    for i in range(k):
        cur, nxt = poly[i], poly[(i + 1) % k]
        if inside[i]:
            out.append(cur)
        if inside[i] != inside[(i + 1) % k]:
            t = (near - cur[0]) / (nxt[0] - cur[0])
            out.append(cur + t * (nxt - cur))
    return np.array(out) if len(out) >= 3 else None


def clip_flat(verts: np.ndarray, counts: np.ndarray, f: np.ndarray):
    """Clip many polygons at once to ``f >= 0`` (Sutherland-Hodgman on flat arrays).

    ``verts`` (V, d) holds the polygons one after the other, ``counts`` (P,) their sizes and ``f`` (V,)
    a linear function of the vertices.  Returns the clipped ``verts``, ``counts`` and the indices of
    the polygons that keep at least three vertices.
    """
    if len(counts) == 0:
        return verts, counts, np.zeros(0, np.int64)
    inside = f >= 0
    if inside.all():
        return verts, counts, np.arange(len(counts))
    owner = np.repeat(np.arange(len(counts)), counts)
    start = np.cumsum(counts) - counts
    nxt = np.arange(len(verts)) + 1
    last = start + counts - 1
    nxt[last] = start
    cross = inside != inside[nxt]
    n_out = inside.astype(np.int64) + cross
    new_counts = np.bincount(owner, n_out, minlength=len(counts)).astype(np.int64)
    with np.errstate(divide="ignore", invalid="ignore"):
        t = f / (f - f[nxt])
        hit = verts + t[:, None] * (verts[nxt] - verts)
    src = np.repeat(np.arange(len(verts)), n_out)
    # a vertex that is inside emits itself, then the crossing point when its edge leaves the half-space
    second = np.concatenate([[False], src[1:] == src[:-1]])
    use_hit = second | ~inside[src]
    out = np.where(use_hit[:, None], hit[src], verts[src])
    kept = new_counts >= 3
    if not kept.all():
        out = out[np.repeat(kept, new_counts)]
    return out, new_counts[kept], np.flatnonzero(kept)


RECT_MARGIN = 8.0    # px kept around the image when clipping polygons to it
CLIP_BEYOND = 600.0  # px: only polygons reaching this far outside the image are clipped


def clip_rect(poly: np.ndarray, lo: float, hi: np.ndarray) -> np.ndarray | None:
    """Clip a 2D polygon (k, 2) to the box [lo, hi[0]] x [lo, hi[1]] (Sutherland-Hodgman)."""
    for axis in (0, 1):
        for bound, keep_above in ((lo, True), (hi[axis], False)):
            v = poly[:, axis]
            inside = v >= bound if keep_above else v <= bound
            if inside.all():
                continue
            if not inside.any():
                return None
            out = []
            k = len(poly)
            for i in range(k):
                j = (i + 1) % k
                if inside[i]:
                    out.append(poly[i])
                if inside[i] != inside[j]:
                    t = (bound - v[i]) / (v[j] - v[i])
                    out.append(poly[i] + t * (poly[j] - poly[i]))
            if len(out) < 3:
                return None
            poly = np.array(out)
    return poly


def _hidden(hits, prisms: PrismSet, cam_z: float, ground_z: float) -> np.ndarray:
    """Per interval (sorted by column, then depth): fully behind nearer ground-standing prisms?

    In a column an interval covers the ray slopes from its bottom at ``t_in`` up to its top at
    ``t_in`` or ``t_out``; ground-standing occluders cover everything below their top, so an interval is
    hidden when its top slope is not above the highest top slope of the nearer ones.
    """
    t_in = np.maximum(hits.t_in, 1e-3)
    z1 = prisms.z1[hits.prism] - cam_z
    top = np.maximum(z1 / t_in, z1 / np.maximum(hits.t_out, 1e-3))
    top = np.clip(top, -1e3, 1e3)
    occluder = (prisms.z0[hits.prism] <= ground_z + 0.2) & (hits.t_in > 0)
    big = 1e4 * hits.col  # cumulative maximum restarted in every column
    occ = np.where(occluder, top, -1e3) + big
    run = np.maximum.accumulate(occ)
    prev = np.concatenate([[-np.inf], run[:-1]]) - big
    first = np.concatenate([[True], hits.col[1:] != hits.col[:-1]])
    prev[first] = -np.inf
    return (top <= prev) & (hits.t_in > 0)


def painter_order(prisms: PrismSet, nodes: np.ndarray, origin, yaw: float, half_fov: float,
                  max_t: float, n_cols: int, cam_z: float | None = None, ground_z: float = 0.0) -> list[int]:
    """Nodes (prism indices) sorted far to near by 2D visibility, distance as the tie-break.

    With ``cam_z``, nodes that appear in some column but are hidden in every one are dropped.
    """
    if len(nodes) == 0:
        return []
    az = yaw + np.linspace(half_fov, -half_fov, n_cols)
    hits = cast_columns(origin, az, prisms, max_t, sort_depth=True)
    if cam_z is not None and hits.n:
        seen = np.zeros(prisms.n, bool)
        seen[hits.prism] = True
        shown = np.zeros(prisms.n, bool)
        shown[hits.prism[~_hidden(hits, prisms, cam_z, ground_z)]] = True
        nodes = nodes[shown[nodes] | ~seen[nodes]]
    same = hits.col[1:] == hits.col[:-1]
    near, far = hits.prism[:-1][same], hits.prism[1:][same]
    node_set = np.zeros(prisms.n, bool)
    node_set[nodes] = True
    ok = node_set[near] & node_set[far] & (near != far)
    pairs = np.unique(far[ok] * prisms.n + near[ok])
    behind = pairs // prisms.n   # drawn first
    front = pairs % prisms.n
    fp = prisms.edge_a
    cnt = prisms.edge_count[nodes]
    idx, owner = _ranges(prisms.edge_start[nodes], prisms.edge_start[nodes] + cnt)
    d = np.hypot(fp[idx, 0] - origin[0], fp[idx, 1] - origin[1])
    dist = np.zeros(prisms.n)
    dist[nodes] = np.bincount(owner, d, minlength=len(nodes)) / np.maximum(cnt, 1)
    indeg = np.bincount(front, minlength=prisms.n).tolist()
    dist_l = dist.tolist()
    succ: dict[int, list[int]] = {}
    for b, f in zip(behind.tolist(), front.tolist()):
        succ.setdefault(b, []).append(f)
    node_l = nodes.tolist()
    heap = [(-dist_l[n], n) for n in node_l if indeg[n] == 0]
    heapq.heapify(heap)
    done = set()
    order = []
    while len(order) < len(node_l):
        if not heap:  # a cycle (overlapping footprints): release the farthest remaining node
            n = max((k for k in node_l if k not in done), key=dist_l.__getitem__)
            indeg[n] = 0
            heap.append((-dist_l[n], n))
        _, n = heapq.heappop(heap)
        if n in done:
            continue
        done.add(n)
        order.append(n)
        for f in succ.get(n, ()):
            indeg[f] -= 1
            if indeg[f] == 0 and f not in done:
                heapq.heappush(heap, (-dist_l[f], f))
    return order


@dataclass
class _Parts:
    node: np.ndarray     # (Q,) node (prism index) of each part
    order: np.ndarray    # (Q,) drawing order of the part within its node
    z0: np.ndarray
    z1: np.ndarray
    side: np.ndarray     # (Q, 3) side albedo
    roof: np.ndarray     # (Q, 3) roof albedo
    mat: np.ndarray
    frame: np.ndarray    # (Q, 5) cx, cy, yaw, ex, ey of the owning actor (nan for static)
    signal: np.ndarray   # (Q,) signal id of light heads, else -1
    facing: np.ndarray   # (Q,) lamp direction of light heads
    verts: np.ndarray    # (V, 2) footprints, contiguous per part, CCW
    counts: np.ndarray   # (Q,)


_STATIC_BGR = np.array([pal.STATIC_BGR.get(t, (128, 128, 128)) for t in PRISM_TYPES], float)
_STATIC_MAT = np.array([{"building": MAT_BUILDING, "light_head": MAT_HEAD, "vegetation": MAT_FOLIAGE}.get(t, 0)
                        for t in PRISM_TYPES], np.int64)


@lru_cache(maxsize=8)
def _static_looks(scene: StaticScene):
    """Side and roof albedo and material of every static prism of a scene (computed once)."""
    code = scene.prism_code.astype(np.int64)
    base = _STATIC_BGR[code]
    is_b = code == 0
    base[is_b] = pal.pick(pal.FACADES, np.flatnonzero(is_b))
    roof = base * np.where(is_b[:, None], 0.8, 1.0)
    return base, roof, _STATIC_MAT[code]


# actor parts: x offset, half length, half width (extent units), z from / to (height fractions),
# side and roof colour sources (index into _actor_colours), material, drawing order in the node
_PART = np.array([
    (0.0, 1.0, 1.0, 0.0, 0.55, 0, 0, MAT_BODY, 0),      # 0 car body
    (-0.2, 0.55, 0.86, 0.55, 1.0, 1, 0, MAT_GLASS, 1),  # 1 car cabin (glass sides, painted roof)
    (0.0, 1.0, 1.0, 0.0, 1.0, 0, 0, MAT_BODY, 0),       # 2 truck / van body
    (0.0, 0.55, 0.6, 0.0, 0.47, 2, 2, MAT_GENERIC, 0),  # 3 walker legs
    (0.0, 0.9, 1.0, 0.47, 0.83, 3, 3, MAT_GENERIC, 1),  # 4 walker torso
    (0.0, 0.45, 0.5, 0.83, 1.0, 4, 6, MAT_GENERIC, 2),  # 5 walker head (hair on top)
    (0.0, 1.0, 1.0, 0.0, 1.0, 5, 5, MAT_GENERIC, 0),    # 6 prop
])


def _actor_colours(ids: np.ndarray) -> np.ndarray:
    """(n, 7, 3): paint, glass, trousers, shirt, skin, prop, hair."""
    n = len(ids)
    skin = pal.pick(pal.SKIN, ids + 3)
    return np.stack([pal.pick(pal.CAR_PAINT, ids), np.tile(np.array(pal.GLASS, float), (n, 1)),
                     pal.pick(pal.TROUSERS, ids + 7), pal.pick(pal.SHIRTS, ids), skin,
                     np.tile(np.array(pal.PROP, float), (n, 1)), skin * 0.6], 1)


def _parts(scene: StaticScene, snapshot: Snapshot, prisms: PrismSet, nodes: np.ndarray) -> _Parts:
    """Drawable parts of the nodes: static prisms as they are, actors split into body parts."""
    kind = prisms.kind[nodes]
    st = nodes[kind == -1]
    src = prisms.source[st]
    base, roof, mat = _static_looks(scene)
    sidx, _ = _ranges(prisms.edge_start[st], prisms.edge_start[st] + prisms.edge_count[st])
    act = nodes[kind >= 0]
    rows = prisms.source[act]
    k = prisms.kind[act]
    h = 2 * snapshot.extent[rows, 2]
    veh, walk = k == int(ActorKind.VEHICLE), k == int(ActorKind.WALKER)
    car = veh & (h <= 2.2)
    # the part types of every actor, in actor order
    n_parts = np.select([car, veh, walk], [2, 1, 3], 1)
    first = np.select([car, veh, walk], [0, 2, 3], 6)
    owner = np.repeat(np.arange(len(act)), n_parts)
    ptype = first[owner] + (np.arange(len(owner)) - np.repeat(np.cumsum(n_parts) - n_parts, n_parts))
    spec = _PART[ptype]
    r = rows[owner]
    pos, yaw, ext = snapshot.position[r], snapshot.yaw[r], snapshot.extent[r]
    c, s_ = np.cos(yaw), np.sin(yaw)
    lx = (_UNIT[None, :, 0] * spec[:, 1:2] + spec[:, 0:1]) * ext[:, 0:1]
    ly = _UNIT[None, :, 1] * spec[:, 2:3] * ext[:, 1:2]
    fp = np.stack([pos[:, 0:1] + c[:, None] * lx - s_[:, None] * ly,
                   pos[:, 1:2] + s_[:, None] * lx + c[:, None] * ly], -1)  # (q, 4, 2)
    hh = h[owner]
    colours = _actor_colours(snapshot.ids[rows])[owner]
    sel = np.arange(len(owner))
    frame = np.stack([pos[:, 0], pos[:, 1], yaw, ext[:, 0], ext[:, 1]], 1)
    n_st, n_ac = len(st), len(owner)
    return _Parts(
        node=np.concatenate([st, act[owner]]).astype(np.int64),
        order=np.concatenate([np.zeros(n_st, np.int64), spec[:, 8].astype(np.int64)]),
        z0=np.concatenate([prisms.z0[st], pos[:, 2] + spec[:, 3] * hh]),
        z1=np.concatenate([prisms.z1[st], pos[:, 2] + spec[:, 4] * hh]),
        side=np.concatenate([base[src], colours[sel, spec[:, 5].astype(np.int64)]]),
        roof=np.concatenate([roof[src], colours[sel, spec[:, 6].astype(np.int64)]]),
        mat=np.concatenate([mat[src], spec[:, 7].astype(np.int64)]),
        frame=np.concatenate([np.full((n_st, 5), np.nan), frame]),
        signal=np.concatenate([scene.prism_signal[src], np.full(n_ac, -1, np.int64)]),
        facing=np.concatenate([scene.prism_yaw[src], np.zeros(n_ac)]),
        verts=np.concatenate([prisms.edge_a[sidx], fp.reshape(-1, 2)]),
        counts=np.concatenate([prisms.edge_count[st], np.full(n_ac, 4, np.int64)]).astype(np.int64))


def _shade_side(albedo, normal_xy, light: Lighting):
    s = light.sun_dir
    lam = np.maximum(normal_xy[:, 0] * s[0] + normal_xy[:, 1] * s[1], 0.0)
    k = light.ambient * 0.85 + light.sun * lam
    return albedo * k[:, None] * np.asarray(light.tint)


def build_drawlist(scene: StaticScene, snapshot: Snapshot, prisms: PrismSet, pose: SensorPose, model,
                   light: Lighting, render_range: float = 150.0, decal_range: float = 60.0,
                   near: float = 0.05, mirror_range: float = 0.0) -> DrawList:
    """Shaded polygons (image coordinates x 2**SHIFT, int32) of every visible prism, in painter's order.

    With ``mirror_range`` > 0 the list also carries ``mirror``: the side faces nearer than that,
    reflected in the ground plane (for wet roads), in the same order (mirroring keeps the 2D
    visibility order; roofs and ground-level undersides are never seen in the mirror).  Prisms the
    painter's order drops as hidden stay hidden in the mirror: seen from below the ground, a nearer
    ground-standing prism covers even more of what stands behind it.
    """
    cam = pose.origin
    rot = pose.rotation
    if prisms.n == 0:
        return DrawList([], [])
    # horizontal frustum cull (conservative: +10 degrees)
    half_fov = math.atan(model.width / 2 / model.f) + math.radians(10)
    fwd = np.array([rot[0, 0], rot[1, 0]])
    fwd /= max(np.linalg.norm(fwd), 1e-9)
    rx, ry = prisms.edge_a[:, 0] - cam[0], prisms.edge_a[:, 1] - cam[1]
    xf = rx * fwd[0] + ry * fwd[1]
    yl = -rx * fwd[1] + ry * fwd[0]
    t = math.tan(min(half_fov, math.radians(89)))
    st = prisms.edge_start
    behind = np.logical_and.reduceat(xf < near, st)
    left = np.logical_and.reduceat(yl > xf * t + 0.5, st)
    right = np.logical_and.reduceat(-yl > xf * t + 0.5, st)
    nodes = np.flatnonzero(~(behind | left | right))
    yaw = math.atan2(fwd[1], fwd[0])
    order = painter_order(prisms, nodes, cam, yaw, half_fov, render_range, max(32, model.width // 4),
                          cam_z=float(cam[2]), ground_z=pose.ground_z)
    rank = np.zeros(prisms.n, np.int64)
    rank[order] = np.arange(len(order))
    parts = _parts(scene, snapshot, prisms, np.asarray(order, np.int64))
    if len(parts.node) == 0:
        return DrawList([], [], len(order))
    tint = np.asarray(light.tint)

    # ---- side faces
    counts = parts.counts
    va = parts.verts
    owner = np.repeat(np.arange(len(counts)), counts)
    start = np.cumsum(counts) - counts
    local = np.arange(len(va)) - start[owner]
    vb = va[start[owner] + (local + 1) % counts[owner]]
    e = vb - va
    elen = np.maximum(np.hypot(e[:, 0], e[:, 1]), 1e-9)
    nrm = np.stack([e[:, 1], -e[:, 0]], 1) / elen[:, None]
    vis = (nrm[:, 0] * (cam[0] - va[:, 0]) + nrm[:, 1] * (cam[1] - va[:, 1])) > 1e-6
    f = np.flatnonzero(vis)
    fo = owner[f]
    z0, z1 = parts.z0[fo], parts.z1[fo]
    quads = np.stack([np.column_stack([va[f], z0]), np.column_stack([vb[f], z0]),
                      np.column_stack([vb[f], z1]), np.column_stack([va[f], z1])], 1)
    col = _shade_side(parts.side[fo], nrm[f], light)
    glass = parts.mat[fo] == MAT_GLASS
    if glass.any():
        col[glass] = col[glass] * 0.6 + np.asarray(light.horizon) * 0.35
    keys_f = np.stack([rank[parts.node[fo]], parts.order[fo], np.zeros_like(fo), local[f]], 1)
    dist_face = np.linalg.norm(quads.mean(1) - cam, axis=1)
    batches = [(keys_f, quads, col, dist_face)]
    mirrored = None
    if mirror_range > 0:
        m = np.flatnonzero(dist_face < mirror_range)
        q = quads[m].copy()
        q[..., 2] = 2 * pose.ground_z - q[..., 2]
        mirrored = _rasterise([(keys_f[m], q, col[m], dist_face[m])], cam, rot, model, light, near, len(order))

    # ---- roofs (camera above) and undersides (camera below), grouped by vertex count
    roof = cam[2] > parts.z1 + 1e-3
    under = cam[2] < parts.z0 - 1e-3
    capped = np.flatnonzero(roof | under)
    if len(capped):
        k_roof = light.ambient + light.sun * max(light.sun_dir[2], 0.0)
        for k in np.unique(counts[capped]).tolist():
            q = capped[counts[capped] == k]
            idx = start[q][:, None] + np.arange(k)[None, :]
            z = np.where(roof[q], parts.z1[q], parts.z0[q])
            poly = np.concatenate([va[idx], np.broadcast_to(z[:, None, None], (len(q), k, 1))], -1)
            c = np.where(roof[q][:, None], parts.roof[q] * k_roof, parts.side[q] * (light.ambient * 0.5)) * tint
            keys = np.stack([rank[parts.node[q]], parts.order[q], np.full(len(q), 2), np.zeros(len(q), np.int64)], 1)
            batches.append((keys, poly, c, None))

    # ---- decals on visible side faces
    dist_f = np.hypot(0.5 * (va[f, 0] + vb[f, 0]) - cam[0], 0.5 * (va[f, 1] + vb[f, 1]) - cam[1])
    if decal_range > 0:
        batches.extend(_decals(parts, f, fo, local, va, vb, nrm, z0, z1, col, dist_f, keys_f, light, snapshot,
                               decal_range, dist_face))
    out = _rasterise(batches, cam, rot, model, light, near, len(order))
    out.mirror = mirrored
    return out


def _rasterise(batches, cam, rot, model, light: Lighting, near: float, n_nodes: int) -> DrawList:
    """Batches of (keys, world polygons, BGR, fog distance or None) -> a sorted, projected DrawList.

    Colours get fog by distance; polygons are clipped to the near plane, projected, clipped to the
    image where they reach far outside it, and sorted by key (node rank, part, layer, face).
    """
    batches = [b for b in batches if len(b[1])]
    if not batches:
        return DrawList([], [], n_nodes)
    keys = np.concatenate([b[0] for b in batches])
    counts = np.concatenate([np.full(len(b[1]), b[1].shape[1], np.int64) for b in batches])
    verts = np.concatenate([b[1].reshape(-1, 3) for b in batches])
    cols = np.concatenate([b[2] for b in batches])
    dist = np.concatenate([np.linalg.norm(b[1].mean(1) - cam, axis=1) if b[3] is None else b[3] for b in batches])
    tr = np.exp(-light.extinction * np.maximum(dist - light.fog_start, 0.0))[:, None]
    cols = np.rint(np.clip(cols * tr + np.asarray(light.fog_color) * (1 - tr), 0, 255)).astype(np.int64)
    p = (verts - cam) @ rot
    p, counts, kept = clip_flat(p, counts, p[:, 0] - near)
    keys, cols = keys[kept], cols[kept]
    x = p[:, 0]
    uv = np.stack([model.cx - model.f * p[:, 1] / x, model.cy - model.f * p[:, 2] / x], 1)
    # fillPoly walks every scan line of a polygon, even those outside the image: clip far ones to it
    lo, hi = -RECT_MARGIN, (model.width + RECT_MARGIN, model.height + RECT_MARGIN)
    starts = np.cumsum(counts) - counts
    far_v = (uv < lo - CLIP_BEYOND).any(1) | (uv[:, 0] > hi[0] + CLIP_BEYOND) | (uv[:, 1] > hi[1] + CLIP_BEYOND)
    if far_v.any():
        far = np.logical_or.reduceat(far_v, starts)
        sel = np.repeat(far, counts)
        fuv, fcounts = uv[sel], counts[far]
        for axis, bound, sign in ((0, lo, 1.0), (0, hi[0], -1.0), (1, lo, 1.0), (1, hi[1], -1.0)):
            fuv, fcounts, k2 = clip_flat(fuv, fcounts, sign * (fuv[:, axis] - bound))
            fidx = np.flatnonzero(far)[k2]
            far = np.zeros(len(counts), bool)
            far[fidx] = True
        near_ok = ~np.logical_or.reduceat(far_v, starts)
        # reassemble: untouched polygons keep their place, clipped ones follow in order
        keep_idx = np.concatenate([np.flatnonzero(near_ok), fidx])
        uv = np.concatenate([uv[np.repeat(near_ok, counts)], fuv])
        counts = np.concatenate([counts[near_ok], fcounts])
        keys, cols = keys[keep_idx], cols[keep_idx]
    if len(counts) == 0:
        return DrawList([], [], n_nodes)
    ints = np.rint((uv - 0.5) * float(1 << SHIFT)).astype(np.int32)
    ends = np.cumsum(counts)
    srt = np.lexsort((keys[:, 3], keys[:, 2], keys[:, 1], keys[:, 0]))
    ks = keys[srt]
    new = np.concatenate([[True], (ks[1:] != ks[:-1]).any(1)])
    groups = np.cumsum(new).tolist()
    polys = [ints[b - n:b] for b, n in zip(ends[srt].tolist(), counts[srt].tolist())]
    return DrawList(polys, cols[srt].tolist(), n_nodes, groups)


def _quad_on_face(a, u, n, s0, s1, z0, z1, out=0.02):
    """Quads (m, 4, 3) on faces starting at ``a`` along unit ``u`` (outward normal ``n``)."""
    base = a + n * out
    p0 = base + u * s0[:, None]
    p1 = base + u * s1[:, None]
    return np.stack([np.column_stack([p0, z0]), np.column_stack([p1, z0]),
                     np.column_stack([p1, z1]), np.column_stack([p0, z1])], 1)


def _decals(parts, f, fo, local, va, vb, nrm, z0, z1, col, dist_f, keys_f, light, snapshot, decal_range,
            dist_face):
    """Decal polygons; each uses its face's distance for fog so a face's decals share one colour."""
    batches = []
    e = vb[f] - va[f]
    elen = np.maximum(np.hypot(e[:, 0], e[:, 1]), 1e-9)
    u = e / elen[:, None]
    a = va[f]
    n = nrm[f]
    mat = parts.mat[fo]
    h = z1 - z0

    # building windows: one band per floor
    sel = np.flatnonzero((mat == MAT_BUILDING) & (dist_f < 2.5 * decal_range) & (elen > 2.5))
    if len(sel):
        pz0 = parts.z0[fo[sel]]
        floors = np.floor((parts.z1[fo[sel]] - pz0 - 0.6) / 3.2).astype(np.int64)
        rep = np.repeat(np.arange(len(sel)), np.maximum(floors, 0))
        if len(rep):
            k = np.arange(len(rep)) - np.repeat(np.cumsum(floors) - floors, np.maximum(floors, 0))
            s = sel[rep]
            lo, hi = pz0[rep] + 1.0 + 3.2 * k, pz0[rep] + 2.3 + 3.2 * k
            q = _quad_on_face(a[s], u[s], n[s], np.full(len(s), 0.7), elen[s] - 0.7, lo, hi)
            c = col[s] * 0.45 + np.asarray(light.horizon) * 0.25 * (0.5 + 0.5 * light.sun)
            kk = keys_f[s].copy()
            kk[:, 2] = 1
            batches.append((kk, q, c, dist_face[s]))
    # vehicle lights and wheels: two decals on every visible body face (rear 1, front 3, sides 0 / 2)
    sel = np.flatnonzero((mat == MAT_BODY) & (dist_f < decal_range))
    if len(sel):
        fr = parts.frame[fo[sel]]
        ex, ey = fr[:, 3], fr[:, 4]
        pz0 = parts.z0[fo[sel]]
        hb = h[sel]
        li = local[f[sel]]
        side = (li % 2) == 0
        length = np.where(side, 2 * ex, 2 * ey)
        lamp_w = np.where(li == 1, 0.35, 0.32)
        # decal 0 near the face start, decal 1 near its end
        c0 = np.where(side, 0.38 * ex, 0.1 + lamp_w / 2)
        c1 = np.where(side, 1.62 * ex, length - 0.1 - lamp_w / 2)
        half = np.where(side, 0.36, lamp_w / 2)
        lo = np.where(side, pz0, pz0 + 0.62 * hb)
        hi = np.where(side, pz0 + np.minimum(0.68, 0.8 * hb), pz0 + 0.85 * hb)
        s2 = np.concatenate([sel, sel])
        cc = np.concatenate([c0, c1])
        hh2 = np.concatenate([half, half])
        q = _quad_on_face(a[s2], u[s2], n[s2], cc - hh2, cc + hh2, np.concatenate([lo, lo]),
                          np.concatenate([hi, hi]))
        table = np.array([pal.TIRE, pal.TAIL_LIGHT, pal.TIRE, pal.HEAD_LIGHT], float)
        gain = np.array([0.4 + 0.6 * light.ambient, 0.75 + 0.25 * light.ambient, 0.4 + 0.6 * light.ambient,
                         0.75 + 0.25 * light.ambient])
        li2 = np.concatenate([li, li])
        kk = keys_f[s2].copy()
        kk[:, 2] = 1
        batches.append((kk, q, table[li2] * gain[li2, None], dist_face[s2]))
    # traffic-light lamps on the face that looks along the head's yaw
    sel = np.flatnonzero(mat == MAT_HEAD)
    if len(sel):
        face_dir = np.stack([np.cos(parts.facing[fo[sel]]), np.sin(parts.facing[fo[sel]])], 1)
        front = (n[sel] * face_dir).sum(1) > 0.9
        sel = sel[front & (dist_f[sel] < 3 * decal_range)]
    if len(sel):
        sig = parts.signal[fo[sel]]
        states = np.full(len(sel), int(LightState.UNKNOWN))
        if len(snapshot.light_ids):
            o = np.argsort(snapshot.light_ids)
            ids_sorted = snapshot.light_ids[o]
            j = np.clip(np.searchsorted(ids_sorted, sig), 0, len(o) - 1)
            found = ids_sorted[j] == sig
            states[found] = snapshot.light_states[o[j[found]]]
        lit_lamp = np.select([states == LightState.RED, states == LightState.YELLOW, states == LightState.GREEN],
                             [0, 1, 2], -1)
        ang = np.linspace(0, 2 * np.pi, 12, endpoint=False)
        circ = np.stack([np.cos(ang), np.sin(ang)], 1)
        centre = a[sel] + u[sel] * (elen[sel] / 2)[:, None] + n[sel] * 0.03
        zc = 0.5 * (z0[sel] + z1[sel])
        hh = h[sel]
        # three lamps per head, plus a halo behind the lit one
        lamp = np.concatenate([np.full(len(sel), i) for i in range(3)] + [lit_lamp])
        row = np.concatenate([np.arange(len(sel))] * 4)
        halo = np.arange(len(lamp)) >= 3 * len(sel)
        keep = lamp >= 0
        lamp, row, halo = lamp[keep], row[keep], halo[keep]
        r = np.where(halo, 0.26, 0.14) * hh[row]
        zl = zc[row] + (0.3 - 0.3 * lamp) * hh[row]
        pts = centre[row, None, :] + u[sel][row, None, :] * (circ[None, :, 0:1] * r[:, None, None])
        z = zl[:, None] + circ[None, :, 1] * r[:, None]
        poly = np.concatenate([pts, z[..., None]], -1)
        is_lit = lamp == lit_lamp[row]
        lamp_c = np.where(is_lit[:, None], pal.LAMP_LIT[lamp], pal.LAMP_UNLIT[lamp])
        strength = np.where(halo, 0.45, 1.0)[:, None]
        c = lamp_c * strength + col[sel][row] * (1 - strength)
        kk = keys_f[sel][row].copy()
        kk[:, 2] = np.where(halo, 1, 2)
        batches.append((kk, poly, c, dist_face[sel][row]))
    return batches
