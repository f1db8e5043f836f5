"""Abrupt changes (docs/abrupt_changes.md): a foot target that jumps (controller.landing_height)
and the touchdown log that measures what each landing does."""

import numpy as np
import pytest

from drake_limit_walk.experiments.runner import run_scenario
from drake_limit_walk.experiments.scenario import load_scenario
from drake_limit_walk.experiments.touchdowns import TOUCHDOWN_COLUMNS, touchdown_log, touchdowns_csv


def test_a_jumping_foot_target_is_met_by_the_kinematic_robot_and_logged_at_each_touchdown():
    """Paper setting (kinematic robot, feet at high priority): from 0.6 s every step is planned to
    land 1 cm below the floor. Swings that lifted off before 0.6 s land at z = 0, the later ones
    at -0.01 m, and the landed sole's highest corner is there to the IK's foot tolerance (feet
    residual <= 1e-5 m, so 1e-4 m is ten times that). The touchdown log has one row per step."""
    r = run_scenario(load_scenario("walk_floor_higher", [
        "preset=paper", "duration=2.5", "walking.controller.landing_height_time=0.6",
        "record.replay=false"]), progress=False)
    logs, m = r.logs, r.metrics
    rows = touchdown_log(r.built.plant, logs)
    assert len(rows) == m["steps_taken"] >= 3
    steps = logs["stepping_state"]
    # Lift-off time of each touchdown's swing: the last tick the swing flag went on before it.
    lift = np.flatnonzero(np.diff(steps[:, 1]) > 0.5) + 1
    for row in rows:
        lifted = logs["t"][lift[logs["t"][lift] < row["t"]][-1]]
        expected = -0.01 if lifted >= 0.6 - 1e-9 else 0.0
        assert row["highest_corner_m"] == pytest.approx(expected, abs=1e-4), (row, lifted)
        assert row["foot_tilt_deg"] < 0.05  # the sole stays flat (corners at high priority)
    assert any(r["highest_corner_m"] < -0.009 for r in rows) and any(abs(r["highest_corner_m"]) < 1e-4 for r in rows)
    text = touchdowns_csv(rows)
    assert text.splitlines()[0] == ",".join(TOUCHDOWN_COLUMNS) and len(text.splitlines()) == len(rows) + 1
    assert m["touchdown_highest_corner_max_m"] == pytest.approx(max(r["highest_corner_m"] for r in rows))


STEP = ["walking.command_limits.max_height_rate=0"]  # the jump as a step (docs/abrupt_changes.md)


def test_a_deep_height_jump_topples_the_robot_with_s_of_the_corners_not_of_the_soles():
    """Physics, proposed defaults but the jump as a step (docs/abrupt_changes.md): refz 0.30 ->
    0.20 m at 2 s. With S of the corners in contact (the paper's reading) the standing robot
    falls within 1.5 s of the jump (measured 2.68 s) although the reference never leaves it
    (gap < 1 cm: measured 7.5 mm): the soles roll onto their edges in the crouch, S shrinks to
    those edges and the ZMP saturates (measured outside S on 25 % of the ticks), not a wind-up.
    With S of the whole soles (the default) it crouches standing, the ZMP never outside S and
    the COM below 0.23 m (measured 0.222 m), first 4.5 s. 0.30 -> 0.25 m stands with the gap
    under 1 mm (measured 0.1 mm; down at 2 s, up at 4 s)."""
    deep = run_scenario(load_scenario("stand_height_jumps", [
        "stop_on_fall=true", "record.replay=false", *STEP, "walking.controller.support_region=corners"]),
        progress=False).metrics
    assert deep["fell"] and 2.0 < deep["fall_time_s"] < 3.5, deep["fall_time_s"]
    assert deep["max_com_gap_m"] < 0.01
    soles = run_scenario(load_scenario("stand_height_jumps", [
        "stop_on_fall=true", "record.replay=false", *STEP, "duration=4.5"]), progress=False).metrics
    assert not soles["fell"] and soles["zmp_outside_support_fraction"] == 0.0 and soles["com_height_min_m"] < 0.23
    shallow = run_scenario(load_scenario("stand_height_jumps", [
        "walking.schedule[1].refz=0.25", "walking.schedule[3].refz=0.25", "duration=4.5",
        "record.replay=false", *STEP]), progress=False).metrics
    assert not shallow["fell"] and shallow["max_com_gap_m"] < 1e-3


def test_the_command_limiter_s_refz_ramp_takes_the_deep_jump_standing():
    """The same deep jump with the package's default ramp (refz at <= 0.05 m/s, ours): no fall,
    the designed ZMP never outside S, and the COM reaches the crouch (below 0.23 m: measured
    0.222 m, the legs' lowest while standing on flat soles is 0.204 m), first 4.5 s."""
    m = run_scenario(load_scenario("stand_height_jumps", ["stop_on_fall=true", "record.replay=false",
                                                          "duration=4.5"]), progress=False).metrics
    assert not m["fell"] and m["zmp_outside_support_fraction"] == 0.0
    assert m["com_height_min_m"] < 0.23 and m["max_com_gap_m"] < 1e-3


# The floor tests change the plan from 1 s and run 5 s (the built-ins: from 3 s, 8 s; the
# sweeps' numbers in docs/abrupt_changes.md are those), to keep the suite short.
SHORT = ["walking.controller.landing_height_time=1.0", "duration=5.0"]


