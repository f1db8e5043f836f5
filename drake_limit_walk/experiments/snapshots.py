"""Images of the robot model without a display: Drake's VTK renderer and an RgbdSensor.

`render_frames(robot_config, qs)` poses the model at each set of positions and returns RGB
images. The camera follows the robot (it keeps its offset from the COM's ground projection,
`RgbdSensor.SetX_PB`), so the robot stays in frame while the ground moves under it: dark lines
across the floor every 0.1 m (and a darker one every 0.5 m) show the distance walked. The default
view is from the side (sagittal plane: the knees' stretch is visible); ``view="front"`` is the
earlier side-front view. A directional light from above and behind the camera plus a dim
headlight light the floor. `snapshot_strip` puts frames side by side, like the paper's Figs.
3(a, b) and 5(a, b). The first render takes a few seconds (VTK start-up).
"""

from __future__ import annotations

import numpy as np
from pydrake.geometry import (
    Box,
    ClippingRange,
    ColorRenderCamera,
    DepthRange,
    DepthRenderCamera,
    LightParameter,
    MakeRenderEngineVtk,
    RenderCameraCore,
    RenderEngineVtkParams,
)
from pydrake.math import RigidTransform, RotationMatrix
from pydrake.systems.framework import DiagramBuilder
from pydrake.systems.sensors import CameraInfo, RgbdSensor

from drake_limit_walk.robot.plant import AddRobotPlant, RobotConfig


def look_at(eye: np.ndarray, target: np.ndarray) -> RigidTransform:
    """Camera pose (Drake camera frame: +z forward, +x right, +y down) at ``eye`` facing ``target``."""
    forward = np.asarray(target, float) - np.asarray(eye, float)
    forward /= np.linalg.norm(forward)
    right = np.cross(forward, [0.0, 0.0, 1.0])
    right /= np.linalg.norm(right)
    down = np.cross(forward, right)
    return RigidTransform(RotationMatrix(np.column_stack([right, down, forward])), eye)


# Camera (eye, target) relative to the COM's ground projection [m], per view.
VIEWS = {
    "side": ((0.0, -1.2, 0.32), (0.0, 0.0, 0.26)),
    "front": ((0.55, -0.75, 0.42), (0.0, 0.0, 0.22)),
}
# Floor lines: every LINE_STEP along x, from -LINE_RANGE to +LINE_RANGE [m].
LINE_STEP, LINE_RANGE = 0.1, 3.0


def _add_floor_lines(plant, instance) -> None:
    """Visual-only lines across the floor (no collision), for `AddRobotPlant`'s before_finalize."""
    world = plant.world_body()
    for i, x in enumerate(np.arange(-LINE_RANGE, LINE_RANGE + 1e-9, LINE_STEP)):
        major = abs(x / 0.5 - round(x / 0.5)) < 1e-6
        plant.RegisterVisualGeometry(
            world, RigidTransform([x, 0.0, 0.0002]), Box(0.006 if major else 0.003, 2 * LINE_RANGE, 0.0004),
            f"floor_line_{i}", np.array([0.25, 0.25, 0.3, 1.0]) if major else np.array([0.55, 0.55, 0.55, 1.0]))


def render_frames(robot_config: RobotConfig, qs: list[np.ndarray], *, width: int = 320,
                  height: int = 400, view: str = "side") -> list[np.ndarray]:
    """RGB images (height, width, 3) of the robot at each positions vector, the camera following
    the COM (``view``: a key of VIEWS)."""
    if view not in VIEWS:
        raise ValueError(f"view={view!r} is not one of {sorted(VIEWS)}")
    eye, target = (np.array(v) for v in VIEWS[view])
    builder = DiagramBuilder()
    robot = AddRobotPlant(builder, robot_config, before_finalize=_add_floor_lines)
    plant, scene_graph = robot.plant, robot.scene_graph
    lights = [
        LightParameter(type="directional", frame="world", direction=[0.3, 0.6, -1.0], intensity=0.9),
        LightParameter(type="directional", frame="camera", direction=[0.0, 0.0, 1.0], intensity=0.35),
    ]
    scene_graph.AddRenderer("vtk", MakeRenderEngineVtk(RenderEngineVtkParams(lights=lights)))
    core = RenderCameraCore("vtk", CameraInfo(width, height, np.pi / 4.5), ClippingRange(0.05, 10.0),
                            RigidTransform())
    sensor = builder.AddSystem(RgbdSensor(
        scene_graph.world_frame_id() if hasattr(scene_graph, "world_frame_id")
        else plant.GetBodyFrameIdOrThrow(plant.world_body().index()),
        look_at(eye, target),
        ColorRenderCamera(core, False), DepthRenderCamera(core, DepthRange(0.06, 9.0))))
    builder.Connect(scene_graph.get_query_output_port(), sensor.query_object_input_port())
    diagram = builder.Build()
    context = diagram.CreateDefaultContext()
    plant_context = plant.GetMyMutableContextFromRoot(context)
    sensor_context = sensor.GetMyMutableContextFromRoot(context)
    images = []
    for q in qs:
        plant.SetPositions(plant_context, np.asarray(q)[: plant.num_positions()])
        com = plant.CalcCenterOfMassPositionInWorld(plant_context)
        follow = np.array([com[0], com[1], 0.0])
        sensor.SetX_PB(sensor_context, look_at(eye + follow, target + follow))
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
