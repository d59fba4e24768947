"""The error the model package raises on a bad name, preset, override or weight file."""

from __future__ import annotations

from mmfnsim.errors import MmfnError


class ModelError(MmfnError):
    """An unknown model / preset / override, an inconsistent configuration or an unloadable weight file."""
