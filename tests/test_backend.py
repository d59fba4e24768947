"""Execution backends: Ray (a local instance, two CPUs) gives the local records and bytes; faults, timeouts."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest
from click.testing import CliRunner

from mmfnsim.backend import RAY_MISSING, Backend, BackendError
from mmfnsim.leaderboard.agent import Track
from mmfnsim.leaderboard.evaluator import EvalConfig, evaluate
from mmfnsim.leaderboard.results import comparable_records, read_checkpoint
from mmfnsim.leaderboard.route_file import write_routes
from mmfnsim.leaderboard.route_runner import RunOptions
from tests.fault_agent import short_routes

ray = pytest.importorskip("ray")

AGENT = str(Path(__file__).with_name("fault_agent.py"))
RAY = Backend("ray")
LOCAL = Backend()


@pytest.fixture(scope="module")
def ray_instance():
    ray.init(num_cpus=2, include_dashboard=False, logging_level="WARNING", _system_config={"worker_niceness": 0})
    yield
    ray.shutdown()


@pytest.fixture(scope="module")
def routes(tmp_path_factory) -> Path:
    path = tmp_path_factory.mktemp("routes") / "routes_short.xml"
    write_routes(path, short_routes(3))
    return path


def _eval(tmp_path, routes, name, agent_cfg, backend=LOCAL, workers=1, repetitions=1) -> Path:
    conf = tmp_path / f"{name}.agent.json"
    conf.write_text(json.dumps(agent_cfg))
    checkpoint = tmp_path / f"{name}.json"
    cfg = EvalConfig(routes=str(routes), agent=AGENT, checkpoint=str(checkpoint), workers=workers,
                     repetitions=repetitions, backend=backend,
                     options=RunOptions(traffic=False, agent_config=str(conf), track=Track.SENSORS))
    evaluate(cfg, echo=lambda *_: None, show_progress=False)
    return checkpoint


@pytest.fixture(scope="module")
def local_run(routes, tmp_path_factory) -> Path:
    return _eval(tmp_path_factory.mktemp("local"), routes, "local", {"mode": "follow"}, repetitions=2)


def test_ray_gives_the_records_of_one_local_worker(ray_instance, routes, local_run, tmp_path):
    got = _eval(tmp_path, routes, "ray", {"mode": "follow"}, RAY, workers=2, repetitions=2)
    assert [r["index"] for r in comparable_records(got)] == list(range(6))
    assert comparable_records(got) == comparable_records(local_run)
    assert got.with_suffix(".csv").read_text() == local_run.with_suffix(".csv").read_text()


def test_a_killed_worker_is_retried_and_its_route_recorded_once(ray_instance, routes, local_run, tmp_path):
    pid_file = tmp_path / "pid"
    box: dict = {}

    def run():
        try:
            box["path"] = _eval(tmp_path, routes, "killed", {"mode": "follow", "pid_file": str(pid_file)}, RAY,
                                workers=2, repetitions=2)
        except BaseException as err:  # noqa: BLE001 - handed to the test thread
            box["error"] = err

    driver = threading.Thread(target=run)
    driver.start()
    deadline = time.monotonic() + 120
    while not (pid_file.exists() and pid_file.read_text()) and time.monotonic() < deadline:
        time.sleep(0.05)
    pid = int(pid_file.read_text())
    assert pid != os.getpid()
    os.kill(pid, signal.SIGKILL)                # the worker, in the middle of its route
    driver.join(180)
    assert "error" not in box, box.get("error")
    assert comparable_records(box["path"]) == comparable_records(local_run)


def test_an_overrunning_task_is_cancelled_and_recorded_as_failed(ray_instance, routes, tmp_path):
    quick = Backend("ray", overrun=0.0, grace_s=4.0)
    path = _eval(tmp_path, routes, "hang", {"mode": "follow", "hang": True}, quick, workers=2)
    records = read_checkpoint(path).records
    assert [r.index for r in records] == [0, 1, 2]
    assert {r.status for r in records} == {"Failed - Simulation crashed"}
    assert all("cancelled after 4 s of wall time" in r.meta["failure"] for r in records)


def test_collection_bytes_equal_on_ray(ray_instance, routes, tmp_path):
    from mmfn.data.collector import CollectSettings
    from mmfn.data.driver import CollectConfig, collect

    def files(root: Path) -> dict[str, bytes]:
        return {str(p.relative_to(root)): p.read_bytes() for p in sorted(root.rglob("*"))
                if p.is_file() and p.name != "index.json"}

    settings = CollectSettings(max_ticks=30, traffic=False)
    here, there = tmp_path / "local", tmp_path / "ray"
    a = collect(CollectConfig(str(routes), str(here), settings, route_ids=("0", "1")), echo=lambda s: None,
                show_progress=False)
    b = collect(CollectConfig(str(routes), str(there), settings, workers=2, route_ids=("0", "1"), backend=RAY),
                echo=lambda s: None, show_progress=False)
    assert files(here) == files(there) and len(files(here)) == 2 * (2 + 6 * 2)
    assert {k: v for k, v in a.items() if k != "code_version"} == {k: v for k, v in b.items() if k != "code_version"}


def test_a_cancelled_collection_task_leaves_a_route_without_frames(ray_instance, routes, tmp_path):
    from mmfn.data.collector import CollectSettings
    from mmfn.data.driver import CollectConfig, collect

    out = tmp_path / "data"
    cfg = CollectConfig(str(routes), str(out), CollectSettings(max_ticks=30, traffic=False), route_ids=("0",),
                        backend=Backend("ray", overrun=0.0, grace_s=0.3))
    index = collect(cfg, echo=lambda s: None, show_progress=False)
    assert index["complete"] and index["frames"] == 0
    assert index["routes"][0]["status"] == "Failed - Simulation crashed"
    summary = json.loads((out / index["routes"][0]["folder"] / "route.json").read_text())
    assert "cancelled after 0 s of wall time" in summary["log"][0]
    assert "cancelled" in summary["task_failure"]          # so --resume drives it again
    assert sorted(p.name for p in (out / index["routes"][0]["folder"]).iterdir()) == ["route.json"]


def test_sigterm_stops_a_ray_run_and_resume_completes_it(routes, local_run, tmp_path):
    """Ray replaces the SIGTERM handler in ray.init; the driver still stops with exit 130 and its message."""
    conf = tmp_path / "agent.json"
    conf.write_text(json.dumps({"mode": "follow"}))
    checkpoint = tmp_path / "run.json"
    cmd = [sys.executable, "-m", "mmfn.cli", "--routes", str(routes), "--agent", AGENT, "--agent-config", str(conf),
           "--checkpoint", str(checkpoint), "--no-traffic", "--quiet", "--scenarios", "none", "--repetitions", "2",
           "--backend", "ray", "--workers", "2"]
    proc = subprocess.Popen(cmd, cwd=Path(__file__).parents[1], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    deadline = time.monotonic() + 180
    while time.monotonic() < deadline and proc.poll() is None:
        time.sleep(0.1)
        if checkpoint.exists() and read_checkpoint(checkpoint).records:
            break
    assert proc.poll() is None, proc.stderr.read().decode()    # still running, with a record written
    proc.send_signal(signal.SIGTERM)
    code = proc.wait(60)
    stderr = proc.stderr.read().decode()
    proc.stderr.close()
    assert code == 130, stderr
    assert "interrupted: finished routes are kept" in stderr
    kept = comparable_records(checkpoint)
    assert 1 <= len(kept) < 6 and all(r in comparable_records(local_run) for r in kept)
    cfg = EvalConfig(routes=str(routes), agent=AGENT, checkpoint=str(checkpoint), repetitions=2, resume=True,
                     options=RunOptions(traffic=False, agent_config=str(conf), track=Track.SENSORS))
    evaluate(cfg, echo=lambda *_: None, show_progress=False)
    assert comparable_records(checkpoint) == comparable_records(local_run)


def test_without_ray_one_line_and_exit_2(monkeypatch, routes):
    from mmfn.cli import eval_main
    from mmfn.cli_collect import collect_main

    monkeypatch.setitem(sys.modules, "ray", None)            # import ray -> ImportError
    with pytest.raises(BackendError, match="needs Ray"):
        RAY.check()
    for main, args in ((eval_main, ["--routes", str(routes)]), (collect_main, ["--routes", str(routes), "--out", "x"])):
        result = CliRunner().invoke(main, [*args, "--backend", "ray"])
        assert result.exit_code == 2
        assert result.output.strip() == f"error: {RAY_MISSING}"


def test_bad_backend_options_are_refused():
    with pytest.raises(BackendError, match="needs --backend ray"):
        Backend("local", gpus_per_worker=0.5)
    with pytest.raises(BackendError, match="unknown backend"):
        Backend("slurm")


@pytest.mark.parametrize("code", [signal.SIGTERM, 1])
def test_sigterm_while_ray_starts_is_an_interrupt(monkeypatch, code):
    """Ray's SIGTERM handlers during ray.init exit with 15 (before its node is up) or 1 (after): both interrupt."""
    import ray

    from mmfnsim.backend import _connect

    def init(**_):
        raise SystemExit(code)

    monkeypatch.setattr(ray, "init", init)
    monkeypatch.setattr(ray, "is_initialized", lambda: False)
    monkeypatch.setattr(ray, "shutdown", lambda: None)
    with pytest.raises(KeyboardInterrupt, match="while Ray was starting"):
        _connect(ray, Backend("ray"), 2)
