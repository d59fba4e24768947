import math

import pytest

from mmfnsim.errors import SensorError
from mmfnsim.sensors import MMFN_SENSORS, SensorSpec, validate_rig
from mmfnsim.sensors.pose import Mount


def test_from_dict_camera_and_defaults():
    s = SensorSpec.from_dict({"type": "sensor.camera.rgb", "id": "rgb", "x": 1.3, "z": 2.3, "width": 400,
                              "height": 300, "fov": 100})
    assert (s.width, s.height, s.fov, s.y, s.yaw) == (400, 300, 100.0, 0.0, 0.0)
    d = SensorSpec.from_dict({"type": "sensor.camera.rgb", "id": "c"})
    assert (d.width, d.height, d.fov) == (800, 600, 90.0)  # CARLA blueprint defaults
    big = SensorSpec.from_dict({"type": "sensor.camera.rgb", "id": "c", "width": 4096, "height": 4096})
    assert (big.width, big.height) == (4096, 4096)          # the largest allowed (docs/sensors.md)


def test_radar_fov_used_for_both_axes():
    s = SensorSpec.from_dict({"type": "sensor.other.radar", "id": "r", "fov": 35})
    assert s.horizontal_fov == s.vertical_fov == 35.0
    s2 = SensorSpec.from_dict({"type": "sensor.other.radar", "id": "r", "horizontal_fov": 40, "vertical_fov": 10})
    assert (s2.horizontal_fov, s2.vertical_fov) == (40.0, 10.0)


@pytest.mark.parametrize("bad", [{"id": "x"}, {"type": "sensor.camera.rgb"},
                                 {"type": "sensor.camera.rgb", "id": "c", "x": "far"},
                                 {"type": "sensor.camera.rgb", "id": "c", "fov": 200},
                                 {"type": "sensor.camera.rgb", "id": "c", "width": 0},
                                 {"type": "sensor.camera.rgb", "id": "c", "width": 99999, "height": 99999},
                                 {"type": "sensor.camera.rgb", "id": "c", "width": 4097}, "not a dict"])
def test_from_dict_errors(bad):
    with pytest.raises(SensorError):
        SensorSpec.from_dict(bad)


@pytest.mark.parametrize("bad", [None, "rgb", 3, {"type": "sensor.camera.rgb", "id": "c"}])
def test_the_rig_must_be_a_list(bad):   # found by tests/fuzz: None gave a TypeError
    with pytest.raises(SensorError):
        validate_rig(bad)


def test_mmfn_rig_is_valid_on_both_tracks():
    assert len(validate_rig(MMFN_SENSORS, "SENSORS")) == 7
    rig = MMFN_SENSORS + [{"type": "sensor.opendrive_map", "id": "hd", "reading_frequency": 1}]
    assert len(validate_rig(rig, "MAP")) == 8


def test_sensors_track_forbids_opendrive():
    with pytest.raises(SensorError, match="MAP track"):
        validate_rig([{"type": "sensor.opendrive_map", "id": "hd", "reading_frequency": 1}], "SENSORS")


def test_illegal_type_radius_counts_and_ids():
    with pytest.raises(SensorError, match="illegal sensor type"):
        validate_rig([{"type": "sensor.camera.depth", "id": "d"}], "SENSORS")
    with pytest.raises(SensorError, match="3.0 m"):
        validate_rig([{"type": "sensor.camera.rgb", "id": "c", "x": 2.5, "y": 2.0, "z": 1.0}], "SENSORS")
    # exactly 3 m is allowed
    validate_rig([{"type": "sensor.camera.rgb", "id": "c", "x": 3.0}], "SENSORS")
    cams = [{"type": "sensor.camera.rgb", "id": f"c{i}"} for i in range(5)]
    with pytest.raises(SensorError, match="too many"):
        validate_rig(cams, "SENSORS")
    validate_rig(cams[:4], "SENSORS")
    with pytest.raises(SensorError, match="too many"):
        validate_rig([{"type": "sensor.lidar.ray_cast", "id": "a"}, {"type": "sensor.lidar.ray_cast", "id": "b"}])
    with pytest.raises(SensorError, match="duplicated"):
        validate_rig([{"type": "sensor.camera.rgb", "id": "c"}, {"type": "sensor.other.gnss", "id": "c"}])
    with pytest.raises(SensorError, match="unknown track"):
        validate_rig([], "QUALIFIERS")


def test_speedometer_pose_is_not_checked():
    validate_rig([{"type": "sensor.speedometer", "id": "s", "reading_frequency": 20, "x": 10}], "SENSORS")


def test_mount_conversion_carla_to_internal():
    m = Mount.from_carla(1.3, 0.5, 2.5, yaw=-90)  # CARLA y right -> internal y = -0.5
    assert m.translation.tolist() == [1.3, -0.5, 2.5]
    fwd = m.rotation[:, 0]  # yaw -90 (to the left in CARLA) faces the vehicle's left (+y internal)
    assert fwd == pytest.approx([0, 1, 0], abs=1e-12)
    p = Mount.from_carla(pitch=5).rotation[:, 0]
    assert p == pytest.approx([math.cos(math.radians(5)), 0, math.sin(math.radians(5))])
    r = Mount.from_carla(roll=10).rotation[:, 2]  # positive roll lowers the right side: up tilts right
    assert r[1] < 0 and Mount.from_carla(yaw=30).is_level and not Mount.from_carla(pitch=1).is_level
