"""JVRC-1 in MultibodyPlant with contact (issue 25, docs/robots.md): it stands at a referential
height above its reach without wind-up, and walks below reach, with the package's controller
unchanged (its sizes derived from its model: robot/sizes.py); and it walks above its reach with
the IK's knee bound at its straight leg (ik.knee_bound), where the conventional method falls."""

import pytest

from drake_limit_walk.experiments.runner import run_scenario
from drake_limit_walk.experiments.scenario import load_scenario

pytestmark = pytest.mark.physics


def _run(name: str, *overrides: str) -> dict:
    return run_scenario(load_scenario(name, ["record.replay=false", *overrides]), progress=False).metrics


def test_jvrc1_stands_above_its_reach_in_physics_where_the_naive_integrator_winds_up():
    """jvrc1_stand_limit for 3 s (refz 0.95 m, reach 0.883 m): the bounded integrator keeps the
    gap under 1 cm (measured 3.7 mm over 5 s) with the COM at its reach to 1.5 cm; the naive one
    winds up past 0.1 m (measured 1.9 m at 5 s). Neither falls."""
    bounded = _run("jvrc1_stand_limit", "duration=3.0")
    naive = _run("jvrc1_stand_limit", "duration=3.0", "walking.integrator.mode=naive")
    assert not bounded["fell"] and not naive["fell"]
    assert bounded["max_com_gap_m"] < 0.01
    assert bounded["com_height_max_m"] > 0.868
    assert naive["max_com_gap_m"] > 0.1


def test_jvrc1_walks_below_its_reach_in_physics():
    """jvrc1_walk for 3 s (vx 0.17 m/s, refz 0.80 m): no fall, at least two steps, the COM
    0.15 m or more forward (measured over 10 s: 0.98 of the command, 10 steps)."""
    m = _run("jvrc1_walk", "duration=3.0")
    assert not m["fell"]
    assert m["steps_taken"] >= 2
    assert m["distance_x_m"] > 0.15


def test_jvrc1_walks_above_its_reach_in_physics_where_the_conventional_method_falls():
    """jvrc1_walk_limit for 6 s (vx 0.17 m/s, refz 0.95 m above its 0.883 m reach): the proposed
    method does not fall, tracks the command within 15 % and keeps the gap under 2 mm x 3 (its
    size; measured over 10 s: 0.97 of the command, gap 0.4 mm, 10 steps); the conventional one
    (the naive integrator) falls within the 6 s (measured at 4.41 s, the gap past 10 m)."""
    proposed = _run("jvrc1_walk_limit", "duration=6.0")
    assert not proposed["fell"]
    assert proposed["forward_tracking_ratio"] == pytest.approx(1.0, abs=0.15)
    assert proposed["max_com_gap_m"] < 0.006
    assert proposed["com_height_max_m"] > 0.868  # at its reach, not crouched below it
    conventional = _run("jvrc1_walk_limit", "duration=6.0", "preset=conventional", "stop_on_fall=true")
    assert conventional["fell"]


def test_jvrc1_walks_above_its_reach_with_the_contact_flags_from_forces():
    """jvrc1_walk_limit for 7 s with the contact flags from the corners' forces (which terrain
    needs): no fall, the command followed within 15 % (measured over 10 s: 0.96, stretched 27 %
    of stance ticks). Without the touchdown of a swing that carries the robot
    (``touchdown_unloaded_support``, ours) it falls (measured at 5.20 s: the swing on its toes at
    phase 0.98, the support sole unloaded, the clock waiting; docs/robots.md)."""
    m = _run("jvrc1_walk_limit", "duration=7.0", "robot.contact_sensing=force")
    assert not m["fell"]
    assert m["forward_tracking_ratio"] == pytest.approx(1.0, abs=0.15)
    off = _run("jvrc1_walk_limit", "duration=7.0", "robot.contact_sensing=force", "stop_on_fall=true",
               "walking.controller.touchdown_unloaded_support=false")
    assert off["fell"]


def test_jvrc1s_backward_walk_falls_on_the_urdfs_knee_torque_and_walks_without_it():
    """jvrc1_walk_backward (vx -0.1 m/s, refz 0.80 m, the knees bent 65 deg): with the URDF's
    100 N m effort limits it falls within 6 s (measured at 3.72 s; its ground forces ask the
    knee for up to 164 N m, docs/knee_torque.py); lifted (servo.motor_limits=false), 6 s with no
    fall and the command followed within 15 % (measured over 10 s: 1.00)."""
    limited = _run("jvrc1_walk_backward", "duration=6.0", "stop_on_fall=true")
    assert limited["fell"]
    lifted = _run("jvrc1_walk_backward", "duration=6.0", "servo.motor_limits=false")
    assert not lifted["fell"]
    assert lifted["forward_tracking_ratio"] == pytest.approx(1.0, abs=0.15)
