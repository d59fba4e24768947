"""Unchanged leaderboard-1.0 agent files (``import carla``, ``leaderboard.autoagents``) through the real evaluator."""

from __future__ import annotations

import json
import math
import re
import sys
import textwrap

import numpy as np
import pytest
from click.testing import CliRunner

from mmfn.cli import eval_main
from mmfnsim.leaderboard import AutonomousAgent, Track, VehicleControl
from mmfnsim.leaderboard.agent import load_agent_class
from mmfnsim.leaderboard.carla_compat import carla as compat
from mmfnsim.leaderboard.dense_route import densify
from mmfnsim.leaderboard.evaluator import EvalConfig, evaluate
from mmfnsim.leaderboard.results import read_checkpoint
from mmfnsim.leaderboard.route_file import RouteConfig, write_routes
from mmfnsim.leaderboard.route_runner import RunOptions, plan_for_agent
from mmfnsim.map import Town
from mmfnsim.sensors.weather import PRESETS

TOWN = "Meadowvale"

DUMMY_AGENT = '''
import carla
from leaderboard.autoagents.autonomous_agent import AutonomousAgent, Track


def get_entry_point():
    return 'DummyAgent'


class DummyAgent(AutonomousAgent):
    """The leaderboard's dummy agent: every sensor, printed each step."""

    def setup(self, path_to_conf_file):
        self.track = Track.MAP

    def sensors(self):
        return [
            {'type': 'sensor.camera.rgb', 'x': 0.7, 'y': -0.4, 'z': 1.60, 'roll': 0.0, 'pitch': 0.0, 'yaw': 0.0,
             'width': 400, 'height': 300, 'fov': 100, 'id': 'Left'},
            {'type': 'sensor.lidar.ray_cast', 'x': 0.7, 'y': -0.4, 'z': 1.60, 'roll': 0.0, 'pitch': 0.0,
             'yaw': -45.0, 'id': 'LIDAR'},
            {'type': 'sensor.other.radar', 'x': 0.7, 'y': -0.4, 'z': 1.60, 'roll': 0.0, 'pitch': 0.0,
             'yaw': -45.0, 'fov': 30, 'id': 'RADAR'},
            {'type': 'sensor.other.gnss', 'x': 0.7, 'y': -0.4, 'z': 1.60, 'id': 'GPS'},
            {'type': 'sensor.other.imu', 'x': 0.7, 'y': -0.4, 'z': 1.60, 'roll': 0.0, 'pitch': 0.0,
             'yaw': -45.0, 'id': 'IMU'},
            {'type': 'sensor.opendrive_map', 'reading_frequency': 1, 'id': 'OpenDRIVE'},
            {'type': 'sensor.speedometer', 'reading_frequency': 20, 'id': 'SPEED'},
        ]

    def run_step(self, input_data, timestamp):
        print("=====================>")
        for key, val in input_data.items():
            if hasattr(val[1], 'shape'):
                print("[{} -- {:06d}] with shape {}".format(key, val[0], val[1].shape))
            else:
                print("[{} -- {:06d}] ".format(key, val[0]))
        print("<=====================")
        control = carla.VehicleControl()
        control.steer = 0.0
        control.throttle = 0.0
        control.brake = 0.0
        control.hand_brake = False
        return control
'''

