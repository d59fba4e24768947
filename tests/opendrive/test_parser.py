"""Parser robustness, safety and error messages."""

from __future__ import annotations

import re

import pytest

from mmfnsim.errors import MapError
from mmfnsim.map import Town
from mmfnsim.opendrive.parser import parse, parse_string
from tests.map import samples


def test_parses_everything_of_the_sample():
    odr = parse_string(samples.t_junction())
    assert set(odr.roads) == {"1", "2", "3", "10", "11", "12", "13", "14", "15"}
    road = odr.roads["12"]
    assert road.plan_view[0].kind == "arc" and road.plan_view[0].curvature == 0.1
    assert road.junction == "100" and road.successor.element_id == "3"
    j = odr.junctions["100"]
    assert len(j.connections) == 6 and j.connections[0].lane_links[0].from_lane == -1
    sig = odr.roads["1"].signals[0]
    assert sig.type == "1000001" and sig.validities[0].from_lane == -1
    assert odr.roads["1"].speeds[0][1] == pytest.approx(30 / 3.6)
    assert "+lat_0=49" in odr.header.geo_reference


def test_tolerates_comment_and_whitespace_before_declaration(tmp_path):
    text = "  \n<!-- written by hand -->\n" + samples.multi_lane_road()
    path = tmp_path / "c.xodr"
    path.write_text(text)
    assert len(parse(path).roads) == 1
    town = Town.from_file(path, use_cache=False)
    assert town.get_waypoint(10, -1.75).lane_id == -1


def test_tolerates_unknown_elements_and_old_revisions():
    text = samples.multi_lane_road().replace('revMinor="4"', 'revMinor="1"').replace(
        "<planView>", "<userData><vendorThing a='1'/></userData><planView>")
    odr = parse_string(text)
    assert odr.header.rev_minor == 1 and len(odr.roads) == 1


def test_refuses_entities():
    evil = '<?xml version="1.0"?><!DOCTYPE r [<!ENTITY a "aaaa">]><OpenDRIVE>&a;</OpenDRIVE>'
    with pytest.raises(MapError, match="entity"):
        parse_string(evil, "evil.xodr")


def test_malformed_xml_names_file_and_line():
    broken = samples.multi_lane_road().replace("</planView>", "\n</planVew>", 1)
    line = broken[:broken.index("</planVew>")].count("\n") + 1
    with pytest.raises(MapError) as err:
        parse_string(broken, "broken.xodr")
    assert err.value.file == "broken.xodr" and err.value.line == line
    assert f"broken.xodr:{line}: malformed XML" in str(err.value)


def test_semantic_error_names_the_line():
    text = samples.multi_lane_road().replace('<geometry s="0" x="0"', '<geometry s="0" x="zero"', 1)
    text = text.replace("<road ", "\n\n<road ", 1)
    line = text[:text.index('x="zero"')].count("\n") + 1
    with pytest.raises(MapError) as err:
        parse_string(text, "bad.xodr")
    assert line == 5 and err.value.line == line and "x='zero'" in str(err.value).replace('"', "'")


def test_missing_file_and_empty_map(tmp_path):
    with pytest.raises(MapError, match="file not found"):
        parse(tmp_path / "nope.xodr")
    with pytest.raises(MapError, match="no <road>"):
        parse_string('<?xml version="1.0"?><OpenDRIVE><header/></OpenDRIVE>', "empty.xodr")


def test_zero_width_and_none_lanes_are_not_matched():
    town = Town.from_string(samples.multi_lane_road().replace(
        '<lane id="-2" type="driving" level="false"><width sOffset="0" a="3.5"',
        '<lane id="-2" type="driving" level="false"><width sOffset="0" a="0.0"'), "zw")
    wp = town.get_waypoint(50.0, -3.4)
    assert wp.lane_id == -1


@pytest.mark.parametrize("old, new, message", [          # found by tests/fuzz
    ('revMinor="4"', 'revMinor="nan"', "revMinor='nan' is not a finite number"),
    ('<geometry s="0" x="0"', '<geometry s="0" x="inf"', "x='inf' is not a finite number"),
    ('<lane id="-1"', '<lane id="-2147483649"', "id='-2147483649' is out of the 32-bit range"),
    ('length="200.0" id="1"', 'length="1e17" id="1"', "road 1 is 1e+17 m long, more than 100000 m"),
    ("+lat_0=49", "+lat_0=4x9", "geoReference +lat_0='4x9' is not a finite number"),
])
def test_numbers_the_map_cannot_use(old, new, message):
    text = samples.multi_lane_road()
    assert old in text
    with pytest.raises(MapError, match=re.escape(message)):
        parse_string(text.replace(old, new, 1), "odd.xodr")


def test_a_signal_value_that_is_not_a_number():   # found by tests/fuzz
    text = samples.t_junction().replace('subtype="-1"', 'subtype="-1" value="abc"', 1)
    with pytest.raises(MapError, match="value='abc' is not a number"):
        parse_string(text, "odd.xodr")
