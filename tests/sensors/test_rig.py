import numpy as np
import pytest

from mmfnsim.errors import SensorError
from mmfnsim.geometry import GeoReference
from mmfnsim.sensors import MMFN_SENSORS, PRESETS, SensorRig, weather_preset
from mmfnsim.sensors.testing import ActorBox, make_snapshot, street_scene, street_traffic

SCENE = street_scene(blocks=1, buildings_per_side=2)


def snap(frame=0):
    return street_traffic(SCENE, n_vehicles=10, n_walkers=3, seed=1, frame=frame)


def test_mmfn_rig_layout_matches_the_leaderboard():
    rig = SensorRig(MMFN_SENSORS, SCENE, geo=GeoReference(49.0, 8.0), seed=7)
    data = rig.step(snap(frame=12))
    assert set(data) == {"rgb", "lidar", "radar", "radar_rear", "imu", "gps", "speed"}
    assert all(v[0] == 12 for v in data.values())
    rgb, lidar, radar = data["rgb"][1], data["lidar"][1], data["radar"][1]
    assert rgb.shape == (300, 400, 4) and rgb.dtype == np.uint8
    assert lidar.ndim == 2 and lidar.shape[1] == 4 and lidar.dtype == np.float32 and len(lidar) > 5000
    assert radar.shape[1] == 4 and radar.dtype == np.float32
    assert data["imu"][1].shape == (7,) and data["imu"][1].dtype == np.float64
    assert data["gps"][1].shape == (3,) and data["gps"][1].dtype == np.float64
    assert data["gps"][1][0] == pytest.approx(49.0, abs=0.01)
    assert isinstance(data["speed"][1], dict) and data["speed"][1]["speed"] == pytest.approx(8.0)
    # LiDAR points are in the sensor frame: the MMFN mount (yaw -90) sees the ground at z = -2.5
    assert np.median(lidar[lidar[:, 2] < -2.0, 2]) == pytest.approx(-2.5, abs=1e-3)


def test_state_advances_and_is_deterministic():
    a = SensorRig(MMFN_SENSORS, SCENE, seed=3)
    b = SensorRig(MMFN_SENSORS, SCENE, seed=3)
    c = SensorRig(MMFN_SENSORS, SCENE, seed=4)
    for f in range(3):
        da, db, dc = a.step(snap(f)), b.step(snap(f)), c.step(snap(f))
        for k in da:
            va, vb = da[k][1], db[k][1]
            if isinstance(va, np.ndarray):
                assert np.array_equal(va, vb), k
    assert a.lidar_angles == {"lidar": 180.0 * 3 % 360}
    assert not np.array_equal(da["lidar"][1], dc["lidar"][1])
    assert not np.array_equal(da["gps"][1], dc["gps"][1])
    a.reset()
    assert a.lidar_angles == {"lidar": 0.0}


def test_sensor_streams_are_independent():
    # removing a sensor does not change the noise of the others
    full = SensorRig(MMFN_SENSORS, SCENE, seed=5).step(snap())
    part = SensorRig([s for s in MMFN_SENSORS if s["id"] != "rgb"], SCENE, seed=5).step(snap())
    assert np.array_equal(full["gps"][1], part["gps"][1])
    assert np.array_equal(full["lidar"][1], part["lidar"][1])


def test_opendrive_on_the_map_track_only_at_its_frequency():
    sensors = [{"type": "sensor.opendrive_map", "id": "hd", "reading_frequency": 4},
               {"type": "sensor.speedometer", "id": "speed", "reading_frequency": 20}]
    with pytest.raises(SensorError):
        SensorRig(sensors, SCENE, xodr="<OpenDRIVE/>")
    rig = SensorRig(sensors, SCENE, xodr="<OpenDRIVE/>", track="MAP")
    seen = ["hd" in rig.step(snap(f)) for f in range(11)]
    assert seen == [True, False, False, False, False, True, False, False, False, False, True]
    assert rig.step(snap(11)).get("hd") is None
    with pytest.raises(SensorError, match="xodr"):
        SensorRig(sensors, SCENE, track="MAP")
    once = SensorRig([dict(sensors[0], reading_frequency=1e-310)], SCENE, xodr="<OpenDRIVE/>", track="MAP")
    assert ["hd" in once.step(snap(f)) for f in range(3)] == [True, False, False]   # was an OverflowError


def test_weather_and_errors():
    rig = SensorRig(MMFN_SENSORS[:1], SCENE)
    s = snap()
    clear = rig.step(s)["rgb"][1]
    rig.set_weather("HardRainNoon")
    assert rig.weather is PRESETS["HardRainNoon"]
    assert np.abs(rig.step(s)["rgb"][1].astype(int) - clear).mean() > 10
    with pytest.raises(SensorError, match="weather"):
        weather_preset("Blizzard")
    with pytest.raises(SensorError, match="ego"):
        rig.step(make_snapshot(ActorBox(0, 0)), ego_id=99)
