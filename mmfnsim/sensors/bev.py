"""Bird's-eye-view semantic raster around the ego (privileged agents, visualisation, MMFN-Image map).

Ego-centred, ego forward up, ego right to the right (not mirrored), ``px_per_m`` pixels per metre.
:func:`bev_masks` gives one boolean layer per class; :func:`render_bev` paints them with a palette.
The default is MMFN-Image's map input (mmfn-spec 3.4): 256 x 256 at 8 px/m (32 m x 32 m), road =
driving-lane polygons with a 5 px outline, lane markings 1 px (broken ones dashed), lane centre lines
1 px, the ego box, and colours in the channel order MMFN feeds them (its BGR<->RGB swapped palette:
road (105, 105, 105), markings (255, 255, 255), centre lines (110, 185, 233), ego (52, 226, 138)).
Vehicles, walkers and traffic lights are extra layers, off in the MMFN palette.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import cv2
import numpy as np

from mmfnsim.sensors.ground import dash_segments, offset_polyline
from mmfnsim.sensors.scene import StaticScene, Surface
from mmfnsim.world.snapshot import ActorKind, LightState, Snapshot

__all__ = ["BEV_LAYERS", "BevConfig", "MMFN_PALETTE", "PRIVILEGED_PALETTE", "bev_masks", "render_bev", "render_bev_at"]

BEV_LAYERS = ("road", "sidewalk", "markings", "centerlines", "vehicles", "walkers", "props",
              "light_red", "light_yellow", "light_green", "ego")

#: MMFN-Image colours as fed to the network (mmfn-spec 3.4); layers not listed are not drawn.
MMFN_PALETTE = {"road": (105, 105, 105), "markings": (255, 255, 255), "centerlines": (110, 185, 233),
                "ego": (52, 226, 138)}
#: A richer RGB palette for privileged agents and pictures.
PRIVILEGED_PALETTE = {"sidewalk": (60, 60, 70), "road": (105, 105, 105), "markings": (255, 255, 255),
                      "centerlines": (110, 185, 233), "props": (230, 120, 30), "vehicles": (30, 110, 255),
                      "walkers": (250, 60, 200), "light_red": (255, 0, 0), "light_yellow": (255, 220, 0),
                      "light_green": (0, 230, 0), "ego": (52, 226, 138)}


@dataclass(frozen=True)
class BevConfig:
    size: int = 256                 # px, square
    px_per_m: float = 8.0
    forward_offset: float = 0.0     # m the view centre lies ahead of the ego (0 = ego centred)
    road_outline_px: int = 5        # MMFN draws road polygons with a 5 px outline
    ego_extent: tuple | None = None  # half (length, width); None = the snapshot's ego extent
    light_radius: float = 1.5       # m, disc drawn at each light's stop position
    palette: dict = field(default_factory=lambda: dict(MMFN_PALETTE))


def _fill(mask: np.ndarray, polys) -> None:
    for p in polys:  # one call per polygon: a list is filled even-odd where polygons overlap
        cv2.fillPoly(mask, [p], 1, cv2.LINE_8, 3)


def _to_px(points, ego_xy, yaw, cfg: BevConfig) -> np.ndarray:
    c, s = math.cos(yaw), math.sin(yaw)
    d = np.asarray(points, float)[:, :2] - ego_xy
    fwd = d[:, 0] * c + d[:, 1] * s - cfg.forward_offset
    left = -d[:, 0] * s + d[:, 1] * c
    half = cfg.size / 2.0 - 0.5  # OpenCV puts pixel centres on integers
    col = half - left * cfg.px_per_m
    row = half - fwd * cfg.px_per_m
    return np.rint(np.stack([col, row], 1) * 8).astype(np.int32)  # shift 3


def bev_masks(scene: StaticScene, snapshot: Snapshot, ego_row: int, config: BevConfig | None = None,
              layers=BEV_LAYERS) -> dict[str, np.ndarray]:
    """One (size, size) bool mask per requested layer."""
    cfg = config or BevConfig()
    n = cfg.size
    ego = snapshot.position[ego_row, :2]
    yaw = float(snapshot.yaw[ego_row])
    centre = ego + cfg.forward_offset * np.array([math.cos(yaw), math.sin(yaw)])
    r = n / cfg.px_per_m * 0.75
    box = (centre[0] - r, centre[1] - r, centre[0] + r, centre[1] + r)
    out = {}

    def canvas():
        return np.zeros((n, n), np.uint8)

    def px(p):
        return _to_px(p, ego, yaw, cfg)

    gidx = scene.ground_in_box(*box)
    if "road" in layers:
        m = canvas()
        polys = [px(scene.ground[i].points) for i in gidx
                 if scene.ground_surface[i] in (Surface.DRIVING, Surface.JUNCTION, Surface.CROSSWALK)]
        if polys:
            _fill(m, polys)
            if cfg.road_outline_px > 0:
                cv2.polylines(m, polys, True, 1, cfg.road_outline_px, cv2.LINE_8, 3)
        out["road"] = m.astype(bool)
    if "sidewalk" in layers:
        m = canvas()
        polys = [px(scene.ground[i].points) for i in gidx if scene.ground_surface[i] == Surface.SIDEWALK]
        if polys:
            _fill(m, polys)
        out["sidewalk"] = m.astype(bool)
    if "markings" in layers:
        m = canvas()
        lines = []
        for i in scene.markings_in_box(*box):
            mk = scene.markings[i]
            kinds = mk.kind.split("_")
            offs = [0.0] if len(kinds) == 1 else [0.25, -0.25]  # MMFN offsets double lines by 0.5 m
            for kind, off in zip(kinds, offs):
                pts = mk.points if off == 0.0 else offset_polyline(mk.points, off)
                lines.extend(px(p) for p in (dash_segments(pts) if kind == "broken" else [pts]))
        if lines:
            cv2.polylines(m, lines, False, 1, 1, cv2.LINE_8, 3)
        out["markings"] = m.astype(bool)
    if "centerlines" in layers:
        m = canvas()
        lines = [px(scene.centerlines[i]) for i in scene.centerlines_in_box(*box)]
        if lines:
            cv2.polylines(m, lines, False, 1, 1, cv2.LINE_8, 3)
        out["centerlines"] = m.astype(bool)
    corners = snapshot.corners()
    dist = np.hypot(snapshot.position[:, 0] - centre[0], snapshot.position[:, 1] - centre[1])
    near = (dist < r + 10.0) & (np.arange(len(snapshot.ids)) != ego_row)
    for name, kind in (("vehicles", ActorKind.VEHICLE), ("walkers", ActorKind.WALKER), ("props", ActorKind.PROP)):
        if name in layers:
            m = canvas()
            rows = np.flatnonzero(near & (snapshot.kinds == int(kind)))
            if len(rows):
                _fill(m, [px(corners[i]) for i in rows])
            out[name] = m.astype(bool)
    light_layers = [x for x in ("light_red", "light_yellow", "light_green") if x in layers]
    if light_layers:
        states = {"light_red": LightState.RED, "light_yellow": LightState.YELLOW, "light_green": LightState.GREEN}
        masks = {x: canvas() for x in light_layers}
        for h in scene.lights:
            if not (box[0] <= h.position[0] <= box[2] and box[1] <= h.position[1] <= box[3]):
                continue
            st = snapshot.light_state(h.signal_id)
            for x in light_layers:
                if st == states[x]:
                    p = px(h.position[None, :2])[0]
                    cv2.circle(masks[x], (int(p[0]), int(p[1])), int(cfg.light_radius * cfg.px_per_m * 8), 1, -1,
                               cv2.LINE_8, 3)
        out.update({k: v.astype(bool) for k, v in masks.items()})
    if "ego" in layers:
        m = canvas()
        if cfg.ego_extent is None:
            poly = corners[ego_row]
        else:
            lx, ly = cfg.ego_extent
            c, s = math.cos(yaw), math.sin(yaw)
            loc = np.array([[lx, ly], [-lx, ly], [-lx, -ly], [lx, -ly]])
            poly = loc @ np.array([[c, s], [-s, c]]) + ego
        cv2.fillPoly(m, [px(poly)], 1, cv2.LINE_8, 3)
        out["ego"] = m.astype(bool)
    return out


def render_bev(scene: StaticScene, snapshot: Snapshot, ego_row: int, config: BevConfig | None = None) -> np.ndarray:
    """uint8 (size, size, 3) picture: layers painted in :data:`BEV_LAYERS` order with the palette."""
    cfg = config or BevConfig()
    layers = [name for name in BEV_LAYERS if name in cfg.palette]
    masks = bev_masks(scene, snapshot, ego_row, cfg, layers)
    img = np.zeros((cfg.size, cfg.size, 3), np.uint8)
    for name in layers:
        img[masks[name]] = cfg.palette[name]
    return img


def render_bev_at(scene: StaticScene, position, yaw: float, extent, config: BevConfig | None = None) -> np.ndarray:
    """:func:`render_bev` of an ego alone at ``position`` (x, y, z), ``yaw``, half ``extent`` (3,).

    What a sensor-only agent can draw from the map and its own pose: with the MMFN palette (no
    other actors) the picture equals :func:`render_bev` of the full snapshot bit for bit.
    """
    one = np.zeros((1, 3))
    snap = Snapshot(frame=0, game_time=0.0, ids=np.zeros(1, np.int64), type_ids=("ego",),
                    kinds=np.array([int(ActorKind.VEHICLE)], np.int8),
                    position=np.asarray(position, float).reshape(1, 3), yaw=np.array([float(yaw)]),
                    velocity=one, acceleration=one, angular_velocity=one,
                    extent=np.asarray(extent, float).reshape(1, 3), light_ids=np.zeros(0, np.int64),
                    light_states=np.zeros(0, np.int8), ego_id=0)
    return render_bev(scene, snap, 0, config)
