"""The robot as a swappable sub-diagram: `MakePhysicsRobot` and `MakeIdealRobot`.

As manipulation's ``MakeHardwareStation(hardware=...)``, both builders return a Diagram named
"robot" with the same measured outputs, so the control loop is wired once:

    desired_joint_positions ──►┌──────────────────────────┐──► state [q; v]
    desired_joint_velocities ─►│ robot                    │──► measured_com_position, _velocity
    ik_positions ─────────────►│ (physics: servo + plant; │──► sole_corner_positions, _contact
    applied_spatial_forces ───►│                          │
                               │  ideal: state = IK)      │──► (physics) sole_corner_normal_forces,
                               └──────────────────────────┘      non_sole_normal_force,
                                                                 self_contact_normal_force,
                                                                 servo_saturation (python servo)

Inputs: the physics robot has a servo, so it takes the joint targets (``desired_joint_positions``
and the optional feed-forward ``desired_joint_velocities``, and the pushes of `AddDisturbances`
on ``applied_spatial_forces``); the ideal robot has none and takes
the IK's full solution (``ik_positions``), which becomes its state. Each exports only the
inputs it uses; `ConnectRobotInputs` connects what the robot has. Outputs: the estimators live
inside the robot (they read its state), so ``measured_*`` and the sole corners are the same
ports on both; the contact forces exist on the physics robot only. ``sole_corner_contact`` comes
from the corners' heights (`SoleCornerEstimator`, ``robot.contact_sensing: height``) or, on the
physics robot, from their forces (`ContactMonitor`, ``force``: any ground, e.g. a `terrain`).

Both set the plant's default positions to the standing posture ``q0``, so every fresh context
starts standing.
"""

from __future__ import annotations

import numpy as np
from pydrake.geometry import Meshcat
from pydrake.multibody.plant import MultibodyPlant
from pydrake.systems.framework import Diagram, DiagramBuilder, OutputPort

from drake_limit_walk.robot.plant import AddRobotPlant, RobotConfig
from drake_limit_walk.robot.terrain import TerrainConfig
from drake_limit_walk.systems.com_state_estimator import ComStateEstimator
from drake_limit_walk.systems.contact_monitor import ContactMonitor
from drake_limit_walk.systems.disturbance_source import Disturbance, DisturbanceSource
from drake_limit_walk.systems.ideal_robot import IdealRobot
from drake_limit_walk.systems.joint_servo import ConfigurePlantPd, JointServo, JointServoConfig
from drake_limit_walk.systems.sole_corner_estimator import SoleCornerEstimator

# The outputs both robots export.
MEASURED_OUTPUTS = ("state", "measured_com_position", "measured_com_velocity",
                    "sole_corner_positions", "sole_corner_contact")


def _AddEstimators(builder: DiagramBuilder, plant: MultibodyPlant, state: OutputPort, *,
                   contact_height: float, export_contact: bool = True) -> None:
    """The COM and sole-corner estimators on ``state``, their outputs exported (the height-based
    contact flags unless ``export_contact`` is False)."""
    estimator = builder.AddNamedSystem("com_state_estimator", ComStateEstimator(plant))
    builder.Connect(state, estimator.GetInputPort("measured_state"))
    corners = builder.AddNamedSystem("sole_corner_estimator", SoleCornerEstimator(
        plant, contact_height=contact_height))
    builder.Connect(state, corners.GetInputPort("measured_state"))
    builder.ExportOutput(state, "state")
    for name in ("measured_com_position", "measured_com_velocity"):
        builder.ExportOutput(estimator.GetOutputPort(name), name)
    for name in ("sole_corner_positions", "sole_corner_contact") if export_contact else ("sole_corner_positions",):
        builder.ExportOutput(corners.GetOutputPort(name), name)


