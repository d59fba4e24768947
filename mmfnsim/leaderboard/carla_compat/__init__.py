"""``carla`` and ``leaderboard`` stand-ins for unchanged leaderboard-1.0 agent files (docs/leaderboard-agents.md).

:func:`agent_imports` puts them into ``sys.modules`` while an agent file is imported, each only when
the real package is not importable (a real CARLA or leaderboard install is never shadowed), and
takes them out again afterwards: the agent module, and the modules it imported meanwhile, keep
their references (``import carla`` at module level, as leaderboard agents do); an ``import carla``
run later, inside a method, sees only what is really installed.
"""

from __future__ import annotations

import importlib
import importlib.util
import sys
from collections.abc import Iterator
from contextlib import contextmanager

_HERE = __name__
#: module name an agent imports -> the module that stands in for it (parents before children)
STAND_INS = {
    "carla": f"{_HERE}.carla",
    "leaderboard": f"{_HERE}.leaderboard",
    "leaderboard.autoagents": f"{_HERE}.leaderboard.autoagents",
    "leaderboard.autoagents.autonomous_agent": f"{_HERE}.leaderboard.autoagents.autonomous_agent",
}


def importable(name: str) -> bool:
    """Whether a real top-level package ``name`` can be imported (already imported, or on ``sys.path``)."""
    if name in sys.modules:
        return True
    try:
        return importlib.util.find_spec(name) is not None
    except (ImportError, ValueError):   # a broken package still counts as installed: never shadow it
        return True


@contextmanager
def agent_imports() -> Iterator[list[str]]:
    """Within the block, ``import carla`` / ``leaderboard...`` give the stand-ins where nothing real exists.

    Yields the module names it installed; removes exactly those afterwards.
    """
    real = {top: importable(top) for top in ("carla", "leaderboard")}
    added: dict[str, object] = {}
    for name, target in STAND_INS.items():
        if not real[name.partition(".")[0]]:
            added[name] = sys.modules[name] = importlib.import_module(target)
    try:
        yield list(added)
    finally:
        for name, module in added.items():
            if sys.modules.get(name) is module:
                del sys.modules[name]
