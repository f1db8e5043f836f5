"""`BuiltDiagram` (what every builder returns) and the logging helpers every builder shares."""

from __future__ import annotations

import dataclasses as dc

import numpy as np
from pydrake.multibody.plant import MultibodyPlant
from pydrake.systems.framework import Context, Diagram, DiagramBuilder, OutputPort, System
from pydrake.systems.primitives import LogVectorOutput, VectorLogSink

from drake_limit_walk.robot.plant import RobotConfig, actuated_joint_names


@dc.dataclass
class BuiltDiagram:
    """A built diagram and what a runner needs to log and replay it.

    Every fresh context of ``diagram`` starts standing: the builders set the plant's default
    positions (``MultibodyPlant.SetDefaultPositions``) and the blocks' initial states to ``q0``.
    """

    diagram: Diagram
    # The plant whose state layout the logs use (the simulated one, or the ideal robot's
    # kinematic one).
    plant: MultibodyPlant
    # Named loggers; `read_logs` turns them into arrays.
    loggers: dict[str, VectorLogSink]
    # Initial plant positions (the standing posture).
    q0: np.ndarray
    # The robot's settings (model file, arms), e.g. to render snapshots.
    robot_config: RobotConfig

    def GetSubsystemByName(self, name: str) -> System:
        """A block of the diagram by its name (e.g. "prioritized_ik"; the robot's inner blocks
        through ``GetSubsystemByName("robot").GetSubsystemByName("plant")``)."""
        return self.diagram.GetSubsystemByName(name)


def joint_positions_from_q(plant: MultibodyPlant, q: np.ndarray) -> np.ndarray:
    """Actuated joint positions (actuator order) from full plant positions."""
    index = [plant.GetJointByName(n).position_start() for n in actuated_joint_names(plant)]
    return np.asarray(q)[index]


def AddLoggers(builder: DiagramBuilder, ports: dict[str, OutputPort], period: float) -> dict[str, VectorLogSink]:
    """One VectorLogSink per named port, named ``log_<name>``; `read_logs` reads them back."""
    loggers = {}
    for name, port in ports.items():
        logger = LogVectorOutput(port, builder, publish_period=period)
        logger.set_name(f"log_{name}")
        loggers[name] = logger
    return loggers


def read_logs(built: BuiltDiagram, root_context: Context) -> dict[str, np.ndarray]:
    """Arrays of every named logger: "t" [s] and one (samples, size) array per logger."""
    out: dict[str, np.ndarray] = {}
    for name, logger in built.loggers.items():
        log = logger.FindLog(root_context)
        if "t" not in out:
            out["t"] = log.sample_times().copy()
        out[name] = log.data().T.copy()
    return out