def MakePhysicsRobot(robot: RobotConfig, servo: JointServoConfig, q0: np.ndarray, *,
                     meshcat: Meshcat | None = None,
                     visualizer_publish_period: float = 1.0 / 30,
                     terrain: TerrainConfig | None = None) -> Diagram:
    """The robot in MultibodyPlant with contact, the `JointServo` and the estimators.

    With ``servo.implementation == "plant"`` the servo feeds the plant's desired-state input
    (the plant's own PD controllers, configured before Finalize); with ``"python"`` it computes
    the actuation at every plant step.

    Args:
        robot: the robot's settings (plant, contact, model, the sole corners' contact height).
        servo: the servo's gains and motor limits.
        q0: the standing posture (the plant's default positions).
        meshcat: optional Meshcat to draw in (the caller binds it to localhost).
        visualizer_publish_period: Meshcat's publish period [s].
        terrain: the ground's boxes (None: the flat floor).
    """
    builder = DiagramBuilder()
    pd = servo.implementation == "plant"
    handles = AddRobotPlant(
        builder, robot, meshcat=meshcat, visualizer_publish_period=visualizer_publish_period,
        before_finalize=(lambda p, instance: ConfigurePlantPd(p, instance, servo)) if pd else None,
        terrain=terrain)
    plant = handles.plant
    plant.SetDefaultPositions(q0)
    joint_servo = builder.AddNamedSystem("joint_servo", JointServo(plant, servo))
    if pd:
        builder.Connect(joint_servo.GetOutputPort("desired_state"),
                        plant.get_desired_state_input_port(handles.model_instance))
    else:
        builder.Connect(plant.get_state_output_port(), joint_servo.GetInputPort("measured_state"))
        builder.Connect(joint_servo.GetOutputPort("actuation"), plant.get_actuation_input_port())
        builder.ExportOutput(joint_servo.GetOutputPort("torque_saturated"), "servo_saturation")
    for name in ("desired_joint_positions", "desired_joint_velocities"):
        builder.ExportInput(joint_servo.GetInputPort(name), name)
    builder.ExportInput(plant.get_applied_spatial_force_input_port(), "applied_spatial_forces")
    by_force = robot.contact_sensing == "force"
    _AddEstimators(builder, plant, plant.get_state_output_port(), contact_height=robot.contact_height,
                   export_contact=not by_force)
    monitor = builder.AddNamedSystem("contact_monitor", ContactMonitor(
        plant, handles.scene_graph, handles.model_instance, contact_force=robot.contact_force))
    builder.Connect(plant.get_contact_results_output_port(), monitor.GetInputPort("contact_results"))
    for name in ("sole_corner_normal_forces", "non_sole_normal_force", "self_contact_normal_force") + (
            ("sole_corner_contact",) if by_force else ()):
        builder.ExportOutput(monitor.GetOutputPort(name), name)
    diagram = builder.Build()
    diagram.set_name("robot")
    return diagram


def MakeIdealRobot(plant: MultibodyPlant, q0: np.ndarray, *, period: float, offset: float,
                   contact_height: float) -> Diagram:
    """The kinematic robot of the paper's simulation: its state is the IK solution.

    Args:
        plant: a finalized kinematic plant (its default positions are set to ``q0``).
        q0: the standing posture.
        period, offset: of the `IdealRobot`'s copy of the IK [s].
        contact_height: corner height below which a sole corner is in contact [m].
    """
    plant.SetDefaultPositions(q0)
    builder = DiagramBuilder()
    ideal = builder.AddNamedSystem("ideal_robot", IdealRobot(
        plant, period=period, offset=offset, initial_positions=q0))
    builder.ExportInput(ideal.GetInputPort("ik_positions"), "ik_positions")
    _AddEstimators(builder, plant, ideal.GetOutputPort("state"), contact_height=contact_height)
    diagram = builder.Build()
    diagram.set_name("robot")
    return diagram


def AddDisturbances(builder: DiagramBuilder, robot: Diagram,
                    disturbances: list[Disturbance]) -> OutputPort | None:
    """The scenario's pushes on the physics robot; returns the ``push_force`` port to log (None
    when there are none). The ideal robot has no dynamics to push: an error names the setting."""
    if not disturbances:
        return None
    if not robot.HasInputPort("applied_spatial_forces"):
        raise ValueError("disturbances act on the physics robot only; set walking.robot=physics "
                         "or remove the disturbances")
    source = builder.AddNamedSystem("disturbance_source", DisturbanceSource(
        robot.GetSubsystemByName("plant"), disturbances))
    builder.Connect(robot.GetOutputPort("state"), source.GetInputPort("state"))
    builder.Connect(source.GetOutputPort("applied_spatial_forces"),
                    robot.GetInputPort("applied_spatial_forces"))
    return source.GetOutputPort("push_force")


def ConnectRobotInputs(builder: DiagramBuilder, robot: Diagram, sources: dict[str, OutputPort]) -> None:
    """Connects each input the robot has from ``sources`` (input name -> output port)."""
    for name, port in sources.items():
        if robot.HasInputPort(name):
            builder.Connect(port, robot.GetInputPort(name))
