"""Train/test parity: what a driving agent builds from ``input_data`` equals what the dataset holds.

A collection runs with a recorder that, on every tick, also feeds the readings it takes (camera,
both LiDAR halves, radars, speedometer, the OpenDRIVE text) into the agents' :class:`RouteSensing`,
as the evaluator would hand them to an agent.  At each saved tick the agent-side inputs must equal
the training side's (:func:`frame_inputs` of the saved frame, the cache's path) in both presets.
"""

from __future__ import annotations

import numpy as np
import pytest

import mmfn.data.collector as collector
from mmfn.agents.sensing import Pose, RouteSensing
from mmfn.data import formats as F
from mmfn.data.collector import CollectSettings
from mmfn.data.driver import CollectConfig, collect
from mmfn.preprocess import CPU, INPUT_NAMES, PAPER, frame_inputs
from mmfnsim.geometry.frames import internal_to_gnss
from mmfnsim.sensors import compass_from_yaw, speedometer_reading
from tests.conftest import REPO_ROOT

ROUTES = REPO_ROOT / "routes" / "training" / "routes_meadowvale_short.xml"
NAMES = INPUT_NAMES


class _Capture:
    """Wraps a SensorRig's ``step`` and keeps its last readings."""

    def __init__(self, rig):
        self.rig, self.last = rig, None

    def step(self, snap, ego_id):
        self.last = self.rig.step(snap, ego_id)
        return self.last

    def __getattr__(self, name):
        return getattr(self.rig, name)


def _recorder_with_agent_side(seen: dict):
    class Recorder(collector.RouteRecorder):
        def __init__(self, *args, **kw):
            super().__init__(*args, **kw)
            self.lidar, self.rig = _Capture(self.lidar), _Capture(self.rig)
            self.sensing = None
            self.town_xodr = args[1].xodr

        def step(self, agent, control, timestamp):
            snap = self.world.snapshot()                     # the snapshot the expert and the sensors see
            step = self.ticks
            super().step(agent, control, timestamp)
            row = snap.index_of(self.ego_id)
            truth = Pose(float(snap.position[row, 0]), float(snap.position[row, 1]), float(snap.yaw[row]))
            data = {"speed": (0, speedometer_reading(snap, row))}
            if step == 0:
                self.sensing = RouteSensing(agent._global_plan, agent._global_plan_world_coord, needs_map=True)
                data["opendrive"] = (0, {"opendrive": self.town_xodr})
                lat, lon, alt = internal_to_gnss(truth.x, truth.y, 0.0, self.world.town.geo)
                from_sensors = self.sensing.pose_from({"gps": (0, np.array([lat, lon, alt])),
                                                       "imu": (0, np.r_[np.zeros(6), compass_from_yaw(truth.yaw)])})
                seen["pose_error"] = (abs(from_sensors.x - truth.x), abs(from_sensors.y - truth.y),
                                      abs(np.angle(np.exp(1j * (from_sensors.yaw - truth.yaw)))))
            phase = step % collector.SAVE_EVERY
            if phase == collector.SAVE_EVERY - 1:
                data["lidar"] = self.lidar.last["lidar"]
            elif phase == 0 and step:
                data["lidar"] = self.lidar.last["lidar"]
                data.update(self.rig.last)
            self.sensing.tick(data, pose=truth)
            if phase == 0 and step:
                seen[step // collector.SAVE_EVERY] = (self.sensing.frame(NAMES), float(data["speed"][1]["speed"]))

    return Recorder


@pytest.fixture(scope="module")
def parity_run(tmp_path_factory, monkeypatch_module):
    seen: dict = {}
    monkeypatch_module.setattr(collector, "RouteRecorder", _recorder_with_agent_side(seen))
    out = tmp_path_factory.mktemp("parity")
    cfg = CollectConfig(routes=str(ROUTES), out=str(out), settings=CollectSettings(max_ticks=45), route_ids=("1",))
    collect(cfg, echo=lambda s: None, show_progress=False)
    route_dir = next(p for p in (out / ROUTES.stem).iterdir() if p.is_dir())
    return seen, route_dir


@pytest.fixture(scope="module")
def monkeypatch_module():
    mp = pytest.MonkeyPatch()
    yield mp
    mp.undo()


@pytest.mark.parametrize("cfg", [CPU, PAPER], ids=["cpu", "paper"])
def test_agent_inputs_equal_the_dataset_inputs(parity_run, cfg):
    seen, route_dir = parity_run
    frames = sorted(k for k in seen if isinstance(k, int))
    assert frames == [1, 2, 3, 4]
    for k in frames:
        agent_frame, speedometer = seen[k]
        saved = F.load_frame(route_dir, k)
        train = frame_inputs(saved, cfg, NAMES)
        drive = frame_inputs(agent_frame, cfg, NAMES)
        for name in NAMES:
            if name == "speed":
                continue
            assert drive[name].dtype == train[name].dtype and drive[name].shape == train[name].shape, name
            assert np.array_equal(drive[name], train[name]), f"frame {k}: {name} differs"
        # the speed input: the recorded expert speed (|v|) vs the speedometer (forward speed)
        assert drive["speed"] == np.float32(speedometer)
        assert abs(float(drive["speed"]) - float(train["speed"])) <= 1e-3 * max(1.0, float(train["speed"]))
        assert train["lidar"].any() and train["map"].any() and train["lane_count"] > 0 and len(saved["radar"])


def test_pose_from_gnss_and_compass_is_exact_to_a_micrometre(parity_run):
    seen, _ = parity_run
    dx, dy, dyaw = seen["pose_error"]
    assert dx < 1e-6 and dy < 1e-6 and dyaw < 1e-12
