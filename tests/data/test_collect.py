"""mmfn-collect end to end on a shipped town: layout, labels, workers, resume after a kill, seeds."""

from __future__ import annotations

import json
import math
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from mmfn.data import formats as F
from mmfn.data.collector import CollectError, CollectSettings
from mmfn.data.driver import CollectConfig, collect
from mmfn.data.labels import g_to_ewp, target_point, waypoint_labels
from mmfn.data.stats import dataset_stats
from mmfn.experts.mmfn_pilot import MMFNPilot
from mmfnsim.leaderboard.route_file import RouteConfig, parse_routes, write_routes
from mmfnsim.leaderboard.route_runner import RouteRun, RunOptions
from mmfnsim.map import Town

TOWN = "Meadowvale"
TICKS = 120                       # per route: frames at steps 10 .. 110 -> 11 frames
REPO = Path(__file__).resolve().parents[2]


def _routes(town: Town, n: int = 3) -> list[RouteConfig]:
    """``n`` 70 m routes from the first spawn points with a lane 70 m ahead."""
    out = []
    for sp in town.spawn_points:
        start = town.get_waypoint(float(sp[0]), float(sp[1]))
        if start is None or start.is_junction:
            continue
        ahead = start.next(70.0)
        if not ahead:
            continue
        out.append(RouteConfig(str(len(out)), TOWN, np.array([[start.x, -start.y, 0.0],
                                                              [ahead[0].x, -ahead[0].y, 0.0]])))
        if len(out) == n:
            return out
    raise AssertionError("not enough routes")


@pytest.fixture(scope="module")
def route_file(tmp_path_factory) -> Path:
    path = tmp_path_factory.mktemp("routes") / "routes_test.xml"
    write_routes(path, _routes(Town.load(TOWN)))
    return path


def _cfg(route_file, out, **kw) -> CollectConfig:
    settings = CollectSettings(expert="mmfn", seed=kw.pop("seed", 0), max_ticks=TICKS)
    return CollectConfig(routes=str(route_file), out=str(out), settings=settings, **kw)


