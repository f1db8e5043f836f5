"""The walking controller's laws without a diagram (`drake_limit_walk.walking`, no Drake): the
state view, the input design standing and saturated, lift-off, the landing target's clearance
and touchdown. The closed loop is `tests/test_walking_controller.py`."""

import ast
import math
from pathlib import Path

import numpy as np
import pytest

from drake_limit_walk import walking
from drake_limit_walk.math.com_zmp import StepPhase
from drake_limit_walk.walking import (
    SoleGeometry,
    Stepping,
    SteppingOutput,
    SteppingState,
    WalkingControllerConfig,
    design,
    initial_state,
    stepping_vector,
    swing_foot,
)
from drake_limit_walk.walking.state import FOOT, SWING0

MASS, G, PERIOD = 5.5, 9.81, 0.005
# A rectangular sole 0.10 x 0.076 m whose centre is 1 cm ahead of the sole frame's origin.
OFFSETS = np.array([[0.06, 0.038, 0.0], [0.06, -0.038, 0.0], [-0.04, 0.038, 0.0], [-0.04, -0.038, 0.0]])
SOLES = SoleGeometry.from_corner_offsets([OFFSETS, OFFSETS])
FEET = np.array([[0.0, 0.042, 0.0, 0.0, 0.0, 0.0], [0.0, -0.042, 0.0, 0.0, 0.0, 0.0]])


def corners(feet=FEET):
    return np.vstack([OFFSETS + [f[0], f[1], 0.0] for f in feet])


def test_the_laws_import_no_drake():
    """Every module of `walking/` imports numpy, the standard library and the package's
    Drake-free modules only (checked on the source, since the package itself loads Drake)."""
    for path in Path(walking.__file__).parent.glob("*.py"):
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            names = [a.name for a in node.names] if isinstance(node, ast.Import) else (
                [node.module] if isinstance(node, ast.ImportFrom) and node.module else [])
            for name in names:
                assert not name.startswith(("pydrake", "drake_limit_walk.systems", "drake_limit_walk.experiments",
                                            "drake_limit_walk.robot")), (path.name, name)


def test_state_view_reads_and_writes_the_array_and_the_output_layout():
    x = initial_state(FEET, SOLES)
    # c between the sole centres (1 cm ahead of the sole frames)
    assert x.c_x == pytest.approx(0.01, abs=1e-15) and x.c_y == pytest.approx(0.0, abs=1e-15)
    array = x[:]
    x.steps, x.crossing = 3.0, 2.0
    x[FOOT[1]] = [1.0, 2.0, 3.0, 4.0]
    assert array[SteppingState.get_fields().index("steps")] == 3.0 and x.right_yaw == 4.0
    out = stepping_vector(array)
    assert len(out) == len(SteppingOutput) == 9
    assert out[SteppingOutput.steps] == 3.0 and out[SteppingOutput.c_x] == x.c_x
    assert out[SteppingOutput.crossing] == 2.0
    assert (swing_foot(+1), swing_foot(-1)) == (1, 0)


def test_design_standing_still_at_refz_holds_the_weight_over_c():
    """At rest at refz over c: f_z = m g exactly (eq. 3 with no error) and the ZMP at c, in S."""
    cfg = WalkingControllerConfig()
    x = initial_state(FEET, SOLES)
    p = np.array([x.c_x, x.c_y, 0.27])
    d = design(cfg, MASS, G, x[:], np.array([0.0, 0.0, 0.0, 0.27]), p, np.zeros(3), corners(), np.ones(8, bool))
    assert d.fz == pytest.approx(MASS * G, rel=1e-12)
    assert d.zeta == pytest.approx(math.sqrt(G / 0.27), rel=1e-12)
    np.testing.assert_allclose(d.zmp[:2], p[:2], atol=1e-12)
    assert not d.outside and not d.walking


