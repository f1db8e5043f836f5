"""A humanoid (the paper's mighty by default) in a Drake `MultibodyPlant` with contact.

`AddRobotPlant(builder, config, meshcat=None)` adds the plant, its `SceneGraph`, the ground and
(optionally) a Meshcat visualizer to a `DiagramBuilder`, and returns `RobotHandles` with the
plant, the model instance and the robot's `RobotDescription` (``robot.yaml`` beside its model:
the names of its legs, soles and corners, which the rest of the package looks up with
`robot_description(plant)`). `MakeRobotPlant(config)` is the stand-alone plant for kinematics.
``AddMightyPlant`` / ``MakeMightyPlant`` / ``MightyHandles`` are the earlier names of the same.

Decisions (see also ``docs/robot.md`` and ``docs/robots.md``):

- **Arms**: the default model keeps the arm joints actuated; the servo holds them at the
  nominal (zero) posture, so their motors and their inertia act as on the real robot.
  ``arms: "fixed"`` loads the description's ``fixed_arms_model`` (mighty's
  ``mighty_fixed_arms.sdf`` welds them at the same posture: 8 fewer degrees of freedom, the
  same mass distribution).
- **Contact**: point contact between four small spheres per sole and the ground's boxes (`terrain`); every
  other link has a box, so a fall shows up as a non-sole contact. Contact inside the robot:
  ``self_collision`` "legs" (default, ours: the legs' shanks, foot boxes and sole spheres against
  each other) or "none" (every pair filtered, as the paper ignores self-collision).
- **Floating base**: the root body ``body`` is a free body; its quaternion is part of q.
"""


import dataclasses as dc
import typing
from pathlib import Path

import numpy as np
from pydrake.geometry import (
    AddContactMaterial,
    Box,
    CollisionFilterDeclaration,
    GeometrySet,
    Meshcat,
    MeshcatVisualizer,
    MeshcatVisualizerParams,
    ProximityProperties,
    Role,
    RoleAssign,
    SceneGraph,
)
from pydrake.math import RigidTransform, RollPitchYaw
from pydrake.multibody.parsing import Parser
from pydrake.multibody.plant import (
    AddMultibodyPlant,
    CoulombFriction,
    MultibodyPlant,
    MultibodyPlantConfig,
)
from pydrake.multibody.tree import ModelInstanceIndex
from pydrake.systems.framework import DiagramBuilder

from drake_limit_walk.robot.description import (  # noqa: F401 (re-exported: the sides and corners by role)
    CORNERS,
    SIDES,
    RobotDescription,
    RobotDescriptionError,
    description_by_name,
    load_robot_description,
    models_dir,
    robot_description,
)
from drake_limit_walk.robot.terrain import TerrainConfig, terrain_boxes


@dc.dataclass
class ContactConfig:
    """Contact parameters of the sole spheres (and every other robot box) against the ground."""

    # Coulomb friction coefficient, static and dynamic [-].
    friction: float = 1.0
    # Point-contact stiffness of each geometry [N/m].
    point_stiffness: float = 5.0e5
    # Hunt-Crossley dissipation [s/m] (used by the "lagged" and "similar" approximations).
    hunt_crossley_dissipation: float = 20.0
    # SAP relaxation time [s] (used by the "sap" approximation).
    relaxation_time: float = 0.01


def _default_plant_config() -> MultibodyPlantConfig:
    return MultibodyPlantConfig(
        time_step=1e-3, discrete_contact_approximation="lagged", contact_model="point"
    )