@pytest.fixture(scope="module")
def dataset(route_file, tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("ds1")
    collect(_cfg(route_file, out), echo=lambda s: None, show_progress=False)
    return out


def _files(root: Path) -> dict[str, bytes]:
    return {str(p.relative_to(root)): p.read_bytes() for p in sorted(root.rglob("*"))
            if p.is_file() and p.name != "index.json"}


def _route_dir(root: Path, i: int) -> Path:
    return root / "routes_test" / f"{TOWN}_{i}"


def test_frame_count_files_shapes_and_dtypes(dataset):
    index = json.loads((dataset / "index.json").read_text())
    assert index["complete"] and index["finished_routes"] == 3 and index["expert"] == "mmfn"
    assert index["towns"][TOWN]["routes"] == 3
    for r in index["routes"]:
        route = json.loads((dataset / r["folder"] / "route.json").read_text())
        ticks = round(route["ticks"])
        assert ticks == TICKS and r["frames"] == (ticks - 1) // 10 == 11
        d = dataset / r["folder"]
        for folder in F.FOLDERS:
            names = sorted(p.name for p in (d / folder).iterdir())
            assert names == [f"{k:04d}{F.EXTENSIONS[folder]}" for k in range(1, 12)], folder
        assert (d / "opendrive.xodr.gz").is_file()
    d = _route_dir(dataset, 0)
    for k in (1, 6, 11):
        fr = F.load_frame(d, k)
        assert fr["rgb"].shape == (300, 400, 3) and fr["rgb"].dtype == np.uint8
        assert fr["maps"].shape == (256, 256, 3) and fr["maps"].dtype == np.uint8
        colours = {tuple(c) for c in fr["maps"].reshape(-1, 3)}
        assert {(105, 105, 105), (52, 226, 138)} <= colours                       # road, ego (spec 3.4)
        assert tuple(fr["maps"][128, 128]) == (52, 226, 138)                      # ego-centred
        lid = fr["lidar"]
        assert lid.dtype == np.float32 and lid.ndim == 2 and lid.shape[1] == 4 and len(lid) > 20000
        for quadrant in ((lid[:, 0] > 5), (lid[:, 0] < -5), (lid[:, 1] > 5), (lid[:, 1] < -5)):
            assert quadrant.sum() > 1000                                          # a 360 deg sweep
        assert np.isclose(np.percentile(lid[:, 2], 10), -2.5, atol=0.05)          # ground 2.5 m below
        rad = fr["radar"]
        assert rad.dtype == np.float32 and rad.shape[1] == 5
        assert set(np.unique(rad[:, 4])) <= {0.0, 1.0} and np.all(np.diff(rad[:, 4]) <= 0)  # front first
        vec = fr["vectormap"]
        assert vec.dtype == np.float32 and vec.ndim == 3 and vec.shape[1:] == (10, 5)
        assert np.hypot(vec[..., 0], vec[..., 1])[np.abs(vec).sum(-1) > 0].min() < 1.0
        m = fr["measurements"]
        for key in ("x", "y", "theta", "speed", "target_speed", "x_command", "y_command", "command", "steer",
                    "throttle", "brake", "reverse", "weather_full", "weather_id", "near", "far", "hazards"):
            assert key in m, key
        assert m["step"] == 10 * k and m["frame"] == k
        assert m["game_time"] == pytest.approx(0.05 * (10 * k + 1))
        assert set(m["hazards"]) == {"vehicle", "walker", "lane", "light", "stop"}
        assert len(m["weather_full"]) == 10 and 0 <= m["weather_id"] < 14


def _true_poses(route_file) -> list[tuple[float, float, float]]:
    """The ego pose at every 10th step of the same route driven by the plain expert (no recorder)."""
    poses = []

    class Spy(MMFNPilot):
        def run_step(self, input_data, timestamp):
            control = super().run_step(input_data, timestamp)
            if self.step % 10 == 0 and self.step:
                snap = self.privileged.world.snapshot()
                row = snap.index_of(self.privileged.ego_id)
                poses.append((float(snap.position[row, 0]), float(snap.position[row, 1]), float(snap.yaw[row])))
            return control

    route = parse_routes(route_file)[0]
    conf = CollectSettings(max_ticks=TICKS).run_options().agent_config       # the same expert config
    opts = RunOptions(traffic=True, seed=0, agent_config=conf, max_ticks=TICKS)
    RouteRun(0, 0, route, str(Town.load(TOWN).path), (), opts).run(Spy)
    return poses


def test_labels_line_up_with_the_recorded_positions(dataset, route_file):
    d = _route_dir(dataset, 0)
    meas = [F.load_measurements(d, k) for k in range(1, 12)]
    poses = _true_poses(route_file)
    # the recorder does not change the drive, and x, y, theta are the ego's G pose at step 10 k
    assert len(poses) == len(meas)
    for m, (x, y, yaw) in zip(meas, poses):
        assert (m["x"], m["y"]) == pytest.approx((y, x), abs=1e-9)              # G: x north, y east
        assert m["theta"] == pytest.approx((math.pi / 2 - yaw) % (2 * math.pi), abs=1e-9)
    moved = 0
    for i in range(len(meas) - 4):
        wp = waypoint_labels(meas, i)
        # independent route: internal frame, ego yaw from the spy, E_wp = (right, -forward)
        x0, y0, yaw = poses[i]
        c, s = math.cos(yaw), math.sin(yaw)
        for j in range(4):
            dx, dy = poses[i + 1 + j][0] - x0, poses[i + 1 + j][1] - y0
            assert wp[j] == pytest.approx((dx * s - dy * c, -(dx * c + dy * s)), abs=1e-6)
        v = 0.5 * (meas[i]["speed"] + meas[i + 1]["speed"])
        if v > 1.0:
            moved += 1
            assert wp[0][1] < 0 and abs(np.hypot(*wp[0]) - 0.5 * v) < 0.25 * v   # 0.5 s ahead
            assert np.all(np.diff(wp[:, 1]) < 0)                                 # further ahead each frame
    assert moved >= 3
    tp = target_point(meas[3])
    assert tp[1] < 0                                                              # the far node is ahead
    assert np.allclose(g_to_ewp(np.array([meas[3]["x"], meas[3]["y"]]), (meas[3]["x"], meas[3]["y"]), 1.0), 0.0)


def test_workers_do_not_change_a_byte(dataset, route_file, tmp_path):
    out = tmp_path / "ds2"
    collect(_cfg(route_file, out, workers=2), echo=lambda s: None, show_progress=False)
    a, b = _files(dataset), _files(out)
    assert a.keys() == b.keys() and len(a) > 3 * 6 * 11
    assert [k for k in a if a[k] != b[k]] == []


def test_another_seed_changes_the_data(route_file, tmp_path, dataset):
    out = tmp_path / "seed1"
    collect(_cfg(route_file, out, seed=1, route_ids=("0",)), echo=lambda s: None, show_progress=False)
    w0 = [F.load_measurements(_route_dir(dataset, 0), k)["weather_id"] for k in range(1, 12)]
    w1 = [F.load_measurements(_route_dir(out, 0), k)["weather_id"] for k in range(1, 12)]
    assert w0 != w1
    assert F.load_rgb(_route_dir(out, 0), 1).tobytes() != F.load_rgb(_route_dir(dataset, 0), 1).tobytes()


def test_resume_after_a_kill_gives_the_same_dataset(dataset, route_file, tmp_path):
    out = tmp_path / "killed"
    cmd = [sys.executable, "-m", "mmfn.cli_collect", "--routes", str(route_file), "--out", str(out),
           "--max-ticks", str(TICKS), "--scenarios", "none", "--quiet"]
    env = {**os.environ, "PYTHONPATH": str(REPO)}
    proc = subprocess.Popen(cmd, cwd=REPO, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    marker = _route_dir(out, 1) / "measurements" / "0003.json"
    deadline = time.monotonic() + 120
    while not marker.exists() and proc.poll() is None and time.monotonic() < deadline:
        time.sleep(0.02)
    assert proc.poll() is None, proc.stderr.read().decode()
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    proc.stderr.close()
    index = json.loads((out / "index.json").read_text())
    assert index["finished_routes"] == 1 and not index["complete"]
    assert not (_route_dir(out, 1) / "route.json").exists()
    # without --resume the folder is refused; with it the half route is redone from scratch
    with pytest.raises(Exception, match="already holds a dataset"):
        collect(_cfg(route_file, out), echo=lambda s: None, show_progress=False)
    lines = []
    final = collect(_cfg(route_file, out, resume=True), echo=lines.append, show_progress=False)
    assert final["complete"] and lines == ["resuming: 1 of 3 routes already collected"]
    a, b = _files(dataset), _files(out)
    assert a.keys() == b.keys()
    assert [k for k in a if a[k] != b[k]] == []
    # resuming a complete dataset does nothing; other settings are refused
    collect(_cfg(route_file, out, resume=True), echo=lines.append, show_progress=False)
    assert lines[-1] == "resuming: 3 of 3 routes already collected"
    with pytest.raises(Exception, match="other settings"):
        collect(_cfg(route_file, out, resume=True, seed=5), echo=lambda s: None, show_progress=False)


def test_sigterm_stops_the_workers_and_resumes_to_the_same_bytes(dataset, route_file, tmp_path):
    out = tmp_path / "terminated"
    cmd = [sys.executable, "-m", "mmfn.cli_collect", "--routes", str(route_file), "--out", str(out),
           "--max-ticks", str(TICKS), "--scenarios", "none", "--quiet", "--workers", "2"]
    proc = subprocess.Popen(cmd, cwd=REPO, env={**os.environ, "PYTHONPATH": str(REPO)}, stdout=subprocess.DEVNULL,
                            stderr=subprocess.PIPE)
    marker = _route_dir(out, 1) / "measurements" / "0003.json"
    deadline = time.monotonic() + 120
    while not marker.exists() and proc.poll() is None and time.monotonic() < deadline:
        time.sleep(0.02)
    workers = [int(c) for t in Path(f"/proc/{proc.pid}/task").glob("*") for c in (t / "children").read_text().split()]
    proc.send_signal(signal.SIGTERM)
    assert proc.wait(60) == 130
    assert "interrupted: finished routes are kept" in proc.stderr.read().decode()
    proc.stderr.close()
    deadline = time.monotonic() + 30
    while [w for w in workers if Path(f"/proc/{w}").exists()] and time.monotonic() < deadline:
        time.sleep(0.05)
    assert len(workers) == 2 and not [w for w in workers if Path(f"/proc/{w}").exists()]
    assert not json.loads((out / "index.json").read_text())["complete"]
    collect(_cfg(route_file, out, resume=True), echo=lambda s: None, show_progress=False)
    a, b = _files(dataset), _files(out)
    assert a.keys() == b.keys() and [k for k in a if a[k] != b[k]] == []


def test_resume_drives_again_a_route_whose_task_failed(dataset, route_file, tmp_path):
    """A route left by a cancelled or lost task (Ray) is collected again on --resume, to the same bytes."""
    from mmfn.data.collector import fail_route
    from mmfn.data.driver import plan_jobs

    out = tmp_path / "ds"
    collect(_cfg(route_file, out), echo=lambda s: None, show_progress=False)
    job = plan_jobs(_cfg(route_file, out))[1]
    fail_route(job, out, _cfg(route_file, out).settings, "task cancelled: test")
    assert sorted(p.name for p in (out / job.folder).iterdir()) == ["route.json"]
    lines = []
    collect(_cfg(route_file, out, resume=True), echo=lines.append, show_progress=False)
    assert any("2 of 3 routes already collected" in line for line in lines)
    assert _files(out) == _files(dataset)


def test_stats_cli(dataset):
    s = dataset_stats(dataset)
    assert s["frames"] == 33 and s["towns"][TOWN]["frames"] == 33 and s["routes"] == 3
    assert s["hours"] == pytest.approx(3 * TICKS * 0.05 / 3600)
    assert sum(s["commands"].values()) == pytest.approx(1.0)
    assert sum(s["weathers"].values()) == pytest.approx(1.0)
    assert 50_000 < s["bytes_per_frame"] < 400_000
    proc = subprocess.run([sys.executable, "-m", "mmfn.cli_collect", "--stats", str(dataset)], cwd=REPO,
                          capture_output=True, text=True, env={**os.environ, "PYTHONPATH": str(REPO)})
    assert proc.returncode == 0, proc.stderr
    assert f"{TOWN}" in proc.stdout and "33" in proc.stdout and "per frame" in proc.stdout
    bad = subprocess.run([sys.executable, "-m", "mmfn.cli_collect", "--routes", "nope.xml", "--out", "x"],
                         cwd=REPO, capture_output=True, text=True, env={**os.environ, "PYTHONPATH": str(REPO)})
    assert bad.returncode == 2 and bad.stderr.startswith("error: ")


def test_a_crashing_route_is_recorded_and_a_write_failure_stops(route_file, tmp_path, monkeypatch):
    real_run = RouteRun.run

    def flaky(self, agent_class, *a, **kw):
        if self.route.id == "1":
            raise RuntimeError("boom")
        return real_run(self, agent_class, *a, **kw)

    monkeypatch.setattr(RouteRun, "run", flaky)
    short = CollectSettings(max_ticks=25)
    index = collect(CollectConfig(str(route_file), str(tmp_path / "a"), short), echo=lambda s: None,
                    show_progress=False)
    status = {r["id"]: (r["status"], r["frames"]) for r in index["routes"]}
    assert index["complete"] and status["1"] == ("Failed - Simulation crashed", 0)
    assert status["0"][1] == status["2"][1] == 2
    monkeypatch.setattr(RouteRun, "run", real_run)

    def full_disk(path, data):
        if Path(path).parent.name == "lidar" and Path(path).name == "0002.npz":
            raise OSError(28, "No space left on device")
        return real_write(path, data)

    real_write = F.write_atomic
    monkeypatch.setattr(F, "write_atomic", full_disk)
    with pytest.raises(CollectError, match="writing frame 2 failed: OSError"):
        collect(CollectConfig(str(route_file), str(tmp_path / "b"), short), echo=lambda s: None, show_progress=False)
    index = json.loads((tmp_path / "b" / "index.json").read_text())
    assert index["finished_routes"] == 0
    assert not (_route_dir(tmp_path / "b", 0) / "route.json").exists()
