"""Plant builder: configuration errors, contact geometry, the COM-height workspace."""

import numpy as np
import pytest
from pydrake.systems.framework import DiagramBuilder

from drake_limit_walk.experiments.scenario import ScenarioError, load_scenario_text
from drake_limit_walk.ik.posture import SolveStandingPosture
from drake_limit_walk.robot.plant import AddRobotPlant, MakeRobotPlant, RobotConfig


def test_builds_with_ground_and_filters():
    builder = DiagramBuilder()
    robot = AddRobotPlant(builder)
    assert robot.plant.is_finalized()
    assert robot.plant.time_step() == pytest.approx(1e-3)
    assert robot.visualizer is None


def test_fixed_arms_option_welds_eight_joints():
    """arms: fixed welds the 8 arm joints: 12 actuators and 7 + 12 positions remain."""
    plant = MakeRobotPlant(RobotConfig(arms="fixed"))
    assert plant.num_actuators() == 12
    assert plant.num_positions() == 19


def test_missing_model_file_is_one_clear_error(tmp_path):
    with pytest.raises(FileNotFoundError, match="robot model file .* does not exist"):
        MakeRobotPlant(RobotConfig(model_file=str(tmp_path / "missing.sdf")))


def test_malformed_model_file_is_one_clear_error(tmp_path):
    bad = tmp_path / "bad.sdf"
    bad.write_text("<sdf version='1.9'><model name='m'><link name='body'>")
    with pytest.raises(ValueError, match="could not be parsed"):
        MakeRobotPlant(RobotConfig(model_file=str(bad)))


def test_negative_time_step_is_one_clear_error():
    with pytest.raises(ScenarioError, match=r"robot\.plant\.time_step=-0\.001 must be a positive"):
        load_scenario_text("robot: {plant: {time_step: -0.001}}")


def test_contact_height_is_the_robot_s_and_positive():
    """The sole corners' contact height belongs to the robot (its corner estimator reads it)."""
    assert load_scenario_text("robot: {contact_height: 0.002}").robot.contact_height == 0.002
    with pytest.raises(ScenarioError, match=r"robot\.contact_height=0\.0 must be a positive height"):
        load_scenario_text("robot: {contact_height: 0.0}")


def test_unknown_config_key_is_one_clear_error():
    with pytest.raises(ScenarioError,
                       match=r"unknown key 'robot\.contact\.frictoin'; allowed keys in 'robot\.contact' are"):
        load_scenario_text("robot: {contact: {frictoin: 0.5}}")


def test_bad_contact_approximation_names_allowed_values():
    with pytest.raises(ScenarioError,
                       match=r"discrete_contact_approximation='tamsi' is not one of \('sap', 'similar', 'lagged'\)"):
        load_scenario_text("robot: {plant: {discrete_contact_approximation: tamsi}}")


def test_com_height_workspace(com_height_limits):
    """Soles flat, torso upright, COM over the support: highest < 0.30 m, lowest > 0.20 m.

    These are the two facts the paper's experiments rest on: refz = 0.30 and refz = 0.20 are
    both out of reach. Found by Drake's InverseKinematics (SNOPT), see posture.FindComHeightLimits.
    """
    (z_min, q_min), (z_max, q_max) = com_height_limits
    assert z_max < 0.30
    assert z_min > 0.20
    # The model facts: the highest is the stretched leg (0.2929 m at zero posture, within 1 mm).
    assert z_max == pytest.approx(0.2929, abs=1e-3)
    plant = MakeRobotPlant()
    context = plant.CreateDefaultContext()
    plant.SetPositions(context, q_max)
    knee_max = plant.GetJointByName("left_knee_flexion_joint").get_angle(context)
    plant.SetPositions(context, q_min)
    knee_min = plant.GetJointByName("left_knee_flexion_joint").get_angle(context)
    assert np.rad2deg(knee_max) < 0.5  # stretched at the top
    assert np.rad2deg(knee_min) > 99.5  # at the knee's 100 deg limit at the bottom


def test_standing_posture_unreachable_height_is_clear_error(plant):
    with pytest.raises(ValueError, match="not reachable"):
        SolveStandingPosture(plant, 0.31)
    with pytest.raises(ValueError, match="must be a positive height"):
        SolveStandingPosture(plant, -0.1)


def test_standing_posture_has_flat_soles_and_target_com(plant):
    q = SolveStandingPosture(plant, 0.27)
    context = plant.CreateDefaultContext()
    plant.SetPositions(context, q)
    assert plant.CalcCenterOfMassPositionInWorld(context)[2] == pytest.approx(0.27, abs=1e-6)
    for side in ("left", "right"):
        for c in ("fl", "fr", "bl", "br"):
            p = plant.GetFrameByName(f"{side}_sole_corner_{c}").CalcPoseInWorld(context).translation()
            assert abs(p[2]) < 1e-6
