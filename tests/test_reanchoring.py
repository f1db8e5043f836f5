"""WalkingController's re-anchoring to the measured feet (ours; `controller.reanchor_time`).

The block alone, on its state update: the sole pose fitted to four corners, the drift taken at a
touchdown, its first-order approach (both feet, the swing, c and the heading moved by one rigid
motion), and the cases that take no drift. The closed-loop effect (the turning walks that fell)
is measured in docs/walking.md; the paper preset leaves it off (tests/test_presets.py).
"""

import math

import numpy as np
import pytest

from drake_limit_walk.robot.plant import MakeRobotPlant
from drake_limit_walk.systems.walking_controller import WalkingController
from drake_limit_walk.walking import SteppingState, WalkingControllerConfig

PERIOD = 0.005
FEET = np.array([[0.0, 0.042, 0.0, 0.0, 0.0, 0.0], [0.0, -0.042, 0.0, 0.0, 0.0, 0.0]])


@pytest.fixture(scope="module")
def plant():
    return MakeRobotPlant()


def controller(plant, reanchor_time=0.5):
    cfg = WalkingControllerConfig(reanchor_time=reanchor_time)
    return WalkingController(plant, cfg, mass=5.5, period=PERIOD, initial_foot_poses=FEET.reshape(-1))


def corners_of(dut, poses):
    """The 8 sole corners (world) of left/right sole frames at (x, y, yaw), on the floor."""
    out = []
    for i, (x, y, yaw) in enumerate(poses):
        c, s = math.cos(yaw), math.sin(yaw)
        for o in dut.soles.corner_offsets[i]:
            out.append([x + c * o[0] - s * o[1], y + s * o[0] + c * o[1], 0.0])
    return np.array(out)


def touchdown(dut, measured, contact=None, t=1.0):
    """One state update at the touchdown of the right foot (left supports), the measured
    corners at `measured` (left, right sole poses)."""
    x = SteppingState(dut.CreateDefaultContext().get_discrete_state_vector().CopyToVector())
    x.swing, x.support, x.phase, x.walking = 1.0, 1.0, 1.0, 1.0
    x.target_x, x.target_y, x.target_yaw = x.right_x, x.right_y, x.right_yaw
    corners = corners_of(dut, measured)
    contact = np.ones(8, bool) if contact is None else contact
    command = np.array([0.05, 0.0, 0.0, 0.29])
    plan = dut.plan(t, x[:], command, np.array([0.0, 0.0, 0.29]), np.zeros(3), corners, contact)
    return SteppingState(dut.next_state(t, x[:], plan, contact)), plan, corners, contact


def test_sole_pose_from_four_corners(plant):
    """The fitted sole frame is the one that made the corners (to 1e-12 m, 1e-12 rad)."""
    dut = controller(plant)
    for pose in [(0.1, -0.05, 0.7), (-0.3, 0.2, -2.9), (0.0, 0.0, 0.0)]:
        corners = corners_of(dut, [pose, pose])
        for i in range(2):
            fit = dut.measured_sole_pose(corners[4 * i : 4 * i + 4], i)
            np.testing.assert_allclose(fit, pose, atol=1e-12)


def test_touchdown_takes_the_support_foots_drift_and_approaches_it(plant):
    """Left sole measured 3 mm / -2 mm / 0.02 rad off its stored pose: both stored feet, c and
    the heading follow that rigid motion with time constant reanchor_time (a fraction
    period / 0.5 s per update), the feet keep their relative pose (1e-12 m)."""
    dut = controller(plant)
    d, shift = 0.02, np.array([0.003, -0.002])
    left = FEET[0]
    measured_left = (left[0] + shift[0], left[1] + shift[1], d)
    x, plan, corners, contact = touchdown(dut, [measured_left, (FEET[1, 0], FEET[1, 1], 0.0)])
    assert x.steps == 1 and x.swing == 0.0  # the touchdown happened
    rel0 = np.array([x.right_x - x.left_x, x.right_y - x.left_y])
    ticks = int(round(5 * 0.5 / PERIOD))  # five time constants: 0.7 % left
    for k in range(ticks):
        x = SteppingState(dut.next_state(1.0 + (k + 1) * PERIOD, x[:], plan, contact))
    # The rotation is about the stored left sole origin, so the left sole moves by the shift.
    left_err = np.array([x.left_x, x.left_y]) - np.array(measured_left[:2])
    assert np.linalg.norm(left_err) < 0.01 * math.hypot(*shift)
    assert x.left_yaw == pytest.approx(d, rel=0.01)
    assert x.right_yaw == pytest.approx(d, rel=0.01)
    assert x.heading == pytest.approx(d, rel=0.01)  # it started at 0
    # One rigid motion for both feet: their distance is kept.
    rel = np.array([x.right_x - x.left_x, x.right_y - x.left_y])
    assert np.linalg.norm(rel) == pytest.approx(np.linalg.norm(rel0), abs=1e-12)


def test_no_drift_without_support_contact_or_when_off(plant):
    """Two corners of the support foot touching, or reanchor_time = 0: the stored feet stay."""
    moved = [(FEET[0, 0] + 0.003, FEET[0, 1], 0.02), (FEET[1, 0], FEET[1, 1], 0.0)]
    two = np.ones(8, bool)
    two[:2] = False
    for dut, contact in [(controller(plant), two), (controller(plant, 0.0), None)]:
        x, plan, _, c = touchdown(dut, moved, contact)
        for k in range(10):
            x = SteppingState(dut.next_state(1.0 + (k + 1) * PERIOD, x[:], plan, c))
        assert (x.left_x, x.left_y, x.left_yaw, x.heading) == (FEET[0, 0], FEET[0, 1], 0.0, 0.0)

