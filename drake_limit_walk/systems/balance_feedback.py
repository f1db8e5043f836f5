"""`BalanceFeedback` (ours): the COM state the walking controller's laws read, from the IK's
achieved COM and the robot's measured one (the law: `walking.balance`).

    achieved_com_position ──►┌─────────────────┐──► balance_com_position
    achieved_com_velocity ──►│ BalanceFeedback │──► balance_com_velocity
    measured_com_position ──►│                 │
    measured_com_velocity ──►└─────────────────┘

The outputs are direct feedthrough of the inputs and the slow deviation (discrete state,
updated every period at the controller's instant, from the inputs of that instant).
"""

import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.systems.framework import BasicVector, Context, DiscreteValues, LeafSystem, ValueProducer

from drake_limit_walk.walking.balance import BalanceFeedbackConfig, balance_com, next_slow_deviation


class BalanceFeedback(LeafSystem):
    """Input ports: achieved_com_position, achieved_com_velocity (the IK's) and
    measured_com_position, measured_com_velocity (the robot's) [m, m/s], world.
    Output ports: balance_com_position, balance_com_velocity [m, m/s], world."""

    def __init__(self, config: BalanceFeedbackConfig, *, period: float, offset: float = 0.0):
        super().__init__()
        config.validate()
        self.config, self.period = config, period
        self._p_ik = self.DeclareVectorInputPort("achieved_com_position", 3)
        self._v_ik = self.DeclareVectorInputPort("achieved_com_velocity", 3)
        self._p_m = self.DeclareVectorInputPort("measured_com_position", 3)
        self._v_m = self.DeclareVectorInputPort("measured_com_velocity", 3)
        self._slow = self.DeclareDiscreteState(3)
        self.DeclarePeriodicDiscreteUpdateEvent(period, offset, self._update)
        self.DeclareInitializationDiscreteUpdateEvent(self._initialize)
        # Both outputs from one evaluation of the law per context.
        self._balance = self.DeclareCacheEntry(
            "balance_com", ValueProducer(allocate=lambda: AbstractValue.Make((np.zeros(3), np.zeros(3))),
                                         calc=lambda c, v: v.set_value(self._calc(c))),
            {self.all_input_ports_ticket(), self.xd_ticket()})
        self.DeclareVectorOutputPort("balance_com_position", 3, lambda c, o: self._out(c, o, 0),
                                     {self._balance.ticket()})
        self.DeclareVectorOutputPort("balance_com_velocity", 3, lambda c, o: self._out(c, o, 1),
                                     {self._balance.ticket()})

    def _deviation(self, context: Context) -> np.ndarray:
        return np.asarray(self._p_m.Eval(context)) - np.asarray(self._p_ik.Eval(context))

    def _initialize(self, context: Context, state: DiscreteValues) -> None:
        # The standing robot's offset at the start is the servo's, not a push.
        state.set_value(self._slow, self._deviation(context))

    def _update(self, context: Context, state: DiscreteValues) -> None:
        state.set_value(self._slow, next_slow_deviation(
            context.get_discrete_state(self._slow).value(), self._deviation(context), self.period,
            self.config.time_constant))

    def _calc(self, context: Context) -> tuple[np.ndarray, np.ndarray]:
        return balance_com(self.config, context.get_discrete_state(self._slow).value(),
                           np.asarray(self._p_ik.Eval(context)), np.asarray(self._v_ik.Eval(context)),
                           self._p_m.Eval(context), self._v_m.Eval(context))

    def _out(self, context: Context, out: BasicVector, which: int) -> None:
        out.SetFromVector(self._balance.Eval(context)[which])