def test_design_saturates_at_the_edge_of_s():
    """The COM 5 cm ahead of c, still: the standing law asks for a ZMP beyond the toes (x + q1 q2
    (x - c) = 0.11 m); it is projected onto S's front edge (x = 0.06 m) and flagged."""
    cfg = WalkingControllerConfig()
    x = initial_state(FEET, SOLES)
    p = np.array([x.c_x + 0.05, 0.0, 0.27])
    d = design(cfg, MASS, G, x[:], np.array([0.0, 0.0, 0.0, 0.27]), p, np.zeros(3), corners(), np.ones(8, bool))
    assert d.designed_zmp[0] == pytest.approx(0.11, abs=1e-12)
    assert d.zmp[0] == pytest.approx(0.06, abs=1e-12) and d.outside
    np.testing.assert_allclose(d.bounds, [-0.04, 0.06, -0.08, 0.08], atol=1e-12)


def test_the_lateral_oscillation_spans_the_sideward_stance_and_is_unchanged_at_vy_0():
    """Walking sideward the limit cycle takes d of the widened stance (`stance_width`: 0.08 +
    1.5 |vy| pi / omega), not foot_distance (the paper's constant d, ``sideward_oscillation_width:
    false``); at vy = 0 the stance is foot_distance and the two are equal to the bit. The COM
    2 cm left of c and still: the lateral law's ZMP y + q1 q2 dy + (q1 + q2) / zeta eta dv, with
    the morphing variable eta from d (the formula written out here)."""
    x = initial_state(FEET, SOLES)
    p = np.array([x.c_x, x.c_y + 0.02, 0.27])
    on, off = WalkingControllerConfig(), WalkingControllerConfig(sideward_oscillation_width=False)
    for vy in (0.0, 0.05):
        d_on, d_off = (design(cfg, MASS, G, x[:], np.array([0.0, vy, 0.0, 0.27]), p, np.zeros(3),
                              corners(), np.ones(8, bool)) for cfg in (on, off))
        if vy == 0.0:
            assert d_on.designed_zmp[1] == d_off.designed_zmp[1] and d_on.eta == d_off.eta
            continue
        zeta = d_on.zeta
        width = walking.input_design.stance_width(on, vy, zeta)
        assert width == pytest.approx(0.08 + 1.5 * vy * math.pi / zeta, rel=1e-12)  # q_y1 q_y2 = 1
        for d, dist in ((d_on, width), (d_off, on.foot_distance)):
            r2 = 0.02**2 + vy**2 / zeta**2
            eta = 1.0 - math.exp(1.0 - (2.0 / (dist / 2)) ** 2 * r2)
            assert d.eta == pytest.approx(eta, rel=1e-9)
            assert d.designed_zmp[1] == pytest.approx(x.c_y + 0.02 + 0.02 + 2.0 / zeta * eta * (-vy), abs=1e-12)
        # The wider cycle: the same state is inside its ring (eta < 0, the oscillator pumps), and
        # outside the narrow one's (eta > 0, it damps).
        assert d_on.eta < 0 < d_off.eta


def test_a_sole_on_its_toes_is_the_toe_line_for_corners_and_the_whole_sole_for_soles():
    """Both soles touch on their front corners only (a robot tilted forward), the COM still
    over c (x = 0.01 m): "corners" (the paper's reading) makes S the toe line x = 0.06 m, so the
    ZMP is projected 5 cm ahead of the COM, flagged; "soles" (ours) keeps the whole soles, so
    the ZMP stays under the COM, unflagged (exact to round-off: a projection onto a rectangle)."""
    x = initial_state(FEET, SOLES)
    p = np.array([x.c_x, 0.0, 0.27])
    toes = np.array([1, 1, 0, 0, 1, 1, 0, 0], bool)
    command = np.array([0.0, 0.0, 0.0, 0.27])
    on_corners = design(WalkingControllerConfig(support_region="corners"), MASS, G, x[:], command, p,
                        np.zeros(3), corners(), toes)
    on_soles = design(WalkingControllerConfig(support_region="soles"), MASS, G, x[:], command, p,
                      np.zeros(3), corners(), toes)
    assert on_corners.zmp[0] == pytest.approx(0.06, abs=1e-12) and on_corners.outside
    np.testing.assert_allclose(on_soles.zmp[:2], p[:2], atol=1e-12)
    assert not on_soles.outside
    np.testing.assert_allclose(on_soles.bounds, [-0.04, 0.06, -0.08, 0.08], atol=1e-12)
    with pytest.raises(ValueError, match="support_region='toes' must be one of corners, soles"):
        WalkingControllerConfig(support_region="toes").validate()


