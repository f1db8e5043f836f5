"""`IdealRobot`: a perfect servo. The robot's state is the IK solution.

    ik_positions ──► IdealRobot ──► state [q; v]

The paper's Fig. 2 reads IK + joint servo + robot as a buffer (actual = desired, saturated at the
workspace boundary). This block is that buffer: every period it copies the IK's positions and
takes v from the change since the previous period (through the plant's q-dot-to-v map, so the
floating base's angular velocity is right). No dynamics and no contact: closed-loop tests of the
controller run fast and a controller bug cannot hide behind contact physics.

Its output has the same layout as the MultibodyPlant's state output, so the estimators downstream
are the same in both robot options.
"""

from __future__ import annotations

import numpy as np
from pydrake.multibody.plant import MultibodyPlant
from pydrake.systems.framework import Context, DiscreteValues, LeafSystem


class IdealRobot(LeafSystem):
    """State = IK solution, velocity by finite difference.

    Input ports:
        ik_positions: full plant positions of the IK solution.
    Output ports:
        state: [q; v] (the plant state layout).
    """

    def __init__(self, plant: MultibodyPlant, *, period: float, offset: float,
                 initial_positions: np.ndarray):
        super().__init__()
        self._plant = plant
        self._context = plant.CreateDefaultContext()  # scratch: overwritten before every use
        self.period = period
        nq, nv = plant.num_positions(), plant.num_velocities()
        self._nq = nq
        self._q = self.DeclareVectorInputPort("ik_positions", nq)
        self._x = self.DeclareDiscreteState(np.concatenate([initial_positions, np.zeros(nv)]))
        self.DeclarePeriodicDiscreteUpdateEvent(period, offset, self._update)
        self.DeclareInitializationDiscreteUpdateEvent(self._initialize)
        self.DeclareStateOutputPort("state", self._x)

    def _update(self, context: Context, discrete_state: DiscreteValues) -> None:
        q_prev = context.get_discrete_state(self._x).value()[: self._nq]
        q = np.array(self._q.Eval(context))
        self._plant.SetPositions(self._context, q)
        v = self._plant.MapQDotToVelocity(self._context, (q - q_prev) / self.period)
        discrete_state.set_value(self._x, np.concatenate([q, v]))

    def _initialize(self, context: Context, discrete_state: DiscreteValues) -> None:
        q = np.array(self._q.Eval(context))
        discrete_state.set_value(self._x, np.concatenate([q, np.zeros(self._plant.num_velocities())]))
