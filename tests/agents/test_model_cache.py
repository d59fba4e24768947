"""A learned agent's network is loaded once per process, not once per route."""

from __future__ import annotations

import os
import shutil

import mmfn.train.checkpoint as checkpoint
from mmfn.agents.model_agent import shipped_checkpoint
from mmfn.cli import builtin_agents
from mmfnsim.leaderboard.agent import Track
from mmfnsim.leaderboard.evaluator import EvalConfig, evaluate
from mmfnsim.leaderboard.results import read_checkpoint
from mmfnsim.leaderboard.route_runner import RunOptions
from tests.conftest import REPO_ROOT

ROUTES = str(REPO_ROOT / "routes" / "training" / "routes_meadowvale_short.xml")


def test_two_routes_one_load_and_a_rewritten_checkpoint_is_reloaded(tmp_path, monkeypatch):
    ckpt = tmp_path / "ckpt"
    shutil.copytree(shipped_checkpoint("mmfn-vectornet"), ckpt)
    loads = []
    real = checkpoint.load_model
    monkeypatch.setattr(checkpoint, "load_model", lambda *a, **k: loads.append(a[0]) or real(*a, **k))

    def run(name: str):
        cfg = EvalConfig(routes=ROUTES, agent="mmfn-vectornet", checkpoint=str(tmp_path / name),
                         builtins=builtin_agents(), route_ids=("0", "1"),
                         options=RunOptions(track=Track.MAP, agent_config=str(ckpt), max_ticks=3, traffic=False))
        evaluate(cfg, echo=lambda s: None, show_progress=False)
        return read_checkpoint(tmp_path / name).records

    records = run("a.json")
    assert len(records) == 2 and not [r.status for r in records if "crashed" in r.status or "set up" in r.status]
    assert len(loads) == 1
    weights = ckpt / checkpoint.WEIGHTS
    os.utime(weights, ns=(weights.stat().st_atime_ns, weights.stat().st_mtime_ns + 1_000_000))
    run("b.json")
    assert len(loads) == 2
