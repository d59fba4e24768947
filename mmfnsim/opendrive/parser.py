"""OpenDRIVE 1.1-1.7 XML -> :mod:`mmfnsim.opendrive.model` dataclasses.

Tolerant of what real tools write (comments or whitespace before the XML declaration, missing
optional attributes, unknown elements), strict about what cannot be understood: a malformed file
raises :class:`~mmfnsim.errors.MapError` naming the file, the line and the problem.  Safe: DTDs and
entity declarations are refused, so there is no external entity or entity expansion.
"""

from __future__ import annotations

import contextlib
import math
import re
import xml.etree.ElementTree as ET
from pathlib import Path
from xml.parsers import expat

from mmfnsim.errors import MapError
from mmfnsim.geometry.frames import GeoReference
from mmfnsim.opendrive.model import (
    Connection,
    Controller,
    Geometry,
    Header,
    Junction,
    Lane,
    LaneLink,
    LaneSection,
    OpenDrive,
    Poly3,
    Road,
    RoadLink,
    RoadMark,
    RoadObject,
    Signal,
    SignalReference,
    Validity,
)

_SPEED_UNITS = {"m/s": 1.0, "mph": 0.44704, "km/h": 1.0 / 3.6, "kmh": 1.0 / 3.6}
_DECL = re.compile(r"<\?xml[^>]*\?>")
_ENCODING = re.compile(rb"""<\?xml[^>]*encoding=["']([A-Za-z0-9._-]+)["']""")
_DTD = re.compile(r"<!DOCTYPE|<!ENTITY")
#: Longest road we build (ours; CARLA's towns have roads of a few km): bounds the Town's memory.
MAX_ROAD_LENGTH = 100_000.0


class _Context:
    """Turns an element into a line number, lazily (only when an error is reported)."""

    def __init__(self, path: str, text: str, root: ET.Element):
        self.path, self.text, self.root = path, text, root

    def error(self, element: ET.Element | None, message: str) -> MapError:
        return MapError(message, file=self.path, line=self._line_of(element) if element is not None else None)

    def _line_of(self, element: ET.Element) -> int | None:
        index = next((i for i, el in enumerate(self.root.iter()) if el is element), None)
        if index is None:
            return None
        state = {"count": -1, "line": None}
        parser = expat.ParserCreate()

        def start(_name, _attrs):
            state["count"] += 1
            if state["count"] == index and state["line"] is None:
                state["line"] = parser.CurrentLineNumber

        parser.StartElementHandler = start
        with contextlib.suppress(expat.ExpatError):
            parser.Parse(self.text, True)
        return state["line"]

    def num(self, el: ET.Element, name: str, default: float | None = None) -> float:
        raw = el.get(name)
        if raw is not None:
            try:
                value = float(raw)
            except ValueError:
                if raw.strip() or default is None:
                    raise self.error(el, f"<{el.tag}> attribute {name}={raw!r} is not a number") from None
                return default
            if not math.isfinite(value):
                raise self.error(el, f"<{el.tag}> attribute {name}={raw!r} is not a finite number")
            return value
        if default is None:
            raise self.error(el, f"<{el.tag}> is missing the attribute '{name}'")
        return default

    def int_(self, el: ET.Element, name: str, default: int | None = None) -> int:
        value = self.num(el, name, None if default is None else float(default))
        if value != int(value):
            raise self.error(el, f"<{el.tag}> attribute {name}={el.get(name)!r} is not an integer")
        if not -2 ** 31 <= value < 2 ** 31:   # ids and counts are stored as int32
            raise self.error(el, f"<{el.tag}> attribute {name}={el.get(name)!r} is out of the 32-bit range")
        return int(value)


def read_text(path: str | Path) -> str:
    """The file's text with any BOM, leading junk and XML declaration removed (decoded properly)."""
    path = Path(path)
    try:
        data = path.read_bytes()
    except FileNotFoundError:
        raise MapError("file not found", file=str(path)) from None
    except OSError as err:
        raise MapError(f"cannot read file: {err.strerror}", file=str(path)) from None
    match = _ENCODING.search(data[:512])
    encoding = match.group(1).decode("ascii") if match else "utf-8"
    try:
        text = data.decode("utf-8-sig" if encoding.lower().replace("_", "-") == "utf-8" else encoding)
    except (LookupError, UnicodeDecodeError) as err:
        raise MapError(f"cannot decode the file as {encoding}: {err}", file=str(path)) from None
    return _DECL.sub("", text, count=1)


