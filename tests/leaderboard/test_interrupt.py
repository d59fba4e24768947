"""Ctrl-C or SIGTERM at any moment of ``mmfn-eval`` keeps every finished route; --resume gives the same records."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

import mmfnsim.leaderboard.results as results_module
from mmfnsim.leaderboard.agent import Track
from mmfnsim.leaderboard.evaluator import EvalConfig, evaluate
from mmfnsim.leaderboard.results import comparable_records, read_checkpoint
from mmfnsim.leaderboard.route_file import write_routes
from mmfnsim.leaderboard.route_runner import RunOptions
from tests.fault_agent import short_routes

AGENT = str(Path(__file__).parents[1] / "fault_agent.py")
REPO = Path(__file__).resolve().parents[2]
SLOW = {"mode": "follow", "step_sleep": 0.01}          # about 2 s of wall time per route


@pytest.fixture(scope="module")
def setup(tmp_path_factory):
    """(routes file, agent config, the records of an uninterrupted run)."""
    root = tmp_path_factory.mktemp("interrupt")
    routes = root / "routes.xml"
    write_routes(routes, short_routes(2))
    conf = root / "agent.json"
    conf.write_text(json.dumps(SLOW))
    full = root / "full.json"
    _evaluate(routes, conf, full)
    return routes, conf, comparable_records(full)


def _evaluate(routes, conf, checkpoint, resume=False):
    cfg = EvalConfig(routes=str(routes), agent=AGENT, checkpoint=str(checkpoint), resume=resume,
                     options=RunOptions(traffic=False, agent_config=str(conf), track=Track.SENSORS))
    evaluate(cfg, echo=lambda *_: None, show_progress=False)


def _children(pid: int) -> list[int]:
    found = []
    for task in Path(f"/proc/{pid}/task").glob("*"):
        found += [int(c) for c in (task / "children").read_text().split()]
    return found


def _wait(cond, timeout=120.0):
    deadline = time.monotonic() + timeout
    while not cond():
        assert time.monotonic() < deadline, "timed out"
        time.sleep(0.02)


def _default_sigint() -> None:
    """In the child before exec: SIGINT to its default, so that Python installs its Ctrl-C handler even
    when the test runner itself was started in the background (where the shell ignores SIGINT)."""
    signal.signal(signal.SIGINT, signal.SIG_DFL)


def _records(path: Path) -> int:
    try:
        return len(read_checkpoint(path).records)
    except Exception:  # noqa: BLE001 - not written yet
        return -1


@pytest.mark.parametrize("point, sig, workers", [
    ("start-up", signal.SIGTERM, 1),          # imports, route planning
    ("route set-up", signal.SIGINT, 1),       # the results file was just started: town, World, agent
    ("mid-route", signal.SIGTERM, 2),         # a fork pool: its workers must go too
    ("between routes", signal.SIGINT, 1),     # the first record was just written
])
def test_interrupted_run_keeps_finished_routes_and_resumes(setup, tmp_path, point, sig, workers):
    routes, conf, full = setup
    checkpoint = tmp_path / "run.json"
    cmd = [sys.executable, "-m", "mmfn.cli", "--routes", str(routes), "--agent", AGENT, "--agent-config", str(conf),
           "--checkpoint", str(checkpoint), "--no-traffic", "--quiet", "--scenarios", "none",
           "--workers", str(workers)]
    proc = subprocess.Popen(cmd, cwd=REPO, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                            preexec_fn=_default_sigint)
    if point == "start-up":
        time.sleep(0.3)
    elif point == "route set-up":
        _wait(lambda: _records(checkpoint) == 0)
    elif point == "mid-route":
        _wait(lambda: _records(checkpoint) == 0 and len(_children(proc.pid)) >= workers)
        time.sleep(1.0)
    else:
        _wait(lambda: _records(checkpoint) >= 1)
    children = _children(proc.pid)
    proc.send_signal(sig)
    rc = proc.wait(60)
    err = proc.stderr.read().decode()
    proc.stderr.close()
    assert rc == 130 or (point == "start-up" and rc == -sig), err    # -sig: before the handlers were installed
    if rc == 130:
        assert "interrupted: finished routes are kept; continue with --resume" in err and "Traceback" not in err
    _wait(lambda: not [c for c in children if Path(f"/proc/{c}").exists()], 30)
    kept = comparable_records(checkpoint) if checkpoint.exists() else []
    assert all(r in full for r in kept)
    if point == "between routes":
        assert len(kept) >= 1
    _evaluate(routes, conf, checkpoint, resume=True)
    assert comparable_records(checkpoint) == full


def test_interrupted_while_writing_the_results_file(setup, tmp_path, monkeypatch):
    """Ctrl-C inside the atomic write of the second record: the file on disk is the first record's."""
    routes, conf, full = setup
    checkpoint = tmp_path / "run.json"
    calls = []

    class Interrupting:
        def __getattr__(self, name):
            return getattr(os, name)

        def replace(self, src, dst):
            calls.append(dst)
            if len(calls) == 5 and str(dst) == str(checkpoint):      # start, record 1 (json, csv), record 2
                raise KeyboardInterrupt
            return os.replace(src, dst)

    monkeypatch.setattr(results_module, "os", Interrupting())
    with pytest.raises(KeyboardInterrupt):
        _evaluate(routes, conf, checkpoint)
    monkeypatch.undo()
    assert comparable_records(checkpoint) == full[:1]
    assert not list(tmp_path.glob(".run.json.*.tmp"))
    _evaluate(routes, conf, checkpoint, resume=True)
    assert comparable_records(checkpoint) == full
