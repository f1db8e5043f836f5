"""Images of the robot model without a display: Drake's VTK renderer and an RgbdSensor.

`render_frames(robot_config, qs)` poses the model at each set of positions (the robot is moved so
that its COM is over the origin, and the camera looks at it from a fixed side-front viewpoint) and
returns RGB images. `snapshot_strip` puts frames side by side, like the paper's Figs. 3(a, b)
and 5(a, b). The first render takes a few seconds (VTK start-up).
"""

from __future__ import annotations

import numpy as np
from pydrake.geometry import (
    ClippingRange,
    ColorRenderCamera,
    DepthRange,
    DepthRenderCamera,
    MakeRenderEngineVtk,
    RenderCameraCore,
    RenderEngineVtkParams,
)
from pydrake.math import RigidTransform, RotationMatrix
from pydrake.systems.framework import DiagramBuilder
from pydrake.systems.sensors import CameraInfo, RgbdSensor

from drake_limit_walk.robot.plant import ROOT_BODY, AddMightyPlant, RobotConfig


def look_at(eye: np.ndarray, target: np.ndarray) -> RigidTransform:
    """Camera pose (Drake camera frame: +z forward, +x right, +y down) at ``eye`` facing ``target``."""
    forward = np.asarray(target, float) - np.asarray(eye, float)
    forward /= np.linalg.norm(forward)
    right = np.cross(forward, [0.0, 0.0, 1.0])
    right /= np.linalg.norm(right)
    down = np.cross(forward, right)
    return RigidTransform(RotationMatrix(np.column_stack([right, down, forward])), eye)


def render_frames(robot_config: RobotConfig, qs: list[np.ndarray], *, width: int = 320,
                  height: int = 400, eye=(0.55, -0.75, 0.42), target=(0.0, 0.0, 0.22)) -> list[np.ndarray]:
    """RGB images (height, width, 3) of the robot at each positions vector, COM centred."""
    builder = DiagramBuilder()
    robot = AddMightyPlant(builder, robot_config)
    plant, scene_graph = robot.plant, robot.scene_graph
    scene_graph.AddRenderer("vtk", MakeRenderEngineVtk(RenderEngineVtkParams()))
    core = RenderCameraCore("vtk", CameraInfo(width, height, np.pi / 4.5), ClippingRange(0.05, 10.0),
                            RigidTransform())
    sensor = builder.AddSystem(RgbdSensor(
        scene_graph.world_frame_id() if hasattr(scene_graph, "world_frame_id")
        else plant.GetBodyFrameIdOrThrow(plant.world_body().index()),
        look_at(np.array(eye), np.array(target)),
        ColorRenderCamera(core, False), DepthRenderCamera(core, DepthRange(0.06, 9.0))))
    builder.Connect(scene_graph.get_query_output_port(), sensor.query_object_input_port())
    diagram = builder.Build()
    context = diagram.CreateDefaultContext()
    plant_context = plant.GetMyMutableContextFromRoot(context)
    sensor_context = sensor.GetMyContextFromRoot(context)
    base = plant.GetBodyByName(ROOT_BODY)
    images = []
    for q in qs:
        plant.SetPositions(plant_context, np.asarray(q)[: plant.num_positions()])
        com = plant.CalcCenterOfMassPositionInWorld(plant_context)
        X = plant.GetFreeBodyPose(plant_context, base)
        plant.SetFreeBodyPose(plant_context, base,
                              RigidTransform(X.rotation(), X.translation() - [com[0], com[1], 0.0]))
        image = sensor.color_image_output_port().Eval(sensor_context)
        images.append(np.array(image.data)[:, :, :3].copy())
    return images


def snapshot_strip(ax_row, images: list[np.ndarray], times: list[float], label: str) -> None:
    """Draws images side by side on a row of matplotlib axes, titled with their times."""
    for ax, image, t in zip(ax_row, images, times):
        ax.imshow(image)
        ax.set_xticks([])
        ax.set_yticks([])
        ax.set_title(f"t = {t:.1f} s", fontsize=8)
    ax_row[0].set_ylabel(label, fontsize=9)
