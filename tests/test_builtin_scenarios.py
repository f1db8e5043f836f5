"""The built-in scenarios in physics (the real robot, MultibodyPlant with contact): each claim of
docs/results.md's table checked with the numbers it names.

"No fall" means: only sole corners touch the ground and the torso stays within 30 degrees of
upright (`metrics.py`). Every scenario runs once per session (a module fixture) at its full
duration; the tests read its metrics and logs.
"""

import numpy as np
import pytest

from drake_limit_walk.experiments.metrics import stride_window
from drake_limit_walk.experiments.runner import run_scenario
from drake_limit_walk.experiments.scenario import load_scenario

pytestmark = [pytest.mark.physics, pytest.mark.slow]

_RUNS: dict = {}


def run(name: str, *overrides: str):
    if name not in _RUNS:
        _RUNS[name] = run_scenario(load_scenario(name, list(overrides)), progress=False)
    return _RUNS[name]


def _no_fall(m):
    assert m["fell"] is False, f"fell at {m['fall_time_s']} s"
    assert m["torso_tilt_max_deg"] < 30.0
    # The legs do not pass through each other (self-collision on, the default): touching
    # geometries overlap by contact compliance only (measured at most 0.03 mm, walk_turn);
    # without self-collision and the stepping's min_foot_separation the sideward walk went 15 mm
    # through the other foot.
    assert m["min_leg_distance_m"] > -1e-4, m["min_leg_distance_m"]


def test_stand_limit_bounded_gap_stays_within_2_mm():
    """refz 0.30 m (out of reach), bounded integrator: no fall, max |dp - p| in z <= 2 mm.

    Measured: 0.2 mm; the COM settles at the kinematic limit (0.292 m) with the knees straight.
    """
    m = run("stand_limit").metrics
    _no_fall(m)
    assert m["max_com_gap_z_m"] <= 0.002
    assert m["com_height_max_m"] == pytest.approx(0.2923, abs=2e-3)
    assert m["stretched_knee_fraction"] > 0.8


def test_stand_limit_naive_winds_up():
    """Same stand, naive integrator: the desired COM runs away from the actual (wind-up).

    Measured in the same session as the bounded run: the gap grows past 20 mm in about 0.5 s
    and reaches metres by 5 s; the feet-task error grows from 0 to ~1.6 cm while the bounded
    run keeps it at 0 (the COM's pull overcomes the high priority, the paper's Fig. 3a, c).
    """
    naive, bounded = run("stand_limit_naive"), run("stand_limit")
    gap = np.linalg.norm(naive.logs["desired_com"] - naive.logs["actual_com"], axis=1)
    t = naive.logs["t"]
    assert gap.max() > 0.020
    # It grows: the gap at the end is larger than at 1 s, which is larger than at 0.5 s.
    g = np.interp([0.5, 1.0, 5.0], t, gap)
    assert g[0] < g[1] < g[2]
    feet = naive.logs["ik_residuals"][:, :2].max(axis=1)
    assert feet[-1] > 10 * max(bounded.metrics["max_foot_task_error_m"], 1e-6)
    assert feet[-1] > 1e-3
    assert bounded.metrics["max_com_gap_m"] < 0.002


def test_walk_forward_with_stretched_knees():
    """vx 0.1, refz 0.30, corners, bounded + gap, 10 s: no fall; mean vx in [0.08, 0.12] over the
    last 6 s; stance knee <= 3 deg for at least half of every stance; ZMP outside S in <= 5 %.
    """
    m = run("walk_forward").metrics
    _no_fall(m)
    assert 0.08 <= m["mean_velocity_x_mps"] <= 0.12
    assert m["stretched_knee_min_stance_fraction"] >= 0.5
    assert m["zmp_outside_support_fraction"] <= 0.05
    assert m["steps_taken"] >= 15
    # The COM stays below refz: the reference is out of reach the whole walk.
    assert m["com_height_max_m"] < 0.30


def test_walk_forward_attitude_side_by_side():
    """Feet position + attitude tasks instead of corners, otherwise the same walk.

    The paper reports a fall (a foot rotates at touchdown and S shrinks). Measured here: it
    walks too, like the corner version (same speed within 10 %, the soles stay flat); with the
    multiplier priority both foot tasks are met to 10 um, so the difference the paper saw does
    not arise. Asserted: what holds, both walk and tilt less than 3 degrees.
    """
    a, c = run("walk_forward_attitude").metrics, run("walk_forward").metrics
    _no_fall(a)
    assert a["mean_velocity_x_mps"] == pytest.approx(c["mean_velocity_x_mps"], rel=0.1)
    assert a["torso_tilt_max_deg"] < 3 and c["torso_tilt_max_deg"] < 3
    assert a["zmp_outside_support_fraction"] <= 0.05