def _plan(stepping, t, x, phase_info, landing=None, command=(0.1, 0.0, 0.0, 0.3), measured=None):
    cfg = stepping.config
    p = np.array([x.c_x, x.c_y, 0.29])
    measured = corners() if measured is None else measured
    d = design(cfg, MASS, G, x[:], np.array(command), p, np.zeros(3), measured, np.ones(8, bool))
    plan = stepping.plan_from(t, x[:], d, stepping.targets(t, x[:]))
    plan.phase_info = phase_info
    plan.landing_estimate = landing
    return plan


def test_lift_off_when_the_phase_estimate_starts_and_the_support_foot_touches():
    cfg = WalkingControllerConfig()
    stepping = Stepping(cfg, PERIOD, SOLES)
    x = initial_state(FEET, SOLES)
    x.walking, x.t_switch = 1.0, 0.0
    contact = np.ones(8, bool)
    plan = _plan(stepping, 1.0, x, {+1: StepPhase(0.2, 0.8), -1: None})
    after = SteppingState(stepping.next_state(1.0, x[:], plan, contact))
    assert (after.swing, after.support, after.phase, after.t_switch) == (1.0, 1.0, 0.0, 1.0)
    np.testing.assert_array_equal(after[SWING0], [0.0, -0.042, 0.0])  # the right foot's start
    assert after.right_ramp_time == 1.0  # its weight ramps from lift-off
    contact[:4] = False  # the left (support) foot off the ground: no lift-off
    assert SteppingState(stepping.next_state(1.0, x[:], plan, contact)).swing == 0.0


def test_landing_target_keeps_the_separation_from_the_support_sole():
    """Left supports; a capture point that would land the right sole centre 2 cm from the left's
    lands it min_foot_separation (8 cm) to the right of it instead."""
    cfg = WalkingControllerConfig()
    stepping = Stepping(cfg, PERIOD, SOLES)
    x = initial_state(FEET, SOLES)
    x.support, x.swing = 1.0, 1.0
    c_H = np.array([0.01, 0.042 + 0.084 / 2 - 0.02])  # c so that the foot would land 2 cm from the left
    target = stepping.landing_target(x, 1, np.array([0.01, 0.0]), np.zeros(2), c_H, 5.0, 0.0, 0.0, 0.0,
                                     np.eye(2), 1.0)
    assert target[1] == pytest.approx(0.042 - cfg.min_foot_separation, abs=1e-12)
    assert target[2] == 0.0 and target[0] == pytest.approx(0.0, abs=1e-12)  # the capture point: the COM, still


def test_touchdown_at_phase_one_stores_the_foot_and_counts_the_step():
    cfg = WalkingControllerConfig(reanchor_time=0.0)
    stepping = Stepping(cfg, PERIOD, SOLES)
    x = initial_state(FEET, SOLES)
    x.walking, x.support, x.swing, x.phase, x.t_switch = 1.0, 1.0, 1.0, 0.99, 0.5
    x.target_x, x.target_y = 0.05, -0.042
    plan = _plan(stepping, 1.0, x, {+1: StepPhase(1.0, 0.0), -1: None}, landing=np.array([0.05, -0.042, 0.0]))
    after = SteppingState(stepping.next_state(1.0, x[:], plan, np.ones(8, bool)))
    assert (after.swing, after.support, after.steps, after.t_touchdown) == (0.0, 0.0, 1.0, 1.0)
    np.testing.assert_allclose(after[FOOT[1]], [0.05, -0.042, 0.0, 0.0], atol=1e-12)
    assert after.c_y == pytest.approx(0.0, abs=1e-12)  # re-centred between the feet


