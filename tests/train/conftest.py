"""Tiny real datasets collected once per session: 3 Meadowvale routes and 1 Brookside route, 120 ticks each."""

from __future__ import annotations

from pathlib import Path

import pytest

from mmfn.data.collector import CollectSettings
from mmfn.data.driver import CollectConfig, collect

REPO = Path(__file__).resolve().parents[2]
TICKS = 120                     # frames at steps 10 .. 110 -> 11 frames, 5 samples per route


def _collect(out: Path, town: str, ids: tuple[str, ...]) -> Path:
    routes = REPO / "routes" / "training" / f"routes_{town.lower()}_short.xml"
    cfg = CollectConfig(routes=str(routes), out=str(out), settings=CollectSettings(max_ticks=TICKS), route_ids=ids)
    collect(cfg, echo=lambda s: None, show_progress=False)
    return out


@pytest.fixture(scope="session")
def meadowvale(tmp_path_factory) -> Path:
    return _collect(tmp_path_factory.mktemp("meadowvale"), "Meadowvale", ("0", "1", "2"))


@pytest.fixture(scope="session")
def brookside(tmp_path_factory) -> Path:
    return _collect(tmp_path_factory.mktemp("brookside"), "Brookside", ("0",))


@pytest.fixture(scope="session")
def cpu_cache(meadowvale):
    from mmfn.preprocess import CPU
    from mmfn.train.cache import get_cache

    return get_cache(meadowvale, CPU, progress=False)