PLAN_AGENT = '''
import json
import math

import carla
from leaderboard.autoagents import autonomous_agent


def get_entry_point():
    return 'PlanAgent'


class PlanAgent(autonomous_agent.AutonomousAgent):
    """Drives the length of its global plan (carla Locations) straight ahead, then brakes."""

    def setup(self, path_to_conf_file):
        self.track = autonomous_agent.Track.SENSORS
        self.report = path_to_conf_file
        self.travelled = 0.0
        self.length = None

    def sensors(self):
        return [{'type': 'sensor.speedometer', 'reading_frequency': 20, 'id': 'speed'}]

    def _read_plan(self):
        plan = [transform for transform, _ in self._global_plan_world_coord]
        self.length = sum(a.location.distance(b.location) for a, b in zip(plan, plan[1:]))
        first, last = plan[0], plan[-1]
        chord = last.location - first.location
        ahead = first.transform(carla.Location(x=self.length))
        forward = first.get_forward_vector()
        with open(self.report, 'w') as fh:
            json.dump({
                'plan': [[t.location.x, t.location.y, t.location.z, t.rotation.yaw] for t in plan],
                'options': [int(option) for _, option in self._global_plan_world_coord],
                'gps': [[g['lat'], g['lon'], g['z']] for g, _ in self._global_plan],
                'types': [isinstance(first, carla.Transform), isinstance(first.location, carla.Location),
                          isinstance(chord, carla.Location), isinstance(forward, carla.Vector3D),
                          isinstance(first.rotation, carla.Rotation)],
                'chord_heading': math.degrees(math.atan2(chord.y, chord.x)),
                'ahead_error': ahead.distance(last.location),
                'forward': [forward.x, forward.y, forward.z],
            }, fh)

    def run_step(self, input_data, timestamp):
        if self.length is None:
            self._read_plan()
        speed = input_data['speed'][1]['speed']
        self.travelled += speed * 0.05
        if self.travelled < self.length + 5.0:
            return carla.VehicleControl(throttle=0.6 if speed < 8.0 else 0.0)
        return carla.VehicleControl(brake=1.0)
'''


@pytest.fixture(scope="module")
def town() -> Town:
    return Town.load(TOWN)


@pytest.fixture(scope="module")
def straight(town) -> RouteConfig:
    """80 m of one straight lane (Meadowvale's spawn point 0), no junction, in the CARLA frame."""
    start = town.get_waypoint(*town.spawn_points[0, :2])
    end = start.next(80.0)[0]
    assert not end.is_junction and abs(end.yaw - start.yaw) < 1e-6
    return RouteConfig("0", TOWN, np.array([[start.x, -start.y, 0.0], [end.x, -end.y, 0.0]]))


def _agent_file(tmp_path, text: str, name: str = "agent.py"):
    path = tmp_path / name
    path.write_text(textwrap.dedent(text))
    return path


def test_dummy_agent_prints_every_sensor(tmp_path, straight, capsys):
    agent = _agent_file(tmp_path, DUMMY_AGENT)
    routes = tmp_path / "routes.xml"
    write_routes(routes, [straight])
    cfg = EvalConfig(routes=str(routes), agent=str(agent), checkpoint=str(tmp_path / "r.json"),
                     options=RunOptions(track=Track.MAP, traffic=False, max_ticks=3))
    evaluate(cfg, echo=lambda *_: None, show_progress=False)
    out = capsys.readouterr().out
    steps = re.findall(r"=+>\n(.*?)<=+", out, re.S)
    assert len(steps) == 3
    lines = [re.findall(r"\[(\w+) -- (\d{6})\] ?(?:with shape (\(.*?\)))?", step) for step in steps]
    shapes = {key: shape for key, _, shape in lines[0]}
    assert shapes["Left"] == "(300, 400, 4)" and shapes["GPS"] == "(3,)" and shapes["IMU"] == "(7,)"
    assert re.fullmatch(r"\(\d+, 4\)", shapes["LIDAR"]) and re.fullmatch(r"\(\d+, 4\)", shapes["RADAR"])
    assert shapes["SPEED"] == "" and shapes["OpenDRIVE"] == ""
    assert {key for key, _, _ in lines[1]} == set(shapes) - {"OpenDRIVE"}   # the map at 1 Hz
    frames = [{frame for _, frame, _ in step} for step in lines]
    assert all(len(f) == 1 for f in frames) and len(set.union(*frames)) == 3
    record = read_checkpoint(tmp_path / "r.json").records[0]
    assert "crashed" not in record.status and "set up" not in record.status
    assert "carla" not in sys.modules and "leaderboard" not in sys.modules