def _swinging_right(stepping, phase):
    """Left supports, the right foot swings at ``phase`` towards (0.05, -0.042), yaw 0."""
    x = initial_state(FEET, SOLES)
    x.walking, x.support, x.swing, x.phase, x.t_switch = 1.0, 1.0, 1.0, phase, 0.5
    x.target_x, x.target_y = 0.05, -0.042
    x.swing0_x, x.swing0_y = 0.0, -0.042
    return x


def _tick(stepping, x, swing_contact, swing_z=0.0, t=1.0, support_contact=(1, 1, 1, 1)):
    """One update with the left sole down (its contact flags ``support_contact``) and the
    right's 4 corners at height ``swing_z`` with the contact flags ``swing_contact``."""
    measured = corners()
    measured[4:, 2] = swing_z
    plan = _plan(stepping, t, x, {+1: StepPhase(1.0, 0.0), -1: None}, landing=np.array([0.05, -0.042, 0.0]),
                 measured=measured)
    contact = np.concatenate([np.asarray(support_contact, bool), np.asarray(swing_contact, bool)])
    return SteppingState(stepping.next_state(t, x[:], plan, contact)), plan


def test_an_early_contact_ends_the_swing_where_it_is_at_the_height_found():
    """Phase 0.7: the planned foot is 5.2 mm up (0.015 x (1 - cos 0.7 2 pi) / 2), more than the
    3 mm margin, but three of its corners touch at 0.4 mm (a floor higher than planned): the
    swing ends there, the foot stored at its planned x-y of this instant and the height found."""
    stepping = Stepping(WalkingControllerConfig(reanchor_time=0.0), PERIOD, SOLES)
    x = _swinging_right(stepping, 0.7)
    after, plan = _tick(stepping, x, [1, 1, 1, 0], swing_z=4e-4)
    planned = plan.feet[6:]
    assert planned[2] == pytest.approx(0.015 * (1 - math.cos(0.7 * 2 * math.pi)) / 2, abs=1e-12)
    assert (after.swing, after.steps) == (0.0, 1.0)
    np.testing.assert_allclose(after[FOOT[1]], [planned[0], planned[1], 4e-4, 0.0], atol=1e-12)
    assert after.touchdown_dz == pytest.approx(4e-4, abs=1e-12)
    # Two corners are not enough (touchdown_corners 3: a tilted sole's edge), and "clock"
    # ignores contact altogether.
    assert _tick(stepping, x, [1, 1, 0, 0], swing_z=4e-4)[0].swing == 1.0
    clock = Stepping(WalkingControllerConfig(reanchor_time=0.0, touchdown="clock"), PERIOD, SOLES)
    assert _tick(clock, _swinging_right(clock, 0.7), [1, 1, 1, 1], swing_z=4e-4)[0].swing == 1.0


def test_a_swing_that_carries_the_robot_lands_where_it_is():
    """The swing sole on its two toe corners, the support sole carrying nothing (as JVRC-1's
    force-flag walk above its reach at phase 0.98, docs/robots.md): the robot stands on the
    swing foot, so it lands now (``touchdown_unloaded_support``, ours), though two corners are
    fewer than touchdown_corners. At phase 0.9 the planned foot, 1.4 mm up, is on time (within
    the 3 mm margin): it is stored as the clock would store it, at the planned height, only
    sooner; at phase 0.7, 5.2 mm up, early: at the height found (0.4 mm). With a corner of the
    support down, with the option off, or before touchdown_min_phase, it swings on (one tick:
    the phase reaches 0.93)."""
    stepping = Stepping(WalkingControllerConfig(reanchor_time=0.0), PERIOD, SOLES)
    toes, none = [1, 1, 0, 0], (0, 0, 0, 0)
    after, plan = _tick(stepping, _swinging_right(stepping, 0.9), toes, swing_z=2e-4, support_contact=none)
    planned = plan.feet[6:]
    assert planned[2] == pytest.approx(0.015 * (1 - math.cos(0.9 * 2 * math.pi)) / 2, abs=1e-12)
    assert (after.swing, after.steps, after.touchdown_dz) == (0.0, 1.0, 0.0)
    np.testing.assert_allclose(after[FOOT[1]], [planned[0], planned[1], 0.0, 0.0], atol=1e-12)
    early, plan = _tick(stepping, _swinging_right(stepping, 0.7), toes, swing_z=4e-4, support_contact=none)
    assert early.swing == 0.0 and early.touchdown_dz == pytest.approx(4e-4, abs=1e-12)
    np.testing.assert_allclose(early[FOOT[1]], [plan.feet[6], plan.feet[7], 4e-4, 0.0], atol=1e-12)
    assert _tick(stepping, _swinging_right(stepping, 0.9), toes, swing_z=2e-4,
                 support_contact=(0, 0, 0, 1))[0].swing == 1.0
    assert _tick(stepping, _swinging_right(stepping, 0.4), toes, swing_z=2e-4, support_contact=none)[0].swing == 1.0
    off = Stepping(WalkingControllerConfig(reanchor_time=0.0, touchdown_unloaded_support=False), PERIOD, SOLES)
    assert _tick(off, _swinging_right(off, 0.9), toes, swing_z=2e-4, support_contact=none)[0].swing == 1.0


