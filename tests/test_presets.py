"""Method presets (paper, proposed, conventional): what each sets, how it combines with a
scenario's own fields, and the paper setting's claims on the kinematic robot, with numbers."""

import numpy as np
import pytest

from drake_limit_walk.experiments.presets import PRESETS, TECHNIQUE_3_READINGS
from drake_limit_walk.experiments.runner import run_scenario
from drake_limit_walk.experiments.scenario import ScenarioError, load_scenario, load_scenario_text


def test_the_paper_preset_is_the_paper_method_alone():
    s = load_scenario("walk_forward", ["preset=paper"])
    w = s.walking
    assert s.preset == "paper"
    assert (w.robot, w.actual_com, w.integrator.mode, w.mitigation.mode) == ("ideal", "ik", "bounded", "gap")
    assert w.mitigation.previous == "raw"  # eq. 10's dp[k-1]: the desired position, as written
    assert w.task_weights.gap_scaling is False  # technique 3 was not used in the paper's walks
    assert w.ik.com_horizontal_multiplier is False  # ours
    assert w.ik.knee_bound == "joint"  # ours: the knee bound at the straight leg (mighty: the same)
    assert (w.ik.priority, w.ik.foot_task) == ("multiplier", "corners")
    assert w.controller.swing_foot_weight == 1.0 and w.controller.contact_ramp is False  # every corner high
    assert w.stabilizer.enabled is False  # ours
    assert w.controller.reanchor_time == 0.0 and w.controller.max_height_error == 0.0  # ours
    assert w.controller.support_region == "corners"  # S of the corners in contact (section 4)
    assert w.controller.touchdown == "clock"  # ours: touchdown detection
    assert w.controller.early_touchdown_lead == 0  # ours (inert with the clock, pinned all the same)
    assert w.controller.com_height_reference == "world"  # ours: refz over the stored feet
    assert (w.controller.recovery_step_sagittal_gain, w.controller.recovery_step_lateral_gain) == (0, 0)  # ours
    assert w.controller.standing_step_threshold == 0 and not w.controller.recovery_step_on()  # ours
    assert w.command_limits.enabled is False  # ours
    assert w.gravity == 9.8  # the paper's g (section 2)
    # Ours, switched off: the walks do without them (docs/paper_setting.md, paper_preset_audit).
    assert w.controller.yaw_aware_separation is False
    assert w.controller.max_target_yaw_speed >= 1000 and w.ik.multiplier_limit >= 1000  # no limit in effect
    # Ours, kept with what broke without them measured (the same table).
    assert w.ik.torso_weight > 0 and w.controller.sideward_landing_lead and w.controller.sideward_width_gain > 0
    assert w.controller.min_foot_separation > 0 and w.ik.warm_start_multipliers
    assert (w.ik.max_iterations, w.ik.predict_convergence) == (20, True)
    # The package defaults carry the additions the paper setting removes.
    d = load_scenario("walk_forward").walking
    assert d.ik.com_horizontal_multiplier and d.controller.swing_foot_weight < 1 and d.stabilizer.enabled
    assert d.ik.knee_bound == "straight_leg"
    assert d.controller.reanchor_time > 0 and d.controller.max_height_error > 0 and d.command_limits.enabled
    assert d.controller.support_region == "soles" and d.controller.touchdown == "contact"
    assert d.controller.recovery_step_lateral_gain > 0 and d.controller.standing_step_threshold > 0


def test_a_preset_comes_first_in_a_file_and_in_place_on_the_command_line():
    s = load_scenario_text("preset: paper\ncontroller: walking\nwalking: {controller: {swing_foot_weight: 0.5}}\n")
    assert s.walking.robot == "ideal" and s.walking.controller.swing_foot_weight == 0.5  # the file wins
    s = load_scenario("walk_forward", ["walking.robot=physics", "preset=paper"])
    assert s.walking.robot == "ideal"  # applied where it appears: after, so it wins
    s = load_scenario("walk_forward", ["preset=paper", "walking.robot=physics"])
    assert s.walking.robot == "physics"
    assert set(PRESETS) == {"paper", "proposed", "conventional", *(f"technique3_{r}" for r in TECHNIQUE_3_READINGS)}


