"""`SoleCornerEstimator`: where the robot's sole corners are, and which touch the ground.

    measured_state ──► SoleCornerEstimator ──► sole_corner_positions, sole_corner_contact

Kinematic: a corner is in contact when its height is below ``contact_height`` (``robot.contact_height``,
default 1 mm, ours). This serves the physics robot (where the contact spheres sink ~0.3 mm) and
the ideal robot (no contact forces at all) alike, so the controller's support region S is computed
the same way in both.
"""

from __future__ import annotations

import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.multibody.plant import MultibodyPlant
from pydrake.systems.framework import Context, LeafSystem, ValueProducer

from drake_limit_walk.systems.contact_monitor import corner_order


class SoleCornerEstimator(LeafSystem):
    """Sole-corner world positions and contact flags from the robot state.

    Input ports:
        measured_state: plant state [q; v].
    Output ports:
        sole_corner_positions: 8 corners x (x, y, z) [m], in `contact_monitor.corner_order(plant)`.
        sole_corner_contact: 8 flags (1.0: height < contact_height).
    """

    def __init__(self, plant: MultibodyPlant, *, contact_height: float = 1e-3):
        super().__init__()
        if not contact_height > 0:
            raise ValueError(f"contact_height={contact_height!r} must be positive [m]")
        self._plant = plant
        self.contact_height = contact_height
        self._frames = [plant.GetFrameByName(n) for n in corner_order(plant)]
        self._state = self.DeclareVectorInputPort(
            "measured_state", plant.num_positions() + plant.num_velocities())
        self._plant_context = self.DeclareCacheEntry(
            "plant_context",
            ValueProducer(allocate=lambda: AbstractValue.Make(plant.CreateDefaultContext()),
                          calc=self._calc_plant_context),
            {self._state.ticket()},
        )
        self._positions = self.DeclareCacheEntry(
            "corner_positions",
            ValueProducer(allocate=lambda: AbstractValue.Make(np.zeros(24)),
                          calc=self._calc_positions),
            {self._plant_context.ticket()},
        )
        self.DeclareVectorOutputPort(
            "sole_corner_positions", 24,
            lambda c, o: o.SetFromVector(self._positions.Eval(c)),
            {self._positions.ticket()})
        self.DeclareVectorOutputPort(
            "sole_corner_contact", 8,
            lambda c, o: o.SetFromVector(
                (self._positions.Eval(c).reshape(8, 3)[:, 2] < self.contact_height).astype(float)),
            {self._positions.ticket()})

    def _calc_plant_context(self, context: Context, value: AbstractValue) -> None:
        plant_context = value.get_mutable_value()
        x = self._state.Eval(context)
        self._plant.SetPositions(plant_context, x[: self._plant.num_positions()])

    def _calc_positions(self, context: Context, value: AbstractValue) -> None:
        plant_context = self._plant_context.Eval(context)
        p = np.concatenate([f.CalcPoseInWorld(plant_context).translation() for f in self._frames])
        value.set_value(p)
