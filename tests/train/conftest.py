"""The cpu-preset cache of the session's Meadowvale dataset (the datasets are in tests/conftest.py)."""

from __future__ import annotations

import pytest


@pytest.fixture(scope="session")
def cpu_cache(meadowvale):
    from mmfn.preprocess import CPU
    from mmfn.train.cache import get_cache

    return get_cache(meadowvale, CPU, progress=False)
