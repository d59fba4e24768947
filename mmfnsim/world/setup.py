"""Everything a World derives from its Town at construction: lanes, lights, signs, static shapes, walkers."""

from __future__ import annotations

import math
import weakref

import numpy as np
import shapely

from mmfnsim.world import blueprints as bps
from mmfnsim.world.lanes import LaneNetwork
from mmfnsim.world.lights import TrafficLightController
from mmfnsim.world.traffic import TrafficManager

INFERRED_LIGHT_BASE = 900_000     # ids of lights the World infers on maps without signals
POLE_RADIUS = 0.15                 # m, collision radius of signal posts
NON_SOLID_OBJECTS = ("crosswalk", "roadmark", "parkingspace", "patch", "none", "-1", "speed", "marking")


def build_town_state(world, infer_lights: bool = True, light_times=(10.0, 3.0, 2.0)) -> None:
    """Fill ``world`` with the Town-derived state (called from ``World.__init__``)."""
    town = world.town
    net = LaneNetwork.for_town(town)
    world.network = net
    lights = list(town.traffic_lights)
    if not lights and infer_lights:
        lights = infer_traffic_lights(town, net)
    world.traffic_lights = lights
    world.stop_signs = list(town.stop_signs)
    groups: dict[int, list[int]] = {}
    for sig in lights:
        groups.setdefault(int(sig.group), []).append(int(sig.id))
    world.lights = TrafficLightController([groups[g] for g in sorted(groups)], *light_times,
                                          light_ids=[int(s.id) for s in lights])
    light_of_lane, stop_of_lane, sign_of_lane = bind_signals(net, lights, world.stop_signs, world.lights)
    world.traffic = TrafficManager(net, world.rng, light_of_lane=light_of_lane, stop_of_lane=stop_of_lane,
                                   sign_of_lane=sign_of_lane)
    if world.physics is not None:
        add_static_geometry(world.physics, town, lights + world.stop_signs)
    from mmfnsim.world.sidewalks import SidewalkWalkers, sidewalk_network

    walk = sidewalk_network(town)
    if walk is not None:
        world.walkers.ai = SidewalkWalkers(walk, world.rng)


def approach_stops(net: LaneNetwork, sig) -> list[tuple[int, float]]:
    """(network lane, stop arc length) of the lanes a signal stops *before its junction*.

    A Town lists for a signal every governed lane; only lanes that lead into a junction, with the
    stop point within 10 m of their end, are approaches (Town01's lists also hold the opposite,
    outgoing lane at its start).
    """
    out = []
    for tl, along in zip(sig.stop_lanes, sig.stop_alongs):
        lane = int(net.town_to_net[tl]) if net.town_to_net is not None and tl < len(net.town_to_net) else -1
        if lane < 0 or net.junction[lane] >= 0:
            continue
        succ = net.successors(lane)
        if not any(net.junction[x] >= 0 for x in succ):
            continue
        if net.length[lane] - along > 10.0:
            continue
        out.append((lane, min(float(along), float(net.length[lane]))))
    return out


def bind_signals(net: LaneNetwork, lights, stops, controller):
    """Per network lane: governing light row (-1), stop-line arc length, stop-sign flag."""
    n = len(net)
    light_of_lane = np.full(n, -1, np.int64)
    stop_of_lane = net.length.copy()
    sign_of_lane = np.zeros(n, bool)
    row = {int(lid): i for i, lid in enumerate(controller.light_ids)}
    for sig in lights:
        for lane, along in approach_stops(net, sig):
            light_of_lane[lane] = row[int(sig.id)]
            stop_of_lane[lane] = along
    for sig in stops:
        for lane, along in approach_stops(net, sig):
            if light_of_lane[lane] < 0:
                sign_of_lane[lane] = True
                stop_of_lane[lane] = along
    return light_of_lane, stop_of_lane, sign_of_lane


