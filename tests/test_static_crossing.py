"""The static crossing (ours, ``terrain_crossing_mode: static``; docs/terrain.md): the legs'
geometry it reads from the model, the COM height a step allows, the laws that hold the COM at
rest and low, when its swing may travel, the transfer to the new sole and the trailing foot's
swing, and the told steps at refz 0.30 (stretched knees) that it walks (physics)."""

import math
import types

import numpy as np
import pytest
from conftest import SOLES, crossing_swing

from drake_limit_walk.experiments.metrics import corner_contact_flags, level_stretched_knee_fractions, stance_flags
from drake_limit_walk.experiments.runner import run_scenario
from drake_limit_walk.experiments.scenario import load_scenario
from drake_limit_walk.robot.plant import MakeRobotPlant
from drake_limit_walk.systems.walking_controller import leg_geometry
from drake_limit_walk.walking.config import WalkingControllerConfig
from drake_limit_walk.walking.input_design import design
from drake_limit_walk.walking.legs import LegGeometry, crossing_com_height
from drake_limit_walk.walking.state import FOOT, SteppingOutput
from drake_limit_walk.walking.stepping import (
    CROSSING_DOUBLE_SUPPORT,
    CROSSING_GATE,
    CROSSING_HOLD,
    CROSSING_MIN_WAIT,
    CROSSING_TRANSFER_TIME,
    Stepping,
)

LEGS = LegGeometry(length=0.25, ankle_height=0.05, com_above_hip=-0.02)
PERIOD = 0.005
STATIC = WalkingControllerConfig(terrain_crossing_mode="static")  # (the default)


def test_the_legs_geometry_from_mightys_model():
    """mighty's legs, read from its model at the zero posture: the straight hip-to-ankle length
    is its thigh (0.1425 m, the hip pitch axis to the knee, 2 cm outward) plus its shank
    (0.113 m), the ankle axis 5.77 cm above the sole, the COM 1.88 cm below the hip axes (the
    model's numbers to 0.1 mm)."""
    legs = leg_geometry(MakeRobotPlant())
    assert legs.length == pytest.approx(0.2556, abs=1e-4)
    assert legs.ankle_height == pytest.approx(0.0577, abs=1e-4)
    assert legs.com_above_hip == pytest.approx(-0.0188, abs=1e-4)


def test_the_com_height_a_step_allows_is_the_lower_foots_reach():
    """With the COM over one foot, the other at s along the ground is reached while the hips are
    at most sqrt(L^2 - s^2) above its ankle: a foot beside (s = 0) allows the straight leg's
    height, 0.15 m away 0.2 m of leg (a 3-4-5 triangle); a step down lowers it by the step, a
    step up does not raise it (the trailing foot on the lower floor is then the one at s)."""
    flat = 0.0 + 0.05 + 0.25 - 0.02
    assert crossing_com_height(LEGS, 0.0, 0.0, 0.0) == pytest.approx(flat, abs=1e-12)
    assert crossing_com_height(LEGS, 0.0, 0.0, 0.15) == pytest.approx(0.05 + 0.20 - 0.02, abs=1e-12)
    assert crossing_com_height(LEGS, 0.0, -0.02, 0.15) == pytest.approx(0.05 + 0.20 - 0.02 - 0.02, abs=1e-12)
    assert crossing_com_height(LEGS, 0.0, 0.02, 0.15) == crossing_com_height(LEGS, 0.0, 0.0, 0.15)
    assert crossing_com_height(LEGS, 0.0, 0.0, 0.3) == pytest.approx(0.03, abs=1e-12)  # beyond reach: none


def test_a_static_crossing_starts_with_its_height_from_the_step():
    """A static crossing (the step over a 2 cm edge: 0.13 m onto a foothold 2 cm lower, moved
    4 cm by the terrain) stores the COM height of that step and is not yet ready; its phase
    rate moves the foot at terrain_crossing_static_speed. Without the legs' geometry it cannot
    start, and says so."""
    stepping = Stepping(STATIC, PERIOD, SOLES, terrain=object(), legs=LEGS)
    x = crossing_swing()
    plan = types.SimpleNamespace(landing_estimate=np.array([0.419, -0.042, 0.0]), foothold_shift=0.04,
                                 landing_level=-0.02, R=np.eye(2))
    stepping._start_crossing(x, plan, support=+1)
    assert x.crossing == 1.0 and x.crossing_ready == 0.0
    step = math.hypot(0.419 - 0.289, 0.084)
    assert x.crossing_z == pytest.approx(crossing_com_height(LEGS, 0.0, -0.02, step), abs=1e-12)
    assert x.crossing_rate == pytest.approx(PERIOD * 0.15 * (1 - 0.3) / (0.419 - 0.221), rel=1e-12)
    with pytest.raises(ValueError, match="legs"):
        Stepping(STATIC, PERIOD, SOLES, terrain=object())._start_crossing(crossing_swing(), plan, support=+1)


