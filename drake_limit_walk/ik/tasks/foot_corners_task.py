"""`FootCornersTask`: the four sole-corner points of one foot (the paper's contact task).

12 rows: the world positions of the corners fl, fr, bl, br (x, y, z each, corner by corner),
e = p_d - p(q), J = the translational Jacobian of the four points in one call. The residual
is the largest corner distance [m]. The target is the sole pose; the corners' targets follow
from the corners' fixed offsets in the sole frame.
"""

import math

import numpy as np

from drake_limit_walk.ik.config import IkTargets
from drake_limit_walk.ik.tasks.task import Task
from drake_limit_walk.math.rotation import rotation_error
from drake_limit_walk.robot.description import robot_description

_SIDE_TASK = {"left": "left_foot", "right": "right_foot"}


def sole_geometry(plant, side: str):
    """(sole frame, its body, the four corners in the sole frame as 3 x 4) of one foot."""
    robot = robot_description(plant)
    sole = plant.GetFrameByName(robot.sole_frame_name(side))
    if not sole.GetFixedPoseInBodyFrame().IsExactlyIdentity():
        raise ValueError(f"frame {sole.name()!r} must coincide with its body's frame")
    default = plant.CreateDefaultContext()
    p_SC = np.array([plant.GetFrameByName(n).CalcPose(default, sole).translation()
                     for n in robot.corner_frame_names(side)]).T
    return sole, sole.body(), p_SC


class FootCornersTask(Task):
    rows = 12
    high_priority = True

    def __init__(self, plant, kinematics, columns, side: str, *, foot_index: int):
        self.name = _SIDE_TASK[side]
        super().__init__(plant, kinematics, columns)
        self.side = side
        self.foot_index = foot_index
        # The sole frame, its body, and the corner positions in the sole frame (3 x 4).
        self.sole, self.body, self.p_SC = sole_geometry(plant, side)
        # The corners as homogeneous rows (4 x 4: x, y, z, 1), so that one product with the
        # sole's 3 x 4 pose [R p] gives the four world positions row by row (as e's rows).
        self._corner_rows = np.vstack([self.p_SC, np.ones((1, 4))]).T.copy()
        self._body = kinematics.body(self.body)
        self._points = kinematics.point_set(self.body, self.p_SC)
        self._target = np.zeros(12)
        self._R_target = np.eye(3)

    def set_target(self, targets: IkTargets) -> None:
        X = targets.foot_poses[self.foot_index].GetAsMatrix34()
        self._R_target = X[:, :3]
        self._target = (self._corner_rows @ X.T).reshape(-1)

    def compute_error(self) -> None:
        X = self.kinematics.pose(self._body)
        np.subtract(self._target, (self._corner_rows @ X.T).reshape(-1), out=self._e)

    def compute_jacobian(self) -> None:
        # Rows point by point (x, y, z of corner 0, then corner 1, ...), as e.
        self.kinematics.points_jacobian(self._points, self._J)

    def residual(self) -> float:
        x = self._e.tolist()
        return math.sqrt(max(x[i] * x[i] + x[i + 1] * x[i + 1] + x[i + 2] * x[i + 2]
                             for i in range(0, 12, 3)))

    def tilt(self) -> float:
        """Attitude error of the sole against its target [rad] (a diagnostic)."""
        R = self.kinematics.pose(self._body)[:, :3]
        return float(np.linalg.norm(rotation_error(self._R_target, R)))