def infer_traffic_lights(town, net: LaneNetwork) -> list:
    """One light per incoming road at every junction where three or more roads meet (stable order)."""
    from mmfnsim.map.features import Signal

    incoming: dict[int, dict[int, list[int]]] = {}
    for lane in range(len(net)):
        if net.junction[lane] >= 0:
            continue
        js = {int(net.junction[x]) for x in net.successors(lane) if net.junction[x] >= 0}
        for j in js:
            incoming.setdefault(j, {}).setdefault(int(net.road[lane]), []).append(lane)
    out = []
    k = 0
    for j in sorted(incoming):
        roads = incoming[j]
        if len(roads) < 3:
            continue
        for road in sorted(roads):
            lanes = sorted(roads[road])
            ends = [net.sample(np.array([ln]), np.array([net.length[ln]])) for ln in lanes]
            pts = np.array([[e[0][0], e[1][0], e[2][0]] for e in ends])
            yaws = np.array([e[3][0] for e in ends])
            yaw = math.atan2(np.mean(np.sin(yaws)), np.mean(np.cos(yaws)))
            fwd = np.array([math.cos(yaw), math.sin(yaw)])
            right = np.array([fwd[1], -fwd[0]])
            lat = (pts[:, :2] - pts[:, :2].mean(0)) @ right
            half_span = float(np.ptp(lat) / 2 + np.max(net.width[lanes]) / 2)
            post = pts[:, :2].mean(0) + right * (half_span + 1.0)
            centre = pts[:, :2].mean(0) - fwd * 2.5
            z = float(pts[:, 2].mean())
            out.append(Signal(
                id=INFERRED_LIGHT_BASE + k, name="Inferred_Light", kind="traffic_light",
                position=(float(post[0]), float(post[1]), z), yaw=yaw + math.pi, height=3.0,
                road_id=road, junction_id=j, group=j, controllers=(),
                trigger_center=(float(centre[0]), float(centre[1]), z + 1.0),
                trigger_extent=(half_span, 2.5, 1.0), trigger_yaw=yaw + math.pi / 2,
                stop_lanes=tuple(int(net.town_lane[ln]) for ln in lanes),
                stop_alongs=tuple(float(net.length[ln]) for ln in lanes)))
            k += 1
    return out


def _object_type_id(obj) -> str:
    t = f"{obj.type} {obj.name}".lower()
    if "trafficlight" in t.replace(" ", "") or "traffic_light" in t:
        return bps.TRAFFIC_LIGHT
    if "stopsign" in t.replace(" ", "") or "stop_sign" in t:
        return bps.TRAFFIC_STOP
    if "pole" in t or "post" in t or "lamp" in t:
        return bps.STATIC_POLE
    if "building" in t or "house" in t:
        return bps.STATIC_BUILDING
    if "tree" in t or "vegetation" in t or "bush" in t:
        return "static.vegetation"
    return bps.STATIC_OBJECT


_SOLIDS: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()     # Town -> solid_objects(town)
_SHAPES: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()     # Town -> _static_shapes(town)


def solid_objects(town) -> list[tuple[object, shapely.Polygon]]:
    """(object, footprint polygon) of the map objects the World makes solid: a height of 0.3 m or more,
    a real footprint, and not a marking (crosswalks, parking spaces...).  Computed once per Town."""
    got = _SOLIDS.get(town)
    if got is not None:
        return got
    got = _SOLIDS[town] = []
    for obj in town.objects:
        kind = f"{obj.type} {obj.name}".lower()
        if obj.height < 0.3 or any(w in kind for w in NON_SOLID_OBJECTS) or len(obj.footprint) < 3:
            continue
        poly = shapely.Polygon(obj.footprint)
        if not poly.is_valid:
            poly = poly.buffer(0)
        if not poly.is_empty:
            got.append((obj, poly))
    return got


def _static_shapes(town) -> tuple[list[tuple[np.ndarray, str]], np.ndarray]:
    """The convex pieces (points, type id) of the solid map objects (their hull when nearly convex, else
    a triangulation) and the objects' centroids; computed once per Town."""
    got = _SHAPES.get(town)
    if got is None:
        pieces, centroids = [], []
        for obj, poly in solid_objects(town):
            tid = _object_type_id(obj)
            centroids.append(np.asarray(poly.centroid.coords)[0])
            if abs(poly.convex_hull.area - poly.area) < 0.05 * max(poly.area, 1e-6):
                pieces.append((np.asarray(poly.convex_hull.exterior.coords)[:-1], tid))
                continue
            pieces += [(np.asarray(tri.exterior.coords)[:-1], tid)
                       for tri in shapely.get_parts(shapely.constrained_delaunay_triangles(poly))]
        got = _SHAPES[town] = (pieces, np.asarray(centroids, float).reshape(-1, 2))
    return got


def add_static_geometry(physics, town, signals) -> None:
    """Map objects with a height as static shapes (id 0); signal posts the map has no object for as poles."""
    pieces, near = _static_shapes(town)
    for points, tid in pieces:
        physics.add_static_polygon(points, 0, tid)
    for sig in signals:
        if len(near) and np.hypot(near[:, 0] - sig.position[0], near[:, 1] - sig.position[1]).min() < 1.5:
            continue
        tid = bps.TRAFFIC_LIGHT if sig.kind == "traffic_light" else bps.TRAFFIC_STOP
        physics.add_static_circle(sig.position[0], sig.position[1], POLE_RADIUS, int(sig.id), tid)
