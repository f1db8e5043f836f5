"""`MakeWalkingDiagram(scenario, meshcat=None)`: the paper's Fig. 2 as one Drake diagram.

    command_schedule ─► walking_controller ──zmp, f_z──► reference_com_integrator
                          ▲   │ foot poses, torso,        │ dp (state)
                          │   │ contact weights           ▼
       actual COM state ──┘   │                      velocity_mitigation ─ dp* ─┐
                              ▼                                                 ▼
                        task_weights ─────────────────────────────────► prioritized_ik
                                                                           │ q_d (state)
          achieved COM (the saturated p, v) ◄──────────────────────────────┤
          ─► controller, integrator, mitigation, weights (actual_com: "ik") ▼
                                                           joint_servo ─► plant (physics)
                                                           or ideal_robot (state = IK)
          measured COM ◄─ com_state_estimator ◄─ robot state   (actual_com: "measured")
          sole corners ◄─ sole_corner_estimator ◄─ robot state ─► walking_controller

Sequencing within one control tick k (period dt): the controller's stepping state and the
integrator update at t_k (offset 0), reading the previous tick's actual COM p[k-1], v[k-1]; the
mitigation and the IK update at t_k + STAGE_OFFSET, reading the integrator's new dp[k] and still
p[k-1] (the IK has not updated yet): eqs. 8-12 apply in the paper's order within one tick, with
no extra delay. The ideal robot copies the IK at t_k + 2 STAGE_OFFSET.

Every block is connected by port name; the diagram's Graphviz reads like Fig. 2.
"""

from __future__ import annotations

import dataclasses as dc

import numpy as np
from pydrake.geometry import Meshcat
from pydrake.multibody.plant import MultibodyPlant
from pydrake.systems.framework import Context, Diagram, DiagramBuilder
from pydrake.systems.primitives import VectorLogSink

from drake_limit_walk.systems.com_state_estimator import ComStateEstimator
from drake_limit_walk.systems.command_schedule import CommandSchedule
from drake_limit_walk.systems.contact_monitor import ContactMonitor
from drake_limit_walk.diagrams import AddLoggers, joint_positions_from_q
from drake_limit_walk.systems.ideal_robot import IdealRobot
from drake_limit_walk.ik.solver import IkConfig
from drake_limit_walk.systems.joint_servo import JointServo
from drake_limit_walk.ik.posture import SolveStandingPosture
from drake_limit_walk.systems.prioritized_ik import PrioritizedIK
from drake_limit_walk.systems.reference_com_integrator import ReferenceComIntegrator
from drake_limit_walk.robot.plant import (
    AddMightyPlant,
    MakeMightyPlant,
    MightyHandles,
    actuated_joint_names,
)
from drake_limit_walk.experiments.scenario import Scenario
from drake_limit_walk.systems.sole_corner_estimator import SoleCornerEstimator
from drake_limit_walk.systems.task_weight_scheduler import TaskWeightScheduler
from drake_limit_walk.systems.torso_stabilizer import TorsoStabilizer
from drake_limit_walk.systems.velocity_mitigation import VelocityMitigation
from drake_limit_walk.systems.walking_controller import WalkingController

# Offset of the mitigation + IK stage after the controller + integrator stage [s].
STAGE_OFFSET = 1e-4


@dc.dataclass
class WalkingDiagram:
    """A built walking diagram and what the runner needs."""

    diagram: Diagram
    # The plant whose state layout the logs use (the simulated one, or the kinematic one of the
    # ideal robot).
    plant: MultibodyPlant
    # The physics robot's handles (None for the ideal robot).
    robot: MightyHandles | None
    loggers: dict[str, VectorLogSink]
    systems: dict[str, object]
    q0: np.ndarray

    def set_initial_state(self, root_context: Context) -> None:
        """The standing posture: the physics plant's state (the IK and ideal robot start there)."""
        if self.robot is not None:
            plant_context = self.plant.GetMyMutableContextFromRoot(root_context)
            self.plant.SetPositions(plant_context, self.q0)
            self.plant.SetVelocities(plant_context, np.zeros(self.plant.num_velocities()))


def _ik_config(scenario: Scenario) -> IkConfig:
    w = scenario.walking
    cfg = dc.replace(w.ik)
    if w.mitigation == "recompute":
        cfg.recompute_body_speed = w.recompute_body_speed
    return cfg


