"""`PostureTask`: the 12 leg joints towards a nominal posture (a light regulariser).

e = q_nominal - q_legs; J is constant (identity on the leg columns), written once at `bind`.
"""

import numpy as np

from drake_limit_walk.ik.config import IkTargets
from drake_limit_walk.ik.tasks.task import Task


class PostureTask(Task):
    name = "posture"
    rows = 12
    constant_jacobian = True

    def __init__(self, plant, kinematics, columns, *, leg_position_indices: np.ndarray,
                 q_nominal: np.ndarray):
        super().__init__(plant, kinematics, columns)
        self._leg_q = np.asarray(leg_position_indices)
        self.q_nominal = np.asarray(q_nominal, float)

    def bind(self, e, J) -> None:
        super().bind(e, J)
        self.compute_jacobian()

    def set_target(self, targets: IkTargets) -> None:
        pass  # the nominal posture is fixed

    def compute_error(self) -> None:
        q = self.kinematics.positions()
        np.subtract(self.q_nominal, q[self._leg_q], out=self._e)

    def compute_jacobian(self) -> None:
        self._J[:] = 0.0
        self._J[:, 6:] = np.eye(self.rows)
