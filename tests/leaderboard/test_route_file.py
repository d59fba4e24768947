import json
from collections import Counter

import numpy as np
import pytest

from mmfnsim.errors import RouteError
from mmfnsim.leaderboard.route_file import (
    CARLA_WEATHER_DEFAULTS,
    DEFAULT_ROUTE_WEATHER,
    RouteConfig,
    parse_routes,
    route_length,
    write_routes,
)

ROUTE = '<route id="{id}" town="Town01">{body}</route>'
TWO_WP = '<waypoint x="1" y="2" z="0"/><waypoint x="4" y="6" z="0"/>'


def write(tmp_path, text, name="routes.xml"):
    path = tmp_path / name
    path.write_text(text)
    return path


def routes_xml(*routes):
    return "<routes>\n" + "\n".join(routes) + "\n</routes>\n"


# --- real CARLA files ----------------------------------------------------------------------------------


@pytest.mark.carla
@pytest.mark.parametrize(
    "name, count", [("routes_training.xml", 50), ("routes_devtest.xml", 4), ("neat_eval_routes.xml", 14)]
)
def test_real_route_files_parse(carla_data, name, count):
    routes = parse_routes(carla_data / "routes" / name)
    assert len(routes) == count
    assert [r.name for r in routes] == [f"RouteScenario_{r.id}" for r in routes]
    assert all(r.keypoints.shape[1] == 3 and len(r.keypoints) >= 2 for r in routes)
    assert all(r.source == str(carla_data / "routes" / name) for r in routes)


@pytest.mark.carla
def test_training_routes_content(carla_data):
    routes = parse_routes(carla_data / "routes" / "routes_training.xml")
    assert Counter(r.town for r in routes) == {"Town03": 20, "Town01": 10, "Town04": 10, "Town06": 10}
    first = routes[0]
    assert (first.id, first.town, len(first.keypoints), first.line) == ("0", "Town01", 11, 3)
    np.testing.assert_array_equal(first.keypoints[0], [338.7027893066406, 226.75003051757812, 0.0])
    # route 0 has an explicit <weather> without fog_falloff: it starts from WeatherParameters()
    assert first.weather == {**CARLA_WEATHER_DEFAULTS, "sun_altitude_angle": 70.0}
    assert all(r.weather == DEFAULT_ROUTE_WEATHER for r in routes[1:])


@pytest.mark.carla
def test_route_length_matches_golden_meta_bit_for_bit(carla_data):
    """NEAT's 14 routes x 3 weathers: meta.route_length is the float32 keypoint polyline."""
    routes = parse_routes(carla_data / "routes" / "neat_eval_routes.xml")
    results = json.loads((carla_data / "results" / "neat_eval_routes_weathers.json").read_text())
    records = results["_checkpoint"]["records"]
    assert len(records) == 3 * len(routes)
    for k, route in enumerate(routes):
        for rep in range(3):
            assert route_length(route.keypoints) == records[3 * k + rep]["meta"]["route_length"]


# --- weather -------------------------------------------------------------------------------------------


def test_default_weather_without_weather_element(tmp_path):
    (route,) = parse_routes(write(tmp_path, routes_xml(ROUTE.format(id=0, body=TWO_WP))))
    assert route.weather == {**CARLA_WEATHER_DEFAULTS, "sun_altitude_angle": 70.0, "cloudiness": 30.0}
    assert route.weather_id is None


def test_later_weather_elements_override_earlier_ones(tmp_path):
    body = (
        TWO_WP + '<weather id="First" cloudiness="5" wetness="40" fog_falloff="0.2"/>'
        '<weather id="MidRainDawn" cloudiness="80" precipitation="30"/>'
    )
    (route,) = parse_routes(write(tmp_path, routes_xml(ROUTE.format(id=7, body=body))))
    assert route.weather == {
        **CARLA_WEATHER_DEFAULTS,
        "cloudiness": 80.0,
        "precipitation": 30.0,
        "wetness": 40.0,
        "fog_falloff": 0.2,
    }
    assert route.weather["sun_altitude_angle"] == 0.0  # no leaderboard default once <weather> exists
    assert route.weather_id == "MidRainDawn"


# --- route_length --------------------------------------------------------------------------------------


def test_route_length_is_3d_polyline():
    assert route_length(np.array([[0, 0, 0], [3, 4, 0], [3, 4, 12]], dtype=float)) == 17.0


def test_route_length_rounds_points_to_float32():
    points = np.array([[0.1, 0.0, 0.0], [0.0, 0.0, 0.0]])
    assert route_length(points) == float(np.float32(0.1))
    with pytest.raises(ValueError):
        route_length(np.zeros((3, 2)))


# --- errors --------------------------------------------------------------------------------------------


def error_for(tmp_path, text) -> RouteError:
    path = write(tmp_path, text)
    with pytest.raises(RouteError) as info:
        parse_routes(path)
    assert info.value.file == str(path)
    return info.value


def test_malformed_xml_reports_line(tmp_path):
    err = error_for(tmp_path, '<routes>\n  <route id="0" town="Town01">\n    <waypoint x="1"\n</routes>\n')
    assert err.line == 4
    assert "malformed XML" in str(err) and f"{err.file}:4:" in str(err)


