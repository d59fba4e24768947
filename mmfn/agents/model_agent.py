"""Leaderboard agents that drive a trained checkpoint (mmfn-spec 5, 2.2): one per model.

``--agent-config`` is a checkpoint folder of ``mmfn-train``, or a JSON object (inline or a file)::

    {"checkpoint": "CKPT_DIR",          # default: the checkpoint shipped with mmfn, where there is one
     "device": "cpu" | "cuda" | "auto", # default cpu
     "backend": "torch" | "onnx",       # onnx: CKPT_DIR/model.onnx through ONNX Runtime (mmfn-train --export-onnx)
     "threads": 1}                      # intra-op threads per evaluation worker

The run-time loop of spec 5: the first ``warmup`` steps output zero control (MMFN: 2, the second one
completes the first 360 deg LiDAR sweep; TransFuser, AIM, CILRS: 1), then a prediction every step, or
every second step after step 4 for TransFuser (its action repeat 2).  Waypoint models steer through the
PID agent (:mod:`mmfn.agents.pid`), CILRS drives from its control outputs.  Every agent sees the 360 deg
sweep it was trained on (TransFuser's agent fed half a sweep to a net trained on full ones).

A network is loaded once per process, not once per route: every worker process (fork pool or Ray)
keeps the last few checkpoints it loaded, keyed by folder, model, agent config and the files' mtimes.
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from mmfn.agents.pid import AIM_GAINS, MMFN_GAINS, TF_GAINS, PIDGains, WaypointController, finish_control
from mmfn.agents.sensing import RouteSensing
from mmfn.models.inputs import sensors_of
from mmfn.preprocess import frame_inputs
from mmfnsim.errors import AgentError, MmfnError
from mmfnsim.leaderboard.agent import AutonomousAgent, Track, config_int, read_json_config
from mmfnsim.sensors import MMFN_SENSORS
from mmfnsim.world.control import VehicleControl

__all__ = ["SHIPPED", "AgentConfig", "ModelAgent", "shipped_checkpoint"]

#: checkpoints shipped inside the package, by model name
SHIPPED = Path(__file__).resolve().parent.parent / "checkpoints"
SENSOR_IDS = {"camera": ("rgb",), "lidar": ("lidar",), "radar": ("radar", "radar_rear"), "map": ()}
ALWAYS = ("imu", "gps", "speed")           # the pose and the speed input of every model


def shipped_checkpoint(model: str) -> Path | None:
    path = SHIPPED / model
    return path if (path / "config.json").is_file() else None


@dataclass(frozen=True)
class AgentConfig:
    checkpoint: str
    device: str = "cpu"
    backend: str = "torch"
    threads: int = 1

    @classmethod
    def load(cls, conf: str, model: str) -> AgentConfig:
        text = (conf or "").strip()
        data = read_json_config(text, "agent config") if text else {}
        if data is None:
            data = {"checkpoint": text}
        unknown = sorted(set(data) - {"checkpoint", "device", "backend", "threads"})
        if unknown:
            raise AgentError(f"unknown agent config keys {unknown}", hint="known: checkpoint, device, backend, threads")
        if "checkpoint" not in data:
            shipped = shipped_checkpoint(model)
            if shipped is None:
                raise AgentError(f"no checkpoint for {model}",
                                 hint="pass --agent-config CKPT_DIR (an mmfn-train folder)")
            data["checkpoint"] = str(shipped)
        cfg = cls(str(data["checkpoint"]), str(data.get("device", "cpu")), str(data.get("backend", "torch")),
                  config_int(data, "threads", 1, "agent config", minimum=1))
        if cfg.device not in ("cpu", "cuda", "auto") or cfg.backend not in ("torch", "onnx"):
            raise AgentError(f"bad agent config {cfg}", hint="device cpu|cuda|auto, backend torch|onnx, threads >= 1")
        return cfg


class _TorchRunner:
    """The checkpoint's network in PyTorch, batch 1, no gradients."""

    def __init__(self, net, device: str):
        import torch

        self.torch, self.device = torch, device
        self.net = net.to(device)

    def __call__(self, inputs: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
        torch = self.torch
        with torch.inference_mode():
            batch = {k: torch.as_tensor(np.asarray(v)[None]).to(self.device) for k, v in inputs.items()}
            return {k: v[0].float().cpu().numpy() for k, v in self.net(batch).items()}


class _OnnxRunner:
    def __init__(self, path: Path, threads: int):
        from mmfn.train.export import OnnxModel

        self.model = OnnxModel(path, threads=threads)

    def __call__(self, inputs: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
        return {k: v[0] for k, v in self.model({k: np.asarray(v)[None] for k, v in inputs.items()}).items()}


_LOADED: dict[tuple, tuple] = {}       # this process's networks: key -> (checkpoint config, inputs, runner)
KEEP_LOADED = 4


def _stamp(ckpt_dir: str) -> tuple:
    """The mtimes of the checkpoint's files (a rewritten checkpoint is loaded again)."""
    from mmfn.train.checkpoint import CONFIG, WEIGHTS

    try:
        return tuple(os.stat(Path(ckpt_dir) / name).st_mtime_ns for name in (CONFIG, WEIGHTS))
    except OSError:
        return ()


class ModelAgent(AutonomousAgent):
    """A trained ``MODEL`` driving through the leaderboard API; subclasses set the class attributes."""

    MODEL = ""
    TRACK = Track.SENSORS
    GAINS: PIDGains | None = MMFN_GAINS     # None: the model outputs controls (CILRS)
    WARMUP = 1                              # steps of zero control at the start
    ACTION_REPEAT = False                   # TransFuser: predict on even steps (and steps <= 4) only

    def setup(self, path_to_conf_file: str) -> None:
        import torch

        from mmfn.preprocess.config import PreprocessConfig

        self.track = self.TRACK
        self.config = AgentConfig.load(path_to_conf_file, self.MODEL)
        torch.set_num_threads(self.config.threads)
        ckpt, self.inputs, self._runner = self._load()
        self.preprocess = PreprocessConfig.from_dict(ckpt["preprocess"])
        self.used_sensors = sensors_of(self.inputs)
        self.controller = WaypointController(self.GAINS) if self.GAINS is not None else None
        self.sensing: RouteSensing | None = None
        self.step = -1
        self.last_control = VehicleControl()
        self.debug_points: dict = {}
        self.last_prediction: dict = {}

    def _load(self) -> tuple:
        """(checkpoint config, inputs, runner) of this process's copy of the network, loaded on first use."""
        from mmfn.train.checkpoint import load_model

        key = (str(Path(self.config.checkpoint).resolve()), self.MODEL, self.config, _stamp(self.config.checkpoint))
        if key not in _LOADED:
            try:
                net, ckpt = load_model(self.config.checkpoint, model=self.MODEL)
            except MmfnError as err:
                raise AgentError(f"{self.MODEL}: {err}") from None
            while len(_LOADED) >= KEEP_LOADED:
                del _LOADED[next(iter(_LOADED))]
            _LOADED[key] = (ckpt, tuple(net.inputs), self._make_runner(net))
        return _LOADED[key]

    def _make_runner(self, net):
        import torch

        if self.config.backend == "onnx":
            return _OnnxRunner(Path(self.config.checkpoint) / "model.onnx", self.config.threads)
        device = self.config.device
        if device == "auto":
            device = "cuda" if torch.cuda.is_available() else "cpu"
        if device == "cuda" and not torch.cuda.is_available():
            raise AgentError("agent config device cuda, but torch sees no CUDA device")
        return _TorchRunner(net, device)

    def sensors(self) -> list[dict]:
        used = self.used_sensors
        ids = {i for s in used for i in SENSOR_IDS.get(s, ())} | set(ALWAYS)
        rig = [dict(s) for s in MMFN_SENSORS if s["id"] in ids]
        if "map" in used:
            rig.append({"type": "sensor.opendrive_map", "id": "opendrive", "reading_frequency": 1})
        return rig

    def set_global_plan(self, global_plan_gps, global_plan_world_coord) -> None:
        super().set_global_plan(global_plan_gps, global_plan_world_coord)
        self.sensing = RouteSensing(global_plan_gps, global_plan_world_coord, "map" in self.used_sensors)
        if self.controller is not None:
            self.controller.reset()
        self.step = -1
        self.last_control = VehicleControl()

    def run_step(self, input_data, timestamp) -> VehicleControl:
        self.step += 1
        self.sensing.tick(input_data)
        if self.step < self.WARMUP:
            return VehicleControl()
        if self.ACTION_REPEAT and self.step % 2 and self.step > 4:
            return self.last_control
        self.last_control = self.predict()
        return self.last_control

    def model_inputs(self) -> dict[str, np.ndarray]:
        """This tick's network inputs: the frame of :class:`RouteSensing` through the training preprocessing."""
        return frame_inputs(self.sensing.frame(self.inputs), self.preprocess, self.inputs)

    def predict(self) -> VehicleControl:
        inputs = self.model_inputs()
        out = self._runner(inputs)
        if not all(np.all(np.isfinite(v)) for v in out.values()):
            raise AgentError(f"{self.MODEL} returned a non-finite output")
        tp = self.sensing.target_point()
        if self.controller is None:
            steer, throttle, brake = float(np.clip(out["steer"], -1, 1)), float(np.clip(out["throttle"], 0, 1)), \
                float(np.clip(out["brake"], 0, 1))
            self.debug_points = {"target_point": _ewp_to_carla(tp[None])}
        else:
            wp = out["waypoints"]
            steer, throttle, brake, _ = self.controller(wp, self.sensing.speed)
            self.debug_points = {"waypoints": _ewp_to_carla(wp), "target_point": _ewp_to_carla(tp[None])}
        steer, throttle, brake = finish_control(steer, throttle, float(brake))
        if not all(math.isfinite(v) for v in (steer, throttle, brake)):
            raise AgentError(f"{self.MODEL}: non-finite control")
        self.last_prediction = {k: np.asarray(v).tolist() for k, v in out.items()}
        return VehicleControl(steer=steer, throttle=throttle, brake=brake)

    def destroy(self) -> None:
        self.sensing = None


def _ewp_to_carla(points) -> np.ndarray:
    """E_wp (x right, y backward) -> the ego's CARLA frame (x forward, y right), for recordings."""
    p = np.asarray(points, float).reshape(-1, 2)
    return np.stack([-p[:, 1], p[:, 0]], 1)


# -- the six agents -------------------------------------------------------------------------------
class MMFNImageAgent(ModelAgent):
    MODEL, TRACK, WARMUP = "mmfn-image", Track.MAP, 2


class MMFNVectorNetAgent(ModelAgent):
    MODEL, TRACK, WARMUP = "mmfn-vectornet", Track.MAP, 2


class MMFNRadarAgent(ModelAgent):
    MODEL, TRACK, WARMUP = "mmfn-radar", Track.MAP, 2


class TransFuserAgent(ModelAgent):
    MODEL, GAINS, ACTION_REPEAT = "transfuser", TF_GAINS, True


class AIMAgent(ModelAgent):
    MODEL, GAINS = "aim", AIM_GAINS


class CILRSAgent(ModelAgent):
    MODEL, GAINS = "cilrs", None
