"""One intra-op thread and an isolated torch RNG for every model test."""

from __future__ import annotations

import pytest
import torch


@pytest.fixture(autouse=True)
def _one_thread_own_rng():
    """Small tensors: one intra-op thread is faster, and far faster on a machine shared with other jobs.
    Tests that seed torch do so on a forked RNG, leaving the session's global state as it was."""
    threads = torch.get_num_threads()
    torch.set_num_threads(1)
    with torch.random.fork_rng(devices=[]):
        yield
    torch.set_num_threads(threads)
