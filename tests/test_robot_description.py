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
from drake_limit_walk.robot.sizes import (
    KIND_EXPONENTS,
    SIZE_RULES,
    derived_size_defaults,
    derived_sizes,
    size_scale,
)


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
    ("root_body: body", "root_body: body\nsize_scaling: metric",
     "size_scaling='metric' is not one of ('none', 'froude')"),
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
    (["robot.name=jvrc1", "robot.arms=fixed", "initial_com_height=0.8"], "robot 'jvrc1' has no fixed-arms model"),
    (["robot.name=jvrc1"], "initial_com_height=0.27 must be in (0.3, 1.2) m for robot 'jvrc1'"),
])
def test_a_bad_robot_in_a_scenario_exits_2_with_one_line(overrides, message, capsys):
    """At the command line a bad robot is a usage error: exit 2, one line naming it."""
    argv = ["run", "stand"] + [a for o in overrides for a in ("--set", o)]
    assert main(argv) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("drake-limit-walk: error: ")
    assert message in err[0]


def test_a_bad_description_file_at_the_command_line_exits_2_naming_the_field(tmp_path, capsys):
    """--set robot.description=FILE with a wrong joint name: exit 2, one line, the field named."""
    path = _bad_copy(tmp_path, "knee: left_knee_flexion_joint", "knee: left_knee_flex_joint")
    assert main(["run", "stand", "--set", f"robot.description={path}"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("drake-limit-walk: error: ")
    assert "left.leg.knee='left_knee_flex_joint' is not a joint of the model" in err[0]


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


def _jvrc1_scenario(tmp_path, text: str) -> Path:
    path = tmp_path / "jvrc1.yaml"
    path.write_text("controller: walking\nrobot: {name: jvrc1}\n" + text, encoding="utf-8")
    return path


def test_a_scenario_naming_jvrc1_gets_its_sizes_under_its_own_fields(tmp_path):
    """The robot's derived sizes and scenario_defaults go under the file: its initial COM height
    and height-error saturation apply, a field the file sets wins, and the paper preset's
    setting wins too."""
    from drake_limit_walk.experiments.scenario import load_scenario

    lam = size_scale(description_by_name("jvrc1")).length
    s = load_scenario(str(_jvrc1_scenario(tmp_path, "walking: {controller: {step_height: 0.05}}\n")))
    assert s.initial_com_height == 0.27 * lam  # (the same product: to the bit)
    assert s.walking.controller.max_height_error == 0.01 * lam
    assert s.walking.controller.foot_distance == 0.192
    assert s.servo.implementation == "plant"  # its scenario_defaults, over the sizes
    assert s.walking.controller.step_height == 0.05  # the file's own
    paper = load_scenario(str(_jvrc1_scenario(tmp_path, "preset: paper\n")))
    assert paper.walking.controller.max_height_error == 0  # the paper's law, as for mighty
    assert paper.initial_com_height == 0.27 * lam


def test_set_robot_name_puts_that_robots_sizes_under_the_file(tmp_path):
    """--set robot.name=jvrc1 on a file that names no robot loads as if the file named it; a
    mighty-sized field of the file is then refused in JVRC-1's bounds."""
    from drake_limit_walk.experiments.scenario import ScenarioError, load_scenario

    plain = tmp_path / "plain.yaml"
    plain.write_text("controller: walking\nwalking: {schedule: [{start: 0, vx: 0.1, refz: 0.5}]}\n",
                     encoding="utf-8")
    s = load_scenario(str(plain), ["robot.name=jvrc1"])
    lam = size_scale(description_by_name("jvrc1")).length
    assert (s.robot.name, s.initial_com_height, s.walking.controller.max_height_error) == (
        "jvrc1", 0.27 * lam, 0.01 * lam)
    mighty = load_scenario(str(plain))
    assert (mighty.initial_com_height, mighty.walking.controller.max_height_error) == (0.27, 0.01)
    with pytest.raises(ScenarioError, match=r"initial_com_height=0.27 must be in \(0.3, 1.2\) m for robot 'jvrc1'"):
        load_scenario("walk_forward", ["robot.name=jvrc1"])


def _jvrc1_kinematic(tmp_path, mode: str, vx: float, refz: float, duration: float):
    from drake_limit_walk.experiments.runner import run_scenario
    from drake_limit_walk.experiments.scenario import load_scenario

    path = _jvrc1_scenario(tmp_path, f"duration: {duration}\nwalking:\n  robot: ideal\n"
                                     f"  integrator: {{mode: {mode}}}\n  ik: {{foot_task: corners}}\n"
                                     f"  schedule: [{{start: 0, vx: {vx}, refz: {refz}}}]\n")
    return run_scenario(load_scenario(str(path)), out_dir=None)


def test_jvrc1_stands_at_its_limit_on_the_kinematic_robot_without_wind_up(tmp_path):
    """refz 0.95 m, above JVRC-1's 0.883 m reach, standing 3 s on the kinematic robot: the
    bounded integrator holds the gap within 5 mm (measured 1.6 mm) with the COM within 1 cm of
    the reach; the naive one winds up past 0.1 m, 20 times that bound (measured 0.35 m at 3 s,
    6.6 m at 8 s)."""
    bounded = _jvrc1_kinematic(tmp_path, "bounded", 0.0, 0.95, 3.0).metrics
    naive = _jvrc1_kinematic(tmp_path, "naive", 0.0, 0.95, 3.0).metrics
    assert bounded["fell"] is False and bounded["max_com_gap_m"] < 0.005
    assert bounded["com_height_max_m"] > 0.873
    assert naive["max_com_gap_m"] > 0.1


def test_jvrc1_walks_below_its_reach_on_the_kinematic_robot(tmp_path):
    """3 s of vx 0.17 m/s at refz 0.80 m (below reach) on the kinematic robot: no fall, at least
    two steps, the COM carried 0.15 m or more forward (measured 2 steps, 0.32 m; the start is slow)."""
    result = _jvrc1_kinematic(tmp_path, "bounded", 0.17, 0.80, 3.0)
    m = result.metrics
    assert m["fell"] is False and m["steps_taken"] >= 2
    assert m["distance_x_m"] > 0.15


def test_jvrc1s_sizes_are_derived_from_the_two_models():
    """lambda and mu come from the models (COM height above the soles at the zero posture, mass),
    and every size rule is the package's default times lambda^a mu^b of its kind; nothing of
    JVRC-1's sizes is written in its description."""
    scale = size_scale(description_by_name("jvrc1"))
    # The models' own numbers (docs/robots.md): 0.8806 / 0.2929 m and 62.40 / 5.531 kg, to 1e-4.
    assert scale.model.com_height == pytest.approx(0.8806, abs=1e-4)
    assert scale.reference.com_height == pytest.approx(0.2929, abs=1e-4)
    assert scale.length == pytest.approx(3.007, abs=1e-3)
    assert scale.mass == pytest.approx(62.40 / 5.531, abs=1e-3)
    rows = {key: (kind, default, value) for key, kind, default, value in derived_sizes(description_by_name("jvrc1"))}
    assert set(rows) == {key for key, _ in SIZE_RULES}
    for key, (kind, default, value) in rows.items():
        if kind == "foot_distance":
            assert value == 0.192 == foot_spacing(MakeRobotPlant(RobotConfig(name="jvrc1")))
        elif kind == "foot_separation":  # mighty's 4 mm margin below its spacing, scaled
            assert value == pytest.approx(0.192 - 0.004 * scale.length, abs=1e-12)
        else:
            a, b = KIND_EXPONENTS[kind]
            assert value == pytest.approx(default * scale.length ** a * scale.mass ** b, rel=1e-12), key
    # Spot checks against the first hand scaling (lambda 3.0, written to two digits: within 3 %):
    # a length, a speed, a time, a yaw rate; the force is 1 % of the weight (6.0 N written, 5.64 N).
    for key, written in (("walking.controller.step_height", 0.045), ("walking.command_limits.max_forward_speed", 0.26),
                         ("walking.controller.min_swing_time", 0.26), ("walking.command_limits.max_yaw_rate", 0.17)):
        assert rows[key][2] == pytest.approx(written, rel=0.03), key
    assert rows["robot.contact_force"][2] == pytest.approx(0.01 * 62.40 * 9.81, rel=0.1)
    text = (REPO / "models" / "jvrc1" / "robot.yaml").read_text(encoding="utf-8")
    assert "size_scaling: froude" in text
    assert not any(key in text for key, _ in SIZE_RULES)


def test_mighty_is_the_reference_and_gets_no_derived_sizes():
    """mighty's own defaults are the package's: no derived override, so its runs do not move; a
    description that says size_scaling: none gets none either."""
    mighty = description_by_name("mighty")
    assert mighty.size_scaling == "none"
    assert derived_size_defaults(mighty) == []
    assert size_scale(mighty).length == 1.0 and size_scale(mighty).mass == 1.0
    jvrc1 = description_by_name("jvrc1")
    assert len(derived_size_defaults(jvrc1)) == len(SIZE_RULES)
    import dataclasses as dc

    assert derived_size_defaults(dc.replace(jvrc1, size_scaling="none")) == []


def test_the_docs_table_of_jvrc1s_sizes_is_the_codes():
    """docs/robots.md shows the derived sizes as `size_table_markdown` prints them, so the page
    cannot drift from the code."""
    from drake_limit_walk.robot.sizes import size_table_markdown

    page = (REPO / "docs" / "robots.md").read_text(encoding="utf-8")
    block = page.split("<!-- sizes:jvrc1 -->\n", 1)[1].split("\n<!-- /sizes:jvrc1 -->", 1)[0]
    assert block == size_table_markdown(description_by_name("jvrc1"))
