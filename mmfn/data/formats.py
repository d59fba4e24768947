"""On-disk formats of the MMFN dataset (mmfn-spec 6.2; layout and sizes in docs/dataset.md).

Per route folder, frame ``k`` (``%04d``, first 0001) is::

    rgb/0001.png          400 x 300 front camera, 8-bit PNG, true colours (load_rgb -> RGB uint8)
    lidar/0001.npz        360 deg sweep (current + previous half), quantised, delta-coded, deflated
    radar/0001.npy        (N, 5) float32 [depth, altitude, azimuth, velocity, is_front], front first
    maps/0001.png         256 x 256 raster map (spec 3.4), PNG whose RGB values are the fed values
    vectormap/0001.npz    "lanes": (L, 10, 5) float32 rough lanes in E_vec (spec 3.3)
    measurements/0001.json  labels (spec 6.2 keys + the expert's targets and hazards), written last

Every byte is a function of the data: PNGs from ``cv2.imencode``, ``.npz`` written by
:func:`npz_bytes` with fixed zip timestamps, JSON with a fixed layout.  Files are written to a
temporary name in the same folder and renamed (:func:`write_atomic`), so a killed writer never
leaves a half-written file under a frame name.
"""

from __future__ import annotations

import io
import json
import os
import zipfile
from pathlib import Path

import cv2
import numpy as np

__all__ = [
    "FOLDERS", "LIDAR_SCALE", "decode_lidar", "encode_lidar", "frame_name", "json_bytes", "load_frame",
    "load_lidar", "load_map", "load_measurements", "load_radar", "load_rgb", "load_vectormap", "npy_bytes",
    "npz_bytes", "png_bytes", "quantise_lidar", "write_atomic",
]

#: Frame folders; ``measurements`` is written last and marks a complete frame.
FOLDERS = ("rgb", "lidar", "radar", "maps", "vectormap", "measurements")
EXTENSIONS = {"rgb": ".png", "lidar": ".npz", "radar": ".npy", "maps": ".png", "vectormap": ".npz",
              "measurements": ".json"}
#: LiDAR quantisation: x, y, z in 1/256 m (int16 covers +-128 m > the 85 m range), intensity in 1/255.
LIDAR_SCALE = np.array([256.0, 256.0, 256.0, 255.0])
PNG_LEVEL = 3          # zlib level of the PNGs (speed / size trade-off measured in docs/dataset.md)
NPZ_LEVEL = 6


def frame_name(k: int) -> str:
    return f"{int(k):04d}"


# -- writing -----------------------------------------------------------------------------------
def write_atomic(path: str | Path, data: bytes) -> None:
    """Write ``data`` to ``path`` through a temporary file in the same folder and ``os.replace``."""
    path = Path(path)
    tmp = path.with_name(f".{path.name}.tmp")
    with open(tmp, "wb") as fh:
        fh.write(data)
    os.replace(tmp, path)


def png_bytes(image: np.ndarray, level: int = PNG_LEVEL) -> bytes:
    """PNG of a BGR (H, W, 3) or grey uint8 image (OpenCV channel order)."""
    ok, buf = cv2.imencode(".png", np.ascontiguousarray(image), [cv2.IMWRITE_PNG_COMPRESSION, int(level)])
    if not ok:
        raise ValueError("PNG encoding failed")
    return buf.tobytes()


def npy_bytes(array: np.ndarray) -> bytes:
    a = np.asarray(array)
    if not a.flags.c_contiguous:
        a = a.copy(order="C")                  # (np.ascontiguousarray would turn 0-d into 1-d)
    buf = io.BytesIO()
    np.lib.format.write_array(buf, a, allow_pickle=False)
    return buf.getvalue()


def npz_bytes(arrays: dict[str, np.ndarray], level: int = NPZ_LEVEL) -> bytes:
    """A deflated ``.npz`` (``np.load`` reads it) whose bytes depend only on the arrays.

    ``np.savez_compressed`` stamps the current time into the zip entries; here every entry has the
    zip epoch (1980-01-01) and fixed attributes.
    """
    buf = io.BytesIO()
    with zipfile.ZipFile(buf, "w", compression=zipfile.ZIP_DEFLATED, compresslevel=level) as zf:
        for name, arr in arrays.items():
            info = zipfile.ZipInfo(f"{name}.npy", date_time=(1980, 1, 1, 0, 0, 0))
            info.compress_type = zipfile.ZIP_DEFLATED
            info.create_system = 3
            info.external_attr = 0o644 << 16
            zf.writestr(info, npy_bytes(np.asarray(arr)), compresslevel=level)
    return buf.getvalue()


