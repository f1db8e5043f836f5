"""TorsoStabilizer: the ankle corrections turn the torso back."""

import numpy as np
import pytest

from drake_limit_walk.math.rotation import rotation_error
from drake_limit_walk.systems.torso_stabilizer import TorsoStabilizer, TorsoStabilizerConfig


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


def test_the_ankle_signs_are_read_at_the_zero_posture_of_any_plant():
    """The stabilizer's ankle signs (with the sole fixed, +d of the joint turns the torso by +-d)
    are the model's, whatever the plant's default posture: mighty's documented pitch +1, roll -1
    left and +1 right, on the kinematic plant and on the walking diagram's physics plant (whose
    defaults are the standing posture); JVRC-1's pitch -1 and roll -1 on both sides."""
    from drake_limit_walk.experiments.scenario import load_scenario
    from drake_limit_walk.robot.plant import MakeRobotPlant, RobotConfig
    from drake_limit_walk.systems.torso_stabilizer import ankle_axis_signs
    from drake_limit_walk.walking_diagram import MakeWalkingDiagram

    mighty, jvrc1 = [[1.0, -1.0], [1.0, 1.0]], [[-1.0, -1.0], [-1.0, -1.0]]
    assert ankle_axis_signs(MakeRobotPlant()).tolist() == mighty
    assert ankle_axis_signs(MakeWalkingDiagram(load_scenario("walk_forward")).plant).tolist() == mighty
    assert ankle_axis_signs(MakeRobotPlant(RobotConfig(name="jvrc1"))).tolist() == jvrc1
    assert ankle_axis_signs(MakeWalkingDiagram(load_scenario("jvrc1_walk")).plant).tolist() == jvrc1
