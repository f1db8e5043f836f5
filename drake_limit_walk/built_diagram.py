"""`BuiltDiagram` (what every builder returns) and the logging helpers every builder shares:
`AddLoggers` (one VectorLogSink per port, each read at its publish) and `AddTickRecorder` (one
row per control tick of the values the blocks used, `TickRecorder`); `read_logs` reads either."""

from __future__ import annotations

import dataclasses as dc

import numpy as np
from pydrake.multibody.plant import MultibodyPlant
from pydrake.systems.framework import Context, Diagram, DiagramBuilder, OutputPort, System
from pydrake.systems.primitives import LogVectorOutput, VectorLogSink

from drake_limit_walk.robot.plant import RobotConfig, actuated_joint_names
from drake_limit_walk.systems.tick_recorder import TickRecorder


@dc.dataclass
class TickLog:
    """The walking loop's log: one `TickRecorder` row per tick, logged by one VectorLogSink."""

    logger: VectorLogSink
    columns: dict[str, slice]  # signal name -> its columns of the row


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
    # The walking loop's per-tick record (`AddTickRecorder`), read with the loggers.
    record: TickLog | None = None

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


def AddTickRecorder(builder: DiagramBuilder, tick: dict[str, OutputPort], ik_stage: dict[str, OutputPort], *,
                    period: float, control_period: float, stage_offset: float) -> TickLog:
    """A `TickRecorder` of ``tick`` (read at t_k) and ``ik_stage`` (read at the IK stage of the
    tick before) ports, named "tick_recorder", and its row's VectorLogSink ("log_ticks")."""
    recorder = builder.AddNamedSystem("tick_recorder", TickRecorder(
        {k: p.size() for k, p in tick.items()}, {k: p.size() for k, p in ik_stage.items()},
        period=period, control_period=control_period, stage_offset=stage_offset))
    for name, port in (*tick.items(), *ik_stage.items()):
        builder.Connect(port, recorder.GetInputPort(name))
    logger = LogVectorOutput(recorder.GetOutputPort("row"), builder, publish_period=period)
    logger.set_name("log_ticks")
    return TickLog(logger, dict(recorder.columns))


def read_logs(built: BuiltDiagram, root_context: Context) -> dict[str, np.ndarray]:
    """Arrays of every named logger: "t" [s] and one (samples, size) array per signal.

    The tick record's rows are dated by their tick (the row's first column; the publish that
    logs a row comes one row period later); the publish before the first tick is dropped."""
    out: dict[str, np.ndarray] = {}
    if built.record is not None:
        rows = built.record.logger.FindLog(root_context).data().T
        rows = rows[np.isfinite(rows[:, 0])]
        out["t"] = rows[:, 0].copy()
        for name, columns in built.record.columns.items():
            out[name] = rows[:, columns].copy()
    for name, logger in built.loggers.items():
        log = logger.FindLog(root_context)
        data = log.data().T
        if built.record is not None:  # beside the record: the publish at each row's tick
            times = log.sample_times()
            index = np.minimum(np.searchsorted(times, out["t"]), len(times) - 1)
            if not np.array_equal(times[index], out["t"]):
                raise RuntimeError(f"log_{name}: its publish times do not include every tick of the record")
            data = data[index]
        if "t" not in out:
            out["t"] = log.sample_times().copy()
        out[name] = data.copy()
    return out
