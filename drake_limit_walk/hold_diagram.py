"""`MakeHoldDiagram(scenario, meshcat=None)`: the robot in physics, the servo holding a posture.

The foundation's "stand" run, and the cost floor of the walking benchmark: the physics robot of
`MakePhysicsRobot` (same plant, contact, servo and estimators as the walking loop) with a constant
joint target, the standing posture at ``scenario.initial_com_height``.
"""

from __future__ import annotations

from pydrake.geometry import Meshcat
from pydrake.systems.framework import DiagramBuilder
from pydrake.systems.primitives import ConstantVectorSource

from drake_limit_walk.built_diagram import AddLoggers, BuiltDiagram, joint_positions_from_q
from drake_limit_walk.ik.posture import SolveStandingPosture
from drake_limit_walk.robot.plant import MakeRobotPlant
from drake_limit_walk.robot_diagrams import AddDisturbances, MakePhysicsRobot
from drake_limit_walk.scenario import Scenario

# The ports every robot run logs (the robot's measured outputs and its contact forces).
ROBOT_LOGS = {"state": "state", "com_position": "measured_com_position",
              "com_velocity": "measured_com_velocity", "corner_forces": "sole_corner_normal_forces",
              "non_sole_force": "non_sole_normal_force", "self_contact_force": "self_contact_normal_force",
              "servo_saturation": "servo_saturation"}


def MakeHoldDiagram(scenario: Scenario, meshcat: Meshcat | None = None) -> BuiltDiagram:
    """The robot + servo holding the initial standing posture (no walking controller).

    Args:
        scenario: the run's settings (robot, servo gains, initial COM height, logging).
        meshcat: optional Meshcat to draw in (the caller creates it; localhost by default).
    """
    q0 = SolveStandingPosture(MakeRobotPlant(scenario.robot), scenario.initial_com_height)
    builder = DiagramBuilder()
    robot = builder.AddSystem(MakePhysicsRobot(
        scenario.robot, scenario.servo, q0, meshcat=meshcat,
        visualizer_publish_period=1.0 / scenario.record.replay_fps, terrain=scenario.terrain))
    plant = robot.GetSubsystemByName("plant")
    target = builder.AddNamedSystem(
        "posture_command", ConstantVectorSource(joint_positions_from_q(plant, q0)))
    builder.Connect(target.get_output_port(), robot.GetInputPort("desired_joint_positions"))
    logged = {k: robot.GetOutputPort(v) for k, v in ROBOT_LOGS.items() if robot.HasOutputPort(v)}
    push_force = AddDisturbances(builder, robot, scenario.disturbances)
    if push_force is not None:
        logged["push_force"] = push_force
    loggers = AddLoggers(builder, logged, scenario.record.log_period)
    diagram = builder.Build()
    diagram.set_name(f"{scenario.robot.name}_hold")
    return BuiltDiagram(diagram, plant, loggers, q0, scenario.robot)
