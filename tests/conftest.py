"""Shared pytest fixtures."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

REPO_ROOT = Path(__file__).resolve().parents[1]


def carla_data_dir() -> Path:
    """The real CARLA material: ``$MMFN_CARLA_DATA`` or ``<repo>/../shared/carla``."""
    default = (REPO_ROOT.parent / "shared" / "carla").resolve()
    return Path(os.environ.get("MMFN_CARLA_DATA", default))


@pytest.fixture
def carla_data() -> Path:
    """Path to the real CARLA material; skips the test when it is absent."""
    path = carla_data_dir()
    if not path.is_dir():
        pytest.skip(f"CARLA data not found at {path} (set MMFN_CARLA_DATA)")
    return path


@pytest.fixture(scope="session", autouse=True)
def _isolated_town_cache(tmp_path_factory):
    """Town builds are cached in a per-session folder, never in the user's cache."""
    os.environ["MMFNSIM_CACHE"] = str(tmp_path_factory.mktemp("mmfnsim-cache"))
    yield


# -- tiny real datasets, collected once per session (tests/train, tests/agents) ---------------------
TICKS = 120                     # frames at steps 10 .. 110 -> 11 frames, 5 samples per route


def _collect(out: Path, town: str, ids: tuple[str, ...]) -> Path:
    from mmfn.data.collector import CollectSettings
    from mmfn.data.driver import CollectConfig, collect

    routes = REPO_ROOT / "routes" / "training" / f"routes_{town.lower()}_short.xml"
    cfg = CollectConfig(routes=str(routes), out=str(out), settings=CollectSettings(max_ticks=TICKS), route_ids=ids)
    collect(cfg, echo=lambda s: None, show_progress=False)
    return out


@pytest.fixture(scope="session")
def meadowvale(tmp_path_factory) -> Path:
    """3 Meadowvale routes and 120 ticks each (11 frames, 5 samples per route)."""
    return _collect(tmp_path_factory.mktemp("meadowvale"), "Meadowvale", ("0", "1", "2"))


@pytest.fixture(scope="session")
def brookside(tmp_path_factory) -> Path:
    """1 Brookside route, 120 ticks."""
    return _collect(tmp_path_factory.mktemp("brookside"), "Brookside", ("0",))
