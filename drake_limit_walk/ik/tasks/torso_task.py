"""`TorsoTask`: the torso's ("body") attitude, 3 rows: e = log(R_d R^T), J = its angular Jacobian.

The torso is the floating base, whose first three velocities are its angular velocity in the
world frame (Drake's quaternion floating joint), so J is the constant selector [I 0]. `bind`
checks that with the kinematics' Jacobian at two configurations and then marks the task
``constant_jacobian`` (the solver stops asking for it); a base parametrised otherwise keeps the
per-iteration evaluation.
"""

import numpy as np

from drake_limit_walk.ik.config import IkTargets
from drake_limit_walk.ik.tasks.task import Task
from drake_limit_walk.math.rotation import rotation_error
from drake_limit_walk.robot.description import robot_description


class TorsoTask(Task):
    name = "torso"
    rows = 3
    rotation_rows = (0, 1, 2)

    def __init__(self, plant, kinematics, columns):
        super().__init__(plant, kinematics, columns)
        self.body = plant.GetBodyByName(robot_description(plant).root_body)
        self._body = kinematics.body(self.body)
        self._spatial = np.zeros((6, len(columns)))
        self._R_target = np.eye(3)
        self.constant_jacobian = False

    def bind(self, e, J) -> None:
        super().bind(e, J)
        self.constant_jacobian = False
        if not self.body.is_floating_base_body():
            return
        plant, start = self.plant, self.body.floating_positions_start()
        samples = []
        for turn in (0.0, 0.7):  # the default pose, then the base turned and every joint moved
            q = plant.GetPositions(plant.CreateDefaultContext()) + turn
            q[start : start + 4] = [np.cos(turn), 0.6 * np.sin(turn), 0.0, 0.8 * np.sin(turn)]
            self.kinematics.set_positions(q)
            samples.append(self._angular_jacobian())
        if np.array_equal(samples[0], samples[1]):
            self._J[:] = samples[0]
            self.constant_jacobian = True

    def set_target(self, targets: IkTargets) -> None:
        self._R_target = targets.torso.matrix()

    def compute_error(self) -> None:
        R = self.kinematics.pose(self._body)[:, :3]
        self._e[:] = rotation_error(self._R_target, R)

    def compute_jacobian(self) -> None:
        if not self.constant_jacobian:
            self._J[:] = self._angular_jacobian()

    def _angular_jacobian(self) -> np.ndarray:
        self.kinematics.origin_spatial_jacobian(self._body, self._spatial)
        return self._spatial[:3].copy()