def test_plan_agent_drives_the_route_with_mmfn_eval(tmp_path, straight, town):
    agent = _agent_file(tmp_path, PLAN_AGENT)
    routes = tmp_path / "routes.xml"
    write_routes(routes, [straight])
    report, checkpoint = tmp_path / "plan.json", tmp_path / "results.json"
    res = CliRunner().invoke(eval_main, ["--routes", str(routes), "--agent", str(agent), "--agent-config",
                                         str(report), "--checkpoint", str(checkpoint), "--scenarios", "none",
                                         "--no-traffic", "--quiet"])
    assert res.exit_code == 0, res.output
    record = read_checkpoint(checkpoint).records[0]
    assert record.status == "Completed" and record.route_completion == pytest.approx(100.0)
    seen = json.loads(report.read_text())
    assert seen["types"] == [True] * 5
    gps, world = plan_for_agent(densify(straight, town), town)
    assert seen["plan"] == [[t.location.x, t.location.y, t.location.z, t.rotation.yaw] for t, _ in world]
    assert seen["options"] == [int(o) for _, o in world]
    assert seen["gps"] == [[g["lat"], g["lon"], g["z"]] for g, _ in gps]
    assert abs(math.remainder(seen["chord_heading"] - seen["plan"][0][3], 360.0)) < 1e-6
    assert seen["ahead_error"] < 1e-6   # Transform.transform goes along the plan's heading
    yaw = math.radians(seen["plan"][0][3])
    assert seen["forward"] == pytest.approx([math.cos(yaw), math.sin(yaw), 0.0])


@pytest.fixture
def forget_carla():
    """Takes a test's own ``carla`` package out of ``sys.modules`` afterwards."""
    yield
    sys.modules.pop("carla", None)


def test_a_real_carla_is_not_shadowed(tmp_path, monkeypatch, forget_carla, straight):
    real = tmp_path / "site" / "carla"
    real.mkdir(parents=True)
    (real / "__init__.py").write_text(textwrap.dedent('''
        class VehicleControl:
            def __init__(self, throttle=0.0, steer=0.0, brake=0.0, hand_brake=False, reverse=False,
                         manual_gear_shift=False, gear=0):
                self.throttle, self.steer, self.brake = throttle, steer, brake
                self.hand_brake, self.reverse, self.manual_gear_shift, self.gear = (hand_brake, reverse,
                                                                                      manual_gear_shift, gear)
        '''))
    monkeypatch.syspath_prepend(str(tmp_path / "site"))
    agent = _agent_file(tmp_path, '''
        import carla
        from leaderboard.autoagents import autonomous_agent

        def get_entry_point():
            return 'Agent'

        class Agent(autonomous_agent.AutonomousAgent):
            def run_step(self, input_data, timestamp):
                return carla.VehicleControl(throttle=0.75, steer=0.0)
        ''')
    cls = load_agent_class(str(agent))
    module = sys.modules[cls.__module__]
    assert module.carla.__file__ == str(real / "__init__.py")
    assert issubclass(cls, AutonomousAgent)            # leaderboard is not installed: the stand-in
    control = cls("").run_step({}, 0.05)
    assert type(control) is not VehicleControl
    assert VehicleControl.coerce(control) == VehicleControl(throttle=0.75)   # what the evaluator drives
    assert sys.modules["carla"] is module.carla        # the real package stays as imported
    routes = tmp_path / "routes.xml"
    write_routes(routes, [straight])
    cfg = EvalConfig(routes=str(routes), agent=str(agent), checkpoint=str(tmp_path / "r.json"),
                     options=RunOptions(traffic=False, max_ticks=80))
    evaluate(cfg, echo=lambda *_: None, show_progress=False)
    record = read_checkpoint(tmp_path / "r.json").records[0]
    assert "crashed" not in record.status and record.route_completion > 0   # its controls drove the car


