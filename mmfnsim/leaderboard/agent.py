"""The leaderboard-1.0 agent API (spec section 6): AutonomousAgent, Track, agent loading.

A leaderboard agent ports unchanged: subclass :class:`AutonomousAgent`, implement ``setup``,
``sensors`` and ``run_step``, and expose ``get_entry_point()`` in the module.  ``--agent`` takes a
built-in name or a path to such a Python file; where CARLA and the leaderboard are not installed,
the file's ``import carla`` and ``from leaderboard.autoagents import autonomous_agent`` get the
stand-ins of :mod:`mmfnsim.leaderboard.carla_compat`.

Privileged agents (the experts, as in CARLA where they read ``CarlaDataProvider``) reach the World
and the Town through :attr:`AutonomousAgent.privileged`, available from ``set_global_plan`` on (not
in ``setup``).  It is PRIVILEGED: a sensor-only agent must never use it.
"""

from __future__ import annotations

import importlib
import importlib.util
import json
import math
import sys
from dataclasses import dataclass
from enum import Enum
from pathlib import Path
from typing import TYPE_CHECKING, Any

from mmfnsim.errors import AgentError
from mmfnsim.leaderboard.carla_compat import agent_imports
from mmfnsim.world.control import VehicleControl

if TYPE_CHECKING:
    from mmfnsim.leaderboard.dense_route import DenseRoute
    from mmfnsim.map import Town
    from mmfnsim.world.world import World


class Track(str, Enum):
    SENSORS = "SENSORS"
    MAP = "MAP"


@dataclass(frozen=True)
class PrivilegedAccess:
    """PRIVILEGED: the live World, the Town, the ego's actor id and the dense 1 m route.

    Use ``world.snapshot()`` for every actor's state and ``world`` light states; the Town for lane
    queries.  Only experts (data labelling) use this; learned agents must not.
    """

    world: World
    town: Town
    ego_id: int
    route: DenseRoute


class AutonomousAgent:
    """Base class of every agent (leaderboard ``autoagents.autonomous_agent.AutonomousAgent``)."""

    def __init__(self, path_to_conf_file: str = ""):
        self.track = Track.SENSORS
        self._global_plan = None
        self._global_plan_world_coord = None
        self._privileged: PrivilegedAccess | None = None
        self.setup(path_to_conf_file)

    # -- to implement -------------------------------------------------------------------------
    def setup(self, path_to_conf_file: str) -> None:
        """Initialise the agent; ``path_to_conf_file`` is ``--agent-config``."""

    def sensors(self) -> list[dict]:
        """The sensor rig as leaderboard sensor dicts (spec 6.1)."""
        return []

    def run_step(self, input_data: dict[str, tuple[int, Any]], timestamp: float) -> VehicleControl:
        """One control per 0.05 s tick; ``input_data[id] = (frame, data)``."""
        return VehicleControl()

    def destroy(self) -> None:
        """Called once when the route ends."""

    # -- provided -----------------------------------------------------------------------------
    def set_global_plan(self, global_plan_gps: list, global_plan_world_coord: list) -> None:
        """The route downsampled at 50 m (the evaluator passes it already downsampled, spec 2.4).

        ``global_plan_gps`` = ``[({'lat', 'lon', 'z'}, RoadOption), ...]``;
        ``global_plan_world_coord`` = ``[(Transform in the CARLA frame, RoadOption), ...]``.
        """
        self._global_plan = global_plan_gps
        self._global_plan_world_coord = global_plan_world_coord

    @property
    def privileged(self) -> PrivilegedAccess:
        """PRIVILEGED access to the World and Town (experts only); see the module docstring."""
        if self._privileged is None:
            raise AgentError("privileged access is only available during a route (from set_global_plan on)")
        return self._privileged


def read_json_config(conf: str, what: str) -> dict | None:
    """``--agent-config`` as a JSON object: inline (``{...}``) or a JSON file; None when it is neither.

    Raises :class:`AgentError` for invalid JSON, a JSON value that is not an object, or a file that
    cannot be read.
    """
    text = conf.strip()
    where = "--agent-config"
    if not text.startswith("{"):
        try:
            if not Path(text).is_file():
                return None
            where, text = text, Path(text).read_text(encoding="utf-8")
        except (OSError, ValueError) as err:   # ValueError: a NUL byte in the path, or not UTF-8
            raise AgentError(f"cannot read the {what}: {err}", file=where) from None
    try:
        data = json.loads(text)
    except json.JSONDecodeError as err:
        raise AgentError(f"{what} is not valid JSON: {err}", file=where) from None
    if not isinstance(data, dict):
        raise AgentError(f"{what} must be a JSON object", file=where)
    return data


def config_int(data: dict, key: str, default: int, what: str, minimum: int | None = None) -> int:
    """``data[key]`` as an int (a JSON integer or an integral number), at least ``minimum``."""
    value = data.get(key, default)
    ok = not isinstance(value, bool) and isinstance(value, (int, float)) and math.isfinite(value) \
        and value == int(value) and (minimum is None or value >= minimum)
    if not ok:
        at_least = "" if minimum is None else f" >= {minimum}"
        raise AgentError(f"{what} '{key}' must be an integer{at_least}, got {value!r}")
    return int(value)


def load_agent_class(agent: str, builtins: dict[str, str] | None = None) -> type[AutonomousAgent]:
    """The agent class named by ``--agent``: a built-in name (``module:Class``) or a ``.py`` path."""
    builtins = builtins or {}
    if agent in builtins:
        module_name, _, cls_name = builtins[agent].partition(":")
        module = importlib.import_module(module_name)
        return getattr(module, cls_name)
    path = Path(agent)
    if not path.exists():
        known = ", ".join(sorted(builtins)) or "none"
        raise AgentError(f"unknown agent {agent!r}", hint=f"built-in agents: {known}; or a path to a .py file")
    spec = importlib.util.spec_from_file_location(f"mmfn_user_agent_{path.stem}", path)
    if spec is None or spec.loader is None:
        raise AgentError("cannot import the agent module", file=str(path))
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module
    sys.path.insert(0, str(path.resolve().parent))
    try:
        with agent_imports():
            spec.loader.exec_module(module)
    except Exception as err:  # noqa: BLE001 - any import failure of user code is reported in one line
        raise AgentError(f"importing the agent failed: {type(err).__name__}: {err}", file=str(path)) from None
    finally:
        sys.path.pop(0)
    entry = getattr(module, "get_entry_point", None)
    if entry is None:
        raise AgentError("the agent module has no get_entry_point()", file=str(path))
    cls = getattr(module, entry(), None)
    if cls is None or not isinstance(cls, type):
        raise AgentError(f"get_entry_point() names {entry()!r}, which the module does not define", file=str(path))
    return cls