def test_technique_3_in_each_reading_on_top_of_a_method_preset():
    """The introduction's reading (the COM's weight by the gap) and the conclusion's (the
    contact points' weights: a swinging foot below full weight, ramps at the switches), or
    neither; each composes with a method preset, applied where it appears."""
    def t3(*overrides):
        w = load_scenario("walk_forward", list(overrides)).walking
        return w.task_weights.gap_scaling, w.controller.swing_foot_weight, w.controller.contact_ramp
    assert t3("preset=paper") == (False, 1.0, False) == t3("preset=paper", "preset=technique3_none")
    assert t3("preset=paper", "preset=technique3_com_weight") == (True, 1.0, False)
    assert t3("preset=paper", "preset=technique3_contact_weights") == (False, 0.3, True)
    assert t3("preset=proposed") == (True, 0.3, True)  # the package's default: both (ours)
    assert t3("preset=proposed", "preset=technique3_none") == (False, 1.0, False)


@pytest.mark.parametrize("load", [lambda: load_scenario("walk_forward", ["preset=fast"]),
                                  lambda: load_scenario_text("preset: fast\n")])
def test_an_unknown_preset_names_the_allowed_ones(load):
    with pytest.raises(ScenarioError, match=r"'fast' is not one of \['conventional', 'paper', 'proposed', "
                                            r"'technique3_com_weight', 'technique3_contact_weights', "
                                            r"'technique3_none'\]"):
        load()


def _paper(name: str, *extra: str, logs: bool = False):
    r = run_scenario(load_scenario(name, ["preset=paper", "record.replay=false", *extra]), progress=False)
    return (r.metrics, r.logs) if logs else r.metrics


def test_paper_setting_stand_at_the_limit_bounded_vs_naive():
    """Fig. 3 in the paper's own setting (kinematic robot): refz 0.30 out of reach. Bounded
    (Fig. 3(b), no mitigation): gap <= 1 mm (measured 0.17 mm while reaching the limit), the COM
    at the kinematic limit 0.292 m, and once there the lead of eq. 9, a_lim dt^2 with
    a_lim = g / refz (refz - z_lim): 6.3 um (2 % tolerance: z_lim read from the run). The
    horizontal COM stays within 0.1 mm after 1 s: this stand does stand still (Fig. 3(b)'s
    "could not" does not reproduce; docs/paper_setting.md). Naive: winds up beyond 1 m in 5 s
    (measured 2.76 m)."""
    bounded, logs = _paper("stand_limit", "walking.mitigation.mode=none", logs=True)
    assert bounded["max_com_gap_m"] < 1e-3
    assert bounded["com_height_max_m"] == pytest.approx(0.292, abs=2e-3)
    t = logs["t"]
    late = t >= 1.0
    z_lim = logs["actual_com"][late, 2].mean()
    a_lim = 9.8 / 0.30 * (0.30 - z_lim)  # (the preset's g)
    lead = (logs["desired_com"] - logs["actual_com"])[late, 2]
    assert lead.mean() == pytest.approx(a_lim * 0.005**2, rel=0.02)
    xy = logs["com_position"][late, :2]
    assert np.ptp(xy, axis=0).max() < 1e-4
    naive = _paper("stand_limit", "walking.integrator.mode=naive", "walking.mitigation.mode=none")
    assert naive["max_com_gap_m"] > 1.0


