"""`DisturbanceSource`: pushes on the physics robot, as externally applied spatial forces.

    state [q; v] ──►┌───────────────────┐──► applied_spatial_forces (to the plant)
                    │ DisturbanceSource │──► push_force [N], world frame (for the logs)
                    └───────────────────┘

Beyond the paper (which has no pushes): the scenario's ``disturbances`` list, each a constant
force on one body for ``duration`` seconds from ``start``, applied at a point fixed in the body.
The force is given in the world frame, or in the robot's heading frame (x forward, y left, z up,
turned by the torso's yaw at that instant, read from ``state``), so "a push from behind" means
the same thing on a turning walk. Pushes that overlap add up. The output is a direct function of
time (and of the state, only while a heading-frame push is active), evaluated at every plant
step; outside the pushes it is an empty list and reads no input.

Its config dataclass has no ``from __future__ import annotations``: Drake's YAML loader reads the
field types, which must be real types, not strings.
"""

import dataclasses as dc

import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.multibody.math import SpatialForce
from pydrake.multibody.plant import ExternallyAppliedSpatialForce, MultibodyPlant
from pydrake.systems.framework import Context, LeafSystem

from drake_limit_walk.robot.description import robot_description

DISTURBANCE_FRAMES = ("world", "heading")


@dc.dataclass
class Disturbance:
    """One push: a constant force on a body over [start, start + duration)."""

    # Start time [s].
    start: float = 1.0
    # How long the force acts [s].
    duration: float = 0.1
    # Body it acts on (a body of the robot model); empty: the robot's root body (its torso, the
    # description's ``root_body``).
    body: str = ""
    # Force [N]: [x, y, z] in `frame`. Or, for a horizontal push, leave it zero and give
    # `magnitude` and `direction_deg` (the form a sweep's axes take).
    force: list[float] = dc.field(default_factory=lambda: [0.0, 0.0, 0.0])
    # Horizontal push [N], towards `direction_deg` in `frame` (0 = +x: forward in the heading
    # frame, i.e. a push from behind; 90 = +y: to the left).
    magnitude: float = 0.0
    direction_deg: float = 0.0
    # Or the horizontal push by its impulse [N s] (ours): the force impulse / duration towards
    # `direction_deg` (give `impulse` or `magnitude`, not both).
    impulse: float = 0.0
    # "world" | "heading" (x forward, y left, z up, turned by the torso's yaw).
    frame: str = "heading"
    # Point of application in the body's frame [m].
    point: list[float] = dc.field(default_factory=lambda: [0.0, 0.0, 0.0])

    def force_in_frame(self) -> np.ndarray:
        """The force [N] in `frame`: `force`, or `magnitude` (or `impulse` / `duration`) towards
        `direction_deg`."""
        magnitude = self.impulse / self.duration if self.impulse else self.magnitude
        if magnitude:
            a = np.deg2rad(self.direction_deg)
            return magnitude * np.array([np.cos(a), np.sin(a), 0.0])
        return np.asarray(self.force, dtype=float)

    def validate(self, where: str = "disturbances[0]") -> None:
        """Raises ValueError naming the field, the value and what is allowed."""
        for name in ("start", "duration"):
            value = getattr(self, name)
            if not isinstance(value, (int, float)) or not np.isfinite(value) or value < 0:
                raise ValueError(f"{where}.{name}={value!r} must be a finite number >= 0 [s]")
        if not self.duration > 0:
            raise ValueError(f"{where}.duration={self.duration!r} must be > 0 [s]")
        for name in ("force", "point"):
            value = getattr(self, name)
            if len(value) != 3 or not np.all(np.isfinite(value)):
                raise ValueError(f"{where}.{name}={value!r} must be 3 finite numbers [x, y, z]")
        for name in ("magnitude", "direction_deg", "impulse"):
            value = getattr(self, name)
            if not isinstance(value, (int, float)) or not np.isfinite(value):
                raise ValueError(f"{where}.{name}={value!r} must be a finite number")
        if self.impulse < 0:
            raise ValueError(f"{where}.impulse={self.impulse!r} must be >= 0 [N s]; turn "
                             "direction_deg by 180 for the opposite push")
        if self.impulse and (self.magnitude or np.any(np.asarray(self.force) != 0)):
            raise ValueError(f"{where}: give impulse={self.impulse!r} (with direction_deg and duration) or "
                             "magnitude or force, not two of them")
        if self.magnitude < 0:
            raise ValueError(f"{where}.magnitude={self.magnitude!r} must be >= 0 [N]; turn "
                             "direction_deg by 180 for the opposite push")
        if self.magnitude and np.any(np.asarray(self.force) != 0):
            raise ValueError(f"{where}: give force={self.force!r} or magnitude={self.magnitude!r} "
                             "with direction_deg, not both")
        if self.frame not in DISTURBANCE_FRAMES:
            raise ValueError(f"{where}.frame={self.frame!r} is not one of {DISTURBANCE_FRAMES}")


