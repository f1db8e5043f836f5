"""Snapshots: the camera follows the robot and the floor lines show the distance walked."""

import numpy as np
import pytest

from drake_limit_walk.experiments.snapshots import LINE_STEP, render_frames
from drake_limit_walk.ik.posture import SolveStandingPosture
from drake_limit_walk.robot.plant import MakeRobotPlant, RobotConfig


@pytest.mark.physics  # (VTK rendering: a few seconds)
def test_the_camera_follows_the_robot_over_the_floor_lines():
    """The same posture moved by 0.5 m (a whole number of line spacings, major lines included)
    renders the same image: the camera followed. Moved by half a spacing (0.05 m), the robot's
    pixels are the same but the floor lines are not: the image changes (> 0.5 % of pixels)."""
    q = SolveStandingPosture(MakeRobotPlant(), 0.27)
    moved, half = q.copy(), q.copy()
    moved[4] += 0.5  # base x (positions: quaternion wxyz, then x y z)
    half[4] += LINE_STEP / 2
    a, b, c = render_frames(RobotConfig(), [q, moved, half], width=160, height=200)
    same = np.abs(a.astype(int) - b.astype(int)).max(axis=2) > 8  # > 8 of 255: not render noise
    changed = np.abs(a.astype(int) - c.astype(int)).max(axis=2) > 8
    assert same.mean() < 0.001
    assert changed.mean() > 0.005
    with pytest.raises(ValueError, match="view='top' is not one of"):
        render_frames(RobotConfig(), [q], view="top")