def parse(path: str | Path) -> OpenDrive:
    """Read an OpenDRIVE file."""
    return parse_string(read_text(path), str(path))


def parse_string(text: str, path: str = "<string>") -> OpenDrive:
    """Read OpenDRIVE from text (the XML declaration, if any, already removed or not)."""
    text = _DECL.sub("", text, count=1)
    if _DTD.search(text):
        raise MapError("DTDs and entity declarations are not allowed in OpenDRIVE files", file=path)
    try:
        root = ET.fromstring(text)
    except ET.ParseError as err:
        line = err.position[0] if err.position else None
        reason = str(err).split(":")[0]
        raise MapError(f"malformed XML: {reason}", file=path, line=line) from None
    ctx = _Context(path, text, root)
    if root.tag != "OpenDRIVE":
        raise ctx.error(root, f"the root element is <{root.tag}>, expected <OpenDRIVE>")
    header_el = root.find("header")
    header = _header(ctx, header_el) if header_el is not None else Header()
    odr = OpenDrive(header=header, path=path)
    for el in root.findall("road"):
        road = _road(ctx, el)
        if road.id in odr.roads:
            raise ctx.error(el, f"duplicate road id {road.id!r}")
        odr.roads[road.id] = road
    for el in root.findall("junction"):
        junction = _junction(ctx, el)
        odr.junctions[junction.id] = junction
    for el in root.findall("controller"):
        controller = _controller(ctx, el)
        odr.controllers[controller.id] = controller
    if not odr.roads:
        raise MapError("the file has no <road> elements", file=path)
    return odr


def _header(ctx: _Context, el: ET.Element) -> Header:
    geo = el.find("geoReference")
    geo_reference = (geo.text or "").strip() if geo is not None else ""
    try:
        GeoReference.parse(geo_reference)
    except MapError as err:
        raise ctx.error(geo, err.message) from None
    return Header(
        rev_major=ctx.int_(el, "revMajor", 1), rev_minor=ctx.int_(el, "revMinor", 4),
        name=el.get("name", ""), version=el.get("version", ""), date=el.get("date", ""),
        vendor=el.get("vendor", ""),
        north=ctx.num(el, "north", 0.0), south=ctx.num(el, "south", 0.0),
        east=ctx.num(el, "east", 0.0), west=ctx.num(el, "west", 0.0),
        geo_reference=geo_reference,
    )


def _poly(ctx: _Context, el: ET.Element, s_name: str = "s") -> Poly3:
    return Poly3(ctx.num(el, s_name, 0.0), ctx.num(el, "a", 0.0), ctx.num(el, "b", 0.0),
                 ctx.num(el, "c", 0.0), ctx.num(el, "d", 0.0))


def _sorted(polys: list[Poly3]) -> tuple[Poly3, ...]:
    return tuple(sorted(polys, key=lambda p: p.s))


def _link(ctx: _Context, el: ET.Element | None) -> RoadLink | None:
    if el is None:
        return None
    kind = el.get("elementType", "road")
    if el.get("elementId") is None:
        raise ctx.error(el, f"<{el.tag}> has no elementId")
    return RoadLink(kind, el.get("elementId"), el.get("contactPoint"))


def _geometry(ctx: _Context, el: ET.Element) -> Geometry:
    base = dict(s=ctx.num(el, "s"), x=ctx.num(el, "x"), y=ctx.num(el, "y"),
                hdg=ctx.num(el, "hdg", 0.0), length=ctx.num(el, "length"))
    if base["length"] < 0:
        raise ctx.error(el, f"negative geometry length {base['length']}")
    for child in el:
        if child.tag == "line":
            return Geometry(kind="line", **base)
        if child.tag == "arc":
            return Geometry(kind="arc", curvature=ctx.num(child, "curvature"), **base)
        if child.tag == "spiral":
            return Geometry(kind="spiral", curv_start=ctx.num(child, "curvStart"),
                            curv_end=ctx.num(child, "curvEnd"), **base)
        if child.tag == "poly3":
            return Geometry(kind="poly3", poly=tuple(ctx.num(child, k, 0.0) for k in "abcd"), **base)
        if child.tag == "paramPoly3":
            u = tuple(ctx.num(child, f"{k}U", 0.0) for k in "abcd")
            v = tuple(ctx.num(child, f"{k}V", 0.0) for k in "abcd")
            normalized = child.get("pRange", "normalized") != "arcLength"
            return Geometry(kind="paramPoly3", u_poly=u, v_poly=v, p_normalized=normalized, **base)
    raise ctx.error(el, "<geometry> has no line, arc, spiral, poly3 or paramPoly3 child")


