"""Leaderboard route XML (spec 2.1): parse, write, and the keypoint polyline length.

Coordinates stay in CARLA's left-handed frame, exactly as written in the file.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from xml.parsers import expat
from xml.sax.saxutils import quoteattr

import numpy as np

from mmfnsim.errors import RouteError

WEATHER_KEYS = (
    "cloudiness", "precipitation", "precipitation_deposits", "wind_intensity", "sun_azimuth_angle",
    "sun_altitude_angle", "wetness", "fog_distance", "fog_density", "fog_falloff",
)
#: ``carla.WeatherParameters()`` in CARLA 0.9.10: every constructor argument defaults to 0.0.
CARLA_WEATHER_DEFAULTS: dict[str, float] = dict.fromkeys(WEATHER_KEYS, 0.0)
#: The leaderboard's weather for a route without a ``<weather>`` element.
DEFAULT_ROUTE_WEATHER: dict[str, float] = {
    **CARLA_WEATHER_DEFAULTS, "sun_altitude_angle": 70.0, "cloudiness": 30.0,
}


@dataclass(frozen=True, eq=False)
class RouteConfig:
    """One ``<route>``: id, town, XML keypoints (N, 3) in the CARLA frame, weather."""

    id: str
    town: str
    keypoints: np.ndarray
    weather: dict[str, float] = field(default_factory=lambda: dict(DEFAULT_ROUTE_WEATHER))
    weather_id: str | None = None
    source: str | None = None
    line: int | None = None

    @property
    def name(self) -> str:
        """The leaderboard's scenario name, used as the record's ``route_id``."""
        return f"RouteScenario_{self.id}"


@dataclass
class _Element:
    tag: str
    attrib: dict[str, str]
    line: int
    children: list[_Element] = field(default_factory=list)


class _Refused(Exception):
    def __init__(self, what: str, line: int):
        super().__init__(what)
        self.what = what
        self.line = line


def _read_tree(path: Path) -> _Element:
    """Parse ``path`` with expat into a small element tree that remembers line numbers."""
    try:
        data = path.read_bytes()
    except OSError as err:
        raise RouteError(f"cannot read route file: {err.strerror or err}", file=str(path)) from None
    parser = expat.ParserCreate()
    stack: list[_Element] = []
    roots: list[_Element] = []

    def start(tag: str, attrib: dict[str, str]) -> None:
        element = _Element(tag, attrib, parser.CurrentLineNumber)
        (stack[-1].children if stack else roots).append(element)
        stack.append(element)

    def refuse(what: str):
        def handler(*_args) -> None:
            raise _Refused(what, parser.CurrentLineNumber)
        return handler

    parser.StartElementHandler = start
    parser.EndElementHandler = lambda _tag: stack.pop()
    parser.StartDoctypeDeclHandler = refuse("DOCTYPE declarations are not allowed")
    parser.EntityDeclHandler = refuse("ENTITY declarations are not allowed")
    try:
        parser.Parse(data, True)
    except expat.ExpatError as err:
        raise RouteError(f"malformed XML: {expat.errors.messages[err.code]}", file=str(path),
                         line=err.lineno) from None
    except _Refused as err:
        raise RouteError(err.what, file=str(path), line=err.line) from None
    except LookupError as err:   # the XML declaration names an encoding Python does not know
        raise RouteError(f"cannot decode the file: {err}", file=str(path)) from None
    return roots[0]


def _required(element: _Element, key: str, path: Path) -> str:
    value = element.attrib.get(key, "").strip()
    if not value:
        raise RouteError(f"<{element.tag}> is missing attribute '{key}'", file=str(path), line=element.line)
    return value


def _number(element: _Element, key: str, path: Path) -> float:
    text = _required(element, key, path)
    try:
        value = float(text)
    except ValueError:
        value = math.nan
    if not math.isfinite(value):
        raise RouteError(f"<{element.tag}> attribute {key}={text!r} is not a finite number",
                         file=str(path), line=element.line)
    return value


def _weather(route: _Element, path: Path) -> tuple[dict[str, float], str | None]:
    """The leaderboard weather rule: default without ``<weather>``, else later elements override."""
    elements = [child for child in route.children if child.tag == "weather"]
    if not elements:
        return dict(DEFAULT_ROUTE_WEATHER), None
    weather = dict(CARLA_WEATHER_DEFAULTS)
    weather_id = None
    for element in elements:
        for key in WEATHER_KEYS:
            if key in element.attrib:
                weather[key] = _number(element, key, path)
        weather_id = element.attrib.get("id", weather_id)
    return weather, weather_id


def _route(element: _Element, path: Path) -> RouteConfig:
    route_id = _required(element, "id", path)
    town = _required(element, "town", path)
    waypoints = [child for child in element.children if child.tag == "waypoint"]
    rows = [[_number(wp, key, path) for key in "xyz"] for wp in waypoints]   # a bad attribute first
    if len(waypoints) < 2:
        raise RouteError(f"route {route_id!r} has {len(waypoints)} waypoint(s); at least 2 are needed",
                         file=str(path), line=element.line)
    keypoints = np.array(rows, dtype=np.float64)
    keypoints.setflags(write=False)
    weather, weather_id = _weather(element, path)
    return RouteConfig(id=route_id, town=town, keypoints=keypoints, weather=weather, weather_id=weather_id,
                       source=str(path), line=element.line)


def parse_routes(path: str | Path) -> list[RouteConfig]:
    """Read a leaderboard route file; raises :class:`RouteError` (file, line) on bad input."""
    path = Path(path)
    root = _read_tree(path)
    if root.tag != "routes":
        raise RouteError(f"root element is <{root.tag}>, expected <routes>", file=str(path), line=root.line)
    routes: list[RouteConfig] = []
    seen: set[str] = set()
    for element in root.children:
        if element.tag != "route":
            continue
        route = _route(element, path)
        if route.id in seen:
            raise RouteError(f"duplicate route id {route.id!r}", file=str(path), line=element.line)
        seen.add(route.id)
        routes.append(route)
    return routes


def route_length(keypoints: np.ndarray) -> float:
    """3D polyline length through the XML keypoints (``meta.route_length``).

    Like the leaderboard, the points are first rounded to float32 (``carla.Location``) and the segment
    lengths are accumulated left to right in double precision, so the result matches real files bit for bit.
    """
    points = np.asarray(keypoints, dtype=np.float32).astype(np.float64)
    if points.ndim != 2 or points.shape[1] != 3:
        raise ValueError(f"keypoints must have shape (N, 3), got {points.shape}")
    delta = points[1:] - points[:-1]
    segments = np.sqrt(delta[:, 0] * delta[:, 0] + delta[:, 1] * delta[:, 1] + delta[:, 2] * delta[:, 2])
    total = 0.0
    for segment in segments.tolist():
        total += segment
    return total


def _attrs(values: dict[str, object]) -> str:
    return " ".join(f"{key}={quoteattr(str(value))}" for key, value in values.items())


def write_routes(path: str | Path, routes: list[RouteConfig]) -> None:
    """Write ``routes`` in the leaderboard route format (round-trips through :func:`parse_routes`)."""
    lines = ['<?xml version="1.0" encoding="UTF-8"?>', "<routes>"]
    for route in routes:
        if len(route.keypoints) < 2:
            raise RouteError(f"route {route.id!r} has fewer than 2 keypoints", file=str(path))
        lines.append(f"  <route {_attrs({'id': route.id, 'town': route.town})}>")
        for x, y, z in np.asarray(route.keypoints, dtype=np.float64).tolist():
            lines.append(f"    <waypoint {_attrs({'x': repr(x), 'y': repr(y), 'z': repr(z)})}/>")
        if route.weather != DEFAULT_ROUTE_WEATHER or route.weather_id is not None:
            weather = {key: repr(float(route.weather[key])) for key in WEATHER_KEYS}
            if route.weather_id is not None:
                weather = {"id": route.weather_id, **weather}
            lines.append(f"    <weather {_attrs(weather)}/>")
        lines.append("  </route>")
    lines.append("</routes>")
    Path(path).write_text("\n".join(lines) + "\n", encoding="utf-8")
