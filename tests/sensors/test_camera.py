import math

import numpy as np
import pytest

from mmfnsim.sensors import PRESETS, CameraConfig, CameraModel, CameraSensor, LightHead, Mount, StaticScene, sensor_pose
from mmfnsim.sensors.scene import GroundPolygon, Marking, Surface
from mmfnsim.sensors.testing import ActorBox, make_snapshot
from mmfnsim.world.snapshot import ActorKind, LightState

MODEL = CameraModel(400, 300, 100)
MOUNT = Mount.from_carla(1.3, 0, 2.3)


def road_scene(lights=()):
    road = GroundPolygon(Surface.DRIVING, np.array([[-50, -3.5], [200, -3.5], [200, 3.5], [-50, 3.5]], float))
    walk = [GroundPolygon(Surface.SIDEWALK, np.array([[-50, s * 3.5], [200, s * 3.5], [200, s * 6.5],
                                                      [-50, s * 6.5]], float)) for s in (-1, 1)]
    marks = [Marking(np.array([[-50, 0.0], [200, 0.0]]), "broken", "white")]
    return StaticScene.build([road, *walk], marks, [], [], lights)


def camera(seed=0, **kw):
    return CameraSensor(MODEL, MOUNT, np.random.default_rng(seed), **kw)


def test_pinhole_projection_matches_fov_100():
    f = 200 / math.tan(math.radians(50))
    assert MODEL.f == pytest.approx(f) and MODEL.K[0, 2] == 200 and MODEL.K[1, 2] == 150
    # a point 11.31 degrees to the right and 5.71 degrees up lands where tan(angle)/tan(50 deg) says
    uv = MODEL.project(np.array([[10.0, 2.0, 1.0]]))[0]
    assert uv[0] == pytest.approx(200 + 200 * math.tan(math.atan(0.2)) / math.tan(math.radians(50)))
    assert uv[1] == pytest.approx(150 - 200 * 0.1 / math.tan(math.radians(50)))
    # image edge = half the fov
    assert MODEL.project(np.array([[1.0, math.tan(math.radians(50)), 0.0]]))[0, 0] == pytest.approx(400)
    pose = sensor_pose(np.array([5.0, 2.0, 0.0]), math.pi / 2, MOUNT)  # facing north
    centre = MODEL.project_world(np.array([[5.0, 2.0 + 1.3 + 20.0, 2.3]]), pose)[0]
    assert centre == pytest.approx([200.0, 150.0])
    right = MODEL.project_world(np.array([[5.0 + 4.0, 2.0 + 1.3 + 20.0, 2.3]]), pose)[0]  # east = right
    assert right[0] == pytest.approx(200 + MODEL.f * 4 / 20)
    assert np.isnan(MODEL.project_world(np.array([[5.0, -20.0, 2.0]]), pose)).all()


def test_output_layout_bgra():
    img = camera().render(road_scene(), make_snapshot(ActorBox(0, 0)), 0, "ClearNoon")
    assert img.shape == (300, 400, 4) and img.dtype == np.uint8 and (img[..., 3] == 255).all()
    sky, ground = img[5, 200, :3].astype(int), img[290, 120, :3].astype(int)
    assert sky[0] > sky[2] + 20  # blue sky (BGR)
    assert abs(ground[0] - ground[2]) < 15 and ground.mean() < 160  # grey asphalt


def test_car_ahead_appears_in_the_image_centre():
    sc = road_scene()
    cfg = CameraConfig(shadows=False)
    empty = camera(config=cfg).render(sc, make_snapshot(ActorBox(0, 0)), 0, "ClearNoon")[..., :3].astype(int)
    snap = make_snapshot(ActorBox(0, 0), [ActorBox(16.3, 0)])  # rear face 13.85 m ahead, 12.55 m from the camera
    car = camera(config=cfg).render(sc, snap, 0, "ClearNoon")[..., :3]
    rows, cols = np.nonzero(np.abs(car.astype(int) - empty).sum(-1) > 15)
    assert len(rows) > 400
    assert cols.mean() == pytest.approx(200, abs=1.5)
    # it spans the projection of its 2.1 m width and its bottom edge is where that ground lands
    assert cols.max() - cols.min() + 1 == pytest.approx(MODEL.f * 2.1 / 12.55, abs=2.5)
    assert rows.max() + 1 == pytest.approx(150 + MODEL.f * 2.3 / 12.55, abs=1.5)


