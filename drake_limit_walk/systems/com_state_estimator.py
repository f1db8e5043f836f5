"""`ComStateEstimator`: the measured COM position and velocity of the simulated robot.

    measured_state ──► ComStateEstimator ──► measured_com_position, measured_com_velocity

Exact kinematics of the plant state (no filter): p_WCcm = CalcCenterOfMassPositionInWorld and
v_WCcm = J_Ccm(q) v. This is the "measured" actual COM of the architecture; the IK's achieved COM
(the kinematic saturation) is the other choice, made in the walking diagram.
"""

from __future__ import annotations

from pydrake.common.value import AbstractValue
from pydrake.multibody.plant import MultibodyPlant
from pydrake.systems.framework import BasicVector, Context, LeafSystem, ValueProducer


class ComStateEstimator(LeafSystem):
    """COM position and velocity from the plant state.

    Input ports:
        measured_state: plant state [q; v].
    Output ports:
        measured_com_position: p_WCcm [m], world frame.
        measured_com_velocity: v_WCcm [m/s], world frame.
    """

    def __init__(self, plant: MultibodyPlant):
        super().__init__()
        self._plant = plant
        self._nq = plant.num_positions()
        self._state = self.DeclareVectorInputPort(
            "measured_state", plant.num_positions() + plant.num_velocities()
        )
        # Scratch plant context, rewritten from the input whenever the state changes.
        self._plant_context = self.DeclareCacheEntry(
            "plant_context",
            ValueProducer(
                allocate=lambda: AbstractValue.Make(plant.CreateDefaultContext()),
                calc=self._calc_plant_context,
            ),
            {self._state.ticket()},
        )
        self.DeclareVectorOutputPort("measured_com_position", 3, self._calc_position)
        self.DeclareVectorOutputPort("measured_com_velocity", 3, self._calc_velocity)

    def _calc_plant_context(self, context: Context, value: AbstractValue) -> None:
        plant_context = value.get_mutable_value()
        self._plant.SetPositionsAndVelocities(plant_context, self._state.Eval(context))

    def _calc_position(self, context: Context, output: BasicVector) -> None:
        plant_context = self._plant_context.Eval(context)
        output.SetFromVector(self._plant.CalcCenterOfMassPositionInWorld(plant_context))

    def _calc_velocity(self, context: Context, output: BasicVector) -> None:
        plant_context = self._plant_context.Eval(context)
        output.SetFromVector(
            self._plant.CalcCenterOfMassTranslationalVelocityInWorld(plant_context)
        )