def test_paper_setting_walks_forward_with_stretched_knees_and_the_conventional_method_falls():
    """Figs. 5-8 at refz 0.30: the paper setting walks at the command within 20 % (measured
    0.0885 m/s), ZMP outside S under 5 % of ticks (measured 0 %), the stance knee at <= 3 deg on
    more than half of the stance ticks (measured 65 %). The same walk with the naive integrator
    and no mitigation falls (measured at 6.17 s, gap 18 m; the run is chaotic once the IK
    diverges: 8.15 s before the landing plan read the stance foot's stored height, 3e-12 m)."""
    m = _paper("walk_forward")
    assert not m["fell"]
    assert m["mean_forward_velocity_mps"] == pytest.approx(0.1, rel=0.2)
    assert m["zmp_outside_support_fraction"] < 0.05
    assert m["stretched_knee_fraction"] > 0.5
    c = _paper("walk_forward", "walking.integrator.mode=naive", "walking.mitigation.mode=none",
               "stop_on_fall=true")
    assert c["fell"] and c["max_com_gap_m"] > 1.0
    # stop_on_fall ended it soon after the fall: checked every 0.1 s, the diverging kinematic
    # robot's torso can swing back under 30 deg for a few checks (measured: ended 0.33 s after).
    assert c["duration_s"] < c["fall_time_s"] + 0.5


def test_the_crouched_walks_com_height_oscillation_follows_the_swing_height():
    """Fig. 9(c), kinematic robot, COM x-y multipliers on (without them the crouched walk does not
    follow its command, docs/paper_setting.md): swing corners at high priority, the COM height oscillates
    with the gait by 10-25 mm peak to peak over the last 6 s (measured 16.1 mm at the 15 mm
    swing height); a 5 mm swing height cuts it below 70 % of that (measured 8.8 mm): the swing
    foot drives it."""
    def peak_to_peak(*extra):
        m, logs = _paper("walk_crouched", "walking.ik.com_horizontal_multiplier=true", *extra, logs=True)
        assert not m["fell"] and m["mean_forward_velocity_mps"] == pytest.approx(0.1, rel=0.2)
        assert m["zmp_outside_support_fraction"] < 0.05
        z = logs["com_position"][logs["t"] >= 4.0, 2]
        return float(np.ptp(z))

    high = peak_to_peak()
    assert 0.010 < high < 0.025
    assert peak_to_peak("walking.controller.step_height=0.005") < 0.7 * high


def test_the_paper_presets_crouched_walk_does_not_follow_the_command():
    """A claim that does not hold in the paper setting (docs/paper_setting.md), measured, not tuned
    away: with the paper's two priority levels the crouched walk does not walk at its command.
    Measured at 10 s: 0.51 of the 0.1 m/s command with the designed ZMP clipped into S on 53 % of
    ticks and the COM down to 0.191 m, below the lowest standing 0.204 m (the walk is that
    sensitive: with g 9.81 instead of the paper's 9.8 it ran 1.74x the command). The COM's
    horizontal rows at their own level (ours) walk it: Fig. 9(c)'s test, 0.1 +- 20 %. Bounds:
    outside 0.8-1.2 of the command and > 30 % clipped separate this from a walk."""
    m = _paper("walk_crouched")
    assert not m["fell"]
    assert not 0.8 <= m["forward_tracking_ratio"] <= 1.2 and m["zmp_outside_support_fraction"] > 0.3
    assert m["com_height_min_m"] < 0.204


def test_the_crouched_walk_on_the_kinematic_robot_follows_the_command():
    """`run walk_crouched --set walking.robot=ideal` (the package's defaults on the kinematic
    robot): 0.1 m/s within 20 % (measured 0.0907) and the ZMP outside S under 5 % of ticks
    (measured 0.8 %); the three-level IK order is what holds the COM's horizontal position. The
    paper preset's two priority levels do not (0.51x, 53 % clipped): docs/paper_setting.md."""
    m = run_scenario(load_scenario("walk_crouched", ["walking.robot=ideal", "record.replay=false"]),
                     progress=False).metrics
    assert not m["fell"]
    assert m["mean_forward_velocity_mps"] == pytest.approx(0.1, rel=0.2)
    assert m["zmp_outside_support_fraction"] < 0.05
    assert m["com_height_min_m"] > 0.204  # above the lowest standing COM: no runaway crouch


