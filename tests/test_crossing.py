"""The told crossing (ours, ``terrain_crossing``; docs/terrain.md), its dynamic form
(``terrain_crossing_mode: dynamic``): which swings are crossings, the lateral law that holds the
COM while one swings and in the double support after it, when that double support ends, and the
told step down at refz 0.25 that it walks (physics)."""

import types

import numpy as np
import pytest
from conftest import SOLES, crossing_swing

from drake_limit_walk.experiments.runner import run_scenario
from drake_limit_walk.experiments.scenario import load_scenario
from drake_limit_walk.walking.config import WalkingControllerConfig
from drake_limit_walk.walking.input_design import design
from drake_limit_walk.walking.state import FOOT, SteppingState
from drake_limit_walk.walking.stepping import CROSSING_DOUBLE_SUPPORT, CROSSING_HOLD, Stepping

PERIOD = 0.005
# The dynamic crossing (``terrain_crossing_mode: dynamic``; the static one: test_static_crossing.py).
DYNAMIC = WalkingControllerConfig(terrain_crossing_mode="dynamic")


def _plan(landing_x: float, shift: float, **kw):
    return types.SimpleNamespace(landing_estimate=np.array([landing_x, -0.042, 0.0]), foothold_shift=shift,
                                 R=np.eye(2), **kw)


def test_a_crossing_is_a_step_beyond_max_step_length_onto_a_foothold_the_terrain_moved():
    """Only a step that the told foothold moved forward (more than terrain_crossing_shift) and
    that is longer than max_step_length (0.10 m) is a crossing: the step over a 2 cm edge from a
    sole at the edge (0.13 m, moved 4 cm) is; the same step not moved by the terrain (a capture
    point that far) is not, nor a moved step within reach (the snap to an edge). A crossing's
    phase rate moves the foot at terrain_crossing_speed on average over the horizontal part of
    its swing (1 - terrain_swing_lead), and the COM is held midway (CROSSING_HOLD) between the
    support sole's centre and its inner edge."""
    cfg = DYNAMIC
    stepping = Stepping(cfg, PERIOD, SOLES, terrain=object())
    for landing_x, shift, crossing in ((0.419, 0.04, True), (0.419, 0.0, False), (0.359, 0.04, False)):
        x = crossing_swing()
        stepping._start_crossing(x, _plan(landing_x, shift), support=+1)
        assert bool(x.crossing == 1.0) is crossing
    x = crossing_swing()
    stepping._start_crossing(x, _plan(0.419, 0.04), support=+1)
    travel = 0.419 - 0.221
    assert x.crossing_rate == pytest.approx(PERIOD * 0.25 * (1 - 0.3) / travel, rel=1e-12)
    centre_y = 0.042 + SOLES.center[1]
    assert x.hold_y == pytest.approx(centre_y - CROSSING_HOLD * SOLES.half_width, abs=1e-12)
    assert x.hold_x == pytest.approx(0.289 + SOLES.center[0], abs=1e-12)


def test_the_double_support_after_a_crossing_ends_with_the_capture_point_over_the_new_sole():
    """After the crossing (the left supported, the right landed at x = 0.419 m at t = 5 s) the
    double support lasts while the capture point x + x'/zeta is behind the new sole's centre,
    and ends past it with the start-up kick mirrored (-1: the trailing left foot lifts first);
    CROSSING_DOUBLE_SUPPORT after the touchdown it ends wherever the capture point is (the legs'
    reach can stop it short), and a stopped walk ends it too."""
    stepping = Stepping(DYNAMIC, PERIOD, SOLES, terrain=object())
    centre = 0.419 + SOLES.center[0]

    def after(t: float, com_x: float, walking: bool = True) -> SteppingState:
        x = crossing_swing()
        x[FOOT[1]] = [0.419, -0.042, -0.02, 0.0]
        x.crossing, x.crossing_block, x.swing, x.t_touchdown = 2.0, 1.0, 0.0, 5.0
        plan = types.SimpleNamespace(R=np.eye(2), p_H=np.array([com_x, 0.0]), v_H=np.array([0.06, 0.0]),
                                     zeta=6.0, walking=walking)  # the capture point 1 cm ahead of the COM
        stepping._end_crossing(t, x, plan)
        return x

    held = after(5.5, centre - 0.02)
    assert held.crossing == 2.0 and held.kick == 0.0
    ended = after(5.5, centre - 0.005)
    assert ended.crossing == 0.0 and ended.kick == -1.0
    assert after(5.0 + CROSSING_DOUBLE_SUPPORT - PERIOD, centre - 0.05).crossing == 2.0
    assert after(5.0 + CROSSING_DOUBLE_SUPPORT, centre - 0.05).crossing == 0.0
    assert after(5.5, centre - 0.05, walking=False).crossing == 0.0


def test_the_lateral_law_holds_the_com_at_rest_during_a_crossing():
    """The lateral ZMP of a crossing is the regulator to its hold point (rho = 0): a COM at rest
    over the hold point gets its ZMP there (to 1e-12 m), and one moving at 0.1 m/s is braked
    (the ZMP ahead of it in its motion); in the double support after it, the hold point is c.
    Without a crossing the oscillator moves the ZMP off the same resting COM."""
    cfg = DYNAMIC
    corners = np.array([[px, py, 0.0] for py in (0.078, 0.006, -0.006, -0.078) for px in (0.0564, -0.0426)])
    contact = np.ones(8)
    command = np.array([0.1, 0.0, 0.0, 0.25])

    def lateral(crossing: float, y: float, vy: float, c_y: float = 0.0) -> float:
        x = crossing_swing()
        x.crossing, x.hold_x, x.hold_y, x.c_y = crossing, 0.29, 0.024, c_y
        d = design(cfg, 5.5, 9.81, x[:], command, np.array([0.29, y, 0.25]), np.array([0.1, vy, 0.0]),
                   corners, contact)
        return float(d.designed_H[1])

    assert lateral(1.0, 0.024, 0.0) == pytest.approx(0.024, abs=1e-12)
    assert lateral(1.0, 0.024, 0.1) > 0.024 + 0.005
    assert lateral(2.0, 0.01, 0.0, c_y=0.01) == pytest.approx(0.01, abs=1e-12)
    assert abs(lateral(0.0, 0.024, 0.0) - 0.024) > 1e-3


def test_told_the_crossing_walks_the_step_down_at_refz_025():
    """Physics: walk_step_down told the terrain at refz 0.25 m (knees bent, the 0.13 m crossing
    step within reach), 7 s. With the crossing it walks past the edge: no fall, the crossing
    sole on the lower floor beyond the edge, forward within 15 % of the command over the
    metrics' window. Without it (terrain_crossing: false, the oscillation timing the long step)
    it falls within the 7 s (at 4.34 s: docs/terrain.md)."""
    sets = ["terrain.known=true", "duration=7", "walking.schedule=[{start: 0.0, vx: 0.1, refz: 0.25}]",
            "walking.controller.terrain_crossing_mode=dynamic"]
    walked = run_scenario(load_scenario("walk_step_down", sets), replay=False, progress=False)
    assert not walked.metrics["fell"]
    assert walked.metrics["forward_tracking_ratio"] == pytest.approx(1.0, abs=0.15)
    feet = walked.logs["foot_targets"][-1].reshape(2, 6)
    assert feet[:, 0].max() > 0.35 + 0.05 and feet[:, 2].min() == pytest.approx(-0.02, abs=1e-9)
    fell = run_scenario(load_scenario("walk_step_down", sets + ["walking.controller.terrain_crossing=false"]),
                        replay=False, progress=False)
    assert fell.metrics["fell"]
