"""How close the two legs come: the smallest signed distance between one leg's collision
geometries and the other's (shank, foot box, sole spheres: `plant.LEG_GEOMETRY_NAMES`) at each
logged sample, from the logged positions.

Computed with SceneGraph's pair query on a plant built from the run's robot config, whatever
its ``self_collision`` (the query works on filtered pairs too), so the metric is the same with
self-collision off (legs may pass through each other: negative distances) and on (contact keeps
it near 0 or above). ``min_leg_distance_m`` in the metrics is the run's minimum.
"""

from __future__ import annotations

import numpy as np
from pydrake.systems.framework import DiagramBuilder

from drake_limit_walk.robot.plant import SIDES, AddRobotPlant, RobotConfig, leg_geometries


def leg_distance_series(robot: RobotConfig, states: np.ndarray) -> np.ndarray:
    """Smallest left-right leg geometry distance at each row of ``states`` ([q; v] rows) [m]."""
    builder = DiagramBuilder()
    handles = AddRobotPlant(builder, robot)
    diagram = builder.Build()
    plant, scene_graph = handles.plant, handles.scene_graph
    context = diagram.CreateDefaultContext()
    plant_context = plant.GetMyMutableContextFromRoot(context)
    sg_context = scene_graph.GetMyContextFromRoot(context)
    left, right = (leg_geometries(plant, scene_graph, handles.model_instance, side, handles.description)
                   for side in SIDES)
    pairs = [(a, b) for a in left for b in right]
    nq = plant.num_positions()
    out = np.empty(len(states))
    for k, x in enumerate(states):
        plant.SetPositions(plant_context, x[:nq])
        query = scene_graph.get_query_output_port().Eval(sg_context)
        out[k] = min(query.ComputeSignedDistancePairClosestPoints(a, b).distance for a, b in pairs)
    return out
