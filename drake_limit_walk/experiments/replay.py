"""Meshcat replays made after a run, from the logged robot positions.

The walking diagram need not draw anything while it simulates (the ideal robot has no
SceneGraph at all): `make_replay_html` builds a small kinematic diagram (plant + scene graph +
Meshcat visualizer), poses it at the logged positions at ``fps`` frames per second while Meshcat
records, and returns the recording as one self-contained HTML page (`Meshcat.StaticHtml`).
"""

from __future__ import annotations

import numpy as np
from pydrake.geometry import Meshcat, MeshcatVisualizer, MeshcatVisualizerParams, Role
from pydrake.systems.framework import DiagramBuilder

from drake_limit_walk.robot.plant import AddRobotPlant, RobotConfig
from drake_limit_walk.robot.terrain import TerrainConfig


def make_replay_html(robot_config: RobotConfig, t: np.ndarray, q: np.ndarray, *, fps: float,
                     meshcat: Meshcat, terrain: TerrainConfig | None = None) -> str:
    """The recording of the robot at positions q(t) as a self-contained HTML page.

    Args:
        robot_config: the robot the positions belong to.
        t: sample times [s], increasing.
        q: (len(t), nq) plant positions.
        fps: replay frame rate [1/s].
        meshcat: the Meshcat to record in (localhost; it is cleared first).
        terrain: the ground the run had (None: the flat floor).
    """
    builder = DiagramBuilder()
    robot = AddRobotPlant(builder, robot_config, terrain=terrain)
    plant = robot.plant
    params = MeshcatVisualizerParams(role=Role.kIllustration, publish_period=1.0 / fps)
    visualizer = MeshcatVisualizer.AddToBuilder(builder, robot.scene_graph, meshcat, params)
    diagram = builder.Build()
    context = diagram.CreateDefaultContext()
    plant_context = plant.GetMyMutableContextFromRoot(context)
    meshcat.Delete()
    meshcat.DeleteRecording()
    # Look at the robot from the front left, about a metre away (Meshcat's default camera is
    # several metres out), and follow its start position.
    q0 = q[0, : plant.num_positions()]
    plant.SetPositions(plant_context, q0)
    c = plant.CalcCenterOfMassPositionInWorld(plant_context)
    meshcat.SetCameraPose([c[0] + 0.7, c[1] - 0.8, 0.55], [c[0] + 0.15, c[1], 0.2])
    visualizer.StartRecording(False)
    frames = np.arange(t[0], t[-1] + 1e-9, 1.0 / fps)
    index = np.clip(np.searchsorted(t, frames), 0, len(t) - 1)
    for time, k in zip(frames, index):
        context.SetTime(float(time))
        plant.SetPositions(plant_context, q[k, : plant.num_positions()])
        diagram.ForcedPublish(context)
    visualizer.StopRecording()
    visualizer.PublishRecording()
    return meshcat.StaticHtml()
