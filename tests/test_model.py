"""The generated mighty model: facts of the data, joint axes, generator reproducibility."""

import filecmp

import numpy as np
import pytest
from conftest import REPO, SHARED_ZTK
from pydrake.math import RigidTransform

from drake_limit_walk.robot.description import SIDES, description_by_name
from drake_limit_walk.robot.ztk import ZtkError, load_ztk

MIGHTY = description_by_name("mighty")
ROOT_BODY = MIGHTY.root_body


def _zero_posture(plant):
    context = plant.CreateDefaultContext()
    # The data's [init]: the root 0.3667 m up puts the soles on z = 0.
    plant.SetFreeBodyPose(context, plant.GetBodyByName(ROOT_BODY), RigidTransform([0, 0, 0.3667]))
    return context


def test_total_mass(plant):
    """Total mass is the data's 5.531 kg within 0.5 % (massless hands/feet stay massless)."""
    context = plant.CreateDefaultContext()
    assert plant.CalcTotalMass(context) == pytest.approx(5.531, rel=0.005)


def test_com_height_at_zero_posture(plant):
    """COM is 0.2929 m above the soles at zero joint angles (within 1 mm)."""
    context = _zero_posture(plant)
    com = plant.CalcCenterOfMassPositionInWorld(context)
    soles_z = [plant.GetFrameByName(MIGHTY.sole_frame_name(s)).CalcPoseInWorld(context).translation()[2] for s in SIDES]
    assert np.allclose(soles_z, 0.0, atol=1e-9)
    assert com[2] == pytest.approx(0.2929, abs=1e-3)


def test_knee_range_is_exactly_0_to_100_deg(plant):
    for side in SIDES:
        knee = plant.GetJointByName(f"{side}_knee_flexion_joint")
        assert np.rad2deg(knee.position_lower_limits()[0]) == pytest.approx(0.0, abs=1e-9)
        assert np.rad2deg(knee.position_upper_limits()[0]) == pytest.approx(100.0, abs=1e-7)


def test_body_count_matches_data(plant):
    """25 bodies as in the data (torso, 2 x (4 arm + hand), 2 x (6 leg + foot)), plus the world."""
    assert plant.num_bodies() == 26
    names = {plant.get_body(b).name() for b in plant.GetBodyIndices(plant.GetModelInstanceByName("mighty"))}
    assert len(names) == 25
    for side in SIDES:
        assert {f"{side}_hand", f"{side}_foot", f"{side}_knee_flexion"} <= names
    assert plant.num_actuators() == 20


def test_sole_frames_and_corners(plant):
    """Soles at y = +-0.042 on z = 0; four corners per sole, 0.099 x 0.072 m, on the sole plane."""
    context = _zero_posture(plant)
    for side, y in (("left", 0.042), ("right", -0.042)):
        X = plant.GetFrameByName(MIGHTY.sole_frame_name(side)).CalcPoseInWorld(context)
        assert X.translation()[1] == pytest.approx(y, abs=1e-9)
        corners = np.array(
            [plant.GetFrameByName(n).CalcPoseInWorld(context).translation() for n in MIGHTY.corner_frame_names(side)]
        )
        assert np.allclose(corners[:, 2], 0.0, atol=1e-9)
        assert np.ptp(corners[:, 0]) == pytest.approx(0.099, abs=1e-6)
        assert np.ptp(corners[:, 1]) == pytest.approx(0.072, abs=1e-6)


# Joint, the body expected to move, and the direction (world) its point below the joint moves
# for a small positive rotation, at zero posture. Signs follow the data's link-frame z axes:
# hip flexion swings the leg forward (+x), knee flexion swings the shin backward (-x), ankle
# flexion tips the toe up; the left hip abduction moves the leg outward (+y for left).
AXIS_CASES = [
    ("hip_flexion", "foot", np.array([1.0, 0, 0])),
    ("hip_abduction", "foot", np.array([0, 1.0, 0])),
    ("knee_flexion", "foot", np.array([-1.0, 0, 0])),
    ("ankle_abduction", "foot", np.array([0, 1.0, 0])),
]


