"""PrioritizedIK LeafSystem: ports, state, warm start, weight manipulation, bad input."""

import numpy as np
import pytest
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder
from pydrake.systems.primitives import ConstantVectorSource

from drake_limit_walk.ik.posture import SolveStandingPosture, default_sole_poses, support_center
from drake_limit_walk.ik.solver import IkConfig, IkTargets
from drake_limit_walk.robot.plant import actuated_joint_names
from drake_limit_walk.systems.prioritized_ik import PrioritizedIK

FEET = np.array([0, 0.042, 0, 0, 0, 0, 0, -0.042, 0, 0, 0, 0], float)


@pytest.fixture(scope="module")
def q_stand(plant):
    return SolveStandingPosture(plant, 0.27)


@pytest.fixture
def dut(plant, q_stand):
    return PrioritizedIK(
        plant, IkConfig(), period=0.005, initial_positions=q_stand,
        actuated_joint_names=actuated_joint_names(plant),
    )


def _context(dut, com, feet=FEET):
    context = dut.CreateDefaultContext()
    dut.GetInputPort("desired_com_position").FixValue(context, com)
    dut.GetInputPort("desired_foot_poses").FixValue(context, feet)
    return context


def test_one_update_matches_the_solver(dut, plant, q_stand):
    """One periodic update equals one warm-started solver call with dt = period."""
    centre = support_center(plant, default_sole_poses())
    com = [centre[0], 0.0, 0.268]
    context = _context(dut, com)
    state = dut.EvalUniquePeriodicDiscreteUpdate(context)
    q = state.get_vector(0).value()
    expected = dut.solver.solve(q_stand, IkTargets.from_vectors(FEET, com))
    assert np.allclose(q, expected.q, atol=1e-12)
    context.SetDiscreteState(state)
    achieved = dut.GetOutputPort("achieved_com_position").Eval(context)
    assert np.allclose(achieved, expected.com, atol=1e-12)
    assert np.allclose(achieved, dut.solver.com_from_q(q), atol=1e-12)
    joints = dut.GetOutputPort("desired_joint_positions").Eval(context)
    names = actuated_joint_names(plant)
    i = names.index("left_knee_flexion_joint")
    assert joints[i] == pytest.approx(q[plant.GetJointByName("left_knee_flexion_joint").position_start()])
    # Arms stay at the nominal (zero) posture.
    assert joints[names.index("left_elbow_flexion_joint")] == 0.0
    assert dut.GetOutputPort("ik_iterations").Eval(context)[0] == expected.iterations
    assert np.allclose(dut.GetOutputPort("task_residuals").Eval(context), expected.residuals)


def test_outputs_read_state_only(dut):
    """No output depends on an input (so the IK can close a loop without an algebraic loop)."""
    for i in range(dut.num_output_ports()):
        for j in range(dut.num_input_ports()):
            assert not dut.HasDirectFeedthrough(j, i)


def test_runs_in_a_diagram_and_reaches_the_limit(plant, q_stand):
    """A 0.30 m COM target in a diagram: after 0.5 s the knees are straight, COM at 0.2923 m."""
    builder = DiagramBuilder()
    ik = builder.AddSystem(PrioritizedIK(
        plant, IkConfig(), period=0.005, initial_positions=q_stand,
        actuated_joint_names=actuated_joint_names(plant),
    ))
    centre = support_center(plant, default_sole_poses())
    com = builder.AddSystem(ConstantVectorSource([centre[0], 0.0, 0.30]))
    feet = builder.AddSystem(ConstantVectorSource(FEET))
    builder.Connect(com.get_output_port(), ik.GetInputPort("desired_com_position"))
    builder.Connect(feet.get_output_port(), ik.GetInputPort("desired_foot_poses"))
    diagram = builder.Build()
    simulator = Simulator(diagram)
    simulator.AdvanceTo(0.5)
    context = ik.GetMyContextFromRoot(simulator.get_context())
    assert ik.GetOutputPort("achieved_com_position").Eval(context)[2] == pytest.approx(0.2923, abs=1e-3)
    q = ik.GetOutputPort("ik_positions").Eval(context)
    knee = q[plant.GetJointByName("left_knee_flexion_joint").position_start()]
    assert abs(np.rad2deg(knee)) < 0.5
    assert np.linalg.norm(q[:4]) == pytest.approx(1.0, abs=1e-12)


def test_weight_manipulation_moves_the_solution_continuously(dut, plant):
    """Lowering the COM weight of an unreachable target shrinks the foot leak in weighted mode."""
    centre = support_center(plant, default_sole_poses())
    ik = PrioritizedIK(
        plant, IkConfig(priority="weighted"), period=0.005,
        initial_positions=SolveStandingPosture(plant, 0.27),
        actuated_joint_names=actuated_joint_names(plant),
    )
    leaks = []
    for w_com in (0.1, 0.05, 0.01):
        context = _context(ik, [centre[0] + 0.12, 0.0, 0.27])
        ik.GetInputPort("task_weights").FixValue(context, [1.0, 1.0, w_com, 0.1, 1e-8])
        for _ in range(200):  # 1 s of ticks: settled (the joint-speed bound slows the start)
            context.SetDiscreteState(ik.EvalUniquePeriodicDiscreteUpdate(context))
        leaks.append(ik.GetOutputPort("task_residuals").Eval(context)[:2].max())
    assert leaks[0] > leaks[1] > leaks[2] > 0


@pytest.mark.parametrize(
    "port,value,message",
    [
        ("desired_com_position", [np.nan, 0, 0.27], "desired_com_position=.* is not finite"),
        ("task_weights", [1, 1, -0.1, 0.1, 0], "task_weights=.* must be >= 0"),
    ],
)
def test_bad_input_is_a_clear_error(dut, plant, port, value, message):
    context = _context(dut, [0.0, 0.0, 0.27])
    dut.GetInputPort(port).FixValue(context, value)
    with pytest.raises(ValueError, match=message):
        dut.EvalUniquePeriodicDiscreteUpdate(context)


def test_bad_period_is_a_clear_error(plant, q_stand):
    with pytest.raises(ValueError, match="IK period=0 must be a positive"):
        PrioritizedIK(plant, period=0, initial_positions=q_stand, actuated_joint_names=[])