def test_a_static_crossing_starts_only_before_its_gate():
    """The same foothold found past CROSSING_GATE of the swing (the foot would stop mid-swing with
    the COM on its way: walk_rough seed 1 fell so) makes no static crossing; the dynamic crossing,
    which does not wait, still starts there."""
    plan = types.SimpleNamespace(landing_estimate=np.array([0.419, -0.042, 0.0]), foothold_shift=0.04,
                                 landing_level=-0.02, R=np.eye(2))
    for phase, mode, crossing in ((CROSSING_GATE, "static", 1.0), (CROSSING_GATE + 0.01, "static", 0.0),
                                  (0.5, "dynamic", 1.0)):
        x = crossing_swing()
        x.phase = phase
        config = WalkingControllerConfig(terrain_crossing_mode=mode)
        Stepping(config, PERIOD, SOLES, terrain=object(), legs=LEGS)._start_crossing(x, plan, support=+1)
        assert x.crossing == crossing, (phase, mode)


def test_the_static_swing_travels_once_the_com_is_low_and_at_rest():
    """The swing may go on from CROSSING_GATE only with the COM at rest and within
    terrain_crossing_margin of the crossing's height (0.23 m here), or, CROSSING_MIN_WAIT after
    lift-off, no longer descending (slower than 2 mm/s: the legs cannot lower it further)."""
    stepping = Stepping(STATIC, PERIOD, SOLES, terrain=object(), legs=LEGS)
    x = crossing_swing()
    x.crossing, x.crossing_z, x.t_switch = 1.0, 0.23, 3.0

    def ready(t, z, vz=-0.01, v=(0.0, 0.0)):
        return stepping._crossing_ready(t, x, types.SimpleNamespace(com_z=z, com_vz=vz, v_H=np.array(v)))

    assert not ready(3.2, 0.24)
    assert ready(3.2, 0.23 - 0.005)
    assert not ready(3.2, 0.23 - 0.005, v=(0.05, 0.0))
    assert not ready(3.0 + CROSSING_MIN_WAIT - PERIOD, 0.24, vz=0.0)
    assert ready(3.0 + CROSSING_MIN_WAIT, 0.24, vz=0.0)
    assert not ready(3.0 + CROSSING_MIN_WAIT, 0.24, vz=-0.01)


def test_the_static_laws_hold_the_com_at_rest_and_lower_it():
    """In a static crossing the sagittal ZMP regulates to the hold point too: a COM at rest over
    it gets its ZMP there (to 1e-12 m), where the walking law (dynamic crossing) puts it behind
    the COM to accelerate it to the command; and refz is capped at the crossing's height less
    twice the margin, so a COM above that gets less than its weight's vertical force."""
    corners = np.array([[px, py, 0.0] for py in (0.078, 0.006, -0.006, -0.078) for px in (0.0564, -0.0426)])
    command = np.array([0.1, 0.0, 0.0, 0.30])
    x = crossing_swing()
    x.crossing, x.hold_x, x.hold_y, x.crossing_z = 1.0, 0.29, 0.024, 0.25
    p, v = np.array([0.29, 0.024, 0.26]), np.zeros(3)
    static = design(STATIC, 5.5, 9.81, x[:], command, p, v, corners, np.ones(8))
    dynamic = design(WalkingControllerConfig(terrain_crossing_mode="dynamic"), 5.5, 9.81, x[:], command, p, v,
                     corners, np.ones(8))
    assert static.designed_H == pytest.approx([0.29, 0.024], abs=1e-12)
    assert dynamic.designed_H[0] < 0.29 - 0.005
    assert static.fz < 5.5 * 9.81 < dynamic.fz


