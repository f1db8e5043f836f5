"""TaskWeightScheduler, CommandSchedule, SoleCornerEstimator, IdealRobot, TorsoStabilizer."""

import numpy as np
import pytest

from drake_limit_walk.ik.posture import SolveStandingPosture
from drake_limit_walk.math.rotation import rotation_error
from drake_limit_walk.robot.plant import MakeMightyPlant
from drake_limit_walk.systems.command_schedule import CommandSchedule, CommandSegment
from drake_limit_walk.systems.ideal_robot import IdealRobot
from drake_limit_walk.systems.sole_corner_estimator import SoleCornerEstimator
from drake_limit_walk.systems.task_weight_scheduler import TaskWeightScheduler, TaskWeightSchedulerConfig
from drake_limit_walk.systems.torso_stabilizer import TorsoStabilizer, TorsoStabilizerConfig


def test_gap_scaled_com_weight():
    """w_com = w0 min(1, eps^2 / |gap|^2); feet weights = foot weight x contact factors."""
    dut = TaskWeightScheduler(TaskWeightSchedulerConfig(gap_scaling=True, gap_epsilon=0.005),
                              base_weights=[1.0, 1.0, 0.1, 0.1, 1e-8])
    ctx = dut.CreateDefaultContext()
    dut.GetInputPort("foot_contact_weights").FixValue(ctx, [1.0, 0.3])
    for gap, expected in ((0.001, 0.1), (0.01, 0.1 * 0.25), (0.05, 0.1 * 0.01)):
        dut.GetInputPort("desired_com_position").FixValue(ctx, [gap, 0.0, 0.3])
        dut.GetInputPort("actual_com_position").FixValue(ctx, [0.0, 0.0, 0.3])
        assert np.allclose(dut.GetOutputPort("task_weights").Eval(ctx), [1.0, 0.3, expected, 0.1, 1e-8])


def test_command_schedule_piecewise_constant():
    dut = CommandSchedule([CommandSegment(0.0, 0.0, 0.0, 0.0, 0.3), CommandSegment(1.0, 0.1, 0.0, 0.0, 0.3)])
    ctx = dut.CreateDefaultContext()
    for t, vx in ((0.0, 0.0), (0.999, 0.0), (1.0, 0.1), (5.0, 0.1)):
        ctx.SetTime(t)
        assert dut.GetOutputPort("walking_command").Eval(ctx)[0] == vx
    with pytest.raises(ValueError, match=r"schedule\[2\].start=0.5 must be after schedule\[1\].start=1.0"):
        CommandSchedule([CommandSegment(0.0), CommandSegment(1.0), CommandSegment(0.5)])


@pytest.fixture(scope="module")
def kin():
    plant = MakeMightyPlant()
    return plant, SolveStandingPosture(plant, 0.27)


def test_sole_corner_estimator_heights_and_contact(kin):
    plant, q = kin
    dut = SoleCornerEstimator(plant)
    ctx = dut.CreateDefaultContext()
    x = np.concatenate([q, np.zeros(plant.num_velocities())])
    dut.GetInputPort("measured_state").FixValue(ctx, x)
    p = dut.GetOutputPort("sole_corner_positions").Eval(ctx).reshape(8, 3)
    assert np.abs(p[:, 2]).max() < 1e-6
    assert dut.GetOutputPort("sole_corner_contact").Eval(ctx).tolist() == [1.0] * 8
    x[6] += 0.002  # lift the robot 2 mm
    dut.GetInputPort("measured_state").FixValue(ctx, x)
    assert dut.GetOutputPort("sole_corner_contact").Eval(ctx).tolist() == [0.0] * 8


def test_ideal_robot_copies_and_differentiates(kin):
    plant, q = kin
    dut = IdealRobot(plant, period=0.005, offset=0.0, initial_positions=q)
    ctx = dut.CreateDefaultContext()
    q2 = q.copy()
    q2[4] += 0.001  # torso 1 mm forward
    dut.GetInputPort("ik_positions").FixValue(ctx, q2)
    x = dut.EvalUniquePeriodicDiscreteUpdate(ctx).get_vector(0).value()
    nq = plant.num_positions()
    assert np.allclose(x[:nq], q2)
    assert x[nq + 3] == pytest.approx(0.2)  # 1 mm / 5 ms
    assert np.abs(np.delete(x[nq:], 3)).max() < 1e-9


def test_stabilizer_signs_turn_the_torso_back(kin):
    """With a sole fixed, the ankle correction for a torso error e turns the torso by -k e.

    Checked kinematically: the stabilizer's correction applied to the left stance leg's ankle
    joints, the foot held fixed, rotates the torso against the error (pitch and roll)."""
    plant, q = kin
    cfg = TorsoStabilizerConfig(k_pitch=1.0, k_roll=1.0, d_pitch=0.0, d_roll=0.0)
    dut = TorsoStabilizer(plant, plant, cfg, period=0.005, offset=0.0,
                          initial_joint_positions=np.zeros(plant.num_actuators()))
    stepping = np.array([1.0, 1.0, 0.5, 0, 0, 0, 0, 1])  # left support, right swinging
    ctx = plant.CreateDefaultContext()
    foot, body = plant.GetBodyByName("left_foot"), plant.GetBodyByName("body")
    for axis in (0, 1):  # roll, pitch
        err = np.zeros(3)
        err[axis] = 0.02
        # A measured torso rotated by err relative to the plan.
        from pydrake.math import RotationMatrix
        R_err = RotationMatrix.MakeXRotation(err[0]) if axis == 0 else RotationMatrix.MakeYRotation(err[1])
        x = np.concatenate([q, np.zeros(plant.num_velocities())])
        x[:4] = R_err.ToQuaternion().wxyz()
        corr = dut.corrections(x, q, stepping)
        plant.SetPositions(ctx, q)
        X_WF = foot.EvalPoseInWorld(ctx)
        R0 = body.EvalPoseInWorld(ctx).rotation().matrix()
        plant.GetJointByName("left_ankle_flexion_joint").set_angle(
            ctx, plant.GetJointByName("left_ankle_flexion_joint").get_angle(ctx) + corr[0, 0])
        plant.GetJointByName("left_ankle_abduction_joint").set_angle(
            ctx, plant.GetJointByName("left_ankle_abduction_joint").get_angle(ctx) + corr[0, 1])
        X_FB = foot.EvalPoseInWorld(ctx).inverse().multiply(body.EvalPoseInWorld(ctx))
        R1 = X_WF.rotation().multiply(X_FB.rotation()).matrix()
        turn = rotation_error(R1, R0)
        # 0.2 % tolerance: the ankle axes are not exactly the torso axes in the bent posture.
        assert turn[axis] == pytest.approx(-err[axis], rel=5e-3)
        assert corr[1].tolist() == [0.0, 0.0]  # the swinging foot is left alone