def test_a_floor_lower_than_planned_stalls_the_kinematic_walk_a_higher_one_does_not():
    """Paper setting (kinematic robot): feet planned 1 cm below the floor keep walking (measured
    0.83 of the command; 0.84 in the 8 s built-in), 1 cm above it leave the raised foot out of the
    1 mm contact band, S shrinks to one foot and the gait stalls (measured 0.03; 0.15 in the
    built-in). Bounds 0.7 and 0.3: the two regimes, each 0.13 or more from its measured value."""
    def ratio(name):
        return run_scenario(load_scenario(name, ["preset=paper", "record.replay=false", *SHORT]),
                            progress=False).metrics["forward_tracking_ratio"]

    assert ratio("walk_floor_higher") > 0.7
    assert ratio("walk_floor_lower") < 0.3


def _feet_run(feet: list[str], *extra: str):
    return run_scenario(load_scenario("walk_floor_higher", [
        "walking.controller.landing_height=-0.005", "stop_on_fall=true", "record.replay=false", *SHORT, *extra,
        *feet]), progress=False)


ATTITUDE_UNIT_ROWS = ["walking.ik.foot_task=attitude", "walking.ik.attitude_weight_scale=4.0"]
CORNERS = ["walking.ik.foot_task=corners"]


def test_corners_and_attitude_meet_a_5mm_target_jump_alike_on_the_kinematic_robot():
    """docs/feet_stress.md, paper setting: every step from 1 s planned 5 mm below the floor. With
    corners and with the attitude task at every row weight equal (scale 4), each of the 7
    landings after the change puts the landed sole flat (tilt < 0.01 deg; measured < 3e-5) at
    -5 mm (highest corner within 0.1 mm, ten times the IK's foot tolerance; measured -5.001)
    with all 4 corners in contact, and the two walks' speeds agree within 1 % (measured 0.8562,
    0.8565): the multiplier IK meets both forms of the high-priority task exactly, so the
    paper's corners-vs-attitude difference has nothing to act on."""
    ratios = []
    for feet in (CORNERS, ATTITUDE_UNIT_ROWS):
        r = _feet_run(feet, "preset=paper")
        assert not r.metrics["fell"]
        late = [row for row in touchdown_log(r.built.plant, r.logs) if row["t"] > 1.6]
        assert len(late) >= 5
        for row in late:
            assert row["foot_tilt_deg"] < 0.01 and row["corners_in_contact"] == 4
            assert row["highest_corner_m"] == pytest.approx(-0.005, abs=1e-4)
        ratios.append(r.metrics["forward_tracking_ratio"])
    assert ratios[0] == pytest.approx(ratios[1], rel=0.01)


def test_a_5mm_floor_error_topples_the_physics_robot_only_with_the_paper_s_s_and_the_clock():
    """Physics, proposed defaults: a floor 5 mm off the plan from 1 s, the corners foot task.
    With S of the corners in contact and the swing ending on the clock (the paper's readings of
    both) the higher floor topples the robot after the first wrong landings (measured 2.62 s, the
    worst landing tilted 14.7 deg; bounds 1.5-3.5 s, after the change and before 2.5 s of it).
    With the defaults (S of the whole soles, touchdown on contact) it walks the 5 s, higher or
    lower, every landing within 2 deg of flat (measured 0.38 and 0.21 deg) and the forward
    speed within 15 % of the command (measured 0.95, 0.96). Each alone is measured in
    docs/abrupt_changes.md (the lower floor needs the touchdown detection: with the clock it
    falls at 2.89 s)."""
    paper = _feet_run(CORNERS, "walking.controller.support_region=corners", "walking.controller.touchdown=clock")
    assert paper.metrics["fell"] and 1.5 < paper.metrics["fall_time_s"] < 3.5, paper.metrics["fall_time_s"]
    assert paper.metrics["touchdown_foot_tilt_max_deg"] > 3.0
    for h in ("-0.005", "0.005"):
        m = _feet_run(CORNERS, f"walking.controller.landing_height={h}").metrics
        assert not m["fell"] and m["touchdown_foot_tilt_max_deg"] < 2.0, (h, m["touchdown_foot_tilt_max_deg"])
        assert abs(m["forward_tracking_ratio"] - 1.0) < 0.15, (h, m["forward_tracking_ratio"])


@pytest.mark.slow
def test_a_floor_1cm_above_every_plan_is_walked_with_the_lead_after_an_early_touchdown():
    """walk_floor_higher (physics, defaults): from 3 s every step is planned 1 cm inside the floor,
    so each sole meets it early and stops a third of the step short. Without the lead after an
    early touchdown (0) the short steps topple the robot (measured 6.15 s); with it (the default,
    0.1) the swings after those touchdowns land where they aim and it walks the 8 s (measured
    0.95 of the command; 15 %: the walks' tracking band), every landing within 2 deg of flat
    (measured 0.61 deg)."""
    runs = {lead: run_scenario(load_scenario("walk_floor_higher", [
        f"walking.controller.early_touchdown_lead={lead}", "stop_on_fall=true", "record.replay=false"]),
        progress=False).metrics for lead in (0.0, 0.1)}
    assert runs[0.0]["fell"]
    assert not runs[0.1]["fell"] and runs[0.1]["forward_tracking_ratio"] == pytest.approx(1.0, abs=0.15)
    assert runs[0.1]["touchdown_foot_tilt_max_deg"] < 2.0
