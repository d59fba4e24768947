"""``sensor.camera.rgb``: a headless OpenCV renderer of the 2D-plus-heights world.

Pinhole model as CARLA: ``f = W / (2 tan(fov / 2))``, principal point ``(W / 2, H / 2)``; a point
``(x forward, y right, z up)`` in the camera frame lands at ``u = W/2 + f y / x``, ``v = H/2 - f z / x``.
A frame is: sky (gradient, clouds that turn with the heading, sun glow) -> ground (the shared
:class:`GroundTexture` remapped through per-pixel ground rays, lit, wet darkening, puddles and
Fresnel reflections of the sky and of the draw list's mirrored side faces, fog by distance) ->
contact and sun shadows -> prisms in painter's order (:mod:`drawlist`) -> rain streaks -> lens
vignette.  Output uint8 H x W x 4 BGRA (alpha 255), as the leaderboard hands it to ``run_step``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache

import cv2
import numpy as np

from mmfnsim.sensors.drawlist import CLIP_BEYOND, RECT_MARGIN, SHIFT, DrawList, build_drawlist, clip_near, clip_rect
from mmfnsim.sensors.ground import GROUND_ALBEDO, GroundTexture, _tileable_noise
from mmfnsim.sensors.pose import Mount, SensorPose, sensor_pose
from mmfnsim.sensors.prisms import ActorBoxes, _in_cone, gather_prisms
from mmfnsim.sensors.scene import StaticScene
from mmfnsim.sensors.weather import Lighting, WeatherParameters, lighting, weather_preset
from mmfnsim.world.snapshot import Snapshot

__all__ = ["CameraConfig", "CameraModel", "CameraSensor"]


@dataclass(frozen=True)
class CameraConfig:
    render_range: float = 150.0   # m, objects farther away are not drawn
    decal_range: float = 60.0     # m, windows / lights / wheels closer than this (x2.5 for windows)
    shadow_range: float = 70.0    # m
    reflection_range: float = 30.0  # m, side faces mirrored in wet ground
    near: float = 0.05            # m
    shadows: bool = True
    reflections: bool = True
    rain_streaks: bool = True
    lens_circle: bool = True      # leaderboard lens_circle_multiplier 3.0, lens_circle_falloff 3.0


class CameraModel:
    """CARLA's pinhole camera of ``width`` x ``height`` pixels and horizontal ``fov`` degrees."""

    def __init__(self, width: int, height: int, fov: float):
        self.width, self.height, self.fov = int(width), int(height), float(fov)
        self.f = self.width / (2.0 * math.tan(math.radians(self.fov) / 2.0))
        self.cx, self.cy = self.width / 2.0, self.height / 2.0

    @property
    def K(self) -> np.ndarray:
        return np.array([[self.f, 0, self.cx], [0, self.f, self.cy], [0, 0, 1.0]])

    def project(self, points_cam: np.ndarray) -> np.ndarray:
        """Camera-frame points in CARLA axes (x forward, y right, z up), (N, 3) -> pixel (u, v) (N, 2)."""
        p = np.asarray(points_cam, float).reshape(-1, 3)
        return np.stack([self.cx + self.f * p[:, 1] / p[:, 0], self.cy - self.f * p[:, 2] / p[:, 0]], 1)

    def project_world(self, points: np.ndarray, pose: SensorPose) -> np.ndarray:
        """World points (N, 3) -> pixels (N, 2) for a camera at ``pose`` (NaN behind the camera)."""
        s = pose.to_sensor(np.asarray(points, float).reshape(-1, 3))
        uv = self.project(np.stack([s[:, 0], -s[:, 1], s[:, 2]], 1))
        uv[s[:, 0] <= 0] = np.nan
        return uv

    def pixel_rays(self) -> np.ndarray:
        """(H, W, 3) ray directions through pixel centres, internal camera axes (forward, left, up)."""
        u = np.arange(self.width) + 0.5
        v = np.arange(self.height) + 0.5
        uu, vv = np.meshgrid(u, v)
        return np.stack([np.ones_like(uu), -(uu - self.cx) / self.f, -(vv - self.cy) / self.f], -1)


