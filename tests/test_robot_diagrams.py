"""The robot as a sub-diagram: the physics and the ideal robot export the same measured ports,
and every fresh context of a built diagram starts standing (SetDefaultPositions)."""

import numpy as np
import pytest

from drake_limit_walk.experiments.scenario import load_scenario
from drake_limit_walk.hold_diagram import MakeHoldDiagram
from drake_limit_walk.ik.posture import SolveStandingPosture
from drake_limit_walk.robot.plant import MakeRobotPlant, RobotConfig
from drake_limit_walk.robot_diagrams import MEASURED_OUTPUTS, MakeIdealRobot, MakePhysicsRobot
from drake_limit_walk.systems.joint_servo import JointServoConfig
from drake_limit_walk.walking_diagram import MakeWalkingDiagram


def _ports(system, kind):
    n = system.num_output_ports() if kind == "out" else system.num_input_ports()
    get = system.get_output_port if kind == "out" else system.get_input_port
    return {get(i).get_name() for i in range(n)}


@pytest.mark.physics
def test_both_robots_export_the_measured_ports():
    """Same outputs (state, measured COM, sole corners); inputs as each robot needs them."""
    plant = MakeRobotPlant()
    q0 = SolveStandingPosture(plant, 0.27)
    physics = MakePhysicsRobot(RobotConfig(), JointServoConfig(), q0)
    ideal = MakeIdealRobot(plant, q0, period=0.005, offset=0.0, contact_height=1e-3)
    for robot in (physics, ideal):
        assert robot.get_name() == "robot"
        assert set(MEASURED_OUTPUTS) <= _ports(robot, "out")
        # The measured COM of a fresh context is the standing posture's.
        ctx = robot.CreateDefaultContext()
        if robot is ideal:
            robot.GetInputPort("ik_positions").FixValue(ctx, q0)
        p = robot.GetOutputPort("measured_com_position").Eval(ctx)
        pc = plant.CreateDefaultContext()
        plant.SetPositions(pc, q0)
        assert np.allclose(p, plant.CalcCenterOfMassPositionInWorld(pc), atol=1e-12)
    assert _ports(physics, "in") == {"desired_joint_positions", "desired_joint_velocities", "applied_spatial_forces"}
    assert _ports(ideal, "in") == {"ik_positions"}
    assert {"sole_corner_normal_forces", "non_sole_normal_force"} <= _ports(physics, "out")


@pytest.mark.physics
@pytest.mark.parametrize("robot", ["physics", "ideal"])
def test_a_fresh_context_starts_standing(robot):
    """No set-up call: the default context of the walking diagram has the plant at q0."""
    sc = load_scenario("walk_forward", [f"walking.robot={robot}"])
    built = MakeWalkingDiagram(sc, log=False)
    ctx = built.diagram.CreateDefaultContext()
    if robot == "physics":
        q = built.plant.GetPositions(built.plant.GetMyContextFromRoot(ctx))
        assert np.array_equal(q, built.q0)
    ik = built.GetSubsystemByName("prioritized_ik")
    # (The IK normalises its warm start's quaternion: equal to round-off.)
    assert np.allclose(ik.GetOutputPort("ik_positions").Eval(ik.GetMyContextFromRoot(ctx)),
                       built.q0, atol=1e-12)
    hold = MakeHoldDiagram(load_scenario("stand"))
    hctx = hold.diagram.CreateDefaultContext()
    assert np.array_equal(hold.plant.GetPositions(hold.plant.GetMyContextFromRoot(hctx)), hold.q0)
