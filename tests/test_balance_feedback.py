"""The measured COM in the walking controller's laws (ours, `walking.balance`): the law without
a diagram, the block on fixed inputs, and the designed ZMP and the landing target responding to
a measured COM offset."""

import numpy as np
import pytest
from pydrake.systems.analysis import Simulator

from drake_limit_walk.experiments.scenario import ScenarioError, load_scenario
from drake_limit_walk.systems.balance_feedback import BalanceFeedback
from drake_limit_walk.walking import SoleGeometry, Stepping, WalkingControllerConfig, design, initial_state
from drake_limit_walk.walking.balance import (
    BalanceFeedbackConfig,
    balance_com,
    capture_point_offset,
    next_slow_deviation,
)

P_IK, V_IK = np.array([0.01, 0.0, 0.29]), np.array([0.1, 0.0, 0.0])


def test_the_law_passes_a_fast_deviation_and_removes_a_slow_one():
    cfg = BalanceFeedbackConfig(enabled=True, position_gain=1.0, velocity_gain=0.5)
    offset = np.array([0.004, -0.002, -0.003])  # the servo's static error: slow, already tracked
    p, v = balance_com(cfg, offset, P_IK, V_IK, P_IK + offset, V_IK + [0.2, 0.0, 0.1])
    np.testing.assert_allclose(p, P_IK, atol=1e-15)  # the slow part is gone
    np.testing.assert_allclose(v, V_IK + [0.1, 0.0, 0.0], atol=1e-15)  # half the velocity deviation, not z
    push = np.array([0.005, 0.0, 0.0])  # a push: all fast
    p, _ = balance_com(cfg, offset, P_IK, V_IK, P_IK + offset + push, V_IK)
    np.testing.assert_allclose(p, P_IK + push, atol=1e-15)
    # The slow part follows a constant deviation first order: after n ticks, 1 - (1 - dt/tau)^n of it.
    d_slow = np.zeros(3)
    for _ in range(100):
        d_slow = next_slow_deviation(d_slow, push, 0.005, 0.5)
    np.testing.assert_allclose(d_slow, push * (1 - (1 - 0.01) ** 100), rtol=1e-12)


def test_the_block_starts_on_the_ik_com_and_shows_a_push_at_once():
    """Fixed inputs: at initialization the measured offset is taken as the slow part (the output
    is the IK's COM); a 5 mm step of the measured COM shows in full at once and decays with tau
    (after tau, 101 updates: 0.99^101 = 0.362 of it, the discrete first order)."""
    dut = BalanceFeedback(BalanceFeedbackConfig(enabled=True), period=0.005)
    context = dut.CreateDefaultContext()
    static = np.array([0.003, 0.001, -0.002])
    for name, value in (("achieved_com_position", P_IK), ("achieved_com_velocity", V_IK),
                        ("measured_com_position", P_IK + static), ("measured_com_velocity", V_IK)):
        dut.GetInputPort(name).FixValue(context, value)
    simulator = Simulator(dut, context)
    simulator.Initialize()
    np.testing.assert_allclose(dut.GetOutputPort("balance_com_position").Eval(context), P_IK, atol=1e-15)
    dut.GetInputPort("measured_com_position").FixValue(context, P_IK + static + [0.005, 0.0, 0.0])
    np.testing.assert_allclose(dut.GetOutputPort("balance_com_position").Eval(context), P_IK + [0.005, 0, 0],
                               atol=1e-15)
    simulator.AdvanceTo(0.5 + 1e-9)  # 101 updates after the step: t = 0, 0.005, ..., 0.5
    shown = dut.GetOutputPort("balance_com_position").Eval(context)[0] - P_IK[0]
    assert shown == pytest.approx(0.005 * 0.99 ** 101, rel=1e-9)


