"""Town queries on hand-made maps with known geometry."""

from __future__ import annotations

import math

import numpy as np
import pytest

from mmfnsim.map import LaneChange, LaneType, Town
from tests.map import samples


def test_lane_centres_and_widths(t_town: Town):
    wp = t_town.get_waypoint(-20.0, -1.0)
    assert (wp.road_id, wp.lane_id) == (1, -1)
    assert wp.y == pytest.approx(-1.75, abs=1e-9)
    assert wp.x == pytest.approx(-20.0, abs=1e-6)
    assert wp.lane_width == pytest.approx(3.5)
    assert wp.yaw == pytest.approx(0.0, abs=1e-9)
    back = t_town.get_waypoint(-20.0, 1.0)
    assert back.lane_id == 1 and abs(back.yaw) == pytest.approx(math.pi, abs=1e-9)
    assert not wp.is_junction
    walk = t_town.get_waypoint(-20.0, -4.5, lane_type=LaneType.SIDEWALK)
    assert walk.lane_id == -2 and walk.y == pytest.approx(-4.5)


def test_projection_and_on_road(t_town: Town):
    xy = np.array([[-20.0, -1.0], [-20.0, 10.0], [40.0, 1.0]])
    batch = t_town.get_waypoints(xy)
    assert batch.inside.tolist() == [True, False, True]
    assert batch.distance[1] == pytest.approx(10.0 - 1.75, abs=1e-9)   # off road: the nearest lane centre
    assert (batch.road_id[1], batch.lane_id[1]) == (1, 1)
    assert t_town.get_waypoint(-20.0, 10.0, project_to_road=False) is None
    assert t_town.is_on_road(xy).tolist() == [True, False, True]
    assert t_town.distance_to_lane([[-20.0, -1.0]])[0] == pytest.approx(0.75, abs=1e-9)
    assert batch.lateral[0] == pytest.approx(0.75, abs=1e-9)   # left of the east-bound lane centre


@pytest.mark.parametrize("lane_type", [LaneType.DRIVING, LaneType.SIDEWALK])
def test_lane_distance_bound_never_exceeds_the_distance(t_town: Town, lane_type):
    rng = np.random.default_rng(3)
    xy = rng.uniform(-60.0, 60.0, (300, 2))
    exact = t_town.get_waypoints(xy, lane_type).distance
    bound = np.array([t_town.lane_distance_bound(x, y, lane_type) for x, y in xy])
    assert np.all(bound <= exact + 1e-9)
    assert np.median(exact - bound) < 1.5                   # and it is close enough to skip queries
    assert t_town.lane_distance_bound(0.0, 0.0, LaneType.PARKING) == math.inf   # no parking lanes


def test_next_branches_through_junction(t_town: Town):
    wp = t_town.get_waypoint(-5.0, -1.75)
    branches = sorted(wp.next(10.0), key=lambda w: w.road_id)
    assert [w.road_id for w in branches] == [10, 12]
    straight, left = branches
    assert (straight.x, straight.y) == pytest.approx((5.0, -1.75), abs=1e-6)
    # 5 m of road s along the radius-10 arc; the lane centre is 1.75 m outside it
    a = 0.5
    assert (left.x, left.y) == pytest.approx((11.75 * math.sin(a), 10 - 11.75 * math.cos(a)), abs=0.01)
    assert left.is_junction and left.junction_id == 100
    far = wp.next(40.0)
    assert sorted((w.road_id, w.lane_id) for w in far) == [(2, -1), (3, -1)]
    start_of_2 = t_town.get_waypoint(25.0, -1.75)
    prev = start_of_2.previous(10.0)
    assert sorted((w.road_id, w.lane_id) for w in prev) == [(10, -1), (15, -1)]


def test_dead_end_and_previous_lists(t_town: Town):
    end = t_town.get_waypoint(69.0, -1.75)
    assert end.next(5.0) == []
    assert len(end.previous(5.0)) == 1