def _validities(ctx: _Context, el: ET.Element) -> tuple[Validity, ...]:
    return tuple(Validity(ctx.int_(v, "fromLane"), ctx.int_(v, "toLane")) for v in el.findall("validity"))


def _speed(ctx: _Context, el: ET.Element) -> float:
    unit = el.get("unit", "m/s")
    raw = el.get("max", "")
    if raw in ("", "no limit", "undefined"):
        return float("inf")
    return ctx.num(el, "max") * _SPEED_UNITS.get(unit, 1.0)


def _lane(ctx: _Context, el: ET.Element) -> Lane:
    link = el.find("link")
    pred = succ = None
    if link is not None:
        p, s = link.find("predecessor"), link.find("successor")
        pred = ctx.int_(p, "id") if p is not None else None
        succ = ctx.int_(s, "id") if s is not None else None
    marks = []
    for m in el.findall("roadMark"):
        marks.append(RoadMark(ctx.num(m, "sOffset", 0.0), m.get("type", "none"), m.get("color", "standard"),
                              m.get("laneChange"), ctx.num(m, "width", 0.12)))
    speeds = tuple((ctx.num(sp, "sOffset", 0.0), _speed(ctx, sp)) for sp in el.findall("speed"))
    return Lane(
        id=ctx.int_(el, "id"), type=el.get("type", "none"), level=el.get("level", "false") in ("true", "1"),
        predecessor=pred, successor=succ,
        widths=_sorted([_poly(ctx, w, "sOffset") for w in el.findall("width")]),
        borders=_sorted([_poly(ctx, b, "sOffset") for b in el.findall("border")]),
        road_marks=tuple(sorted(marks, key=lambda m: m.s_offset)), speeds=speeds,
    )


def _section(ctx: _Context, el: ET.Element) -> LaneSection:
    def side(name: str, sign: int) -> tuple[Lane, ...]:
        node = el.find(name)
        lanes = [_lane(ctx, lane) for lane in node.findall("lane")] if node is not None else []
        for lane, lane_el in zip(lanes, node.findall("lane") if node is not None else []):
            if lane.id * sign <= 0:
                raise ctx.error(lane_el, f"lane id {lane.id} is on the {name} side")
        return tuple(sorted(lanes, key=lambda lane: abs(lane.id)))

    center_node = el.find("center")
    center_lane = center_node.find("lane") if center_node is not None else None
    center = _lane(ctx, center_lane) if center_lane is not None else Lane(0, "none")
    return LaneSection(s=ctx.num(el, "s", 0.0), left=side("left", 1), center=center, right=side("right", -1),
                       single_side=el.get("singleSide", "false") == "true")


def _object(ctx: _Context, el: ET.Element) -> RoadObject:
    outline, outline_road = [], []
    for node in list(el.iter("outline")):
        for corner in node:
            if corner.tag == "cornerLocal":
                outline.append((ctx.num(corner, "u"), ctx.num(corner, "v")))
            elif corner.tag == "cornerRoad":
                outline_road.append((ctx.num(corner, "s"), ctx.num(corner, "t")))
        break  # the first outline is the footprint
    height = ctx.num(el, "height", 0.0)
    for corner in el.iter("cornerLocal"):
        height = max(height, ctx.num(corner, "height", 0.0))
    return RoadObject(
        id=el.get("id", ""), name=el.get("name", ""), type=el.get("type", ""),
        s=ctx.num(el, "s", 0.0), t=ctx.num(el, "t", 0.0), z_offset=ctx.num(el, "zOffset", 0.0),
        hdg=ctx.num(el, "hdg", 0.0), length=ctx.num(el, "length", 0.0), width=ctx.num(el, "width", 0.0),
        height=height, radius=ctx.num(el, "radius", 0.0), outline=tuple(outline), outline_road=tuple(outline_road),
    )


