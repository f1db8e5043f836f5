"""WalkingController's stepping, checked on the closed loop with the ideal robot (3 s of
walk_forward): lift-off at the inner-edge crossing, the swing profile, touchdown at phase 1,
the contact-weight ramps, and the ZMP kept in S."""

import math

import numpy as np
import pytest

from drake_limit_walk.experiments.runner import run_scenario
from drake_limit_walk.experiments.scenario import load_scenario
from drake_limit_walk.robot.plant import MakeRobotPlant
from drake_limit_walk.systems.walking_controller import WalkingController
from drake_limit_walk.walking import SteppingState, ramp, swing_profile


@pytest.fixture(scope="module")
def walk():
    sc = load_scenario("walk_forward")
    sc.walking.robot = "ideal"
    sc.duration = 3.0
    return run_scenario(sc, progress=False)


def test_swing_profile_formula():
    """x(phi) = phi - sin(2 pi phi) / 2 pi, z(phi) = (1 - cos 2 pi phi) / 2."""
    for phi in (0.0, 0.1, 0.5, 0.9, 1.0):
        h, z = swing_profile(phi)
        assert h == pytest.approx(phi - math.sin(2 * math.pi * phi) / (2 * math.pi))
        assert z == pytest.approx((1 - math.cos(2 * math.pi * phi)) / 2)


def test_ramp_is_a_raised_cosine():
    assert ramp(1.0, 0.3, 0.0, 0.08) == 1.0
    assert ramp(1.0, 0.3, 0.04, 0.08) == pytest.approx(0.65)
    assert ramp(1.0, 0.3, 0.08, 0.08) == pytest.approx(0.3)
    assert ramp(1.0, 0.3, 0.01, 0.0) == pytest.approx(0.3, abs=1e-15)  # no ramp: at once


def test_swing_foot_height_follows_the_phase(walk):
    """During every swing the swing sole's target height is step_height (1 - cos 2 pi phi) / 2
    of the logged phase, and both soles are on the floor otherwise (to 1e-9 m: the swing runs
    from its lift-off height to the stance foot's, the standing posture's FK heights, ~1e-11 m)."""
    L = walk.logs
    feet = L["foot_targets"].reshape(-1, 2, 6)
    st = L["stepping_state"]
    h = load_scenario("walk_forward").walking.controller.step_height
    swinging = st[:, 1] > 0.5
    assert swinging.any()
    for k in np.flatnonzero(swinging):
        j = 0 if st[k, 0] == -1 else 1
        assert feet[k, j, 2] == pytest.approx(h * swing_profile(st[k, 2])[1], abs=1e-9)
        assert abs(feet[k, 1 - j, 2]) < 1e-9  # the initial soles come from FK (~1e-12)
    assert np.abs(feet[~swinging, :, 2]).max() < 1e-9


def test_lift_off_when_the_zmp_crosses_the_inner_edge(walk):
    """At each lift-off the designed ZMP is beyond the support sole's inner edge, on its side."""
    L = walk.logs
    st, zmp, feet = L["stepping_state"], L["designed_zmp"], L["foot_targets"].reshape(-1, 2, 6)
    lifts = [k for k in range(1, len(st)) if st[k, 1] > 0.5 and st[k - 1, 1] < 0.5]
    assert len(lifts) >= 4
    for k in lifts:
        side = st[k, 0]
        i = 0 if side == 1 else 1
        inner_edge = feet[k, i, 1] - side * 0.036  # sole half-width 36 mm
        assert side * (zmp[k - 1, 1] - inner_edge) > -1e-3


def test_phase_is_monotone_and_touchdown_at_phase_one(walk):
    st = walk.logs["stepping_state"]
    for k in range(1, len(st)):
        if st[k, 1] > 0.5 and st[k - 1, 1] > 0.5:
            assert st[k, 2] >= st[k - 1, 2] - 1e-12
        if st[k, 3] > st[k - 1, 3]:  # a touchdown
            assert st[k, 2] == 1.0


def test_contact_weights_ramp_between_stance_and_swing(walk):
    w = walk.logs["task_weights"][:, :2]
    assert w.max() == pytest.approx(1.0) and w.min() == pytest.approx(0.3)
    # The change per 5 ms tick is bounded by the raised cosine's slope (pi / 2 * 0.7 / 0.08 * dt).
    assert np.abs(np.diff(w, axis=0)).max() <= math.pi / 2 * 0.7 / 0.08 * 0.005 + 1e-9


def test_zmp_kept_in_support(walk):
    """The ZMP given to the integrator is inside S whenever the designed one was outside."""
    L = walk.logs
    b, z = L["support_bounds"], L["zmp"]
    inside = ((z[:, 0] >= b[:, 0] - 1e-9) & (z[:, 0] <= b[:, 1] + 1e-9)
              & (z[:, 1] >= b[:, 2] - 1e-9) & (z[:, 1] <= b[:, 3] + 1e-9))
    assert inside.all()
    assert L["zmp_outside_support"][:, 0].mean() < 0.05


