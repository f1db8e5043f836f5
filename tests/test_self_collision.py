"""The legs' self-collision (robot.self_collision) and the legs' clearance metric."""

import pytest
from pydrake.math import RigidTransform
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder

from drake_limit_walk.experiments.leg_clearance import leg_distance_series
from drake_limit_walk.robot.plant import AddRobotPlant, MakeRobotPlant, RobotConfig
from drake_limit_walk.systems.contact_monitor import ContactMonitor

# Sole corner spheres at y = +-0.036 m in the sole frame, radius 2 mm; the sole frames 0.084 m
# apart at the zero posture: the soles' inner spheres are 0.084 - 2 (0.036 + 0.002) apart.
ZERO_POSTURE_GAP = 0.084 - 2 * (0.036 + 0.002)


def _crossed_legs_in_the_air(mode: str):
    """The robot 1 m above the ground, the right hip abducted 0.3 rad inward (the right leg
    through the left); the monitor's three outputs."""
    builder = DiagramBuilder()
    h = AddRobotPlant(builder, RobotConfig(self_collision=mode))
    monitor = builder.AddSystem(ContactMonitor(h.plant, h.scene_graph, h.model_instance))
    builder.Connect(h.plant.get_contact_results_output_port(), monitor.GetInputPort("contact_results"))
    diagram = builder.Build()
    context = diagram.CreateDefaultContext()
    pc = h.plant.GetMyMutableContextFromRoot(context)
    h.plant.SetFreeBodyPose(pc, h.plant.GetBodyByName(h.description.root_body), RigidTransform([0.0, 0.0, 1.0]))
    h.plant.GetJointByName("right_hip_abduction_joint").set_angle(pc, -0.3)
    x = h.plant.GetPositionsAndVelocities(pc)
    # The discrete plant reports the contact of its last step: take one 1 ms step.
    simulator = Simulator(diagram, context)
    simulator.AdvanceTo(h.plant.time_step())
    mc = monitor.GetMyContextFromRoot(context)
    out = [monitor.GetOutputPort(n).Eval(mc) for n in
           ("sole_corner_normal_forces", "non_sole_normal_force", "self_contact_normal_force")]
    return out, x


def test_crossed_legs_collide_with_legs_on_and_pass_through_with_it_off():
    """With "legs" the crossed legs push on each other (a self contact, not ground contact: no
    corner force, no fall force); with "none" (the paper's filter) nothing touches. The
    clearance metric sees the overlap either way (-66 mm measured, the query ignores filters)."""
    (corners, other, inside), x = _crossed_legs_in_the_air("legs")
    assert inside[0] > 1.0 and other[0] == 0.0 and not corners.any()
    (corners, other, inside), _ = _crossed_legs_in_the_air("none")
    assert inside[0] == 0.0 and other[0] == 0.0 and not corners.any()
    for mode in ("legs", "none"):
        assert leg_distance_series(RobotConfig(self_collision=mode), x[None, :])[0] < -0.05


def test_the_clearance_at_the_zero_posture_is_the_soles_gap():
    """8 mm between the inner sole spheres at the zero posture, from the model's numbers (1e-9:
    the geometry is exact)."""
    plant = MakeRobotPlant(RobotConfig())
    x = plant.GetPositionsAndVelocities(plant.CreateDefaultContext())
    assert leg_distance_series(RobotConfig(), x[None, :])[0] == pytest.approx(ZERO_POSTURE_GAP, abs=1e-9)
