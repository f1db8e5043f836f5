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
    x.steps = 3.0
    x[FOOT[1]] = [1.0, 2.0, 3.0, 4.0]
    assert array[SteppingState.get_fields().index("steps")] == 3.0 and x.right_yaw == 4.0
    out = stepping_vector(array)
    assert len(out) == len(SteppingOutput) == 8
    assert out[SteppingOutput.steps] == 3.0 and out[SteppingOutput.c_x] == x.c_x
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


def _plan(stepping, t, x, phase_info, landing=None, command=(0.1, 0.0, 0.0, 0.3)):
    cfg = stepping.config
    p = np.array([x.c_x, x.c_y, 0.29])
    d = design(cfg, MASS, G, x[:], np.array(command), p, np.zeros(3), corners(), np.ones(8, bool))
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