FEET = np.array([[0.0, 0.042, 0.0, 0.0, 0.0, 0.0], [0.0, -0.042, 0.0, 0.0, 0.0, 0.0]])


def _controller_and_corners():
    """A controller standing on FEET, and the 8 sole corners of that stance (on the floor)."""
    dut = WalkingController(MakeRobotPlant(), mass=5.5, period=0.005,
                            initial_foot_poses=FEET.reshape(-1))
    corners = np.zeros((8, 3))
    for i in range(2):
        corners[4 * i : 4 * i + 4, :2] = dut.soles.corner_offsets[i][:, :2] + FEET[i, :2]
    return dut, corners


def test_the_iks_targets_need_only_the_time_and_the_stepping_state():
    """The foot poses, torso and contact weights (what the IK stage reads) come from the time
    and the stepping state alone: they evaluate with no input connected (the input design, which
    needs the inputs, is not computed), and equal the full plan's to the bit, mid-swing with a
    contact ramp running and a turned heading."""
    dut, corners = _controller_and_corners()
    context = dut.CreateDefaultContext()
    x = SteppingState(context.get_discrete_state_vector().CopyToVector())
    # The right foot swings (left supports), 40 % through, lifted off 30 ms ago.
    x.swing, x.support, x.phase, x.walking, x.heading = 1.0, 1.0, 0.4, 1.0, 0.1
    x.swing0_x, x.swing0_y, x.swing0_yaw = 0.0, -0.042, 0.0
    x.target_x, x.target_y, x.target_yaw = 0.05, -0.045, 0.1
    x.t_switch, x.right_ramp_weight, x.right_ramp_time = 0.97, 1.0, 0.97
    context.SetDiscreteState(x[:])
    context.SetTime(1.0)
    ports = ("desired_foot_poses", "desired_torso_rpy", "foot_contact_weights")
    out = {name: dut.GetOutputPort(name).Eval(context) for name in ports}
    with pytest.raises(RuntimeError, match="not connected|fix"):
        dut.GetOutputPort("zmp").Eval(context)  # the input design needs the inputs
    command, p = np.array([0.05, 0.0, 0.0, 0.29]), np.array([0.0, 0.0, 0.29])
    plan = dut.plan(1.0, x[:], command, p, np.zeros(3), corners, np.r_[np.ones(4), np.zeros(4)] > 0.5)
    assert np.array_equal(out["desired_foot_poses"], plan.feet)
    assert np.array_equal(out["desired_torso_rpy"], plan.torso)
    assert np.array_equal(out["foot_contact_weights"], plan.weights)
    # The swing foot is mid-profile and its weight mid-ramp (so the comparison covers both).
    h, z = swing_profile(0.4)
    assert plan.feet[6] == pytest.approx(0.05 * h) and plan.feet[8] == pytest.approx(0.015 * z)
    assert plan.weights[1] == pytest.approx(ramp(1.0, 0.3, 0.03, 0.08))
    assert 0.3 < plan.weights[1] < 1.0
    assert plan.torso[2] == 0.1


def test_each_port_computes_only_what_it_reads():
    """The input design's ports (what the integrator and the loggers read) leave the stepping
    estimates uncomputed, the targets' ports (what the IK stage reads) leave the design
    uncomputed; the state update computes the plan, which reuses the design already computed at
    the same instant (the cache entries' state, read from the context)."""
    dut, corners = _controller_and_corners()
    context = dut.CreateDefaultContext()
    for name, value in (("walking_command", [0.1, 0.0, 0.0, 0.29]),
                        ("actual_com_position", [0.0, 0.0, 0.29]), ("actual_com_velocity", np.zeros(3)),
                        ("sole_corner_positions", corners.reshape(-1)), ("sole_corner_contact", np.ones(8))):
        dut.GetInputPort(name).FixValue(context, value)
    design, targets, plan = dut.design_cache, dut.targets_cache, dut.plan_cache
    dut.GetOutputPort("desired_foot_poses").Eval(context)
    assert not targets.is_out_of_date(context)
    assert design.is_out_of_date(context) and plan.is_out_of_date(context)
    zmp = dut.GetOutputPort("zmp").Eval(context)
    assert not design.is_out_of_date(context) and plan.is_out_of_date(context)
    # The update's plan is built on that design (the very same ZMP array, not a recomputation).
    assert plan.Eval(context).zmp is design.Eval(context).zmp
    assert np.array_equal(plan.Eval(context).zmp, zmp)