def test_empty_file_is_malformed(tmp_path):
    assert "malformed XML" in error_for(tmp_path, "").message


def test_doctype_and_entities_are_refused(tmp_path):
    bomb = (
        '<?xml version="1.0"?>\n<!DOCTYPE routes [\n <!ENTITY a "aaaaaaaa">\n <!ENTITY b "&a;&a;&a;">\n]>\n'
        "<routes>&b;</routes>\n"
    )
    err = error_for(tmp_path, bomb)
    assert "DOCTYPE" in err.message and err.line == 2


def test_route_with_one_waypoint(tmp_path):
    text = routes_xml(
        ROUTE.format(id=0, body=TWO_WP),
        '  <route id="1" town="Town01">\n    <waypoint x="1" y="2" z="0"/>\n  </route>',
    )
    err = error_for(tmp_path, text)
    assert err.line == 3 and "'1' has 1 waypoint" in err.message


@pytest.mark.parametrize(
    "attrs, missing", [('id="3"', "town"), ('town="Town01"', "id"), ('id="" town="Town01"', "id")]
)
def test_missing_town_or_id(tmp_path, attrs, missing):
    err = error_for(tmp_path, routes_xml(f"<route {attrs}>{TWO_WP}</route>"))
    assert err.line == 2 and f"missing attribute '{missing}'" in err.message


@pytest.mark.parametrize("value", ["abc", "nan", "inf", ""])
def test_non_numeric_coordinate_reports_waypoint_line(tmp_path, value):
    text = routes_xml(
        '<route id="0" town="Town01">\n<waypoint x="1" y="2" z="0"/>\n'
        f'<waypoint x="1" y="{value}" z="0"/>\n</route>'
    )
    err = error_for(tmp_path, text)
    assert err.line == 4 and err.message.startswith("<waypoint>")
    assert "'y'" in err.message or f"y={value!r}" in err.message


def test_missing_z_and_bad_weather_value(tmp_path):
    err = error_for(
        tmp_path,
        routes_xml('<route id="0" town="T"><waypoint x="1" y="2"/><waypoint x="1" y="2" z="0"/></route>'),
    )
    assert "missing attribute 'z'" in err.message
    err = error_for(tmp_path, routes_xml(ROUTE.format(id=0, body=TWO_WP + '<weather wetness="wet"/>')))
    assert "wetness='wet'" in err.message and err.line == 2


def test_duplicate_route_ids(tmp_path):
    text = routes_xml(
        ROUTE.format(id=5, body=TWO_WP), ROUTE.format(id=6, body=TWO_WP), ROUTE.format(id=5, body=TWO_WP)
    )
    err = error_for(tmp_path, text)
    assert err.line == 4 and "duplicate route id '5'" in err.message


def test_wrong_root_and_missing_file(tmp_path):
    assert "expected <routes>" in error_for(tmp_path, "<scenarios/>").message
    with pytest.raises(RouteError, match="cannot read route file"):
        parse_routes(tmp_path / "absent.xml")


# --- writing -------------------------------------------------------------------------------------------


def test_write_routes_round_trips(tmp_path):
    routes = [
        RouteConfig(id="0", town="Town01", keypoints=np.array([[0.1, -2.5, 0.0], [1e-7, 3.333333333, 0.5]])),
        RouteConfig(
            id="a&b",
            town="Town05",
            keypoints=np.array([[1.0, 2.0, 3.0], [4.0, 5.0, 6.0]]),
            weather={**CARLA_WEATHER_DEFAULTS, "precipitation": 55.5},
            weather_id="HardRain",
        ),
        RouteConfig(
            id="2",
            town="Town02",
            keypoints=np.zeros((2, 3)),
            weather={**CARLA_WEATHER_DEFAULTS, "sun_altitude_angle": -10.0},
        ),
    ]
    path = tmp_path / "out.xml"
    write_routes(path, routes)
    assert path.read_text().count("<weather") == 2  # the default weather is implied, not written
    again = parse_routes(path)
    for a, b in zip(routes, again, strict=True):
        assert (a.id, a.town, a.weather, a.weather_id) == (b.id, b.town, b.weather, b.weather_id)
        np.testing.assert_array_equal(a.keypoints, b.keypoints)


def test_write_routes_refuses_short_routes(tmp_path):
    with pytest.raises(RouteError):
        write_routes(tmp_path / "x.xml", [RouteConfig(id="0", town="T", keypoints=np.zeros((1, 3)))])


def test_a_lone_waypoint_with_a_bad_number_names_the_attribute(tmp_path):
    err = error_for(tmp_path, routes_xml('<route id="0" town="Town01">\n<waypoint x="abc" y="1" z="0"/>\n</route>'))
    assert err.line == 3 and err.message == "<waypoint> attribute x='abc' is not a finite number"


def test_unknown_encoding_is_a_route_error(tmp_path):   # found by tests/fuzz
    err = error_for(tmp_path, '<?xml version="1.0" encoding="abc"?>\n' + routes_xml(ROUTE.format(id=0, body=TWO_WP)))
    assert "cannot decode the file" in err.message and "abc" in err.message
