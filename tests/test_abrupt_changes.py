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


def test_a_deep_height_jump_topples_the_physics_robot_a_shallow_one_does_not():
    """Physics, proposed defaults (docs/abrupt_changes.md): refz 0.30 -> 0.20 m at 2 s makes the
    standing robot fall within 1.5 s of the jump (measured 2.83-2.86 s with every mitigation form)
    although the reference never leaves it (gap < 1 cm: measured 5.6 mm): the fall is the ZMP
    saturating during the crouch, not a wind-up. 0.30 -> 0.25 m stands the full 8 s with the gap
    under 1 mm (measured 0.1 mm)."""
    deep = run_scenario(load_scenario("stand_height_jumps", ["stop_on_fall=true", "record.replay=false"]),
                        progress=False).metrics
    assert deep["fell"] and 2.0 < deep["fall_time_s"] < 3.5, deep["fall_time_s"]
    assert deep["max_com_gap_m"] < 0.01
    shallow = run_scenario(load_scenario("stand_height_jumps", [
        "walking.schedule[1].refz=0.25", "walking.schedule[3].refz=0.25", "record.replay=false"]),
        progress=False).metrics
    assert not shallow["fell"] and shallow["max_com_gap_m"] < 1e-3


def test_a_floor_lower_than_planned_stalls_the_kinematic_walk_a_higher_one_does_not():
    """Paper setting (kinematic robot, 8 s): feet planned 1 cm below the floor keep walking
    (measured 0.84 of the command), 1 cm above it leave the raised foot out of the 1 mm contact
    band, S shrinks to one foot and the gait stalls (measured 0.15). Bounds 0.7 and 0.3: the two
    regimes, each 0.14 or more from its measured value."""
    def ratio(name):
        return run_scenario(load_scenario(name, ["preset=paper", "record.replay=false"]),
                            progress=False).metrics["forward_tracking_ratio"]

    assert ratio("walk_floor_higher") > 0.7
    assert ratio("walk_floor_lower") < 0.3