def test_the_stand_ins_are_only_there_for_the_import(tmp_path):
    agent = _agent_file(tmp_path, '''
        import carla
        import leaderboard.autoagents.autonomous_agent as aa

        def get_entry_point():
            return 'A'

        class A(aa.AutonomousAgent):
            def run_step(self, input_data, timestamp):
                import carla          # a late import sees only what is really installed
                return carla.VehicleControl()
        ''')
    cls = load_agent_class(str(agent))
    module = sys.modules[cls.__module__]
    assert module.carla is compat and module.aa.Track is Track and module.carla.VehicleControl is VehicleControl
    assert not {"carla", "leaderboard", "leaderboard.autoagents"} & set(sys.modules)
    with pytest.raises(ModuleNotFoundError):
        cls("").run_step({}, 0.05)


def test_carla_0910_value_semantics():
    loc = compat.Location(1.0, 2.0, 3.0)
    assert loc + compat.Location(1, 1, 1) == compat.Location(2.0, 3.0, 4.0)
    assert type(loc - compat.Location()) is compat.Location
    assert type(loc * 2.0) is compat.Vector3D and loc * 2.0 == compat.Vector3D(2.0, 4.0, 6.0) == 2.0 * loc
    assert loc / 2.0 == compat.Vector3D(0.5, 1.0, 1.5)
    assert type(loc + compat.Vector3D(1, 0, 0)) is compat.Vector3D
    assert compat.Location(compat.Vector3D(4, 5, 6)) == compat.Location(4, 5, 6)
    assert loc.distance(compat.Location(4.0, 6.0, 3.0)) == 5.0
    loc.x = 7.0                                        # mutable, as CARLA's
    assert loc != compat.Location(1.0, 2.0, 3.0) and repr(loc) == "Location(x=7.000000, y=2.000000, z=3.000000)"
    rot = compat.Rotation(yaw=90.0)
    assert (rot.pitch, rot.yaw, rot.roll) == (0.0, 90.0, 0.0)
    tf = compat.Transform(compat.Location(10.0, 0.0, 0.0), rot)
    point = compat.Location(x=1.0, y=2.0, z=3.0)
    out = tf.transform(point)              # local x forward, y right, z up -> world (left-handed)
    assert out is point and (out.x, out.y, out.z) == pytest.approx((8.0, 1.0, 3.0))
    for r in (compat.Rotation(10.0, 35.0, -20.0), compat.Rotation(-5.0, 200.0, 45.0)):
        axes = np.array([[v.x, v.y, v.z] for v in (r.get_forward_vector(), r.get_right_vector(), r.get_up_vector())])
        assert axes @ axes.T == pytest.approx(np.eye(3))
        assert np.linalg.det(axes) == pytest.approx(1.0)    # a rotation: right = y, up = z at rest
    assert compat.Rotation(pitch=90.0).get_forward_vector().z == pytest.approx(1.0)
    assert compat.Transform() == compat.Transform(compat.Location(), compat.Rotation())


def test_carla_0910_control_geolocation_weather():
    c = compat.VehicleControl()
    assert (c.throttle, c.steer, c.brake, c.hand_brake, c.reverse, c.manual_gear_shift, c.gear) == \
        (0.0, 0.0, 0.0, False, False, False, 0)
    assert compat.VehicleControl(0.5, -0.2, 0.1) == VehicleControl(throttle=0.5, steer=-0.2, brake=0.1)
    g = compat.GeoLocation(latitude=48.1, longitude=11.5, altitude=3.0)
    assert (g.latitude, g.longitude, g.altitude) == (48.1, 11.5, 3.0) and g == compat.GeoLocation(48.1, 11.5, 3.0)
    w = compat.WeatherParameters()
    assert w.cloudiness == w.sun_altitude_angle == w.wetness == 0.0
    assert compat.WeatherParameters(sun_altitude_angle=70.0, cloudiness=30.0).sun_altitude_angle == 70.0
    for name, preset in PRESETS.items():
        got = getattr(compat.WeatherParameters, name)
        assert isinstance(got, compat.WeatherParameters)
        assert (got.precipitation, got.sun_altitude_angle, got.fog_density) == \
            (preset.precipitation, preset.sun_altitude_angle, preset.fog_density)
    assert len(PRESETS) == 14 and compat.WeatherParameters.HardRainSunset.precipitation == 60.0
