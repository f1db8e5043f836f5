"""The robot descriptions (``models/<robot>/robot.yaml``): they load, name what is in the model,
are found from a plant, and a bad one is refused at load with the field named."""

from pathlib import Path

import numpy as np
import pytest
from conftest import REPO

from drake_limit_walk.experiments.cli import main
from drake_limit_walk.ik.posture import FOOT_SPACING, FindComHeightLimits, SolveStandingPosture, foot_spacing
from drake_limit_walk.robot.description import (
    LEG_ROLES,
    SIDES,
    RobotDescriptionError,
    bundled_robots,
    description_by_name,
    load_robot_description,
    robot_description,
)
from drake_limit_walk.robot.plant import MakeRobotPlant, RobotConfig


def test_both_robots_are_bundled_and_describe_their_models():
    """mighty and jvrc1 load; each names six leg joints, a sole and four corners per side, all
    present in its model (checked at load), and the plant built from it is found again."""
    assert bundled_robots() == ["jvrc1", "mighty"]
    for name in bundled_robots():
        d = description_by_name(name)
        plant = MakeRobotPlant(RobotConfig(name=name))
        assert robot_description(plant) is d
        for side in SIDES:
            assert len(d.leg_joint_names(side)) == len(LEG_ROLES) == 6
            assert len(d.corner_frame_names(side)) == 4
            for joint in d.leg_joint_names(side):
                assert plant.HasJointNamed(joint)
            assert plant.HasFrameNamed(d.sole_frame_name(side))


def test_jvrc1_names_its_legs_by_role_not_by_chain_order():
    """JVRC-1's ankle chain is roll then pitch; the description's order is by role (pitch, roll),
    and the knee is the joint the stretched-knee metrics read."""
    d = description_by_name("jvrc1")
    assert d.leg_joint_names("left") == ["L_HIP_P", "L_HIP_R", "L_HIP_Y", "L_KNEE", "L_ANKLE_P", "L_ANKLE_R"]
    assert d.knee_joint_name("right") == "R_KNEE"
    assert d.model_file().name == "jvrc1.urdf"
    with pytest.raises(RobotDescriptionError, match="robot 'jvrc1' has no fixed-arms model"):
        d.model_file("fixed")


def test_the_foot_spacing_is_derived_from_the_model():
    """mighty's derived spacing is its 0.084 m to the bit (so its numbers do not move); JVRC-1's
    sole frames are 0.192 m apart (rounded to the nanometre, the model files' precision)."""
    assert foot_spacing(MakeRobotPlant()) == FOOT_SPACING
    assert foot_spacing(MakeRobotPlant(RobotConfig(name="jvrc1"))) == 0.192


def test_jvrc1_stands_at_a_com_height_from_its_own_seed():
    """The standing-posture solver, seeded by JVRC-1's description, reaches a COM of 0.80 m
    (to 1e-6 m: SNOPT's feasibility tolerance) with the knees bent; its COM-height workspace
    (soles flat, torso upright, COM over the feet) reaches 0.883 m (to 1 cm), against mighty's
    0.29 m. Its lowest is a local minimum of a non-convex program: 0.452 or 0.470 m measured with
    foot spacings 7e-16 m apart, so only a crouch below 0.50 m is asserted."""
    plant = MakeRobotPlant(RobotConfig(name="jvrc1"))
    q = SolveStandingPosture(plant, 0.80)
    context = plant.CreateDefaultContext()
    plant.SetPositions(context, q)
    assert plant.CalcCenterOfMassPositionInWorld(context)[2] == pytest.approx(0.80, abs=1e-6)
    for side in SIDES:
        assert plant.GetJointByName(robot_description(plant).knee_joint_name(side)).get_angle(context) > 0.5
    (z_min, _), (z_max, _) = FindComHeightLimits(plant)
    assert 0.40 < z_min < 0.50
    assert z_max == pytest.approx(0.883, abs=0.01)


def _bad_copy(tmp_path: Path, old: str, new: str) -> Path:
    """mighty's description beside a copy of its model, with ``old`` replaced by ``new``."""
    folder = tmp_path / "mighty"
    folder.mkdir()
    src = REPO / "models" / "mighty"
    text = (src / "robot.yaml").read_text(encoding="utf-8")
    assert old in text
    (folder / "robot.yaml").write_text(text.replace(old, new), encoding="utf-8")
    for name in ("mighty.sdf", "mighty_fixed_arms.sdf"):  # (the load check needs no meshes)
        (folder / name).write_bytes((src / name).read_bytes())
    return folder / "robot.yaml"


@pytest.mark.parametrize("old,new,message", [
    ("knee: left_knee_flexion_joint", "knee: left_knee_flex_joint",
     "left.leg.knee='left_knee_flex_joint' is not a joint of the model 'mighty.sdf' (nearest: left_knee_flexion_joint"),
    ("sole: right_sole", "sole: right_foot_sole", "right.sole='right_foot_sole' is not a frame of the model"),
    ("corners: [left_sole_corner_fl, ", "corners: [", "left.corners has 3 frames; it must list 4"),
    ("root_body: body", "root_body: torso", "root_body='torso' is not a body of the model"),
    ("name: mighty", "name: mightier", "name='mightier' is not the name of the model in 'mighty.sdf'"),
    ("model: mighty.sdf", "model: missing.sdf", "model='missing.sdf' is not a file in"),
    ("root_body: body", "root_body: body\nfeet: 2", "feet"),
])
def test_a_bad_description_is_refused_at_load_naming_the_field(tmp_path, old, new, message):
    """Each broken field is named, with what is allowed (or the model's nearest names)."""
    path = _bad_copy(tmp_path, old, new)
    with pytest.raises(RobotDescriptionError) as info:
        load_robot_description(path)
    assert str(path) in str(info.value)
    assert message in str(info.value)


@pytest.mark.parametrize("overrides,message", [
    (["robot.name=atlas"], "robot.name='atlas' is not one of the bundled robots ['jvrc1', 'mighty']"),
    (["robot.description=/no/such/robot.yaml"], "robot description '/no/such/robot.yaml' does not exist"),
    (["robot.name=jvrc1", "robot.arms=fixed"], "robot 'jvrc1' has no fixed-arms model"),
])
def test_a_bad_robot_in_a_scenario_exits_2_with_one_line(overrides, message, capsys):
    """At the command line a bad robot is a usage error: exit 2, one line naming it."""
    argv = ["run", "stand"] + [a for o in overrides for a in ("--set", o)]
    assert main(argv) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("drake-limit-walk: error: ")
    assert message in err[0]


def test_a_description_naming_another_robot_is_refused(tmp_path):
    """robot.description must describe robot.name (the model instance the blocks look up)."""
    with pytest.raises(RobotDescriptionError, match="robot.name='jvrc1' but the description"):
        RobotConfig(name="jvrc1", description=str(REPO / "models" / "mighty")).validate()


def test_the_mighty_blocks_read_the_same_names_as_before():
    """The names the package used before the descriptions (kept here literally) are mighty's
    description, so every block reads the same frames and joints."""
    d = description_by_name("mighty")
    assert d.root_body == "body"
    for side in SIDES:
        assert d.leg_joint_names(side) == [f"{side}_{j}_joint" for j in (
            "hip_flexion", "hip_abduction", "knee_rotation", "knee_flexion", "ankle_flexion", "ankle_abduction")]
        assert d.sole_frame_name(side) == f"{side}_sole"
        assert d.corner_frame_names(side) == [f"{side}_sole_corner_{c}" for c in ("fl", "fr", "bl", "br")]
    assert np.isclose(d.standing_seed.base_above_com, 0.06)
