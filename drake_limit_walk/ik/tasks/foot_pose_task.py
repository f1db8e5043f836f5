"""`FootPoseTask`: one sole's attitude and position (the conventional foot task).

6 rows: the attitude error log(R_d R^T) (rows 0-2), then the sole-origin position error (rows
3-5); J = Drake's spatial-velocity Jacobian of the sole frame. Row weights: the attitude rows
weigh the corners' second moment sum |p_SC|^2 and the position rows 4 (the corner count), so
small rotations and translations cost what they cost in `FootCornersTask` (the two foot modes
compare at equal stiffness; ``IkConfig.attitude_weight_scale`` overrides the second moment). The
residual is the position error norm [m].
"""

import numpy as np

from drake_limit_walk.ik.config import IkTargets
from drake_limit_walk.ik.tasks.foot_corners_task import _SIDE_TASK, sole_geometry
from drake_limit_walk.ik.tasks.task import Task
from drake_limit_walk.math.rotation import rotation_error


class FootPoseTask(Task):
    rows = 6
    rotation_rows = (0, 1, 2)
    high_priority = True

    def __init__(self, plant, kinematics, columns, side: str, *, foot_index: int,
                 attitude_weight_scale: float = 0.0):
        self.name = _SIDE_TASK[side]
        super().__init__(plant, kinematics, columns)
        self.side, self.foot_index = side, foot_index
        self.sole, self.body, p_SC = sole_geometry(plant, side)
        scale = attitude_weight_scale or float(np.sum(p_SC ** 2))
        self._row_scale = np.concatenate([np.full(3, scale), np.full(3, 4.0)])
        self._body = kinematics.body(self.body)
        self._R_target = np.eye(3)
        self._p_target = np.zeros(3)

    def set_target(self, targets: IkTargets) -> None:
        X = targets.foot_poses[self.foot_index]
        self._R_target, self._p_target = X.rotation().matrix(), X.translation()

    def compute_error(self) -> None:
        X = self.kinematics.pose(self._body)
        self._e[:3] = rotation_error(self._R_target, X[:, :3])
        np.subtract(self._p_target, X[:, 3], out=self._e[3:])

    def compute_jacobian(self) -> None:
        self.kinematics.origin_spatial_jacobian(self._body, self._J)

    def row_weights(self, weight: float) -> np.ndarray:
        return weight * self._row_scale

    def residual(self) -> float:
        p = self._e[3:]
        return float(np.sqrt(p @ p))

    def tilt(self) -> float:
        """Attitude error of the sole against its target [rad] (a diagnostic)."""
        R = self.kinematics.pose(self._body)[:, :3]
        return float(np.linalg.norm(rotation_error(self._R_target, R)))
