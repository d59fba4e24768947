"""The six model agents in the evaluator: rigs, the run-time loop, recordings, and bad input."""

from __future__ import annotations

import json

import pytest
from safetensors.torch import load_file, save_file

from mmfn.agents import BUILTIN_AGENTS
from mmfn.agents.model_agent import AgentConfig, ModelAgent, TransFuserAgent
from mmfn.cli import agent_track, builtin_agents
from mmfn.models import MODEL_NAMES
from mmfn.train.loop import TrainConfig, train
from mmfnsim.errors import AgentError
from mmfnsim.leaderboard.agent import Track, load_agent_class
from mmfnsim.leaderboard.evaluator import EvalConfig, evaluate
from mmfnsim.leaderboard.route_runner import RunOptions
from tests.conftest import REPO_ROOT

ROUTES = str(REPO_ROOT / "routes" / "training" / "routes_meadowvale_short.xml")
TICKS = 40


@pytest.fixture(scope="module")
def checkpoints(meadowvale, tmp_path_factory):
    """One epoch of real training per model on the session's Meadowvale data (cpu preset)."""
    root = tmp_path_factory.mktemp("ckpt")
    out = {}
    for name in MODEL_NAMES:
        cfg = TrainConfig(model=name, data=(str(meadowvale),), out=str(root / name), epochs=1, batch=4, threads=1,
                          workers=0, val_fraction=0.34)
        train(cfg, echo=lambda s: None, show_progress=False)
        out[name] = root / name
    return out


def _evaluate(tmp_path, agent: str, agent_config: str, ticks: int = TICKS, **opts):
    builtins = builtin_agents()
    options = RunOptions(track=Track(agent_track(agent, builtins)), agent_config=agent_config, max_ticks=ticks,
                         **opts)
    results = tmp_path / f"{agent.replace('/', '_')}.json"
    cfg = EvalConfig(routes=ROUTES, agent=agent, checkpoint=str(results), builtins=builtins, scenarios=None,
                     route_ids=("0",), options=options)
    evaluate(cfg, echo=lambda s: None, show_progress=False)
    return json.loads(results.read_text())["_checkpoint"]["records"][0]


def test_builtin_names_and_tracks():
    assert set(BUILTIN_AGENTS) == set(MODEL_NAMES)
    tracks = {name: agent_track(name, builtin_agents()) for name in MODEL_NAMES}
    assert tracks == {"mmfn-image": "MAP", "mmfn-vectornet": "MAP", "mmfn-radar": "MAP", "transfuser": "SENSORS",
                      "aim": "SENSORS", "cilrs": "SENSORS"}


@pytest.mark.parametrize("name", MODEL_NAMES)
def test_each_agent_declares_the_sensors_of_its_inputs(name, checkpoints):
    agent = load_agent_class(name, builtin_agents())(str(checkpoints[name]))
    ids = {s["id"] for s in agent.sensors()}
    want = {"imu", "gps", "speed", "rgb"}
    want |= {"lidar"} if name in ("mmfn-image", "mmfn-vectornet", "mmfn-radar", "transfuser") else set()
    want |= {"opendrive"} if name.startswith("mmfn-") else set()
    want |= {"radar", "radar_rear"} if name == "mmfn-radar" else set()
    assert ids == want


@pytest.mark.parametrize("name", MODEL_NAMES)
def test_each_agent_drives_a_route_start(name, checkpoints, tmp_path, monkeypatch):
    controls = []
    cls = load_agent_class(name, builtin_agents())
    run_step = cls.run_step

    def spy(self, input_data, timestamp):
        control = run_step(self, input_data, timestamp)
        controls.append((control.steer, control.throttle, control.brake))
        return control

    monkeypatch.setattr(cls, "run_step", spy)
    record = _evaluate(tmp_path, name, str(checkpoints[name]))
    assert "crashed" not in record["status"] and "set up" not in record["status"], record["meta"].get("failure")
    assert len(controls) == TICKS
    warmup = 2 if name.startswith("mmfn-") else 1
    assert all(c == (0.0, 0.0, 0.0) for c in controls[:warmup])
    assert any(c != (0.0, 0.0, 0.0) for c in controls[warmup:])
    if name == "transfuser":                   # action repeat 2 after step 4
        assert all(controls[s] == controls[s - 1] for s in range(5, TICKS, 2))


def test_same_checkpoint_same_drive(checkpoints, tmp_path):
    a = _evaluate(tmp_path / "a", "mmfn-vectornet", str(checkpoints["mmfn-vectornet"]))
    b = _evaluate(tmp_path / "b", "mmfn-vectornet", str(checkpoints["mmfn-vectornet"]))
    assert a["scores"] == b["scores"] and a["infractions"] == b["infractions"]


def test_recording_shows_the_predicted_waypoints(checkpoints, tmp_path):
    record = _evaluate(tmp_path, "mmfn-vectornet", str(checkpoints["mmfn-vectornet"]), ticks=10,
                       record_dir=str(tmp_path / "rec"))
    assert "crashed" not in record["status"]
    rrd = next((tmp_path / "rec").glob("*.rrd"))
    blob = rrd.read_bytes()
    assert b"agent/waypoints" in blob and b"agent/target_point" in blob


