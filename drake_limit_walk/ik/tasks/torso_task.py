"""`TorsoTask`: the torso's ("body") attitude, 3 rows: e = log(R_d R^T), J = its angular Jacobian.

The torso is the floating base, whose first three velocities are its angular velocity in the
world frame (Drake's quaternion floating joint), so J is the constant selector [I 0]. `bind`
checks that with Drake's Jacobian at two configurations and then marks the task
``constant_jacobian`` (the solver stops asking for it, ~9 us an iteration); a base that Drake
parametrises otherwise keeps the per-iteration call.
"""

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
        self.constant_jacobian = False

    def bind(self, e, J) -> None:
        super().bind(e, J)
        self.constant_jacobian = False
        if not self.body.is_floating_base_body():
            return
        plant, start = self.plant, self.body.floating_positions_start()
        samples = []
        for turn in (0.0, 0.7):  # the default pose, then the base turned and every joint moved
            ctx = plant.CreateDefaultContext()
            q = plant.GetPositions(ctx) + turn
            q[start : start + 4] = [np.cos(turn), 0.6 * np.sin(turn), 0.0, 0.8 * np.sin(turn)]
            plant.SetPositions(ctx, q)
            samples.append(self._drake_jacobian(ctx))
        if np.array_equal(samples[0], samples[1]):
            self._J[:] = samples[0]
            self.constant_jacobian = True

    def set_target(self, targets: IkTargets) -> None:
        self._R_target = targets.torso.matrix()

    def compute_error(self) -> None:
        R = self.plant.EvalBodyPoseInWorld(self.context, self.body).rotation().matrix()
        self._e[:] = rotation_error(self._R_target, R)

    def compute_jacobian(self) -> None:
        if not self.constant_jacobian:
            self._J[:] = self._drake_jacobian(self.context)

    def _drake_jacobian(self, context) -> np.ndarray:
        J = self.plant.CalcJacobianSpatialVelocity(
            context, JacobianWrtVariable.kV, self.body.body_frame(), self._zero3,
            self._world, self._world)
        return J[:3, self.columns]