def _road(ctx: _Context, el: ET.Element) -> Road:
    road_id = el.get("id")
    if road_id is None:
        raise ctx.error(el, "<road> has no id")
    link = el.find("link")
    pred = _link(ctx, link.find("predecessor")) if link is not None else None
    succ = _link(ctx, link.find("successor")) if link is not None else None
    plan = el.find("planView")
    if plan is None or plan.find("geometry") is None:
        raise ctx.error(el, f"road {road_id} has no <planView> geometry")
    geometries = tuple(sorted((_geometry(ctx, g) for g in plan.findall("geometry")), key=lambda g: g.s))
    elev = el.find("elevationProfile")
    elevation = _sorted([_poly(ctx, e) for e in elev.findall("elevation")]) if elev is not None else ()
    lanes = el.find("lanes")
    if lanes is None or lanes.find("laneSection") is None:
        raise ctx.error(el, f"road {road_id} has no <lanes>/<laneSection>")
    offsets = _sorted([_poly(ctx, o) for o in lanes.findall("laneOffset")])
    sections = tuple(sorted((_section(ctx, s) for s in lanes.findall("laneSection")), key=lambda s: s.s))
    speeds = []
    for type_el in el.findall("type"):
        sp = type_el.find("speed")
        if sp is not None:
            speeds.append((ctx.num(type_el, "s", 0.0), _speed(ctx, sp)))
    signals, refs = [], []
    sig_node = el.find("signals")
    if sig_node is not None:
        for s in sig_node.findall("signal"):
            value = s.get("value")
            signals.append(Signal(
                id=s.get("id", ""), name=s.get("name", ""), s=ctx.num(s, "s", 0.0), t=ctx.num(s, "t", 0.0),
                z_offset=ctx.num(s, "zOffset", 0.0), h_offset=ctx.num(s, "hOffset", 0.0),
                orientation=s.get("orientation", "+"), dynamic=s.get("dynamic", "no") == "yes",
                country=s.get("country", ""), type=s.get("type", ""), subtype=s.get("subtype", ""),
                value=ctx.num(s, "value") if value not in (None, "") else None,
                height=ctx.num(s, "height", 0.0), width=ctx.num(s, "width", 0.0),
                validities=_validities(ctx, s)))
        for r in sig_node.findall("signalReference"):
            refs.append(SignalReference(id=r.get("id", ""), s=ctx.num(r, "s", 0.0), t=ctx.num(r, "t", 0.0),
                                        orientation=r.get("orientation", "+"), validities=_validities(ctx, r)))
    obj_node = el.find("objects")
    objects = tuple(_object(ctx, o) for o in obj_node.findall("object")) if obj_node is not None else ()
    length = ctx.num(el, "length")
    if length < 0:
        raise ctx.error(el, f"road {road_id} has negative length {length}")
    if length > MAX_ROAD_LENGTH:
        raise ctx.error(el, f"road {road_id} is {length:g} m long, more than {MAX_ROAD_LENGTH:g} m")
    return Road(
        id=road_id, name=el.get("name", ""), length=length, junction=el.get("junction", "-1"),
        predecessor=pred, successor=succ, plan_view=geometries, elevation=elevation,
        lane_offsets=offsets, sections=sections, speeds=tuple(speeds), signals=tuple(signals),
        signal_references=tuple(refs), objects=objects,
    )


def _junction(ctx: _Context, el: ET.Element) -> Junction:
    connections = []
    for c in el.findall("connection"):
        incoming, connecting = c.get("incomingRoad"), c.get("connectingRoad")
        if incoming is None or connecting is None:
            # OpenDRIVE 1.7 direct junctions use linkedRoad; treat it as the connecting road.
            connecting = connecting or c.get("linkedRoad")
            if incoming is None or connecting is None:
                raise ctx.error(c, "<connection> needs incomingRoad and connectingRoad")
        links = tuple(LaneLink(ctx.int_(ll, "from"), ctx.int_(ll, "to")) for ll in c.findall("laneLink"))
        connections.append(Connection(c.get("id", ""), incoming, connecting, c.get("contactPoint", "start"), links))
    controllers = tuple(cc.get("id", "") for cc in el.findall("controller"))
    return Junction(el.get("id", ""), el.get("name", ""), tuple(connections), controllers)


def _controller(ctx: _Context, el: ET.Element) -> Controller:
    seq = el.get("sequence")
    return Controller(el.get("id", ""), el.get("name", ""), int(seq) if seq not in (None, "") else None,
                      tuple(c.get("signalId", "") for c in el.findall("control")))