@dataclass
class _WeatherCache:
    light: Lighting
    sky: np.ndarray        # (Hs, W, 3) float32 gradient
    clouds: np.ndarray     # (256, 1024) float32 cloud alpha panorama
    cloud_col: np.ndarray  # (3,)
    fog_t: np.ndarray      # (Hg, W, 1) ground transmittance
    refl: np.ndarray       # (Hg, W, 3) uint8 sky seen in the ground mirror
    ground_gain: np.ndarray  # (3,) light on a flat surface
    mul: np.ndarray        # (Hg, W, 3) gain x fog transmittance
    add: np.ndarray        # (Hg, W, 3) fog in-scatter
    refl_t: np.ndarray     # (Hg, W, 3) sky mirror x transmittance
    r_wet: np.ndarray      # (Hg, W) reflectance of wet ground per unit wetness potential
    r_puddle: np.ndarray   # (Hg, W) reflectance of a puddle


class CameraSensor:
    """One RGB camera on the ego vehicle; keeps its caches, its Generator and (optionally) a texture."""

    def __init__(self, model: CameraModel, mount: Mount, rng: np.random.Generator,
                 ground: GroundTexture | None = None, config: CameraConfig | None = None):
        self.model = model
        self.mount = mount
        self.rng = rng
        self.ground = ground
        self.config = config or CameraConfig()
        self._weather: dict[WeatherParameters, _WeatherCache] = {}
        self._shadow_cache: dict = {}
        m = model
        rays = m.pixel_rays() @ mount.rotation.T            # vehicle frame
        norm = np.linalg.norm(rays, axis=-1)
        unit = rays / norm[..., None]
        self._unit = unit.astype(np.float32)
        dz = rays[..., 2]
        h = float(mount.translation[2])
        self._is_ground = dz < -1e-9
        rows_g = np.flatnonzero(self._is_ground.any(1))
        rows_s = np.flatnonzero((~self._is_ground).any(1))
        self._g0 = int(rows_g[0]) if len(rows_g) else m.height
        self._s1 = int(rows_s[-1]) + 1 if len(rows_s) else 0
        g = slice(self._g0, m.height)
        with np.errstate(divide="ignore"):
            s = np.where(self._is_ground[g], -h / np.where(dz[g] < 0, dz[g], -1.0), 1e6)
        s = np.minimum(s, 1e6)
        self._gx = (mount.translation[0] + s * rays[g][..., 0]).astype(np.float32)
        self._gy = (mount.translation[1] + s * rays[g][..., 1]).astype(np.float32)
        self._gdist = (s * norm[g]).astype(np.float32)
        cos_i = np.clip(-unit[g][..., 2], 0.0, 1.0)
        self._fresnel = (0.04 + 0.96 * (1.0 - cos_i) ** 5).astype(np.float32)
        self._gmask = self._is_ground[g]
        # the sky is smooth: computed on every 4th pixel (centred) and resized
        self._sky_unit = np.ascontiguousarray(unit[1:self._s1:4, 1::4]).astype(np.float32)
        self._elev = np.arcsin(np.clip(self._sky_unit[..., 2], -1, 1)).astype(np.float32)
        self._az = np.arctan2(self._sky_unit[..., 1], self._sky_unit[..., 0]).astype(np.float32)
        yy, xx = np.mgrid[0:m.height, 0:m.width]
        r = np.hypot((xx + 0.5 - m.cx) / m.cx, (yy + 0.5 - m.cy) / m.cy) / math.sqrt(2)
        vig = np.clip(1.0 - 0.28 * r ** 3.0, 0, 1)
        self._vignette = np.repeat((vig * 255).round().astype(np.uint8)[..., None], 3, axis=2)

    # ------------------------------------------------------------------ caches
    def _cache(self, weather: WeatherParameters) -> _WeatherCache:
        c = self._weather.get(weather)
        if c is not None:
            return c
        L = lighting(weather)
        zen, hor = np.asarray(L.zenith, np.float32), np.asarray(L.horizon, np.float32)
        t = np.clip(self._elev / (math.pi / 2), 0, 1)[..., None] ** 0.55
        sky = hor * (1 - t) + zen * t
        pano = _cloud_noise()
        thr = 1.0 - L.clouds
        clouds = np.clip((pano - thr * 0.9) / 0.25, 0, 1) * min(1.0, L.clouds * 1.6)
        clouds *= np.clip(np.linspace(1.0, 0.3, 256), 0, 1)[:, None]  # thinner overhead
        grey = 235 - 110 * L.clouds * (0.5 + L.rain)
        cloud_col = np.array([grey, grey, grey], np.float32) * np.asarray(L.tint, np.float32)
        g = slice(self._g0, self.model.height)
        elev_m = np.arcsin(np.clip(-self._unit[g][..., 2], 0, 1))
        tm = np.clip(elev_m / (math.pi / 2), 0, 1)[..., None] ** 0.55
        refl = np.clip(hor * (1 - tm) + zen * tm, 0, 255).astype(np.uint8)
        fog_t = np.exp(-L.extinction * np.maximum(self._gdist - L.fog_start, 0.0))[..., None].astype(np.float32)
        gain = (L.ambient + L.sun * max(L.sun_dir[2], 0.0)) * np.asarray(L.tint)
        fog = np.asarray(L.fog_color, np.float32)
        c = _WeatherCache(L, sky.astype(np.float32), clouds.astype(np.float32), cloud_col, fog_t, refl,
                          gain.astype(np.float32), (gain.astype(np.float32) * fog_t).astype(np.float32),
                          (fog * (1.0 - fog_t)).astype(np.float32), (refl * fog_t).astype(np.float32),
                          (L.wet * (0.06 + 0.55 * self._fresnel)).astype(np.float32),
                          (0.3 + 0.6 * self._fresnel).astype(np.float32))
        self._weather[weather] = c
        return c

    # ------------------------------------------------------------------ frame
    def render(self, scene: StaticScene, snapshot: Snapshot, ego_row: int, weather="ClearNoon",
               boxes: ActorBoxes | None = None) -> np.ndarray:
        """One frame, uint8 (H, W, 4) BGRA."""
        m, cfg = self.model, self.config
        wc = self._cache(weather_preset(weather))
        L = wc.light
        pose = sensor_pose(snapshot.position[ego_row], snapshot.yaw[ego_row], self.mount)
        ego_yaw = float(snapshot.yaw[ego_row])
        if self.ground is None:
            self.ground = GroundTexture(scene)
        img = np.empty((m.height, m.width, 3), np.uint8)
        self._sky(img, wc, pose, ego_yaw)
        prisms = gather_prisms(scene, snapshot, pose.origin, cfg.render_range,
                               exclude_ids=(int(snapshot.ids[ego_row]),), boxes=boxes)
        wet = cfg.reflections and L.wet > 0.15
        dl = build_drawlist(scene, snapshot, prisms, pose, m, L, cfg.render_range, cfg.decal_range, cfg.near,
                            mirror_range=cfg.reflection_range if wet else 0.0)
        refl = None
        if dl.mirror is not None and dl.mirror.polys:
            refl = np.empty((m.height, m.width, 3), np.uint8)
            refl[self._g0:] = wc.refl
            _draw(refl, dl.mirror)
            refl = refl[self._g0:]
        maps = self._ground_maps(scene, snapshot, ego_row)
        shade = self._shadows(scene, prisms, pose, L, maps) if cfg.shadows else None
        self._ground_pass(img, wc, maps, refl, shade)
        _draw(img, dl)
        if cfg.rain_streaks and L.rain > 0.02:
            self._rain(img, L)
        if cfg.lens_circle:
            img = cv2.multiply(img, self._vignette, scale=1.0 / 255.0)
        return cv2.cvtColor(img, cv2.COLOR_BGR2BGRA)

    def _sky(self, img, wc: _WeatherCache, pose: SensorPose, ego_yaw: float) -> None:
        if self._s1 == 0:
            return
        L = wc.light
        sky = wc.sky
        if L.clouds > 0.03:
            mx = (np.mod(self._az + ego_yaw, 2 * math.pi) * (1024 / (2 * math.pi))).astype(np.float32)
            my = (np.clip(self._elev, 0, None) * (255 / (math.pi / 2))).astype(np.float32)
            a = cv2.remap(wc.clouds, mx, my, cv2.INTER_LINEAR, borderMode=cv2.BORDER_WRAP)[..., None]
            sky = sky * (1 - a) + wc.cloud_col * a
        # sun disc and glow when the sun can be in view
        s = L.sun_dir
        c, sn = math.cos(-ego_yaw), math.sin(-ego_yaw)
        sv = np.array([c * s[0] - sn * s[1], sn * s[0] + c * s[1], s[2]], np.float32)  # vehicle frame
        u = self._sky_unit
        cosang = u[..., 0] * sv[0] + u[..., 1] * sv[1] + u[..., 2] * sv[2]
        if float(cosang.max()) > 0.75:
            vis = max(0.0, 1.0 - 0.9 * L.clouds)
            glow = (np.exp((cosang - 1.0) * 1500.0) * 1.2 + np.exp((cosang - 1.0) * 12.0) * 0.35) * vis
            sky = sky + glow[..., None] * np.array([170, 215, 255], np.float32) * np.asarray(L.tint, np.float32)
        small = np.clip(sky, 0, 255).astype(np.uint8)
        img[: self._s1] = cv2.resize(small, (self.model.width, self._s1), interpolation=cv2.INTER_LINEAR)

    def _ground_maps(self, scene, snapshot: Snapshot, ego_row: int):
        """cv2.remap maps from the ground pixels to the ground texture for this ego pose."""
        if self.ground is None:
            self.ground = GroundTexture(scene)
        x, y = float(snapshot.position[ego_row, 0]), float(snapshot.position[ego_row, 1])
        yaw = float(snapshot.yaw[ego_row])
        tex = self.ground
        tex.ensure(x, y)
        c, s = math.cos(yaw), math.sin(yaw)
        px0, py0 = tex.to_pixels(x, y)
        k = tex.ppm
        mx = np.float32(c * k) * self._gx - np.float32(s * k) * self._gy + np.float32(px0)
        my = np.float32(-s * k) * self._gx - np.float32(c * k) * self._gy + np.float32(py0)
        return mx, my

    def _ground_pass(self, img, wc: _WeatherCache, maps, refl, shade) -> None:
        m = self.model
        if self._g0 >= m.height:
            return
        L = wc.light
        tex = self.ground
        mx, my = maps
        border = (*GROUND_ALBEDO["terrain"], 64)
        g = cv2.remap(tex.image, mx, my, cv2.INTER_LINEAR, borderMode=cv2.BORDER_CONSTANT, borderValue=border)
        bgr = cv2.cvtColor(g, cv2.COLOR_BGRA2BGR)
        gain = wc.mul  # light x fog transmittance, per pixel
        if L.wet > 0.0:
            a = g[..., 3].astype(np.float32) * (1.0 / 255.0)
            r = a * wc.r_wet
            if L.puddles > 0:
                r += np.clip((a - (1.0 - L.puddles)) * 12.0, 0.0, 1.0) * wc.r_puddle
            np.clip(r, 0.0, 0.9, out=r)
            k = (1.0 - 0.45 * L.wet * a) * (1.0 - r)
            if shade is not None:
                k *= shade
            col = cv2.multiply(bgr, gain * k[..., None], dtype=cv2.CV_32F)
            mirror = wc.refl_t if refl is None else refl.astype(np.float32) * wc.fog_t
            col += mirror * r[..., None]
        else:
            col = cv2.multiply(bgr, gain if shade is None else gain * shade[..., None], dtype=cv2.CV_32F)
        col += wc.add
        out = cv2.convertScaleAbs(col)
        region = img[self._g0:]
        if self._gmask.all():
            region[:] = out
        else:
            region[self._gmask] = out[self._gmask]

    def _static_shadows(self, scene: StaticScene, L: Lighting):
        """Sun-shadow polygons of every static prism for one sun direction (cached per weather)."""
        key = (id(scene), tuple(np.round(L.sun_dir, 6)))
        hit = self._shadow_cache.get(key)
        if hit is not None:
            return hit
        off = -L.sun_dir[:2] / max(L.sun_dir[2], 0.05)
        polys, boxes = [], []
        for i, fp in enumerate(scene.footprints):
            z0, z1 = float(scene.prism_z0[i]), float(scene.prism_z1[i])
            lo = fp + off * max(z0, 0.0)
            hi = fp + off * min(z1, 60.0)
            hull = cv2.convexHull(np.concatenate([lo, hi]).astype(np.float32))[:, 0, :].astype(float)
            polys.append(hull)
            boxes.append([hull[:, 0].min(), hull[:, 1].min(), hull[:, 0].max(), hull[:, 1].max()])
        out = (polys, np.array(boxes).reshape(-1, 4))
        self._shadow_cache = {key: out}
        return out

    def _shadows(self, scene, prisms, pose: SensorPose, L: Lighting, maps):
        """Light factor (Hg, W) in [0, 1] of the ground rows from contact and sun shadows, or None."""
        cfg, m = self.config, self.model
        if prisms.n == 0 or self._g0 >= m.height:
            return None
        ox, oy = pose.origin[0], pose.origin[1]
        gz = pose.ground_z
        r = cfg.shadow_range
        strength_sun = 0.62 * L.sun / (L.sun + L.ambient + 1e-6)
        sun_ok = strength_sun > 0.05 and L.sun_dir[2] > 0.05
        off = -L.sun_dir[:2] / max(L.sun_dir[2], 0.05)
        half = math.atan(m.width / 2 / m.f) + math.radians(5)
        cone = (pose.yaw, half)
        first = prisms.edge_a[prisms.edge_start]
        actors = np.flatnonzero((prisms.kind >= 0) & (np.hypot(first[:, 0] - ox, first[:, 1] - oy) < r))
        polys_c, polys_s = [], []
        if len(actors):
            fp = prisms.edge_a[prisms.edge_start[actors][:, None] + np.arange(4)]  # (n, 4, 2) boxes
            c = fp.mean(1, keepdims=True)
            grown = c + (fp - c) * 1.12
            inview = _in_cone(ox, oy, c[:, 0, 0], c[:, 0, 1], np.hypot(*(fp[:, 0] - c[:, 0]).T) * 1.2, cone)
            polys_c = list(grown[inview])
            if sun_ok:
                h = (prisms.z1[actors] - gz)[:, None, None]
                both = np.concatenate([fp, fp + off * h], 1).astype(np.float32)
                bc = both.mean(1)
                rad = np.linalg.norm(both - bc[:, None], axis=2).max(1)
                keep = np.flatnonzero(_in_cone(ox, oy, bc[:, 0], bc[:, 1], rad, cone)).tolist()
                polys_s = [cv2.convexHull(both[i])[:, 0, :] for i in keep]
        h = m.height - self._g0
        k = None
        if sun_ok:  # static shadows live in a ground-aligned mask; the camera only remaps it
            spolys, sbox = self._static_shadows(scene, L)
            if len(sbox):
                smask = self.ground.shadow(tuple(np.round(L.sun_dir, 6)), spolys, sbox)
                sample = cv2.remap(smask, maps[0], maps[1], cv2.INTER_LINEAR, borderMode=cv2.BORDER_CONSTANT,
                                   borderValue=0)
                k = sample.astype(np.float32) * (strength_sun / 255.0)
        for polys, strength, blur in ((polys_s, strength_sun, 0), (polys_c, 0.45, 5)):
            pts = self._ground_polys(polys, pose, gz)
            if not pts:
                continue
            mask = np.zeros((h, m.width), np.uint8)
            for q in pts:  # one call per polygon: a list is filled even-odd where polygons overlap
                cv2.fillPoly(mask, [q], 255, cv2.LINE_AA, SHIFT)
            if blur:
                mask = cv2.blur(mask, (blur, blur))
            km = mask.astype(np.float32) * (strength / 255.0)
            k = km if k is None else np.maximum(k, km)
        return None if k is None else 1.0 - k

    def _ground_polys(self, polys, pose: SensorPose, gz: float) -> list:
        """World ground polygons -> int32 pixel polygons (rows relative to the ground region)."""
        if not len(polys):
            return []
        m, near = self.model, self.config.near
        counts = np.array([len(p) for p in polys])
        pts = np.concatenate(polys).astype(float)
        cam = pose.to_sensor(np.column_stack([pts, np.full(len(pts), gz)]))
        starts = np.cumsum(counts) - counts
        ok = np.logical_and.reduceat(cam[:, 0] >= near, starts)
        scale = float(1 << SHIFT)

        lo, hi = -RECT_MARGIN, np.array([m.width + RECT_MARGIN, m.height - self._g0 + RECT_MARGIN])

        def proj(c):
            x = np.maximum(c[:, 0], 1e-9)
            return np.stack([m.cx - m.f * c[:, 1] / x, m.cy - m.f * c[:, 2] / x - self._g0], 1)

        def to_int(uv):
            if ((uv < lo - CLIP_BEYOND) | (uv > hi + CLIP_BEYOND)).any():
                uv = clip_rect(uv, lo, hi)
                if uv is None:
                    return None
            return np.rint((uv - 0.5) * scale).astype(np.int32)

        allp = proj(cam)
        far = np.logical_or.reduceat(((allp < lo - CLIP_BEYOND) | (allp > hi + CLIP_BEYOND)).any(1), starts)
        simple = ok & ~far
        ints = np.rint((np.clip(allp, -1e6, 1e6) - 0.5) * scale).astype(np.int32)
        out = [ints[s0:s0 + n] for s0, n, good in zip(starts.tolist(), counts.tolist(), simple.tolist()) if good]
        for i in np.flatnonzero(~simple).tolist():
            s0, n = starts[i], counts[i]
            if ok[i]:
                q = to_int(allp[s0:s0 + n])
            else:
                c = clip_near(cam[s0:s0 + n], near)
                q = None if c is None else to_int(proj(c))
            if q is not None:
                out.append(q)
        return out

    def _rain(self, img, L: Lighting) -> None:
        m = self.model
        n = int(500 * L.rain * m.width * m.height / (400 * 300))
        rng = self.rng
        x = rng.random(n) * m.width
        y = rng.random(n) * m.height
        ln = (8 + 18 * rng.random(n)) * (m.height / 300)
        slant = 0.15 + 0.35 * L.wind
        dx, dy = ln * slant, ln
        pts = np.stack([np.stack([x, y], 1), np.stack([x + dx, y + dy], 1)], 1)
        streaks = list(np.round((pts - 0.5) * (1 << SHIFT)).astype(np.int32))
        colour = tuple(float(v) for v in np.clip(np.asarray(L.fog_color) * 0.8 + 45, 0, 255))
        cv2.polylines(img, streaks, False, colour, 1, cv2.LINE_AA, SHIFT)


@lru_cache(maxsize=1)
def _cloud_noise() -> np.ndarray:
    """A fixed (256, 1024) cloud panorama in [0, 1] (azimuth x elevation); a constant, not random state."""
    pano = _tileable_noise(1024, 11, 90.0)
    out = cv2.resize(pano.astype(np.float32), (1024, 256), interpolation=cv2.INTER_AREA)
    out.setflags(write=False)
    return out


def _draw(img: np.ndarray, dl: DrawList) -> None:
    """Fill the polygons in order; consecutive ones of one group and colour (never overlapping) at once."""
    if not dl.polys:
        return
    batch, colour, group = [], None, None
    for p, c, g in zip(dl.polys, dl.colors, dl.groups):
        if (c != colour or g != group) and batch:
            cv2.fillPoly(img, batch, colour, cv2.LINE_8, SHIFT)
            batch = []
        batch.append(p)
        colour, group = c, g
    if batch:
        cv2.fillPoly(img, batch, colour, cv2.LINE_8, SHIFT)
