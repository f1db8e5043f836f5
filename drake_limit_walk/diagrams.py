"""Builder functions: the only place where systems are wired together.

`MakeHoldDiagram(scenario, meshcat=None)`: mighty in physics with the `JointServo` holding the
initial standing posture (the foundation's "stand" run, and the cost floor of the walking
benchmark). Every diagram built here has the same named loggers, so one results writer serves all.
"""

from __future__ import annotations

import dataclasses as dc

import numpy as np
from pydrake.geometry import Meshcat
from pydrake.multibody.plant import MultibodyPlant
from pydrake.systems.framework import Context, Diagram, DiagramBuilder, OutputPort
from pydrake.systems.primitives import ConstantVectorSource, LogVectorOutput, VectorLogSink

from drake_limit_walk.systems.com_state_estimator import ComStateEstimator
from drake_limit_walk.systems.contact_monitor import ContactMonitor
from drake_limit_walk.systems.joint_servo import JointServo
from drake_limit_walk.ik.posture import SolveStandingPosture
from drake_limit_walk.robot.plant import AddMightyPlant, MightyHandles, actuated_joint_names
from drake_limit_walk.experiments.scenario import Scenario


@dc.dataclass
class BuiltDiagram:
    """A built diagram and what a runner needs to initialise, log and visualise it."""

    diagram: Diagram
    robot: MightyHandles
    # Named loggers; `diagrams.read_logs` turns them into arrays.
    loggers: dict[str, VectorLogSink]
    # Initial plant positions (standing posture).
    q0: np.ndarray

    @property
    def plant(self) -> MultibodyPlant:
        return self.robot.plant

    def set_initial_state(self, root_context: Context) -> None:
        """Puts the robot in its initial standing posture with zero velocity."""
        plant_context = self.plant.GetMyMutableContextFromRoot(root_context)
        self.plant.SetPositions(plant_context, self.q0)
        self.plant.SetVelocities(plant_context, np.zeros(self.plant.num_velocities()))


def joint_positions_from_q(plant: MultibodyPlant, q: np.ndarray) -> np.ndarray:
    """Actuated joint positions (actuator order) from full plant positions."""
    index = [plant.GetJointByName(n).position_start() for n in actuated_joint_names(plant)]
    return np.asarray(q)[index]


def AddStandardLoggers(
    builder: DiagramBuilder, robot: MightyHandles, period: float
) -> tuple[dict[str, VectorLogSink], dict[str, object]]:
    """Adds the estimator, the contact monitor and loggers for the robot's state.

    Returns:
        (loggers by name, systems by name): "state", "com_position", "com_velocity",
        "corner_forces", "non_sole_force".
    """
    plant = robot.plant
    estimator = builder.AddNamedSystem("com_state_estimator", ComStateEstimator(plant))
    builder.Connect(plant.get_state_output_port(), estimator.GetInputPort("measured_state"))
    monitor = builder.AddNamedSystem(
        "contact_monitor", ContactMonitor(plant, robot.scene_graph, robot.model_instance)
    )
    builder.Connect(plant.get_contact_results_output_port(), monitor.GetInputPort("contact_results"))
    ports: dict[str, OutputPort] = {
        "state": plant.get_state_output_port(),
        "com_position": estimator.GetOutputPort("measured_com_position"),
        "com_velocity": estimator.GetOutputPort("measured_com_velocity"),
        "corner_forces": monitor.GetOutputPort("sole_corner_normal_forces"),
        "non_sole_force": monitor.GetOutputPort("non_sole_normal_force"),
    }
    return AddLoggers(builder, ports, period), {"com_state_estimator": estimator, "contact_monitor": monitor}


def AddLoggers(builder: DiagramBuilder, ports: dict[str, OutputPort], period: float) -> dict[str, VectorLogSink]:
    """One VectorLogSink per named port, named ``log_<name>``; `read_logs` reads them back."""
    loggers = {}
    for name, port in ports.items():
        logger = LogVectorOutput(port, builder, publish_period=period)
        logger.set_name(f"log_{name}")
        loggers[name] = logger
    return loggers


def MakeHoldDiagram(scenario: Scenario, meshcat: Meshcat | None = None) -> BuiltDiagram:
    """mighty + servo holding the initial standing posture (no walking controller).

    Args:
        scenario: the run's settings (robot, servo gains, initial COM height, logging).
        meshcat: optional Meshcat to draw in (the caller creates it; localhost by default).
    """
    builder = DiagramBuilder()
    robot = AddMightyPlant(
        builder, scenario.robot, meshcat=meshcat,
        visualizer_publish_period=1.0 / scenario.record.replay_fps,
    )
    plant = robot.plant
    q0 = SolveStandingPosture(plant, scenario.initial_com_height)
    servo = builder.AddNamedSystem("joint_servo", JointServo(plant, scenario.servo))
    target = builder.AddNamedSystem(
        "posture_command", ConstantVectorSource(joint_positions_from_q(plant, q0))
    )
    builder.Connect(target.get_output_port(), servo.GetInputPort("desired_joint_positions"))
    builder.Connect(plant.get_state_output_port(), servo.GetInputPort("measured_state"))
    builder.Connect(servo.GetOutputPort("actuation"), plant.get_actuation_input_port())
    loggers, _ = AddStandardLoggers(builder, robot, scenario.record.log_period)
    diagram = builder.Build()
    diagram.set_name("mighty_hold")
    return BuiltDiagram(diagram, robot, loggers, q0)


def read_logs(built, root_context: Context) -> dict[str, np.ndarray]:
    """Arrays of every named logger: "t" [s] and one (samples, size) array per logger."""
    out: dict[str, np.ndarray] = {}
    for name, logger in built.loggers.items():
        log = logger.FindLog(root_context)
        if "t" not in out:
            out["t"] = log.sample_times().copy()
        out[name] = log.data().T.copy()
    return out