def test_on_time_the_foot_lands_as_planned():
    stepping = Stepping(WalkingControllerConfig(reanchor_time=0.0), PERIOD, SOLES)
    after, _ = _tick(stepping, _swinging_right(stepping, 0.999), [1, 1, 1, 1], swing_z=3e-4)
    assert after.swing == 0.0 and after.touchdown_dz == 0.0
    np.testing.assert_allclose(after[FOOT[1]], [0.05, -0.042, 0.0, 0.0], atol=1e-12)


def test_a_late_contact_searches_downward_until_a_corner_touches():
    """No corner of the swing sole touches at phase 1 (a floor lower than planned): the target
    goes down 0.5 mm a tick (0.1 m/s x 5 ms); 4 mm down the corners touch at -4 mm and the foot
    is stored there."""
    stepping = Stepping(WalkingControllerConfig(reanchor_time=0.0), PERIOD, SOLES)
    x = _swinging_right(stepping, 0.999)
    for k in range(1, 9):
        x, _ = _tick(stepping, x, [0, 0, 0, 0], swing_z=0.01)
        assert x.swing == 1.0 and x.phase == 1.0 and x.swing_depth == pytest.approx(5e-4 * k, abs=1e-12)
        assert stepping.targets(1.0, x[:]).feet[8] == pytest.approx(-5e-4 * k, abs=1e-12)
    after, _ = _tick(stepping, x, [0, 1, 0, 1], swing_z=-0.004)
    assert (after.swing, after.swing_depth) == (0.0, 0.0)
    np.testing.assert_allclose(after[FOOT[1]], [0.05, -0.042, -0.004, 0.0], atol=1e-12)
    assert after.touchdown_dz == pytest.approx(-0.004, abs=1e-12)


def test_with_no_contact_within_the_search_the_foot_lands_as_planned():
    """3 cm (60 ticks of 0.5 mm) without a contact: the search ends and the foot is stored at
    the planned height (there is no ground found to take)."""
    stepping = Stepping(WalkingControllerConfig(reanchor_time=0.0), PERIOD, SOLES)
    x = _swinging_right(stepping, 0.999)
    for _ in range(60):
        x, _ = _tick(stepping, x, [0, 0, 0, 0], swing_z=0.05)
        assert x.swing == 1.0
    assert x.swing_depth == pytest.approx(0.03, abs=1e-12)
    after, _ = _tick(stepping, x, [0, 0, 0, 0], swing_z=0.05)
    assert after.swing == 0.0 and after.right_z == 0.0 and after.touchdown_dz == 0.0


def test_the_horizontal_lead_puts_the_foot_over_its_target_before_it_lands():
    """swing_horizontal_lead 0.2: at phase 0.8 the foot is over its target, still up; without
    the lead it is 2.4 mm short of it (0.05 x (1 - f), f = 0.8 - sin(1.6 pi) / (2 pi))."""
    for lead, short in ((0.2, 0.0), (0.0, 0.05 * (1 - (0.8 - math.sin(1.6 * math.pi) / (2 * math.pi))))):
        stepping = Stepping(WalkingControllerConfig(swing_horizontal_lead=lead), PERIOD, SOLES)
        feet = stepping.targets(1.0, _swinging_right(stepping, 0.8)[:]).feet
        assert feet[6] == pytest.approx(0.05 - short, abs=1e-12) and feet[8] > 0.003


