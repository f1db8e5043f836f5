"""`TaskWeightScheduler`: the IK's task weights, with low-priority weight manipulation.

    foot_contact_weights ──►┌─────────────────────┐
    desired_com_position ──►│ TaskWeightScheduler │──► task_weights
    actual_com_position ───►└─────────────────────┘

task_weights = [w_left, w_right, w_com, w_torso, w_posture] (`ik_solver.TASKS`).

- Feet: the walking controller's per-foot weights (stance 1, swing lower, raised-cosine ramps
  at the switches; see `WalkingController`), times ``foot_weight``.
- COM, **gap-scaled** (a reconstruction; the paper leaves the law open): with the gap
  de = dp - p (the IK's COM target minus the actual COM of the previous tick),
  w_com = w_com0 * min(1, eps_w^2 / |de|^2). It caps the COM's pull on the feet when the target
  is out of reach and restores it as the gap closes. Off: w_com = w_com0.

Stateless, direct feedthrough.
"""


import dataclasses as dc

import numpy as np
from pydrake.systems.framework import BasicVector, Context, LeafSystem


@dc.dataclass
class TaskWeightSchedulerConfig:
    """Settings of the low-priority weight manipulation (the paper's technique 3)."""

    # Scale the COM weight down by (eps / |gap|)^2 when the gap exceeds eps.
    gap_scaling: bool = True
    # The gap threshold eps [m] (ours).
    gap_epsilon: float = 0.005

    def validate(self) -> None:
        if not np.isfinite(self.gap_epsilon) or self.gap_epsilon <= 0:
            raise ValueError(f"task_weights.gap_epsilon={self.gap_epsilon!r} must be a positive "
                             "number [m]")


class TaskWeightScheduler(LeafSystem):
    """Computes the five IK task weights every evaluation.

    Input ports:
        foot_contact_weights: per-foot weight factors (left, right) in [0, 1].
        desired_com_position: the COM target given to the IK [m].
        actual_com_position: the actual COM of the previous tick [m].
    Output ports:
        task_weights: (left_foot, right_foot, com, torso, posture).
    """

    def __init__(self, config: TaskWeightSchedulerConfig | None = None, *,
                 base_weights: np.ndarray):
        """
        Args:
            config: the settings.
            base_weights: the IK's default weights (left foot, right foot, com, torso, posture),
                `IkConfig.default_weights()`; the feet use the left one.
        """
        super().__init__()
        self.config = config or TaskWeightSchedulerConfig()
        self.config.validate()
        w = np.asarray(base_weights, float)
        if w.shape != (5,) or not np.all(np.isfinite(w)) or np.any(w < 0):
            raise ValueError(f"base_weights={w.tolist()} must be 5 finite numbers >= 0")
        self._w = (w[0], w[2], w[3], w[4])
        self.gap_scaling, self.gap_epsilon = self.config.gap_scaling, self.config.gap_epsilon
        self._feet = self.DeclareVectorInputPort("foot_contact_weights", 2)
        self._dp = self.DeclareVectorInputPort("desired_com_position", 3)
        self._p = self.DeclareVectorInputPort("actual_com_position", 3)
        self.DeclareVectorOutputPort("task_weights", 5, self._calc)

    def com_weight(self, gap: np.ndarray) -> float:
        w0 = self._w[1]
        if not self.gap_scaling:
            return w0
        g2 = float(np.dot(gap, gap))
        return w0 if g2 <= self.gap_epsilon ** 2 else w0 * self.gap_epsilon ** 2 / g2

    def _calc(self, context: Context, output: BasicVector) -> None:
        feet = self._feet.Eval(context)
        gap = self._dp.Eval(context) - self._p.Eval(context)
        fw, _, tw, pw = self._w
        output.SetFromVector([fw * feet[0], fw * feet[1], self.com_weight(gap), tw, pw])