def MakeWalkingDiagram(scenario: Scenario, meshcat: Meshcat | None = None, *,
                       log: bool = True) -> WalkingDiagram:
    """The whole loop of Fig. 2 for ``scenario`` (robot: physics or ideal).

    Args:
        scenario: a validated scenario with ``controller: walking``.
        meshcat: optional Meshcat for live drawing (physics robot only; localhost by the caller).
        log: add the loggers (False: the control loop alone, e.g. to draw the diagram).
    """
    w = scenario.walking
    dt = w.period
    builder = DiagramBuilder()
    kin_plant = MakeMightyPlant(scenario.robot)  # kinematics for the IK and the controller
    robot = None
    if w.robot == "physics":
        robot = AddMightyPlant(builder, scenario.robot, meshcat=meshcat,
                               visualizer_publish_period=1.0 / scenario.record.replay_fps)
        plant = robot.plant
    else:
        plant = kin_plant
    q0 = SolveStandingPosture(kin_plant, scenario.initial_com_height)
    mass = kin_plant.CalcTotalMass(kin_plant.CreateDefaultContext())
    kin_context = kin_plant.CreateDefaultContext()
    kin_plant.SetPositions(kin_context, q0)
    com0 = kin_plant.CalcCenterOfMassPositionInWorld(kin_context)
    from drake_limit_walk.ik.solver import PrioritizedIkSolver

    feet0 = []
    for X in PrioritizedIkSolver(kin_plant, _ik_config(scenario)).foot_poses_from_q(q0):
        from pydrake.math import RollPitchYaw

        feet0.extend([*X.translation(), *RollPitchYaw(X.rotation()).vector()])
    feet0 = np.array(feet0)

    add = builder.AddNamedSystem
    schedule = add("command_schedule", CommandSchedule(w.schedule))
    controller = add("walking_controller", WalkingController(
        kin_plant, w.controller, mass=mass, period=dt, initial_foot_poses=feet0, offset=0.0))
    integrator = add("reference_com_integrator", ReferenceComIntegrator(
        w.integrator, mass=mass, period=dt, initial_com=com0, offset=0.0))
    mitigation = add("velocity_mitigation", VelocityMitigation(
        "gap" if w.mitigation == "gap" else "none", period=dt, epsilon=w.mitigation_epsilon,
        previous=w.mitigation_previous, offset=STAGE_OFFSET, initial_com=com0))
    ikc = _ik_config(scenario)
    weights = add("task_weights", TaskWeightScheduler(
        foot_weight=ikc.foot_weight, com_weight=ikc.com_weight, torso_weight=ikc.torso_weight,
        posture_weight=ikc.posture_weight, gap_scaling=w.gap_scaled_com_weight,
        gap_epsilon=w.gap_epsilon))
    ik = add("prioritized_ik", PrioritizedIK(
        kin_plant, ikc, period=dt, initial_positions=q0,
        actuated_joint_names=actuated_joint_names(plant) if robot else actuated_joint_names(kin_plant),
        offset=STAGE_OFFSET))

    if robot is not None:
        servo = add("joint_servo", JointServo(plant, scenario.servo))
        stabilizer = add("torso_stabilizer", TorsoStabilizer(
            plant, kin_plant, w.stabilizer, period=dt, offset=2 * STAGE_OFFSET,
            initial_joint_positions=joint_positions_from_q(plant, q0)))
        builder.Connect(ik.GetOutputPort("desired_joint_positions"), stabilizer.GetInputPort("desired_joint_positions"))
        builder.Connect(ik.GetOutputPort("ik_positions"), stabilizer.GetInputPort("ik_positions"))
        builder.Connect(plant.get_state_output_port(), stabilizer.GetInputPort("measured_state"))
        builder.Connect(controller.GetOutputPort("stepping_state"), stabilizer.GetInputPort("stepping_state"))
        builder.Connect(stabilizer.GetOutputPort("stabilized_joint_positions"),
                        servo.GetInputPort("desired_joint_positions"))
        if w.servo_velocity_feedforward:
            builder.Connect(ik.GetOutputPort("desired_joint_velocities"),
                            servo.GetInputPort("desired_joint_velocities"))
        builder.Connect(plant.get_state_output_port(), servo.GetInputPort("measured_state"))
        builder.Connect(servo.GetOutputPort("actuation"), plant.get_actuation_input_port())
        state_port = plant.get_state_output_port()
        monitor = add("contact_monitor", ContactMonitor(plant, robot.scene_graph, robot.model_instance))
        builder.Connect(plant.get_contact_results_output_port(), monitor.GetInputPort("contact_results"))
    else:
        ideal = add("ideal_robot", IdealRobot(kin_plant, period=dt, offset=2 * STAGE_OFFSET,
                                              initial_positions=q0))
        builder.Connect(ik.GetOutputPort("ik_positions"), ideal.GetInputPort("ik_positions"))
        state_port = ideal.GetOutputPort("state")
        monitor = None

    estimator = add("com_state_estimator", ComStateEstimator(plant))
    builder.Connect(state_port, estimator.GetInputPort("measured_state"))
    if robot is not None:
        for name in ("measured_com_position", "measured_com_velocity"):
            builder.Connect(estimator.GetOutputPort(name), stabilizer.GetInputPort(name))
        for name in ("achieved_com_position", "achieved_com_velocity"):
            builder.Connect(ik.GetOutputPort(name), stabilizer.GetInputPort(name))
    corners = add("sole_corner_estimator", SoleCornerEstimator(
        plant, contact_height=w.controller.contact_height))
    builder.Connect(state_port, corners.GetInputPort("measured_state"))

    if w.actual_com == "ik":
        actual_p = ik.GetOutputPort("achieved_com_position")
        actual_v = ik.GetOutputPort("achieved_com_velocity")
    else:
        actual_p = estimator.GetOutputPort("measured_com_position")
        actual_v = estimator.GetOutputPort("measured_com_velocity")

    c = builder.Connect
    c(schedule.GetOutputPort("walking_command"), controller.GetInputPort("walking_command"))
    c(actual_p, controller.GetInputPort("actual_com_position"))
    c(actual_v, controller.GetInputPort("actual_com_velocity"))
    c(corners.GetOutputPort("sole_corner_positions"), controller.GetInputPort("sole_corner_positions"))
    c(corners.GetOutputPort("sole_corner_contact"), controller.GetInputPort("sole_corner_contact"))
    c(controller.GetOutputPort("zmp"), integrator.GetInputPort("zmp"))
    c(controller.GetOutputPort("vertical_force"), integrator.GetInputPort("vertical_force"))
    c(actual_p, integrator.GetInputPort("actual_com_position"))
    c(actual_v, integrator.GetInputPort("actual_com_velocity"))
    c(integrator.GetOutputPort("desired_com_position"), mitigation.GetInputPort("desired_com_position"))
    c(actual_p, mitigation.GetInputPort("actual_com_position"))
    c(mitigation.GetOutputPort("mitigated_com_position"), ik.GetInputPort("desired_com_position"))
    c(mitigation.GetOutputPort("mitigated_com_position"), weights.GetInputPort("desired_com_position"))
    c(actual_p, weights.GetInputPort("actual_com_position"))
    c(controller.GetOutputPort("foot_contact_weights"), weights.GetInputPort("foot_contact_weights"))
    c(weights.GetOutputPort("task_weights"), ik.GetInputPort("task_weights"))
    c(controller.GetOutputPort("desired_foot_poses"), ik.GetInputPort("desired_foot_poses"))
    c(controller.GetOutputPort("desired_torso_rpy"), ik.GetInputPort("desired_torso_rpy"))

    # Loggers: every control tick for the controller's signals, the same for the robot state.
    ports = {
        "state": state_port,
        "com_position": estimator.GetOutputPort("measured_com_position"),
        "com_velocity": estimator.GetOutputPort("measured_com_velocity"),
        "corner_contact": corners.GetOutputPort("sole_corner_contact"),
        "command": schedule.GetOutputPort("walking_command"),
        "desired_com": integrator.GetOutputPort("desired_com_position"),
        "mitigated_com": mitigation.GetOutputPort("mitigated_com_position"),
        "mitigation_active": mitigation.GetOutputPort("mitigation_active"),
        "achieved_com": ik.GetOutputPort("achieved_com_position"),
        "actual_com": actual_p,
        "ik_positions": ik.GetOutputPort("ik_positions"),
        "zmp": controller.GetOutputPort("zmp"),
        "designed_zmp": controller.GetOutputPort("designed_zmp"),
        "vertical_force": controller.GetOutputPort("vertical_force"),
        "zmp_outside_support": controller.GetOutputPort("zmp_outside_support"),
        "support_bounds": controller.GetOutputPort("support_bounds"),
        "foot_targets": controller.GetOutputPort("desired_foot_poses"),
        "stepping_state": controller.GetOutputPort("stepping_state"),
        "task_weights": weights.GetOutputPort("task_weights"),
        "ik_residuals": ik.GetOutputPort("task_residuals"),
        "ik_iterations": ik.GetOutputPort("ik_iterations"),
        "ik_solves": ik.GetOutputPort("ik_solves"),
        "ik_wall_time": ik.GetOutputPort("ik_wall_time"),
    }
    if monitor is not None:
        ports["corner_forces"] = monitor.GetOutputPort("sole_corner_normal_forces")
        ports["non_sole_force"] = monitor.GetOutputPort("non_sole_normal_force")
    loggers = AddLoggers(builder, ports, max(scenario.record.log_period, dt)) if log else {}
    diagram = builder.Build()
    diagram.set_name("walking_at_the_kinematic_limit")
    systems = dict(command_schedule=schedule, walking_controller=controller,
                   reference_com_integrator=integrator, velocity_mitigation=mitigation,
                   task_weights=weights, prioritized_ik=ik, com_state_estimator=estimator,
                   sole_corner_estimator=corners)
    return WalkingDiagram(diagram, plant, robot, loggers, systems, q0)
