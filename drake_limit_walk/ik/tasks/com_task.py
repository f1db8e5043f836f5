"""`ComTask`: the whole-body centre of mass (the paper's low-priority task).

3 rows, e = p_d - p_COM(q), J = Drake's COM translational Jacobian. Row weights (1, 1,
``vertical_weight_ratio``). With ``horizontal_multiplier`` the x and y rows get accumulators in
the multiplier mode, clamped at ``multiplier_limit`` (ours, beyond the paper: a three-level order
feet > COM x, y > COM z; see `IkConfig.com_horizontal_multiplier`). After `compute_error`, `com`
holds the configuration's COM: the "achieved" (kinematically saturated) COM of eq. 7.
"""

import numpy as np
from pydrake.multibody.tree import JacobianWrtVariable

from drake_limit_walk.ik.config import IkTargets
from drake_limit_walk.ik.tasks.task import Task


class ComTask(Task):
    name = "com"
    rows = 3

    def __init__(self, plant, context, columns, *, vertical_weight_ratio: float = 1.0,
                 horizontal_multiplier: bool = False, multiplier_limit: float = 0.0):
        super().__init__(plant, context, columns)
        self._row_scale = np.array([1.0, 1.0, vertical_weight_ratio])
        if horizontal_multiplier:
            self.multiplier_rows = np.array([0, 1])
            self.multiplier_limit = multiplier_limit
        self._world = plant.world_frame()
        self._target = np.zeros(3)
        self.com = np.zeros(3)

    def set_target(self, targets: IkTargets) -> None:
        self._target = np.asarray(targets.com, float)

    def compute_error(self) -> None:
        self.com = self.plant.CalcCenterOfMassPositionInWorld(self.context)
        np.subtract(self._target, self.com, out=self._e)

    def compute_jacobian(self) -> None:
        J = self.plant.CalcJacobianCenterOfMassTranslationalVelocity(
            self.context, JacobianWrtVariable.kV, self._world, self._world)
        self._J[:] = J[:, self.columns]

    def row_weights(self, weight: float) -> np.ndarray:
        return weight * self._row_scale