@dc.dataclass
class RobotConfig:
    """How the robot is built. Loaded from YAML as part of a scenario."""

    # The robot: a bundled one (a folder of ``models/`` with a ``robot.yaml``: "mighty", the
    # paper's robot, or "jvrc1"), or the ``name`` of the description in ``description``.
    name: str = "mighty"
    # A user's robot description (a ``robot.yaml``, or the folder holding one; see
    # docs/robots.md); empty: the bundled robot ``name``.
    description: str = ""
    # Model file (SDF or URDF) overriding the description's; empty: the description's.
    model_file: str = ""
    # "servoed": arm joints actuated, held at the nominal posture by the servo (default);
    # "fixed": the arm joints are welded at the same posture.
    arms: str = "servoed"
    # Drake's plant settings: time step [s], contact approximation ("sap" | "similar" | "lagged").
    plant: MultibodyPlantConfig = dc.field(default_factory=_default_plant_config)
    contact: ContactConfig = dc.field(default_factory=ContactConfig)
    # Collision inside the robot: "none" (every pair filtered, as the paper) | "legs" (ours:
    # the two legs' shanks, foot boxes and sole spheres collide with each other; adjacent links
    # and everything else stay filtered).
    self_collision: str = "legs"
    # Height [m] at which to weld the torso to the world (a robot hanging in a test rig, for
    # servo bench tests); None (default) leaves the floating base free.
    welded_base_height: typing.Optional[float] = None  # (typing.Optional: Drake's YAML needs it)
    # How the robot senses which sole corners touch the ground (the contact flags, and so the
    # support region S and the touchdowns of the controller; ours): "height" (a corner below
    # contact_height, the floor taken to be z = 0; the only one the ideal robot has) | "force"
    # (the physics robot's corner spheres carrying more than contact_force; any ground).
    contact_sensing: str = "height"
    # Height below which a sole corner counts as in contact [m] ("height"; ours).
    contact_height: float = 1e-3
    # Normal force above which a sole corner counts as in contact [N] ("force"; ours: about
    # 1 % of the robot's weight).
    contact_force: float = 0.5

    def robot_description(self) -> RobotDescription:
        """The robot's description (`robot.description`), loaded and validated."""
        if self.description:
            d = load_robot_description(self.description)
            if d.name != self.name:
                raise RobotDescriptionError(
                    f"robot.name={self.name!r} but the description {self.description!r} describes {d.name!r}: "
                    f"set robot.name={d.name}")
            return d
        return description_by_name(self.name)

    def validate(self) -> None:
        """Raises ValueError naming the field and what is allowed."""
        description = self.robot_description()
        if self.arms not in ("servoed", "fixed"):
            raise ValueError(f"robot.arms={self.arms!r} is not one of 'servoed', 'fixed'")
        if not self.model_file:
            description.model_file(self.arms)  # (raises if the robot has no fixed-arms model)
        if self.self_collision not in SELF_COLLISION_MODES:
            raise ValueError(f"robot.self_collision={self.self_collision!r} is not one of {SELF_COLLISION_MODES}")
        if self.contact_sensing not in CONTACT_SENSING_MODES:
            raise ValueError(f"robot.contact_sensing={self.contact_sensing!r} is not one of {CONTACT_SENSING_MODES}")
        if not (np.isfinite(self.contact_force) and self.contact_force > 0):
            raise ValueError(f"robot.contact_force={self.contact_force!r} must be a positive force [N]")
        if not (np.isfinite(self.contact_height) and self.contact_height > 0):
            raise ValueError(f"robot.contact_height={self.contact_height!r} must be a positive height [m]")
        ts = self.plant.time_step
        if not np.isfinite(ts) or ts <= 0:
            raise ValueError(
                f"robot.plant.time_step={ts!r} must be a positive number of seconds "
                "(a discrete plant: the continuous one ignores joint limits)"
            )
        if ts > 0.01:
            raise ValueError(f"robot.plant.time_step={ts!r} s is too coarse for contact; use <= 0.01")
        allowed = ("sap", "similar", "lagged")
        if self.plant.discrete_contact_approximation not in allowed:
            raise ValueError(
                "robot.plant.discrete_contact_approximation="
                f"{self.plant.discrete_contact_approximation!r} is not one of {allowed}"
            )
        if self.plant.contact_model != "point":
            raise ValueError(
                f"robot.plant.contact_model={self.plant.contact_model!r}: only 'point' is "
                "supported (the sole-corner spheres are point-contact geometry)"
            )
        h = self.welded_base_height
        if h is not None and (not np.isfinite(h) or h <= 0):
            raise ValueError(f"robot.welded_base_height={h!r} must be a positive height or null")
        c = self.contact
        for name in ("friction", "point_stiffness"):
            value = getattr(c, name)
            if not np.isfinite(value) or value <= 0:
                raise ValueError(f"robot.contact.{name}={value!r} must be positive")
        for name in ("hunt_crossley_dissipation", "relaxation_time"):
            value = getattr(c, name)
            if not np.isfinite(value) or value < 0:
                raise ValueError(f"robot.contact.{name}={value!r} must be >= 0")

    def resolved_model_file(self) -> Path:
        if self.model_file:
            return Path(self.model_file)
        return self.robot_description().model_file(self.arms)


SELF_COLLISION_MODES = ("none", "legs")
CONTACT_SENSING_MODES = ("height", "force")
def leg_geometries(plant: MultibodyPlant, scene_graph: SceneGraph, instance: ModelInstanceIndex,
                   side: str, description: RobotDescription) -> list:
    """The collision geometry ids of one leg (the description's ``leg_collision``: for mighty the
    shank, the foot box and the sole spheres)."""
    inspector = scene_graph.model_inspector()
    wanted = set(description.leg_collision_names(side))
    ids = [gid for b in plant.GetBodyIndices(instance) for gid in plant.GetCollisionGeometriesForBody(plant.get_body(b))
           if inspector.GetName(gid).split("::")[-1] in wanted]
    if len(ids) != len(wanted):
        raise RobotDescriptionError(f"{side}.leg_collision: the robot model must have the collision geometries "
                                    f"{sorted(wanted)}")
    return ids


