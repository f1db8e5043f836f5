"""`ContactMonitor`: which sole corners touch the ground, and whether anything else does.

    contact_results ──► ContactMonitor ──► sole_corner_normal_forces, sole_corner_contact,
                                           non_sole_normal_force, self_contact_normal_force

The contact flags from the forces (``robot.contact_sensing: force``, ours) hold on any ground;
the kinematic ones of `SoleCornerEstimator` take the floor to be z = 0.

A "fall", in this package, is any contact between the ground and a robot geometry other than the
eight sole-corner spheres (or a torso tilt beyond 30°, which the metrics check separately).
"""

from __future__ import annotations

import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.geometry import SceneGraph
from pydrake.multibody.plant import ContactResults, MultibodyPlant
from pydrake.multibody.tree import ModelInstanceIndex
from pydrake.systems.framework import BasicVector, Context, LeafSystem, ValueProducer

from drake_limit_walk.robot.description import CORNERS, SIDES, robot_description


def corner_order(plant: MultibodyPlant) -> list[str]:
    """The robot's corner frame names in the order of `sole_corner_normal_forces`: left fl fr bl
    br, right fl fr bl br (`CORNER_LABELS`)."""
    robot = robot_description(plant)
    return [name for side in SIDES for name in robot.corner_frame_names(side)]


# The corners by role, in `corner_order`'s order (plot labels).
CORNER_LABELS = [f"{side} {c}" for side in SIDES for c in CORNERS]


class ContactMonitor(LeafSystem):
    """Normal forces on the sole-corner spheres and on every other robot geometry.

    Input ports:
        contact_results: the plant's ContactResults (point contact).
    Output ports:
        sole_corner_normal_forces: normal force on each of the 8 corner spheres [N], in
            `corner_order(plant)`.
        sole_corner_contact: 8 flags (1.0: that corner's normal force > contact_force).
        non_sole_normal_force: total normal force between the ground and all other robot
            geometries [N] (> 0: fall).
        self_contact_normal_force: total normal force between robot geometries [N] (the legs
            touching each other, with ``robot.self_collision: legs``; 0 otherwise).
    """

    def __init__(self, plant: MultibodyPlant, scene_graph: SceneGraph, instance: ModelInstanceIndex, *,
                 contact_force: float = 0.5):
        super().__init__()
        if not contact_force > 0:
            raise ValueError(f"contact_force={contact_force!r} must be a positive force [N]")
        self.contact_force = contact_force
        inspector = scene_graph.model_inspector()
        # (A corner's contact sphere is named after its frame: ``<corner frame>_sphere``.)
        corner_index = {f"{name}_sphere": i for i, name in enumerate(corner_order(plant))}
        # Geometry id -> corner index (0..7) or -1 for any other robot geometry.
        self._slot: dict = {}
        for b in plant.GetBodyIndices(instance):
            for gid in plant.GetCollisionGeometriesForBody(plant.get_body(b)):
                name = inspector.GetName(gid).split("::")[-1]
                self._slot[gid] = corner_index.get(name, -1)
        found = sorted(i for i in self._slot.values() if i >= 0)
        if found != list(range(8)):
            raise ValueError(
                "the robot model must have the 8 collision spheres "
                f"{sorted(corner_index)}; found {len(found)}"
            )
        self._contact = self.DeclareAbstractInputPort(
            "contact_results", AbstractValue.Make(ContactResults())
        )
        # Both outputs come from one pass over the contact results (a cache entry).
        self._cache = self.DeclareCacheEntry(
            "forces", ValueProducer(allocate=lambda: AbstractValue.Make((np.zeros(8), 0.0, 0.0)),
                                    calc=lambda c, v: v.set_value(self._forces(c))),
            {self._contact.ticket()})
        self.DeclareVectorOutputPort("sole_corner_normal_forces", 8, self._calc_corners,
                                     {self._cache.ticket()})
        self.DeclareVectorOutputPort(
            "sole_corner_contact", 8,
            lambda c, o: o.SetFromVector((self._cache.Eval(c)[0] > self.contact_force).astype(float)),
            {self._cache.ticket()})
        self.DeclareVectorOutputPort("non_sole_normal_force", 1, self._calc_other,
                                     {self._cache.ticket()})
        self.DeclareVectorOutputPort("self_contact_normal_force", 1,
                                     lambda c, o: o.SetFromVector([self._cache.Eval(c)[2]]),
                                     {self._cache.ticket()})

    def _forces(self, context: Context) -> tuple[np.ndarray, float, float]:
        results: ContactResults = self._contact.Eval(context)
        corners = np.zeros(8)
        other = inside = 0.0
        # (Each binding call and GeometryId hash costs ~1-2 us: the ids are read and looked up
        # once per pair.)
        for i in range(results.num_point_pair_contacts()):
            info = results.point_pair_contact_info(i)
            pair = info.point_pair()
            fn = abs(float(np.dot(info.contact_force(), pair.nhat_BA_W)))
            slot_a, slot_b = self._slot.get(pair.id_A), self._slot.get(pair.id_B)
            if slot_a is not None and slot_b is not None:
                inside += fn  # the robot touching itself, not the ground
                continue
            for slot in (slot_a, slot_b):
                if slot is None:
                    continue
                if slot >= 0:
                    corners[slot] += fn
                else:
                    other += fn
        return corners, other, inside

    def _calc_corners(self, context: Context, output: BasicVector) -> None:
        output.SetFromVector(self._cache.Eval(context)[0])

    def _calc_other(self, context: Context, output: BasicVector) -> None:
        output.SetFromVector([self._cache.Eval(context)[1]])
