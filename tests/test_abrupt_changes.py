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