def test_walk_crouched_below_reach(com_height_limits):
    """vx 0.1, refz 0.20 (below reach): no fall; mean vx >= 0.07; the COM never below the lowest
    reachable height (soles flat, torso upright: 0.204 m) minus 5 mm; the gap stays bounded."""
    (z_min, _), _ = com_height_limits
    m = run("walk_crouched").metrics
    _no_fall(m)
    assert m["mean_velocity_x_mps"] >= 0.07
    assert m["com_height_min_m"] >= z_min - 0.005
    assert m["max_com_gap_m"] < 0.005


def test_walk_backward():
    """vx -0.1: no fall; mean vx within 30 % of the command."""
    m = run("walk_backward").metrics
    _no_fall(m)
    assert m["mean_velocity_x_mps"] == pytest.approx(-0.1, rel=0.3)


def test_walk_sideward_both_ways():
    """vy +0.05 for 5 s then -0.05 for 5 s: no fall, no foot through the other; each segment's
    mean vy over whole strides of its last 3 s within 15 % of the command.

    Measured: 0.978 and 0.976 of the command over strides (the endpoint mean of the same 3 s,
    0.69 / 0.71, holds half a sway of +-2 cm; metrics.stride_window); the legs >= 1 mm apart.
    The sideward lead and the widened stance make it (docs/walking.md, "Following the command").
    The reversal at 5 s ramps vy at the limiter's 0.3 m/s^2 (measured over 15 switch times: at
    0.1 m/s^2 or as a step the reversal fell at 9-11 of them, at 0.3 m/s^2 at 1)."""
    r = run("walk_sideward")
    _no_fall(r.metrics)
    assert r.metrics["min_leg_distance_m"] > 0.0 and r.metrics["self_contact_time_s"] == 0.0
    t, y, stepping = r.logs["t"], r.logs["com_position"][:, 1], r.logs["stepping_state"]
    for (a, b), v in (((2.0, 5.0), 0.05), ((7.0, 10.0), -0.05)):
        ka, kb = np.searchsorted(t, a), np.searchsorted(t, b) - 1
        k1, k2 = stride_window(stepping[: kb + 1], ka, kb + 1)
        assert t[k2] - t[k1] > 1.5, (t[k1], t[k2])  # whole strides over at least half of the 3 s
        mean_vy = (y[k2] - y[k1]) / (t[k2] - t[k1])
        assert mean_vy / v == pytest.approx(1.0, abs=0.15), (a, b, mean_vy)


def test_walk_turn():
    """vx 0.05, yaw rate 0.2 rad/s: no fall; mean yaw rate within 30 %. In the heading frame the
    circle is a forward walk: forward velocity within 30 % of 0.05 m/s and the sideward mean
    below 0.015 m/s (the world-frame vy of this circle is ~0.04 m/s: the frame matters)."""
    m = run("walk_turn").metrics
    _no_fall(m)
    assert m["mean_yaw_rate_radps"] == pytest.approx(0.2, rel=0.3)
    assert m["mean_forward_velocity_mps"] == pytest.approx(0.05, rel=0.3)
    assert abs(m["mean_sideward_velocity_mps"]) < 0.015
    assert m["forward_tracking_ratio"] == pytest.approx(m["mean_forward_velocity_mps"] / 0.05)
    assert m["sideward_tracking_ratio"] is None  # no sideward command


def test_walk_conventional_fails():
    """Naive integrator, no mitigation, refz 0.30: the paper says the conventional method fails.

    Measured: the referential COM winds up (the gap grows to metres) and the robot falls within
    2 s. Asserted: it falls, and the gap exceeds 10 cm before the fall (the run stops at the
    fall: `stop_on_fall`, checked every 0.1 s, so the fall is within the log).
    """
    r = run("walk_conventional", "stop_on_fall=true")
    m = r.metrics
    assert m["fell"] is True
    t = r.logs["t"]
    gap = np.linalg.norm(r.logs["desired_com"] - r.logs["actual_com"], axis=1)
    assert gap[t <= m["fall_time_s"]].max() > 0.10


def test_walk_bent_knees_baseline_walks():
    """The conservative baseline: naive integrator, no mitigation, refz 0.25 (reachable): walks."""
    m = run("walk_bent_knees").metrics
    _no_fall(m)
    assert m["mean_velocity_x_mps"] == pytest.approx(0.1, rel=0.2)
    assert m["stance_knee_min_deg"] > 3.0  # bent knees throughout


def test_start_walk_stop():
    """Stand 1 s, vx 0.1 for 6 s, stop: the robot stops within one step and stands still
    (horizontal COM speed < 1 cm/s over the last second)."""
    r = run("start_walk_stop")
    _no_fall(r.metrics)
    t, st = r.logs["t"], r.logs["stepping_state"]
    steps_at_stop = st[np.searchsorted(t, 7.0), 3]
    assert st[-1, 3] - steps_at_stop <= 1
    speed = np.linalg.norm(r.logs["com_velocity"][t >= 9.0, :2], axis=1)
    assert speed.max() < 0.01
    # It did walk in between.
    k1, k7 = np.searchsorted(t, 2.0), np.searchsorted(t, 7.0)
    assert (r.logs["com_position"][k7, 0] - r.logs["com_position"][k1, 0]) / 5.0 > 0.07
