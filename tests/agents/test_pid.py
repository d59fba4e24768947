"""The PID agent of mmfn-spec 5 against hand-computed values."""

from __future__ import annotations

import math

import pytest

from mmfn.agents.pid import AIM_GAINS, MMFN_GAINS, TF_GAINS, WaypointController, finish_control

# E_wp: x right, y backward; 2 m per 0.5 s straight ahead = 4 m/s desired
AHEAD = [[0.0, -2.0], [0.0, -4.0], [0.0, -6.0], [0.0, -8.0]]


def test_gains_are_the_specs():
    assert (MMFN_GAINS.turn, MMFN_GAINS.speed) == ((1.0, 0.65, 0.2, 30), (4.0, 0.4, 0.8, 30))
    assert (TF_GAINS.turn, TF_GAINS.speed) == ((1.25, 0.75, 0.3, 40), (5.0, 0.5, 1.0, 40))
    assert (AIM_GAINS.brake_speed, TF_GAINS.brake_speed, MMFN_GAINS.brake_speed) == (0.4, 0.1, 0.1)
    for g in (MMFN_GAINS, TF_GAINS, AIM_GAINS):
        assert (g.max_throttle, g.brake_ratio, g.clip_delta) == (0.75, 1.1, 0.25)


def test_straight_ahead_from_standstill():
    steer, throttle, brake, info = WaypointController(MMFN_GAINS)(AHEAD, 0.0)
    assert info["desired_speed"] == pytest.approx(4.0) and not brake
    assert steer == 0.0
    # delta = clip(4 - 0, 0, 0.25) = 0.25; 4.0*0.25 + 0.4*(0.25/30) + 0.8*0.25 = 1.2033 -> max_throttle
    assert throttle == 0.75


def test_a_right_turn_and_the_windowed_terms():
    ctl = WaypointController(MMFN_GAINS)
    wp = [[1.0, -1.0], [1.0, -1.0], [1.0, -1.0], [1.0, -1.0]]       # aim 45 deg to the right, desired 0
    steer, throttle, brake, info = ctl(wp, 3.0)
    assert info["angle"] == pytest.approx(0.5) and brake and throttle == 0.0
    assert steer == pytest.approx(1.0 * 0.5 + 0.65 * 0.5 / 30 + 0.2 * 0.5)
    steer2, *_ = ctl(wp, 3.0)                                     # second step: derivative 0, mean 2 * 0.5 / 30
    assert steer2 == pytest.approx(1.0 * 0.5 + 0.65 * 1.0 / 30)
    # speed PID: delta = clip(0 - 3, 0, 0.25) = 0 both steps


def test_slow_down_when_faster_than_brake_ratio():
    _, throttle, brake, info = WaypointController(TF_GAINS)(AHEAD, 4.5)     # 4.5 / 4.0 > 1.1
    assert brake and throttle == 0.0
    _, throttle, brake, _ = WaypointController(TF_GAINS)(AHEAD, 4.3)        # 4.3 / 4.0 < 1.1
    assert not brake and throttle == pytest.approx(0.0)                      # delta clipped at 0


def test_angle_zero_when_stopped_except_aim():
    left = [[-2.0, -2.0], [-2.0, -2.0], [0, 0], [0, 0]]
    s_mmfn, *_ = WaypointController(MMFN_GAINS)(left, 0.0)
    s_aim, _, _, info = WaypointController(AIM_GAINS)(left, 0.0)
    assert s_mmfn == 0.0
    assert info["angle"] == pytest.approx(-0.5) and s_aim == pytest.approx(1.25 * -0.5 + 0.75 * -0.5 / 40 + 0.3 * -0.5)


def test_brake_speed_threshold():
    tiny = [[0.0, -0.03], [0.0, -0.06], [0.0, -0.09], [0.0, -0.12]]          # desired 0.06 m/s
    assert WaypointController(MMFN_GAINS)(tiny, 0.0)[2]
    crawl = [[0.0, -0.1], [0.0, -0.2], [0.0, -0.3], [0.0, -0.4]]             # desired 0.2 m/s
    assert not WaypointController(MMFN_GAINS)(crawl, 0.0)[2]
    assert WaypointController(AIM_GAINS)(crawl, 0.0)[2]                      # AIM brakes below 0.4


def test_finish_control_rules():
    assert finish_control(0.1, 0.5, 0.04) == (0.1, 0.5, 0.0)       # brake < 0.05 -> 0
    assert finish_control(0.1, 0.5, 0.3) == (0.1, 0.5, 0.0)        # throttle > brake -> no brake
    assert finish_control(-0.2, 0.0, 1.0) == (-0.2, 0.0, 1.0)


def test_reset_empties_the_windows():
    ctl = WaypointController(MMFN_GAINS)
    first = ctl([[1.0, -1.0]] * 4, 3.0)[0]
    ctl([[1.0, -1.0]] * 4, 3.0)
    ctl.reset()
    assert ctl([[1.0, -1.0]] * 4, 3.0)[0] == first
    assert math.isfinite(first)
