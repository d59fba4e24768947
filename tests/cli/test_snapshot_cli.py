"""mmfnsim snapshot: the MMFN rig's view at a spawn point, with traffic."""

from __future__ import annotations

import cv2
import numpy as np
from click.testing import CliRunner

from mmfnsim.cli import main


def test_snapshot_writes_every_sensor(tmp_path):
    res = CliRunner().invoke(main, ["snapshot", "--town", "Meadowvale", "--spawn", "3", "--seconds", "0.2",
                                    "-o", str(tmp_path)])
    assert res.exit_code == 0, res.output
    rgb = cv2.imread(str(tmp_path / "rgb.png"))
    assert rgb.shape == (300, 400, 3) and rgb.std() > 10
    lidar = np.load(tmp_path / "lidar.npy")
    assert lidar.dtype == np.float32 and lidar.shape[1] == 4 and len(lidar) > 10_000   # half a sweep, less the sky
    radar = np.load(tmp_path / "radar.npy")
    assert radar.shape[1] == 5 and set(np.unique(radar[:, 4])) <= {0.0, 1.0}
    assert cv2.imread(str(tmp_path / "topdown.png")).shape[:2] == (512, 512)
    assert cv2.imread(str(tmp_path / "lidar.png")) is not None


def test_snapshot_bad_spawn_is_one_line(tmp_path):
    res = CliRunner().invoke(main, ["snapshot", "--town", "Meadowvale", "--spawn", "99999", "-o", str(tmp_path)])
    assert res.exit_code == 2 and res.output.startswith("error: ") and res.output.count("\n") == 1