def json_bytes(obj) -> bytes:
    return (json.dumps(obj, indent=1, allow_nan=False) + "\n").encode()


def encode_lidar(current: np.ndarray, previous: np.ndarray | None = None, level: int = NPZ_LEVEL) -> bytes:
    """The saved sweep: ``current`` then ``previous`` half, (N, 4) [x, y, z, intensity] sensor frame.

    Stored as ``delta`` (4, N) int16: the first differences (wrapping) along the scan order of the
    values quantised by :data:`LIDAR_SCALE` (x, y, z to 1/256 m, intensity to 1/255), plus
    ``n_current`` (how many leading points are the current half).  Consecutive points are
    neighbours on one channel, so the differences are small and deflate well.
    """
    parts = [np.asarray(current, np.float32).reshape(-1, 4)]
    if previous is not None:
        parts.append(np.asarray(previous, np.float32).reshape(-1, 4))
    pts = np.concatenate(parts)
    limit = 32767 / LIDAR_SCALE
    if len(pts) and np.any(np.abs(pts) > limit):
        raise ValueError("LiDAR value out of the quantisation range (|xyz| < 128 m, |intensity| < 128)")
    q = np.rint(pts.astype(np.float64) * LIDAR_SCALE).astype(np.int16).T
    delta = np.diff(q, axis=1, prepend=np.zeros((4, 1), np.int16))
    return npz_bytes({"delta": delta, "n_current": np.array(len(parts[0]), np.int64)}, level)


def quantise_lidar(points: np.ndarray) -> np.ndarray:
    """(N, 4) float32: ``points`` on the saved grid, equal to ``decode_lidar(encode_lidar(points))``.

    A driving agent applies it to its live sweep, so it sees the values the networks were trained on.
    """
    q = np.rint(np.asarray(points, np.float32).reshape(-1, 4).astype(np.float64) * LIDAR_SCALE).astype(np.int16)
    return (q / LIDAR_SCALE).astype(np.float32)


def decode_lidar(data) -> np.ndarray:
    """(N, 4) float32 [x, y, z, intensity] from :func:`encode_lidar` output (bytes, path or NpzFile)."""
    with np.load(io.BytesIO(data) if isinstance(data, bytes | bytearray) else data) as z:
        q = np.cumsum(z["delta"], axis=1, dtype=np.int16)
    return (q.T / LIDAR_SCALE).astype(np.float32)


# -- reading -----------------------------------------------------------------------------------
def _path(route_dir, folder: str, k: int) -> Path:
    return Path(route_dir) / folder / (frame_name(k) + EXTENSIONS[folder])


def load_rgb(route_dir, k: int) -> np.ndarray:
    """(300, 400, 3) uint8 RGB (MMFN's loader reads the PNG with PIL as RGB)."""
    return cv2.imread(str(_path(route_dir, "rgb", k)), cv2.IMREAD_COLOR)[..., ::-1].copy()


def load_map(route_dir, k: int) -> np.ndarray:
    """(256, 256, 3) uint8, the values MMFN-Image is fed (road 105, centre lines (110, 185, 233), ...)."""
    return cv2.imread(str(_path(route_dir, "maps", k)), cv2.IMREAD_COLOR)[..., ::-1].copy()


def load_lidar(route_dir, k: int) -> np.ndarray:
    return decode_lidar(_path(route_dir, "lidar", k))


def load_radar(route_dir, k: int) -> np.ndarray:
    return np.load(_path(route_dir, "radar", k), allow_pickle=False)


def load_vectormap(route_dir, k: int) -> np.ndarray:
    with np.load(_path(route_dir, "vectormap", k), allow_pickle=False) as z:
        return z["lanes"]


def load_measurements(route_dir, k: int) -> dict:
    return json.loads(_path(route_dir, "measurements", k).read_text())


def load_frame(route_dir, k: int) -> dict:
    """Every file of frame ``k`` decoded: rgb, lidar, radar, maps, vectormap, measurements."""
    return {"rgb": load_rgb(route_dir, k), "lidar": load_lidar(route_dir, k), "radar": load_radar(route_dir, k),
            "maps": load_map(route_dir, k), "vectormap": load_vectormap(route_dir, k),
            "measurements": load_measurements(route_dir, k)}