def test_agent_config_forms(checkpoints, tmp_path):
    ck = str(checkpoints["aim"])
    assert AgentConfig.load(ck, "aim").checkpoint == ck
    assert AgentConfig.load(json.dumps({"checkpoint": ck, "threads": 2}), "aim").threads == 2
    f = tmp_path / "conf.json"
    f.write_text(json.dumps({"checkpoint": ck, "backend": "torch"}))
    assert AgentConfig.load(str(f), "aim").checkpoint == ck
    for bad in ('{"checkpoint": "x", "colour": 1}', '{"checkpoint": "x", "device": "tpu"}', "{not json"):
        with pytest.raises(AgentError):
            AgentConfig.load(bad, "aim")
    # found by tests/fuzz: these raised ValueError / TypeError / OverflowError
    for threads in ('"abc"', "null", "1e400", "2.5", "0", "true"):
        with pytest.raises(AgentError, match="'threads' must be an integer >= 1"):
            AgentConfig.load(f'{{"checkpoint": "x", "threads": {threads}}}', "aim")
    with pytest.raises(AgentError, match="cannot read the agent config"):
        AgentConfig.load("a" * 5000, "aim")   # the name is too long for the file system: OSError


@pytest.mark.parametrize("case", ["missing", "not-a-checkpoint", "other-model"])
def test_bad_checkpoint_fails_the_route_with_a_reason(case, checkpoints, tmp_path):
    conf = {"missing": str(tmp_path / "nowhere"), "not-a-checkpoint": str(tmp_path),
            "other-model": str(checkpoints["cilrs"])}[case]
    record = _evaluate(tmp_path, "mmfn-vectornet", conf, ticks=5)
    assert record["status"] == "Failed - Agent couldn't be set up"
    reason = record["meta"]["failure"]
    expect = {"missing": "checkpoint folder not found", "not-a-checkpoint": "no config.json",
              "other-model": "holds cilrs/cpu, not mmfn-vectornet/cpu"}[case]
    assert expect in reason and "\n" not in reason


def test_nan_outputs_crash_the_route_with_a_reason(checkpoints, tmp_path):
    broken = tmp_path / "nan"
    broken.mkdir()
    src = checkpoints["transfuser"]
    (broken / "config.json").write_text((src / "config.json").read_text())
    weights = load_file(str(src / "model.safetensors"))
    weights = {k: (v * float("nan") if v.is_floating_point() else v) for k, v in weights.items()}
    save_file(weights, str(broken / "model.safetensors"))
    record = _evaluate(tmp_path, "transfuser", str(broken), ticks=10)
    assert record["status"] == "Failed - Agent crashed"
    assert "non-finite" in record["meta"]["failure"]


def test_a_user_file_can_subclass_an_agent(checkpoints, tmp_path):
    path = tmp_path / "my_agent.py"
    path.write_text("from mmfn.agents.model_agent import TransFuserAgent\n\n"
                    "def get_entry_point():\n    return 'Slow'\n\n"
                    "class Slow(TransFuserAgent):\n"
                    "    def run_step(self, input_data, timestamp):\n"
                    "        c = super().run_step(input_data, timestamp)\n"
                    "        c.throttle = min(c.throttle, 0.3)\n        return c\n")
    cls = load_agent_class(str(path), builtin_agents())
    assert issubclass(cls, TransFuserAgent) and issubclass(cls, ModelAgent)
    record = _evaluate(tmp_path, str(path), str(checkpoints["transfuser"]), ticks=10)
    assert "crashed" not in record["status"] and "set up" not in record["status"]


def test_missing_shipped_checkpoint_names_the_fix(monkeypatch, tmp_path):
    import mmfn.agents.model_agent as ma

    monkeypatch.setattr(ma, "SHIPPED", tmp_path)
    with pytest.raises(AgentError, match="--agent-config CKPT_DIR"):
        AgentConfig.load("", "aim")


def test_the_shipped_checkpoint_loads_and_is_small():
    from mmfn.agents.model_agent import shipped_checkpoint
    from mmfn.train.checkpoint import load_model

    path = shipped_checkpoint("mmfn-vectornet")
    assert path is not None, "mmfn/checkpoints/mmfn-vectornet is missing (python benchmarks/table2.py --stage ship)"
    files = sorted(p.name for p in path.iterdir())
    assert "model.safetensors" in files and not [f for f in files if f.endswith((".pt", ".pth", ".pkl", ".bin"))]
    assert sum(p.stat().st_size for p in path.iterdir()) <= 25e6
    net, config = load_model(path, model="mmfn-vectornet", preset="cpu")
    assert config["dataset"] and config["epoch"] >= 1
    agent = load_agent_class("mmfn-vectornet", builtin_agents())("")          # the default config: shipped
    assert agent.config.checkpoint == str(path) and agent.TRACK == Track.MAP