# Every built-in walking scenario on the kinematic robot (package defaults), 4 s: the expected
# outcome and, where the command is steady from the start, the mean forward velocity in the
# heading frame (last 2.4 s) within 30 % of it. Measured at 10 s: walk_forward 0.094,
# walk_forward_attitude 0.094, walk_crouched 0.091, walk_backward -0.094, walk_turn 0.048,
# walk_bent_knees 0.100; walk_conventional falls (the paper's claim).
KINEMATIC_TABLE = {
    "stand_limit": (False, None),
    "stand_limit_naive": (False, None),
    "walk_forward": (False, 0.1),
    "walk_forward_attitude": (False, 0.1),
    "walk_crouched": (False, 0.1),
    "walk_backward": (False, -0.1),
    "walk_sideward": (False, None),
    "walk_turn": (False, 0.05),
    "walk_conventional": (True, None),  # (stop_on_fall: the run ends at the fall)
    "walk_bent_knees": (False, 0.1),
    "start_walk_stop": (False, None),
    "stand_height_jumps": (False, None),
    "walk_height_jumps": (False, 0.1),
    "walk_floor_higher": (False, 0.1),
    "walk_floor_lower": (False, 0.1),
    # JVRC-1 (its sizes derived from its model: robot/sizes.py; the knee bound at its straight
    # leg). Measured at 4 s: stand_limit gap 0.16 mm, walk_limit 0.163 (gap 0.38 mm), walk 0.163,
    # walk_backward -0.100, walk_crouched 0.101 (its legs through each other by 3.0 mm).
    "jvrc1_stand_limit": (False, None),
    "jvrc1_walk_limit": (False, 0.17),
    "jvrc1_walk": (False, 0.17),
    "jvrc1_walk_backward": (False, -0.1),
    "jvrc1_walk_turn": (False, None),
    "jvrc1_walk_crouched": (False, 0.1),
}
# Built-ins whose legs pass through each other on the kinematic robot (it has no contact, and
# the IK no self-collision task): JVRC-1's crouched walk, by 3.1 mm (measured), a finding kept
# here so that it is seen if it changes.
LEGS_CROSS = {"jvrc1_walk_crouched"}


def test_the_kinematic_robot_table_covers_every_walking_builtin():
    from drake_limit_walk.experiments.scenario import builtin_scenarios

    # (The terrain scenarios are physics only: the ideal robot has no ground to touch.)
    walking = {n for n in builtin_scenarios()
               if load_scenario(n).controller == "walking" and load_scenario(n).terrain.flat}
    assert walking == set(KINEMATIC_TABLE)


@pytest.mark.parametrize("name", sorted(KINEMATIC_TABLE))
def test_every_walking_builtin_on_the_kinematic_robot(name):
    fell, vx = KINEMATIC_TABLE[name]
    duration = 10.0 if name == "walk_conventional" else 4.0  # it falls at ~6 s with the ideal robot
    m = run_scenario(load_scenario(name, ["walking.robot=ideal", f"duration={duration}", "stop_on_fall=true",
                                          "record.replay=false"]), progress=False).metrics
    assert m["fell"] is fell, m["fall_time_s"]
    if not fell:  # the legs never pass through each other (measured >= 3.1 mm, walk_turn) ...
        if name in LEGS_CROSS:  # ... except where they are measured to
            assert m["min_leg_distance_m"] < 0.0, m["min_leg_distance_m"]
        else:
            assert m["min_leg_distance_m"] > 0.0, m["min_leg_distance_m"]
    if vx is not None:
        assert m["mean_forward_velocity_mps"] == pytest.approx(vx, rel=0.3)