def test_left_right_lanes(t_town: Town):
    wp = t_town.get_waypoint(-20.0, -1.75)
    left, right = wp.get_left_lane(), wp.get_right_lane()
    assert left.lane_id == 1 and left.s == pytest.approx(wp.s)
    assert right.lane_id == -2 and right.lane_type == LaneType.SIDEWALK
    assert left.get_left_lane().lane_id == -1


def test_lane_change_from_marks(road_town: Town):
    lane1 = road_town.get_waypoint(50.0, -1.75)
    lane2 = road_town.get_waypoint(50.0, -5.25)
    assert lane1.lane_change == LaneChange.RIGHT      # broken "both" outside, solid solid centre
    assert lane2.lane_change == LaneChange.LEFT
    back = road_town.get_waypoint(50.0, 1.75)
    assert back.lane_change == LaneChange.RIGHT       # mirrored for lanes driving against s
    solid = Town.from_string(samples.multi_lane_road(change="none", mark="solid"), "solid")
    assert solid.get_waypoint(50.0, -1.75).lane_change == LaneChange.NONE
    increase = Town.from_string(samples.multi_lane_road(change="increase"), "inc")
    assert increase.get_waypoint(50.0, -1.75).lane_change == LaneChange.RIGHT
    assert increase.get_waypoint(50.0, -5.25).lane_change == LaneChange.NONE


def test_signals_and_stop_lines(t_town: Town):
    (light,) = t_town.traffic_lights
    assert light.id == 501 and light.junction_id == 100 and light.group == 100
    (stop_wp,) = [t_town.waypoint_at(la, al) for la, al in zip(light.stop_lanes, light.stop_alongs)]
    assert (stop_wp.road_id, stop_wp.lane_id) == (1, -1)
    assert stop_wp.x == pytest.approx(-1.0, abs=1e-6)          # the signal's s = 49
    (stop,) = t_town.stop_signs
    assert stop.kind == "stop"
    (sw,) = [t_town.waypoint_at(la, al) for la, al in zip(stop.stop_lanes, stop.stop_alongs)]
    assert (sw.road_id, sw.lane_id) == (3, 1)
    # the trigger box sits just upstream of the stop line, across the governed lane
    c = np.array(light.trigger_center[:2])
    assert c == pytest.approx([-1.0 - 2.5, -1.75], abs=1e-6)


def test_topology_and_generate(t_town: Town):
    topo = t_town.get_topology()
    pairs = {(a.road_id, b.road_id) for a, b in topo}
    assert {(1, 10), (1, 12), (10, 2), (12, 3), (3, 13), (3, 15)} <= pairs
    wps = t_town.generate_waypoints(5.0)
    assert all(w.lane_type == LaneType.DRIVING for w in wps)
    assert len(wps) > 60


def test_junction_box_and_spawn_points(t_town: Town):
    j = t_town.junctions[100]
    assert set(t_town.lanes.road[list(j.lanes)]) == {10, 11, 12, 13, 14, 15}
    # connecting lanes span x 0..20 and y -3.5 (straight lanes' outer border) .. 10 (the arcs' ends)
    assert j.center == pytest.approx([10.0, 3.25], abs=1e-6)
    assert j.extent == pytest.approx([10.0, 6.75], abs=1e-6)
    assert sorted(t_town.lanes.road[list(j.incoming)]) == [1, 2, 3]
    sp = t_town.spawn_points
    on = t_town.get_waypoints(sp[:, :2])
    assert on.inside.all() and not on.is_junction.any()


def test_polygons_markings_box_query(t_town: Town):
    lane = int(t_town.get_waypoint(-20.0, -1.75).lane)
    poly = t_town.lane_polygon(lane)
    assert poly[:, 1].min() == pytest.approx(-3.5) and poly[:, 1].max() == pytest.approx(0.0)
    assert lane in t_town.lanes_in_box(-30, -3, -10, 3)
    assert lane not in t_town.lanes_in_box(30, -3, 40, 3)
    kinds = {m.type.name for m in t_town.markings}
    assert "SOLID" in kinds


def test_continuity_report(t_town: Town):
    rep = t_town.link_continuity()
    assert rep["links_checked"] >= 12 and rep["link_gaps_over_5cm"] == 0 and rep["max_link_gap_m"] < 1e-6