def heading_yaw(R: np.ndarray) -> float:
    """Yaw of a rotation matrix's x axis projected on the ground [rad] (the heading)."""
    return float(np.arctan2(R[1, 0], R[0, 0]))


class DisturbanceSource(LeafSystem):
    """The scenario's pushes as a list of ``ExternallyAppliedSpatialForce`` (see module docstring).

    Input ports:
        state: the robot's [q; v] (the plant's state), read only during heading-frame pushes.
    Output ports:
        applied_spatial_forces: ``list[ExternallyAppliedSpatialForce]`` for the plant's
            ``applied_spatial_force`` input (empty outside the pushes).
        push_force: the total applied force [N], world frame (3).
    """

    def __init__(self, plant: MultibodyPlant, disturbances: list[Disturbance]):
        super().__init__()
        self._plant = plant
        self._plant_context = plant.CreateDefaultContext()
        root = robot_description(plant).root_body
        self._root = plant.GetBodyByName(root)
        self._pushes = []
        for i, d in enumerate(disturbances):
            d.validate(f"disturbances[{i}]")
            body = d.body or root
            if not plant.HasBodyNamed(body):
                raise ValueError(f"disturbances[{i}].body={d.body!r} is not a body of the robot; "
                                 f"e.g. {root!r}")
            self._pushes.append((d, plant.GetBodyByName(body).index()))
        self._state = self.DeclareVectorInputPort("state", plant.num_multibody_states())
        self.DeclareAbstractOutputPort(
            "applied_spatial_forces", lambda: AbstractValue.Make([ExternallyAppliedSpatialForce()]),
            self._calc_forces, {self.time_ticket(), self._state.ticket()})
        self.DeclareVectorOutputPort(
            "push_force", 3, lambda c, o: o.SetFromVector(sum(
                (f for _, f in self._active_forces(c)), np.zeros(3))),
            {self.time_ticket(), self._state.ticket()})

    def _active_forces(self, context: Context) -> list[tuple[int, np.ndarray]]:
        """(push index, world-frame force [N]) of the pushes acting at the context's time."""
        t = context.get_time()
        active = []
        yaw = None
        for i, (d, _) in enumerate(self._pushes):
            if not d.start <= t < d.start + d.duration:
                continue
            f = d.force_in_frame()
            if d.frame == "heading":
                if yaw is None:
                    self._plant.SetPositionsAndVelocities(self._plant_context, self._state.Eval(context))
                    yaw = heading_yaw(self._plant.EvalBodyPoseInWorld(
                        self._plant_context, self._root).rotation().matrix())
                c, s = np.cos(yaw), np.sin(yaw)
                f = np.array([c * f[0] - s * f[1], s * f[0] + c * f[1], f[2]])
            active.append((i, f))
        return active

    def _calc_forces(self, context: Context, value: AbstractValue) -> None:
        forces = []
        for i, f in self._active_forces(context):
            d, body_index = self._pushes[i]
            applied = ExternallyAppliedSpatialForce()
            applied.body_index = body_index
            applied.p_BoBq_B = np.asarray(d.point, dtype=float)
            applied.F_Bq_W = SpatialForce(tau=np.zeros(3), f=f)
            forces.append(applied)
        value.set_value(forces)