def test_box_centre_lands_on_its_projection():
    sc = road_scene()
    snap = make_snapshot(ActorBox(0, 0), [ActorBox(25.0, 3.0, length=0.05, width=1, height=1, z=1.5,
                                                   kind=ActorKind.PROP)])
    cfg = CameraConfig(shadows=False)
    img = camera(config=cfg).render(sc, snap, 0, "ClearNoon")[..., :3].astype(int)
    base = camera(config=cfg).render(sc, make_snapshot(ActorBox(0, 0)), 0, "ClearNoon")[..., :3].astype(int)
    rows, cols = np.nonzero(np.abs(img - base).sum(-1) > 60)
    pose = sensor_pose(np.zeros(3), 0.0, MOUNT)
    u, v = MODEL.project_world(np.array([[24.975, 3.0, 2.0]]), pose)[0]
    assert len(rows) == pytest.approx((MODEL.f / 22.5) ** 2, rel=0.25)  # a 1 m square 22.5 m away
    assert cols.mean() + 0.5 == pytest.approx(u, abs=0.5) and rows.mean() + 0.5 == pytest.approx(v, abs=0.5)


def test_weather_changes_the_picture():
    sc = road_scene()
    snap = make_snapshot(ActorBox(0, 0), [ActorBox(20, 0)])
    cam = camera()
    imgs = {w: cam.render(sc, snap, 0, w)[..., :3].astype(int) for w in PRESETS}
    assert len(imgs) == 14
    names = list(imgs)
    for i in range(len(names)):
        for j in range(i + 1, len(names)):
            assert np.abs(imgs[names[i]] - imgs[names[j]]).mean() > 0.5, (names[i], names[j])
    assert np.abs(imgs["ClearNoon"] - imgs["HardRainSunset"]).mean() > 15
    assert imgs["ClearNoon"].mean() > imgs["HardRainNoon"].mean() + 10  # rain darkens
    sunset = imgs["ClearSunset"][:140].mean((0, 1))
    assert sunset[2] > imgs["ClearNoon"][:140].mean((0, 1))[2]  # warmer (more red) sky


def test_deterministic_for_a_seed():
    sc = road_scene()
    snap = make_snapshot(ActorBox(0, 0), [ActorBox(20, 0), ActorBox(8, 5, kind=ActorKind.WALKER, length=0.5,
                                                                    width=0.5, height=1.8)])
    a = camera(seed=3).render(sc, snap, 0, "HardRainNoon")
    b = camera(seed=3).render(sc, snap, 0, "HardRainNoon")
    c = camera(seed=4).render(sc, snap, 0, "HardRainNoon")
    assert np.array_equal(a, b) and not np.array_equal(a, c)  # rain streaks come from the Generator


@pytest.mark.parametrize("state, channel", [(LightState.RED, 2), (LightState.GREEN, 1)])
def test_traffic_light_shows_its_state(state, channel):
    head = LightHead(42, np.array([15.0, 0.0, 2.8]), math.pi, height=1.0, pole=False)  # facing the ego
    sc = road_scene([head])
    snap = make_snapshot(ActorBox(0, 0), lights={42: state})
    img = camera().render(sc, snap, 0, "ClearNoon")[..., :3].astype(int)
    pose = sensor_pose(np.zeros(3), 0.0, MOUNT)
    z = 2.8 + (0.3 if state == LightState.RED else -0.3)
    u, v = MODEL.project_world(np.array([[14.8, 0.0, z]]), pose)[0]
    patch = img[int(v) - 1:int(v) + 2, int(u) - 1:int(u) + 2].reshape(-1, 3).mean(0)
    others = [c for c in range(3) if c != channel]
    assert patch[channel] > patch[others].max() + 60


def test_wet_ground_mirrors_a_car_below_its_base():
    sc = road_scene()
    snap = make_snapshot(ActorBox(0, 0), [ActorBox(16.3, 0)])  # rear face 12.55 m from the camera, 1.5 m tall

    def render(reflections):
        cfg = CameraConfig(shadows=False, rain_streaks=False, reflections=reflections)
        return camera(config=cfg).render(sc, snap, 0, "WetNoon")[..., :3].astype(int)

    diff = render(True) - render(False)
    f = MODEL.f
    base, top = 150 + f * 2.3 / 12.55, 150 + f * 0.8 / 12.55  # rows of the rear face's bottom and top edges
    end = 2 * base - top                                        # the mirror image ends here
    cols = slice(185, 216)                                      # inside the car's 2.1 m width
    assert (diff[: int(base) - 1] == 0).all()                   # nothing changes above the base
    assert diff[int(base) + 2:int(end) - 1, cols].mean() < -3   # the dark car replaces the bright sky
    assert (diff[int(end) + 2:, cols] == 0).all()
    assert (diff[:, :150] == 0).all() and (diff[:, 250:] == 0).all()
    for w in ("HardRainSunset", "SoftRainNoon"):
        assert camera().render(sc, snap, 0, w).shape == (300, 400, 4)