def test_after_an_early_touchdown_the_next_swing_leads():
    """early_touchdown_lead (ours, 0.1 by default): a swing whose last touchdown found the ground
    more than touchdown_early_margin (3 mm) above its plan ends its horizontal motion at phase
    0.9: over its target there; otherwise (on time, 0; or within the margin, 2 mm; or late,
    below the plan) it is 0.2 mm short at phase 0.9 (0.05 x (1 - f), f = 0.9 - sin(1.8 pi) / (2 pi))."""
    stepping = Stepping(WalkingControllerConfig(), PERIOD, SOLES)
    short = 0.05 * (1 - (0.9 - math.sin(1.8 * math.pi) / (2 * math.pi)))
    for dz, lead in ((0.01, True), (0.0, False), (0.002, False), (-0.01, False)):
        x = _swinging_right(stepping, 0.9)
        x.touchdown_dz = dz
        feet = stepping.targets(1.0, x[:]).feet
        assert feet[6] == pytest.approx(0.05 if lead else 0.05 - short, abs=1e-12)
    assert WalkingControllerConfig().early_touchdown_lead == 0.1
    with pytest.raises(ValueError, match=r"controller.early_touchdown_lead=0.5 must be in \[0, 0.5\)"):
        WalkingControllerConfig(early_touchdown_lead=0.5).validate()


def _standing(stepping, t, x, offset):
    """A standing plan (no velocity command, the laws' COM still at c) with the robot's capture
    point ``offset`` from c (heading frame [m]): its offset from the laws' COM's is the same."""
    cfg = stepping.config
    p = np.array([x.c_x, x.c_y, 0.29])
    d = design(cfg, MASS, G, x[:], np.array([0.0, 0.0, 0.0, 0.3]), p, np.zeros(3), corners(), np.ones(8, bool))
    offset = np.asarray(offset, float)
    return stepping.plan_from(t, x[:], d, stepping.targets(t, x[:]), offset, d.c_H + offset)


def test_a_standing_step_starts_beyond_the_threshold_with_the_unloaded_foot():
    """Standing (ours, ``standing_step_threshold`` 4 cm): the robot's capture point beyond the
    threshold from c along the heading lifts a foot at once (no oscillator); the one on the side
    it does not lean to (lateral offset >= 0: the right); a lateral offset alone, or one within
    the threshold, or the threshold 0 (the paper preset), lifts none."""
    cfg = WalkingControllerConfig()
    stepping = Stepping(cfg, PERIOD, SOLES)
    x = initial_state(FEET, SOLES)
    contact = np.ones(8, bool)
    for offset, support in (([0.041, 0.0], +1), ([-0.041, 0.001], +1), ([0.05, -0.001], -1),
                            ([0.039, 0.0], 0), ([0.0, 0.08], 0)):
        after = SteppingState(stepping.next_state(1.0, x[:], _standing(stepping, 1.0, x, offset), contact))
        assert (after.support, after.swing, after.standing_step) == ((support, 1.0, 1.0) if support else (0, 0, 0))
    off = Stepping(WalkingControllerConfig(standing_step_threshold=0.0), PERIOD, SOLES)
    assert SteppingState(off.next_state(1.0, x[:], _standing(off, 1.0, x, [0.2, 0.0]), contact)).swing == 0.0
    walking = x[:].copy()
    SteppingState(walking).walking = 1.0  # walking: the oscillator lifts the feet, not this
    plan = _plan(stepping, 1.0, SteppingState(walking), {+1: None, -1: None})
    plan.capture_point = plan.c_H + [0.2, 0.0]
    assert SteppingState(stepping.next_state(1.0, walking, plan, contact)).swing == 0.0


