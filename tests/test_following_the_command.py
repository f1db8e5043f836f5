"""Following the command on the kinematic robot: sideward placement, turning in place, the
command limiter in a run (docs/walking.md, "Following the command"). The physics numbers are in
test_builtin_scenarios.py (walk_sideward) and in the `directions` sweeps."""

import numpy as np
import pytest

from drake_limit_walk.experiments.runner import run_scenario
from drake_limit_walk.experiments.scenario import load_scenario


def _walk(vx=0.0, vy=0.0, yaw_rate=0.0, duration=8.0, *extra):
    return run_scenario(load_scenario("walk_forward", [
        f"duration={duration}", "walking.robot=ideal", f"walking.schedule[0].vx={vx}",
        f"walking.schedule[0].vy={vy}", f"walking.schedule[0].yaw_rate={yaw_rate}", *extra]),
        progress=False)


@pytest.fixture(scope="module")
def sideward():
    return _walk(vy=0.05)


def test_sideward_walk_follows_vy_within_15_percent(sideward):
    """vy 0.05 from standing: the landing leads by vy T / 2, so the re-centring of c at each
    touchdown takes nothing back. Measured (8 s, strides of the last 60 %): 0.96 of the command,
    the soles 4.0 mm apart at the closest (landing at c alone keeps half of c's drift: 0.51;
    docs/walking.md)."""
    m = sideward.metrics
    assert not m["fell"]
    assert m["sideward_tracking_ratio"] == pytest.approx(1.0, abs=0.15)
    assert abs(m["mean_forward_velocity_mps"]) < 0.005
    assert m["min_leg_distance_m"] > 0.0


def test_turning_in_place_at_0_3_rad_s_keeps_the_posture_and_the_soles_apart():
    """yaw rate 0.3 rad/s in place: the landing yaw has its own rate limit and the lateral
    clearance counts the feet's yaw, so the feet keep up with the heading and the soles apart
    (without them the IK jumped to a crouched posture and the soles went 66 mm through each
    other: docs/walking.md). Measured: yaw ratio 1.00, soles 4.0 mm apart at the closest,
    COM >= 0.270 m, COM speed <= 0.12 m/s."""
    r = _walk(yaw_rate=0.3)
    m = r.metrics
    assert not m["fell"]
    assert m["yaw_tracking_ratio"] == pytest.approx(1.0, abs=0.15)
    assert m["min_leg_distance_m"] > 1e-3
    assert m["com_height_min_m"] > 0.265  # starts at 0.27; the jump went to 0.19
    assert np.abs(r.logs["com_velocity"][:, :2]).max() < 0.3  # the jump peaked at 8.3 m/s


def test_a_command_beyond_the_reach_is_clipped_and_says_so():
    """vx 0.2 asked, reach 0.15 m/s, ramp 0.1 m/s^2: the controller gets 0.15 from 1.5 s on (to
    one tick), every tick is logged as ramping or clipped, and the metrics name the axis."""
    r = _walk(0.2, 0.0, 0.0, 4.0)
    t, applied, reason = r.logs["t"], r.logs["applied_command"], r.logs["command_limit_reason"]
    assert applied[:, 0].max() == pytest.approx(0.15, abs=1e-12)
    reached = t[np.argmax(applied[:, 0] >= 0.15 - 1e-12)]
    assert reached == pytest.approx(1.5, abs=0.011)  # the 5 ms log and the 5 ms tick
    assert np.all(reason[t > reached + 0.01, 0] == 1) and np.all(reason[1:, 1:] == 0)
    m = r.metrics
    assert m["command_clipped_axes"] == "vx"
    assert m["command_clipped_fraction"] == pytest.approx((4.0 - 1.5) / 4.0, abs=0.01)
    assert m["commanded_forward_velocity_mps"] == pytest.approx(0.2)  # the ratio is of the asked


def test_the_sideward_reach_is_not_the_legs_kinematic_reach(sideward):
    """Issue 13 asks for a lateral reach from the model (hip abduction -30..90 deg, ankle roll
    -90..20 deg). The widest stance the stepping lands at vy 0.05 (sole centres, laterally) is
    0.137 m (measured here); the model stands with flat soles 0.30 m apart and the COM up to
    0.283 m (SNOPT, torso upright, COM over the support; 0.293 at 0.084 m). So the legs reach
    twice as wide as the stepping asks: the sideward reach 0.06 m/s is the measured dynamic
    one (docs/walking.md), not a kinematic limit."""
    from pydrake.math import RigidTransform

    from drake_limit_walk.ik.posture import FindComHeightLimits
    from drake_limit_walk.robot.plant import MakeRobotPlant

    feet = sideward.logs["foot_targets"].reshape(-1, 2, 6)
    widest = float(np.max(feet[:, 0, 1] - feet[:, 1, 1]))  # heading 0: y is lateral
    assert 0.12 < widest < 0.16  # measured 0.137 m (sole frames; their centres share the offset)
    soles = {"left": RigidTransform([0, 0.15, 0]), "right": RigidTransform([0, -0.15, 0])}
    _, (z_max, _) = FindComHeightLimits(MakeRobotPlant(), sole_poses=soles)
    assert z_max > 0.28  # refz 0.30 asks for what the legs give at 0.084 m too (0.293)


def test_jvrc1s_sideward_walk_follows_vy_when_the_oscillation_spans_its_stance():
    """JVRC-1 at vy 0.087 m/s (mighty's 0.05 scaled), refz 0.85 m, 6 s, kinematic robot. Its
    soles are narrow for its sideward stance (0.30 m between the sole centres, each sole 0.10 m
    wide), so with the paper's constant d (foot_distance 0.192 m) the oscillator's ZMP reaches
    the inner edges only as the COM drifts: measured 0.62 of the command, 3 steps, the designed
    ZMP clipped into S on 45 % of the ticks (over 10 s with the return at 5 s: 2.65x the
    command). With d of the stance walked (the default): measured 0.98, 5 steps, 3.2 % clipped.
    Tolerances: within 15 % (the package's claim) and under 10 % clipped for the default; below
    0.8 and above 30 % clipped without it."""
    def run(on: bool) -> dict:
        scenario = load_scenario("jvrc1_walk_limit", [
            "walking.robot=ideal", "duration=6.0", "record.replay=false",
            "walking.schedule=[{start: 0.0, vy: 0.087, refz: 0.85}]",
            f"walking.controller.sideward_oscillation_width={str(on).lower()}"])
        return run_scenario(scenario, progress=False).metrics

    spans = run(True)
    assert not spans["fell"]
    assert spans["sideward_tracking_ratio"] == pytest.approx(1.0, abs=0.15)
    assert spans["zmp_outside_support_fraction"] < 0.10
    constant = run(False)
    assert constant["sideward_tracking_ratio"] < 0.8
    assert constant["zmp_outside_support_fraction"] > 0.30