@pytest.mark.parametrize("side", SIDES)
@pytest.mark.parametrize("joint,body,direction", AXIS_CASES)
def test_leg_joint_axis_signs(plant, side, joint, body, direction):
    """Moving a leg joint by +0.1 rad moves the expected body in the expected direction.

    The right side mirrors the left: its abduction joints move the foot to -y (outward).
    """
    mirror = np.array([1.0, -1.0, 1.0]) if side == "right" else np.ones(3)
    context = _zero_posture(plant)
    frame = plant.GetBodyByName(f"{side}_{body}").body_frame()
    before = frame.CalcPoseInWorld(context).translation()
    plant.GetJointByName(f"{side}_{joint}_joint").set_angle(context, 0.1)
    after = frame.CalcPoseInWorld(context).translation()
    moved = after - before
    assert np.linalg.norm(moved) > 1e-3, "the body did not move"
    expected = direction * mirror
    # The motion is mostly along the expected axis (cosine > 0.9).
    assert np.dot(moved, expected) / np.linalg.norm(moved) > 0.9


@pytest.mark.parametrize("side", SIDES)
def test_ankle_flexion_tips_toe_up_and_yaw_turns_toe_inward(plant, side):
    """Ankle flexion +: the toe rises; knee rotation (thigh yaw) +: the left toe turns to +y... mirrored."""
    context = _zero_posture(plant)
    toe = plant.GetFrameByName(MIGHTY.corner_frame_names(side)[0])
    z0 = toe.CalcPoseInWorld(context).translation()
    plant.GetJointByName(f"{side}_ankle_flexion_joint").set_angle(context, 0.1)
    z1 = toe.CalcPoseInWorld(context).translation()
    assert z1[2] - z0[2] > 1e-3
    context = _zero_posture(plant)
    R0 = plant.GetBodyByName(f"{side}_foot").body_frame().CalcPoseInWorld(context).rotation().matrix()
    plant.GetJointByName(f"{side}_knee_rotation_joint").set_angle(context, 0.1)
    R1 = plant.GetBodyByName(f"{side}_foot").body_frame().CalcPoseInWorld(context).rotation().matrix()
    yaw = np.arctan2(R1[1, 0], R1[0, 0]) - np.arctan2(R0[1, 0], R0[0, 0])
    # Left: +0.1 rad turns the toe to the left (+yaw); right mirrors (-yaw).
    assert yaw == pytest.approx(0.1 if side == "left" else -0.1, abs=1e-6)


def test_leg_chain_order(plant):
    """Each leg's joints are, from the torso: hip pitch, roll, yaw, knee, ankle pitch, roll."""
    for side in SIDES:
        names = MIGHTY.leg_joint_names(side)
        for parent_joint, child_joint in zip(names, names[1:]):
            child_body = plant.GetJointByName(child_joint).parent_body()
            assert child_body.name() == plant.GetJointByName(parent_joint).child_body().name()


def test_motor_data_in_sdf(plant):
    """Effort limit = stall torque G k V/R and reflected inertia from the motor data."""
    knee = plant.get_joint_actuator(
        [a for a in plant.GetJointActuatorIndices()
         if plant.get_joint_actuator(a).joint().name() == "left_knee_flexion_joint"][0]
    )
    # RE-max24-belt: G=120, k=3.01e-2 N m/A, 1/R=0.076336, V=24 V.
    assert knee.effort_limit() == pytest.approx(120 * 3.01e-2 * 24 * 0.076336, rel=1e-9)
    assert knee.default_gear_ratio() == 120
    assert knee.default_rotor_inertia() == pytest.approx(4.99e-7 + 4.27e-7, rel=1e-9)


@pytest.mark.skipif(not SHARED_ZTK.is_file(), reason="the shared robot data is not beside this checkout")
def test_generator_reproduces_committed_model(tmp_path):
    """Regenerating from mighty.ztk gives byte-identical committed files."""
    from drake_limit_walk.robot.model_generator import generate

    files = generate(SHARED_ZTK, tmp_path)
    committed = REPO / "models" / "mighty"
    for path in files:
        rel = path.relative_to(tmp_path)
        assert filecmp.cmp(path, committed / rel, shallow=False), f"{rel} differs: regenerate the model"


def test_ztk_missing_file(tmp_path):
    with pytest.raises(ZtkError, match="does not exist"):
        load_ztk(tmp_path / "nope.ztk")


def test_ztk_malformed_file(tmp_path):
    bad = tmp_path / "bad.ztk"
    bad.write_text("[link]\nname: a\njointtype: revolute\nmin: 0\nmax: 1\nframe: { 1, 0, 0\n")
    with pytest.raises(ZtkError, match="never closed"):
        load_ztk(bad)
    bad.write_text("[link]\nname: a\njointtype: revolute\nmax: 10\nframe: { 1 0 0 0 0 1 0 0 0 0 1 0 }\n")
    with pytest.raises(ZtkError, match="missing 'min'"):
        load_ztk(bad)