def test_the_designed_zmp_and_the_landing_target_respond_to_a_measured_offset():
    """Standing over c, a 1 cm forward offset of the COM the laws read moves the designed ZMP by
    (1 + q1 q2) x 1 cm = 2 cm (eq. 4, standing gains 1); swinging, a 0.1 m/s forward velocity
    moves the capture point, so the landing target, by v (t_rem + 1 / zeta)."""
    offsets = np.array([[0.06, 0.038, 0.0], [0.06, -0.038, 0.0], [-0.04, 0.038, 0.0], [-0.04, -0.038, 0.0]])
    soles = SoleGeometry.from_corner_offsets([offsets, offsets])
    feet = np.array([[0.0, 0.042, 0.0, 0.0, 0.0, 0.0], [0.0, -0.042, 0.0, 0.0, 0.0, 0.0]])
    corners = np.vstack([offsets + [f[0], f[1], 0.0] for f in feet])
    cfg = WalkingControllerConfig()
    x = initial_state(feet, soles)
    p0 = np.array([x.c_x, 0.0, 0.27])
    command = np.array([0.0, 0.0, 0.0, 0.27])
    base = design(cfg, 5.5, 9.81, x[:], command, p0, np.zeros(3), corners, np.ones(8, bool))
    moved = design(cfg, 5.5, 9.81, x[:], command, p0 + [0.01, 0, 0], np.zeros(3), corners, np.ones(8, bool))
    assert moved.designed_zmp[0] - base.designed_zmp[0] == pytest.approx(0.02, abs=1e-12)
    stepping = Stepping(cfg, 0.005, soles)
    x.support, x.swing = 1.0, 1.0
    args = (np.array([0.01, 0.0]), np.zeros(2), np.array([0.01, 0.0]), 5.0, 0.2, 0.0, 0.0, np.eye(2), 1.0)
    still = stepping.landing_target(x, 1, *args)
    pushed = stepping.landing_target(x, 1, args[0], np.array([0.1, 0.0]), *args[2:])
    assert pushed[0] - still[0] == pytest.approx(0.1 * (0.2 + 1 / 5.0), abs=1e-12)


def test_balance_needs_the_ik_com_as_the_actual_one():
    with pytest.raises(ScenarioError, match=r"walking.balance.enabled needs walking.actual_com='ik'"):
        load_scenario("walk_forward", ["walking.balance.enabled=true", "walking.actual_com=measured"])
    with pytest.raises(ScenarioError, match=r"balance.time_constant=0.0 must be a positive time"):
        load_scenario("walk_forward", ["walking.balance.time_constant=0"])


