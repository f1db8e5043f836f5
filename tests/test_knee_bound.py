"""The IK's knee bound at the straight leg (``ik.knee_bound``, ours; docs/robots.md).

mighty's knee limit (0 deg) lies before its straight leg (-2.53 deg), so the paper's robot cannot
fold its knee backward and the bound leaves it as it is. JVRC-1's straight leg is inside its
knee's range (9.34 deg): below it the same leg length comes back on a second branch, and at its
reach the IK jumped between the two. The bound sits 2.5 deg bent from the straight leg."""

import numpy as np
import pytest

from drake_limit_walk.experiments.runner import run_scenario
from drake_limit_walk.experiments.scenario import load_scenario
from drake_limit_walk.ik.config import IkConfig
from drake_limit_walk.ik.posture import straight_knee_angles, stretched_knee_angles
from drake_limit_walk.ik.solver import PrioritizedIkSolver
from drake_limit_walk.robot.description import robot_description
from drake_limit_walk.robot.plant import MakeRobotPlant, RobotConfig


def _hip_ankle_distance(plant, side: str, knee_angle: float) -> float:
    robot = robot_description(plant)
    leg = robot.side(side).leg
    context = plant.CreateDefaultContext()
    plant.GetJointByName(leg.knee).set_angle(context, knee_angle)
    hip = plant.GetJointByName(leg.hip_pitch).frame_on_child().CalcPoseInWorld(context).translation()
    ankle = plant.GetJointByName(leg.ankle_pitch).frame_on_parent().CalcPoseInWorld(context).translation()
    return float(np.linalg.norm(hip - ankle))


@pytest.mark.parametrize("name,straight_deg", [("mighty", -2.53), ("jvrc1", 9.34)])
def test_the_straight_leg_is_where_the_hip_ankle_distance_is_largest(name, straight_deg):
    """The closed form (the hip and ankle points on opposite sides of the knee axis) against a
    0.001 deg scan of the hip-ankle distance over +-20 deg around it; the models' numbers to
    0.01 deg."""
    plant = MakeRobotPlant(RobotConfig(name=name))
    angles = straight_knee_angles(plant)
    assert np.degrees(angles) == pytest.approx([straight_deg] * 2, abs=0.01)
    for side, angle in zip(("left", "right"), angles):
        scan = angle + np.radians(np.arange(-20.0, 20.0, 0.001))
        best = scan[np.argmax([_hip_ankle_distance(plant, side, a) for a in scan])]
        assert np.degrees(best - angle) == pytest.approx(0.0, abs=0.002)


def test_the_bound_leaves_mightys_limit_and_raises_jvrc1s():
    """With the default bound the IK's knee limits are mighty's joint limits to the bit, and
    JVRC-1's straight leg plus 2.5 deg; ``knee_bound: joint`` gives the joint limits."""
    mighty = MakeRobotPlant(RobotConfig(name="mighty"))
    joint = PrioritizedIkSolver(mighty, IkConfig(knee_bound="joint"))
    bound = PrioritizedIkSolver(mighty, IkConfig())
    assert np.array_equal(joint.lower, bound.lower) and np.array_equal(joint.upper, bound.upper)
    assert np.array_equal(stretched_knee_angles(mighty, IkConfig().knee_straight_margin), [0.0, 0.0])
    jvrc1 = MakeRobotPlant(RobotConfig(name="jvrc1"))
    solver = PrioritizedIkSolver(jvrc1, IkConfig())
    knees = [solver.leg_joint_names.index(robot_description(jvrc1).knee_joint_name(s)) for s in ("left", "right")]
    assert np.degrees(solver.lower[knees]) == pytest.approx([9.34 + 2.5] * 2, abs=0.01)
    others = np.delete(np.arange(12), knees)
    assert np.array_equal(solver.lower[others], PrioritizedIkSolver(jvrc1, IkConfig(knee_bound="joint")).lower[others])
    with pytest.raises(ValueError, match="ik.knee_bound='knee' is not one of"):
        IkConfig(knee_bound="knee").validate()
    with pytest.raises(ValueError, match="ik.knee_straight_margin=-0.1 must be a finite number >= 0"):
        IkConfig(knee_straight_margin=-0.1).validate()


def _kinematic_walk_limit(*overrides: str) -> dict:
    scenario = load_scenario("jvrc1_walk_limit", ["walking.robot=ideal", "duration=6.0", "record.replay=false",
                                                  *overrides])
    return run_scenario(scenario, progress=False).metrics


def test_jvrc1_walks_above_its_reach_on_the_kinematic_robot_with_the_bound_and_collapses_without():
    """jvrc1_walk_limit on the kinematic robot, 6 s (refz 0.95 m, reach 0.883 m). With the bound:
    forward within 15 % of the command, the gap under 2 mm x 3 (its size), the COM at its reach
    (measured over 10 s: 0.97, gap 0.4 mm, COM 0.812-0.880 m, joints at most 8.7 rad/s). With the
    joint limit only, the IK jumps between the two knee branches (joints past 50 rad/s), the gap
    passes 0.1 m and the COM sinks below 0.75 m (measured: 0.709 m within the 6 s; over 10 s to
    0.33 m, the gap 0.42 m, joints at 205 rad/s, tracking -0.31)."""
    bound = _kinematic_walk_limit()
    assert not bound["fell"]
    assert bound["forward_tracking_ratio"] == pytest.approx(1.0, abs=0.15)
    assert bound["max_com_gap_m"] < 0.006
    assert bound["com_height_min_m"] > 0.8
    assert bound["peak_joint_speed_radps"] < 50
    joint = _kinematic_walk_limit("walking.ik.knee_bound=joint")
    assert joint["peak_joint_speed_radps"] > 50
    assert joint["max_com_gap_m"] > 0.1
    assert joint["com_height_min_m"] < 0.75
