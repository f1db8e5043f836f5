"""Metrics in the robot's heading frame, on synthetic trajectories."""

import numpy as np
import pytest

from drake_limit_walk.experiments.metrics import (
    STRETCHED_KNEE,
    heading_frame_velocities,
    level_stretched_knee_fractions,
    stride_window,
    tracking_metrics,
)


def test_a_circle_walked_at_constant_speed_is_forward_in_the_heading_frame():
    # 0.05 m/s around a circle at 0.2 rad/s (walk_turn's command), 10 s sampled at 5 ms: the
    # world-frame mean velocity over the last 6 s is far from the speed; the heading frame's is it.
    t = np.arange(0.0, 10.0 + 1e-9, 0.005)
    speed, rate = 0.05, 0.2
    yaw = rate * t
    r = speed / rate
    com = np.stack([r * np.sin(yaw), r * (1 - np.cos(yaw)), np.full_like(t, 0.29)], axis=1)
    k0 = int(np.searchsorted(t, 4.0))
    world = (com[-1, :2] - com[k0, :2]) / (t[-1] - t[k0])
    forward, sideward = heading_frame_velocities(t, com, yaw, k0)
    assert abs(world[0] - speed) > 0.02  # the world-frame mean misses the speed by > 40 %
    # Midpoint rotation of 5 ms chords on a 0.25 m circle: error O((rate*dt)^2) ~ 1e-6 relative.
    assert forward == pytest.approx(speed, rel=1e-5)
    assert sideward == pytest.approx(0.0, abs=1e-7)


def test_a_sideward_walk_while_facing_backward_is_sideward():
    # Facing -x (yaw = pi), the robot's left is world -y: moving along -y is walking sideward left.
    t = np.linspace(0.0, 2.0, 401)
    yaw = np.full_like(t, np.pi)
    com = np.stack([np.zeros_like(t), -0.03 * t, np.zeros_like(t)], axis=1)
    forward, sideward = heading_frame_velocities(t, com, yaw, 0)
    assert forward == pytest.approx(0.0, abs=1e-12)
    assert sideward == pytest.approx(0.03, rel=1e-9)  # heading-frame left of a robot facing -x is -y


def test_tracking_ratios_per_axis_and_none_without_a_command():
    command = np.tile([0.1, 0.0, 0.2, 0.3], (100, 1))
    m = tracking_metrics(command, (0.09, 0.004, 0.1))
    assert m["forward_tracking_ratio"] == pytest.approx(0.9)
    assert m["yaw_tracking_ratio"] == pytest.approx(0.5)
    assert m["sideward_tracking_ratio"] is None  # no sideward command: no ratio, not inf
    assert m["commanded_forward_velocity_mps"] == pytest.approx(0.1)


def test_whole_strides_take_the_sway_out_of_the_mean_velocity():
    """A sideward walk at 0.04 m/s with a +-2 cm sway of period 1.1 s (one stride = two steps):
    the mean from the window's endpoints is off by up to 2 x 0.02 / 6 s = 6.7e-3 m/s (17 %); over
    whole strides (first touchdown to the last touchdown of the same foot) it is the drift to
    rounding, because the sway has the same phase at both ends."""
    t = np.arange(0.0, 10.0, 0.005)
    period = 1.1
    y = 0.04 * t + 0.02 * np.sin(2 * np.pi * t / period + 0.3)
    steps = np.floor(2 * t / period + 0.2)  # a touchdown every half period
    stepping = np.zeros((len(t), 8))
    stepping[:, 3] = steps
    k0 = int(np.searchsorted(t, 4.0))
    ka, kb = stride_window(stepping, k0, len(t))
    assert t[ka] >= 4.0 and (steps[kb] - steps[ka]) % 2 == 0 and steps[kb] - steps[ka] >= 2
    assert (y[kb] - y[ka]) / (t[kb] - t[ka]) == pytest.approx(0.04, abs=2e-4)  # phase at 5 ms
    assert abs((y[-1] - y[k0]) / (t[-1] - t[k0]) - 0.04) > 1e-3  # the endpoints are off
    # Fewer than three touchdowns in the window (standing): the whole window.
    assert stride_window(np.zeros((len(t), 8)), k0, len(t)) == (k0, len(t) - 1)
    assert stride_window(None, k0, len(t)) == (k0, len(t) - 1)


def test_the_centre_of_pressure_from_the_corner_forces_and_its_margin():
    """Two soles 0.10 x 0.06 m, left at y = +0.042, right at -0.042 (mighty's 0.084 m apart).
    Equal load on the four left corners: the CoP is the left sole's centre, 0.03 m inside (the
    right foot unloaded, so the polygon is the left sole alone). Only the two front corners of
    the left sole loaded: the CoP sits on the toe edge, margin 0 (a sole pivoting). Both feet
    flat with equal loads: the CoP midway between them, in the hull of both soles (x 0..0.1,
    y -0.072..0.072), 0.05 m from its toe and heel edges. No load: NaN. (1e-15: rounding.)"""
    from drake_limit_walk.experiments.metrics import centre_of_pressure

    def sole(yc):  # fl, fr, bl, br
        return [[0.1, yc + 0.03, 0], [0.1, yc - 0.03, 0], [0.0, yc + 0.03, 0], [0.0, yc - 0.03, 0]]
    corners = np.array([sole(0.042) + sole(-0.042)] * 4)
    forces = np.array([[10, 10, 10, 10, 0, 0, 0, 0], [20, 20, 0, 0, 0, 0, 0, 0],
                       [5, 5, 5, 5, 5, 5, 5, 5], [0] * 8], float)
    cop, margin = centre_of_pressure(corners, forces)
    np.testing.assert_allclose(cop[0], [0.05, 0.042], atol=1e-15)
    assert margin[0] == pytest.approx(0.03, abs=1e-15)
    np.testing.assert_allclose(cop[1], [0.1, 0.042], atol=1e-15)
    assert margin[1] == pytest.approx(0.0, abs=1e-15)
    np.testing.assert_allclose(cop[2], [0.05, 0.0], atol=1e-15)
    assert margin[2] == pytest.approx(0.05, abs=1e-15)
    assert np.isnan(cop[3]).all() and np.isnan(margin[3])


def test_level_knees_leave_out_the_ticks_with_the_feet_on_two_levels():
    """Synthetic: both feet on z = 0 (ticks 0-3), the left foot steps down 2 cm (its stance from
    tick 4, the right foot still above: left out), then the right foot joins it (ticks 6-9). The
    knees are stretched but for one stance tick on each level and the crossing's."""
    n = 10
    stance = np.ones((n, 2), bool)
    stance[2:4, 0] = False  # the left foot swings
    stance[4:6, 1] = False  # the right foot swings
    heights = np.zeros((n, 8))
    heights[4:, :4] = -0.0203  # (the corner spheres sink ~0.3 mm)
    heights[6:, 4:] = -0.0198
    bends = np.zeros((n, 2))
    bends[0, 0] = bends[7, 1] = bends[4, 0] = 2 * STRETCHED_KNEE
    levels = level_stretched_knee_fractions(stance, heights, bends)
    assert list(levels) == pytest.approx([-0.02, 0.0])
    assert levels[-0.02] == (8, pytest.approx(7 / 8))  # ticks 6-9, both feet
    assert levels[0.0] == (6, pytest.approx(5 / 6))  # ticks 0-1 both feet, 2-3 the right foot
    skip = np.zeros(n, bool)
    skip[1:4] = True  # (e.g. a crossing under way)
    assert level_stretched_knee_fractions(stance, heights, bends, skip)[0.0] == (2, pytest.approx(1 / 2))