def foot_outlines(config: RobotConfig | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Per foot (left, right): the vertices of its leg's collision boxes (the description's
    ``leg_collision`` boxes, e.g. mighty's ankle box and shank) in its sole frame at the zero
    posture, k x 3 [m]; z is each vertex's height above the sole frame. The told-terrain
    foothold keeps the ground under each vertex below it (`walking.stepping`): a sole whose
    corners clear an edge can still land its ankle box on it. From a plant with a scene graph,
    built here once (the controller's own plant has none)."""
    config = config or RobotConfig()
    description = config.robot_description()
    builder = DiagramBuilder()
    plant, scene_graph = AddMultibodyPlant(config.plant, builder)
    instance = load_model(plant, config.resolved_model_file(), description)
    plant.Finalize()
    inspector = scene_graph.model_inspector()
    context = plant.CreateDefaultContext()
    signs = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)], float)
    outlines = []
    for side in SIDES:
        X_WS = plant.GetFrameByName(description.sole_frame_name(side)).CalcPoseInWorld(context)
        vertices = []
        for gid in leg_geometries(plant, scene_graph, instance, side, description):
            shape = inspector.GetShape(gid)
            if not isinstance(shape, Box):
                continue
            X_WG = plant.EvalBodyPoseInWorld(context, plant.GetBodyFromFrameId(inspector.GetFrameId(gid))) \
                @ inspector.GetPoseInFrame(gid)
            half = np.array([shape.width(), shape.depth(), shape.height()]) / 2
            vertices.extend((X_WS.inverse() @ X_WG).multiply((signs * half).T).T)
        outlines.append(np.array(vertices).reshape(-1, 3))
    return outlines[0], outlines[1]


@dc.dataclass
class RobotHandles:
    """What `AddRobotPlant` returns."""

    plant: MultibodyPlant
    scene_graph: SceneGraph
    model_instance: ModelInstanceIndex
    visualizer: MeshcatVisualizer | None
    config: RobotConfig
    description: RobotDescription


def load_model(plant: MultibodyPlant, model_file: Path, description: RobotDescription) -> ModelInstanceIndex:
    """Parses the robot model into ``plant`` with a clear error if it is missing, malformed or not
    the robot ``description`` describes."""
    if not model_file.is_file():
        raise FileNotFoundError(
            f"robot model file {str(model_file)!r} does not exist "
            "(regenerate it with `python -m drake_limit_walk.robot.model_generator`)"
        )
    parser = Parser(plant)
    package_xml = model_file.parent / "package.xml"
    if package_xml.is_file():
        parser.package_map().AddPackageXml(str(package_xml))
    try:
        (instance,) = parser.AddModels(str(model_file))
    except Exception as e:  # Drake raises RuntimeError/SyntaxError with the parser's text
        raise ValueError(f"robot model file {str(model_file)!r} could not be parsed: {e}") from e
    if plant.GetModelInstanceName(instance) != description.name:
        raise RobotDescriptionError(
            f"robot model file {str(model_file)!r} holds the model {plant.GetModelInstanceName(instance)!r}, "
            f"not {description.name!r} (the description's name)")
    if not plant.HasBodyNamed(description.root_body, instance):
        raise RobotDescriptionError(
            f"robot model file {str(model_file)!r} has no body named {description.root_body!r} (root_body)")
    return instance


def _assign_contact_properties(
    plant: MultibodyPlant, scene_graph: SceneGraph, instance: ModelInstanceIndex, c: ContactConfig
) -> None:
    for body_index in plant.GetBodyIndices(instance):
        for gid in plant.GetCollisionGeometriesForBody(plant.get_body(body_index)):
            props = ProximityProperties()
            AddContactMaterial(
                dissipation=c.hunt_crossley_dissipation,
                point_stiffness=c.point_stiffness,
                friction=CoulombFriction(c.friction, c.friction),
                properties=props,
            )
            props.AddProperty("material", "relaxation_time", c.relaxation_time)
            scene_graph.AssignRole(plant.get_source_id(), gid, props, RoleAssign.kReplace)


