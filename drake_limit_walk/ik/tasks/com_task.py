"""`ComTask`: the whole-body centre of mass (the paper's low-priority task).

3 rows, e = p_d - p_COM(q), J = the COM's translational Jacobian. Row weights (1, 1,
``vertical_weight_ratio``). With ``horizontal_multiplier`` the x and y rows get accumulators in
the multiplier mode, clamped at ``multiplier_limit`` (ours, beyond the paper: a three-level order
feet > COM x, y > COM z; see `IkConfig.com_horizontal_multiplier`). After `compute_error`, `com`
holds the configuration's COM: the "achieved" (kinematically saturated) COM of eq. 7.
"""

import numpy as np

from drake_limit_walk.ik.config import IkTargets
from drake_limit_walk.ik.tasks.task import Task


class ComTask(Task):
    name = "com"
    rows = 3

    def __init__(self, plant, kinematics, columns, *, vertical_weight_ratio: float = 1.0,
                 horizontal_multiplier: bool = False, multiplier_limit: float = 0.0):
        super().__init__(plant, kinematics, columns)
        self._row_scale = np.array([1.0, 1.0, vertical_weight_ratio])
        if horizontal_multiplier:
            self.multiplier_rows = np.array([0, 1])
            self.multiplier_limit = multiplier_limit
        self._target = np.zeros(3)
        self.com = np.zeros(3)

    def set_target(self, targets: IkTargets) -> None:
        self._target = np.asarray(targets.com, float)

    def compute_error(self) -> None:
        self.com = np.array(self.kinematics.com())
        np.subtract(self._target, self.com, out=self._e)

    def compute_jacobian(self) -> None:
        self.kinematics.com_jacobian(self._J)

    def row_weights(self, weight: float) -> np.ndarray:
        return weight * self._row_scale