def test_a_standing_step_with_the_feet_apart_swings_the_foot_farther_from_the_capture_point():
    """Feet more than 1 cm apart along the heading (after a first step): a forward offset swings
    the foot behind, a backward one the foot ahead; and no step within ``standing_step_rest`` (1 s)
    of the last touchdown."""
    stepping = Stepping(WalkingControllerConfig(), PERIOD, SOLES)
    x = initial_state(FEET, SOLES)
    x.left_x = 0.06  # the left foot 6 cm ahead
    contact = np.ones(8, bool)
    forward = SteppingState(stepping.next_state(3.0, x[:], _standing(stepping, 3.0, x, [0.05, 0.01]), contact))
    backward = SteppingState(stepping.next_state(3.0, x[:], _standing(stepping, 3.0, x, [-0.05, 0.01]), contact))
    assert (forward.support, backward.support) == (+1.0, -1.0)  # +1: the left supports, the right swings
    x.t_touchdown = 2.5
    assert SteppingState(stepping.next_state(3.0, x[:], _standing(stepping, 3.0, x, [0.05, 0.0]), contact)).swing == 0
    assert SteppingState(stepping.next_state(3.51, x[:], _standing(stepping, 3.51, x, [0.05, 0.0]),
                                             contact)).swing == 1


def test_a_standing_step_runs_on_its_clock_and_lands_at_the_predicted_capture_point():
    """The phase advances by period / standing_step_time a tick (0.25 s: 50 ticks), whatever
    the oscillator says; the landing target along the heading is the robot's capture point xi
    predicted to touchdown with the ZMP at the support sole's front edge,
    zmp + (xi - zmp) e^(zeta t_rem); a far one stops at max_step_length; c follows the middle
    of the support sole and the landing target."""
    cfg = WalkingControllerConfig()
    stepping = Stepping(cfg, PERIOD, SOLES)
    x = SteppingState(stepping.next_state(1.0, initial_state(FEET, SOLES)[:],
                                          _standing(stepping, 1.0, initial_state(FEET, SOLES), [0.05, 0.0]),
                                          np.ones(8, bool)))
    assert x.phase == 0.0 and x.support == 1.0
    offset = [0.052, 0.0]  # xi = 0.062: 2 mm beyond the front edge (0.06)
    plan = _standing(stepping, 1.005, x, offset)
    plan.phase_info = {+1: StepPhase(0.9, 0.1), -1: None}  # an oscillator estimate, ignored
    after = SteppingState(stepping.next_state(1.005, x[:], plan, np.ones(8, bool)))
    assert after.phase == pytest.approx(PERIOD / cfg.standing_step_time, abs=1e-15)
    zeta = plan.zeta
    xi = plan.capture_point[0]
    assert xi == pytest.approx(plan.c_H[0] + offset[0], abs=1e-15)
    front = SOLES.center[0] + SOLES.half_length  # the left sole's front edge (its frame at x = 0)
    expected = front + (xi - front) * math.exp(zeta * (1 - x.phase) * cfg.standing_step_time)
    assert 0.065 < expected < SOLES.center[0] + cfg.max_step_length  # within the reach
    assert plan.landing_estimate[0] + SOLES.center[0] == pytest.approx(expected, abs=1e-12)
    near = _standing(stepping, 1.005, x, [0.0, 0.0])  # xi inside the sole: the capture point itself
    assert near.landing_estimate[0] + SOLES.center[0] == pytest.approx(near.capture_point[0], abs=1e-12)
    far = _standing(stepping, 1.005, x, [0.3, 0.0])
    assert far.landing_estimate[0] + SOLES.center[0] == pytest.approx(SOLES.center[0] + cfg.max_step_length,
                                                                      abs=1e-12)
    centre = 0.5 * ((after.left_x + SOLES.center[0]) + (after.target_x + SOLES.center[0]))
    assert after.c_x == pytest.approx(centre, abs=1e-12)


def test_bad_standing_step_settings_are_refused():
    for key, value, message in (("standing_step_threshold", -0.01, "must be >= 0"),
                                ("standing_step_time", 0.0, "must be positive"),
                                ("standing_step_rest", -1.0, "must be >= 0")):
        with pytest.raises(ValueError, match=f"controller.{key}={value!r} {message}"):
            WalkingControllerConfig(**{key: value}).validate()
