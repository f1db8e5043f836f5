"""`TorsoTask`: the torso's ("body") attitude, 3 rows: e = log(R_d R^T), J = its angular Jacobian."""

import numpy as np
from pydrake.multibody.tree import JacobianWrtVariable

from drake_limit_walk.ik.config import IkTargets
from drake_limit_walk.ik.tasks.task import Task
from drake_limit_walk.math.rotation import rotation_error
from drake_limit_walk.robot.plant import ROOT_BODY


class TorsoTask(Task):
    name = "torso"
    rows = 3
    rotation_rows = (0, 1, 2)

    def __init__(self, plant, context, columns):
        super().__init__(plant, context, columns)
        self.body = plant.GetBodyByName(ROOT_BODY)
        self._world = plant.world_frame()
        self._zero3 = np.zeros(3)
        self._R_target = np.eye(3)

    def set_target(self, targets: IkTargets) -> None:
        self._R_target = targets.torso.matrix()

    def compute_error(self) -> None:
        R = self.plant.EvalBodyPoseInWorld(self.context, self.body).rotation().matrix()
        self._e[:] = rotation_error(self._R_target, R)

    def compute_jacobian(self) -> None:
        J = self.plant.CalcJacobianSpatialVelocity(
            self.context, JacobianWrtVariable.kV, self.body.body_frame(), self._zero3,
            self._world, self._world)
        self._J[:] = J[:3, self.columns]