def test_the_recovery_step_lands_at_the_measured_capture_point_within_the_landing_bounds():
    """The recovery step (ours): the capture-point offset is (p_bal - p) + (v_bal - v) / zeta in
    the heading frame; the landing moves by gain x what of it exceeds the dead band (1 cm), and
    the usual bounds still hold:
    a lateral offset towards the support foot stops at min_foot_separation (no crossing), a
    sagittal one at max_step_length (the reach)."""
    R = np.array([[0.0, -1.0], [1.0, 0.0]])  # heading 90 deg: world y is heading x
    offset = capture_point_offset([0.0, 0.02, 0.3], [-0.1, 0.0, 0.0], np.zeros(3), np.zeros(3), 5.0, R)
    np.testing.assert_allclose(offset, [0.02, 0.02], atol=1e-15)  # x_H = 0.02; y_H = -(-0.1 / 5)
    offsets = np.array([[0.06, 0.038, 0.0], [0.06, -0.038, 0.0], [-0.04, 0.038, 0.0], [-0.04, -0.038, 0.0]])
    soles = SoleGeometry.from_corner_offsets([offsets, offsets])
    feet = np.array([[0.0, 0.042, 0.0, 0.0, 0.0, 0.0], [0.0, -0.042, 0.0, 0.0, 0.0, 0.0]])
    cfg = WalkingControllerConfig(recovery_step_sagittal_gain=0.5, recovery_step_lateral_gain=1.0)
    stepping = Stepping(cfg, 0.005, soles)
    x = initial_state(feet, soles)
    x.support, x.swing = 1.0, 1.0  # left support: the right foot swings
    args = (np.array([0.01, 0.0]), np.zeros(2), np.array([0.01, 0.0]), 5.0, 0.2, 0.0, 0.0, np.eye(2), 1.0)
    still = stepping.landing_target(x, 1, *args)
    np.testing.assert_array_equal(stepping.landing_target(x, 1, *args, None), still)
    np.testing.assert_array_equal(stepping.landing_target(x, 1, *args, np.array([0.0099, -0.0099])), still)
    out = stepping.landing_target(x, 1, *args, np.array([0.02, -0.03]))  # pushed right: step out
    assert out[0] - still[0] == pytest.approx(0.5 * (0.02 - 0.01), abs=1e-12)
    assert out[1] - still[1] == pytest.approx(-(0.03 - 0.01), abs=1e-12)
    sup_y = x.left_y + soles.center[1]
    inward = stepping.landing_target(x, 1, *args, np.array([0.0, 0.2]))  # pushed left: no crossing
    assert sup_y - (inward[1] + soles.center[1]) == pytest.approx(cfg.min_foot_separation, abs=1e-12)
    far = stepping.landing_target(x, 1, *args, np.array([1.0, 0.0]))  # a huge offset: the reach
    assert far[0] + soles.center[0] - (x.left_x + soles.center[0]) == pytest.approx(cfg.max_step_length, abs=1e-12)


def test_a_negative_recovery_gain_is_refused():
    with pytest.raises(ScenarioError, match=r"recovery_step_sagittal_gain=-0.1 must be >= 0"):
        load_scenario("walk_forward", ["walking.controller.recovery_step_sagittal_gain=-0.1"])


@pytest.mark.slow
def test_with_the_balance_feedback_a_push_shows_in_the_designed_zmp_within_one_tick():
    """walk_forward at refz 0.30, pushed left 10 N x 0.1 s at 4.2 s, against the same run
    unpushed (the designed ZMP's largest difference, per logged tick of 5 ms). With the balance
    feedback (the laws read the measured COM's fast deviation; gains 1 / 0.3) the first tick after
    the push moves it (measured 2.0 mm at 4.205 s, 13.1 mm at 4.25 s; 0.36 mm already at the 4.2 s
    tick, which reads the robot 1 ms into the push); with the defaults the laws read the IK's COM
    and it moves only as the IK's COM does (measured at most 0.71 mm until 4.3 s; the landing sees
    the push instead, `tests/test_recovery_step.py`). 1 mm: between the two."""
    from drake_limit_walk.experiments.runner import run_scenario

    base = ["duration=4.3", "record.replay=false", "walking.schedule[0].refz=0.30"]
    push = ["disturbances=[{start: 4.2, duration: 0.1, magnitude: 10.0, direction_deg: 90.0, frame: heading}]"]
    feedback = ["walking.balance.enabled=true", "walking.balance.velocity_gain=0.3"]
    for extra, first_tick in (([], False), (feedback, True)):
        still = run_scenario(load_scenario("walk_forward", base + extra), progress=False).logs
        pushed = run_scenario(load_scenario("walk_forward", base + extra + push), progress=False).logs
        t = still["t"]
        np.testing.assert_array_equal(t, pushed["t"])
        moved = np.abs(still["designed_zmp"] - pushed["designed_zmp"]).max(axis=1)
        # The same run until the push. (The tick at 4.2 s reads the robot after the plant's step
        # at 4.2 s, which the push already acts in: 1e-7 m there.)
        assert moved[t < 4.2].max() == 0.0
        k = int(np.searchsorted(t, 4.205 - 1e-9))  # the first tick after the push's start
        if first_tick:
            assert moved[k] > 1e-3
        else:
            assert moved[t >= 4.2].max() < 1e-3
