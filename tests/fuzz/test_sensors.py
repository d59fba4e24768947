"""An agent's ``sensors()`` list (``validate_rig``): parsed specs within the documented limits, or one SensorError."""

from __future__ import annotations

import json

from hypothesis import given
from hypothesis import strategies as st

from mmfnsim.errors import SensorError
from mmfnsim.sensors import MMFN_SENSORS, validate_rig
from mmfnsim.sensors.spec import MAX_CAMERA_SIDE, MAX_SENSOR_RADIUS
from tests.fuzz.strategies import FUZZ, JSON_VALUES, expect_clear, mutated_json

RIG = json.loads(json.dumps(MMFN_SENSORS)) + [{"type": "sensor.opendrive_map", "id": "hd", "reading_frequency": 1}]


@FUZZ
@given(sensors=st.one_of(mutated_json(RIG, 4), JSON_VALUES), track=st.sampled_from(["SENSORS", "MAP"]))
def test_mutated_rigs(sensors, track):
    out = expect_clear(validate_rig, sensors, track)
    if isinstance(out, Exception):
        assert isinstance(out, SensorError)
        return
    for spec in out:
        assert not spec.has_pose or spec.radius <= MAX_SENSOR_RADIUS
        assert 1 <= spec.width <= MAX_CAMERA_SIDE and 1 <= spec.height <= MAX_CAMERA_SIDE
        assert 0 < spec.fov < 180 and spec.reading_frequency > 0