def AddRobotPlant(
    builder: DiagramBuilder,
    config: RobotConfig | None = None,
    *,
    meshcat: Meshcat | None = None,
    visualizer_publish_period: float = 1.0 / 32,
    before_finalize: typing.Callable[[MultibodyPlant, ModelInstanceIndex], None] | None = None,
    terrain: TerrainConfig | None = None,
) -> RobotHandles:
    """Adds the robot + ground to ``builder`` (plant and scene graph named "plant", "scene_graph").

    Args:
        builder: the diagram builder.
        config: robot, plant and contact settings (validated here).
        meshcat: a Meshcat to draw the robot in (illustration geometry), or None.
        visualizer_publish_period: Meshcat publish period [s].
        before_finalize: called with (plant, model instance) just before ``Finalize``, for
            settings Drake accepts only then (e.g. the actuators' PD gains, joint damping).
        terrain: the ground's boxes and rough floor (`robot.terrain`; None: the flat floor),
            each registered as collision and illustration geometry named as in `terrain_boxes`.

    Returns:
        RobotHandles with the finalized plant.
    """
    config = config or RobotConfig()
    config.validate()
    description = config.robot_description()
    plant, scene_graph = AddMultibodyPlant(config.plant, builder)
    instance = load_model(plant, config.resolved_model_file(), description)
    _assign_contact_properties(plant, scene_graph, instance, config.contact)

    # Ground: boxes (rather than a HalfSpace: Drake warns that half-spaces do not support
    # deformable contact, and a box is as good a floor for point contact), for contact and to see.
    ground_props = ProximityProperties()
    AddContactMaterial(
        dissipation=config.contact.hunt_crossley_dissipation,
        point_stiffness=config.contact.point_stiffness,
        friction=CoulombFriction(config.contact.friction, config.contact.friction),
        properties=ground_props,
    )
    ground_props.AddProperty("material", "relaxation_time", config.contact.relaxation_time)
    world = plant.world_body()
    for spec in terrain_boxes(terrain or TerrainConfig()):
        X = RigidTransform(RollPitchYaw(spec.rpy), spec.centre)
        box = Box(*spec.size)
        plant.RegisterCollisionGeometry(world, X, box, spec.name, ground_props)
        colour = [0.85, 0.85, 0.8, 1.0] if spec.name.startswith("ground") else [0.72, 0.62, 0.5, 1.0]
        plant.RegisterVisualGeometry(world, X, box, f"{spec.name}_visual", np.array(colour))

    # Filter all contact inside the robot (the paper's "none"); "legs" (the default) allows the
    # two legs' geometries (`leg_geometries`) against each other again.
    robot_geometries = GeometrySet(
        [
            gid
            for b in plant.GetBodyIndices(instance)
            for gid in plant.GetCollisionGeometriesForBody(plant.get_body(b))
        ]
    )
    declaration = CollisionFilterDeclaration().ExcludeWithin(robot_geometries)
    if config.self_collision == "legs":
        left, right = (GeometrySet(leg_geometries(plant, scene_graph, instance, side, description)) for side in SIDES)
        declaration.AllowBetween(left, right)
    scene_graph.collision_filter_manager().Apply(declaration)

    if config.welded_base_height is not None:
        plant.WeldFrames(
            plant.world_frame(),
            plant.GetBodyByName(description.root_body, instance).body_frame(),
            RigidTransform([0.0, 0.0, config.welded_base_height]),
        )
    if before_finalize is not None:
        before_finalize(plant, instance)
    plant.Finalize()
    description.check_model(plant, config.arms)
    visualizer = None
    if meshcat is not None:
        params = MeshcatVisualizerParams(role=Role.kIllustration, publish_period=visualizer_publish_period)
        visualizer = MeshcatVisualizer.AddToBuilder(builder, scene_graph, meshcat, params)
    return RobotHandles(plant, scene_graph, instance, visualizer, config, description)


def MakeRobotPlant(config: RobotConfig | None = None) -> MultibodyPlant:
    """A stand-alone finalized plant (no scene graph) for kinematics: IK, tests, benchmarks."""
    config = config or RobotConfig()
    config.validate()
    description = config.robot_description()
    plant = MultibodyPlant(config.plant.time_step)
    load_model(plant, config.resolved_model_file(), description)
    plant.Finalize()
    description.check_model(plant, config.arms)
    return plant


# The earlier names (mighty was the only robot).
AddMightyPlant = AddRobotPlant
MakeMightyPlant = MakeRobotPlant
MightyHandles = RobotHandles


def actuated_joint_names(plant: MultibodyPlant) -> list[str]:
    """Joint names in actuator (= actuation vector) order."""
    return [
        plant.get_joint_actuator(a).joint().name() for a in plant.GetJointActuatorIndices()
    ]


def nominal_joint_positions(plant: MultibodyPlant) -> np.ndarray:
    """Nominal posture, actuation order: every joint at zero, clipped into its limits [rad]."""
    out = []
    for a in plant.GetJointActuatorIndices():
        joint = plant.get_joint_actuator(a).joint()
        out.append(np.clip(0.0, joint.position_lower_limits()[0], joint.position_upper_limits()[0]))
    return np.array(out)
