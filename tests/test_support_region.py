"""The support region S in physics (``walking.controller.support_region``): a push at the
kinematic limit that tilts the robot onto the edges of its soles (docs/balance.md)."""

import pytest

from drake_limit_walk.experiments.runner import run_scenario
from drake_limit_walk.experiments.scenario import load_scenario

# walk_forward at refz 0.30 (beyond reach, the knees stretched), pushed on the torso to the left
# by 8 N for 0.1 s (0.8 N s) at 4.2 s, late in a swing: a cell of the balance_pushes sweep. The
# recovery step off (it came later; with it the soles run settles in 0.34 s without a step):
# this isolates the reading of S.
PUSH = ["duration=6.0", "stop_on_fall=true", "record.replay=false", "walking.schedule[0].refz=0.30",
        "walking.controller.recovery_step_lateral_gain=0",
        "disturbances=[{start: 4.2, duration: 0.1, magnitude: 8.0, direction_deg: 90.0, frame: heading}]"]


@pytest.mark.slow
def test_a_push_at_the_limit_is_recovered_with_s_of_the_soles_and_falls_with_s_of_the_corners():
    """With S of the whole soles that touch (the default) the robot recovers: no fall, settled
    (``push_recovered``: the tilt back within its margin for the calm time) within 1 s, a step
    taken meanwhile (measured 0.55 s, 1 step; the metric's rule is in `metrics.push_metrics`).
    With S of the corners in contact (the paper's reading) the same push topples it (measured:
    falls, tilt 31 deg): a sole landing on its edge makes S that edge, off the COM."""
    soles = run_scenario(load_scenario("walk_forward", PUSH), progress=False).metrics
    assert soles["push_recovered"] and not soles["fell"]
    assert soles["push_recovery_time_s"] < 1.0 and soles["push_recovery_steps"] >= 1
    corners = run_scenario(load_scenario("walk_forward", [*PUSH, "walking.controller.support_region=corners"]),
                           progress=False).metrics
    assert corners["fell"] and not corners["push_recovered"]