def test_after_the_swing_the_com_moves_to_the_new_sole_then_the_trailing_foot_swings():
    """After the static swing (the left supported, the right landed at x = 0.419 m at t = 5 s)
    the hold point moves from the left sole's to the right's in CROSSING_TRANSFER_TIME; the
    trailing left foot lifts (crossing 3, the right supporting) once the COM is at rest there,
    or after CROSSING_DOUBLE_SUPPORT; a stopped walk ends the crossing. Its touchdown resumes
    the walk (crossing 0, the start-up kick)."""
    stepping = Stepping(STATIC, PERIOD, SOLES, terrain=object(), legs=LEGS)
    old = np.array([0.289 + SOLES.center[0], 0.042 + SOLES.center[1] - CROSSING_HOLD * SOLES.half_width])
    new = np.array([0.419 + SOLES.center[0], -0.042 + SOLES.center[1] + CROSSING_HOLD * SOLES.half_width])

    def after(t, com, v=(0.0, 0.0), walking=True):
        x = crossing_swing()
        x[FOOT[1]] = [0.419, -0.042, -0.02, 0.0]
        x.crossing, x.crossing_block, x.swing, x.support, x.t_touchdown = 2.0, 1.0, 0.0, 0.0, 5.0
        plan = types.SimpleNamespace(R=np.eye(2), p_H=np.asarray(com, float), v_H=np.array(v), walking=walking,
                                     weights=np.ones(2))
        stepping._end_static_crossing(t, x, plan)
        return x

    halfway = after(5.0 + CROSSING_TRANSFER_TIME / 2, old)
    assert [halfway.hold_x, halfway.hold_y] == pytest.approx((old + new) / 2, abs=1e-12)
    assert halfway.crossing == 2.0 and halfway.swing == 0.0
    assert after(5.0 + CROSSING_TRANSFER_TIME, new, v=(0.05, 0.0)).crossing == 2.0
    lifted = after(5.0 + CROSSING_TRANSFER_TIME, new)
    assert lifted.crossing == 3.0 and lifted.swing == 1.0 and lifted.support == -1.0
    assert after(5.0 + CROSSING_DOUBLE_SUPPORT, old).crossing == 3.0
    assert after(5.5, old, walking=False).crossing == 0.0
    plan = types.SimpleNamespace(R=np.eye(2), weights=np.ones(2), corners=np.zeros((8, 3)))
    lifted.foothold_set, lifted.foothold_z = 1.0, -0.02  # the level the trailing swing committed to
    stepping._touch_down(7.0, lifted, plan, np.ones(8), -1, np.array([0.419, 0.042, -0.02, 0.0]))
    assert lifted.crossing == 0.0 and lifted.kick == 1.0


@pytest.mark.slow
@pytest.mark.parametrize("scenario, level, sets", [
    ("walk_step_down", -0.02, []),
    # (told, the scenario's 3.5 cm apex for the untold riser is not needed, and turns the walk on
    # the step 0.2 rad in 20 s: docs/terrain.md)
    ("walk_step_up", 0.02, ["walking.controller.step_height=0.015"]),
    ("walk_stairs_down", -0.045, []),  # (30 s: three crossings)
])
def test_the_static_crossing_walks_the_told_steps_at_stretched_knees(scenario, level, sets):
    """Physics: the 2 cm step down and up and the three 1.5 cm steps down, told, at refz 0.30 m
    (the knees stretched on the level floor), each for its scenario's duration (20, 20, 30 s).
    With the static crossing each walks: no fall, both feet on the last level, the COM gap under
    2 mm, and on that level (both feet on it, no crossing under way) the stance knee within
    3 deg of stretched on at least half of the stance ticks (the claim's "most"), over more than
    300 of them (1.5 s at the 5 ms log: several strides). With the dynamic crossing the same
    runs fall (at 4.90, 4.96 and 4.90 s: docs/terrain.md)."""
    sets = ["terrain.known=true"] + sets
    walked = run_scenario(load_scenario(scenario, sets), replay=False, progress=False)
    m = walked.metrics
    assert not m["fell"] and m["max_com_gap_m"] < 0.002
    double = np.flatnonzero(walked.logs["stepping_state"][:, 1] < 0.5)  # the last double support
    feet = walked.logs["foot_targets"][double[-1]].reshape(2, 6)
    assert feet[:, 2] == pytest.approx([level, level], abs=2e-3)  # (the spheres sink ~0.3 mm)
    stance = stance_flags(corner_contact_flags(walked.logs))
    crossing = walked.logs["stepping_state"][:, SteppingOutput.crossing] > 0.5
    levels = level_stretched_knee_fractions(stance, walked.series["corner_heights"], walked.series["knee_bends"],
                                            crossing)
    ticks, fraction = levels[level]
    assert ticks > 300 and fraction >= 0.5, levels
    dynamic = ["duration=6", "walking.controller.terrain_crossing_mode=dynamic"]
    fell = run_scenario(load_scenario(scenario, sets[:1] + dynamic), replay=False, progress=False)
    assert fell.metrics["fell"]


@pytest.mark.parametrize("key, value, message", [
    ("terrain_crossing_mode", "sideways", "terrain_crossing_mode='sideways' must be one of dynamic, static"),
    ("terrain_crossing_margin", -0.001, "terrain_crossing_margin=-0.001 must be >= 0"),
    ("terrain_crossing_static_speed", 0.0, "terrain_crossing_static_speed=0.0 must be positive"),
])
def test_bad_static_crossing_settings_are_refused_at_load(key, value, message):
    """A scenario's bad crossing setting is refused when it loads, naming the field and what is
    allowed."""
    with pytest.raises(ValueError, match=message):
        load_scenario("walk_step_down", [f"walking.controller.{key}={value}"])
