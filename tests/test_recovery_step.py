"""The recovery steps in physics (ours): walking (``walking.controller.recovery_step_*_gain``), a
lateral push at the kinematic limit that the walk without it does not survive; standing
(``standing_step_*``), a forward push beyond what the ankles hold (docs/balance.md)."""

import numpy as np
import pytest

from drake_limit_walk.experiments.runner import run_scenario
from drake_limit_walk.experiments.scenario import load_scenario
from drake_limit_walk.walking.state import SteppingOutput

# walk_forward at refz 0.30 (beyond reach, the knees stretched), pushed on the torso to the left
# by 10 N for 0.1 s (1.0 N s) at 4.2 s, early in a left swing: the worst cell of `pushes_limit`.
PUSH = ["duration=7.0", "stop_on_fall=true", "record.replay=false", "walking.schedule[0].refz=0.30",
        "disturbances=[{start: 4.2, duration: 0.1, magnitude: 10.0, direction_deg: 90.0, frame: heading}]"]
OFF = ["walking.controller.recovery_step_lateral_gain=0"]


def _first_touchdown_after(logs: dict, t0: float) -> int:
    """The log row of the first touchdown after t0."""
    t, swing = logs["t"], logs["stepping_state"][:, SteppingOutput.swing]
    return next(k for k in range(1, len(t)) if t[k] > t0 and swing[k - 1] > 0.5 and swing[k] < 0.5)


@pytest.mark.slow
def test_a_lateral_push_at_the_limit_is_recovered_with_the_recovery_step():
    """Without the recovery step (gain 0: the laws and the stepping on the IK's COM) the push changes
    nothing in the plan: the left foot swinging at the push keeps its landing target (y within
    1.3 mm of 0.042 m, measured), the robot rocks on its soles' edges and does not settle
    (``push_recovered`` false); without the touchdown of a swing that carries the robot too
    (``touchdown_unloaded_support``, ours since 386a4c8) it falls (measured 5.74 s; with that
    touchdown it stands the 7 s rocking, its swing landing 0.335 s after the push). With the
    recovery step (the default: lateral gain 0.75, 1 cm dead band) the same swing's target follows
    the measured capture point (measured: 8.9 mm out at 4.42 s, then 5.0 mm in as the robot rolls
    back; it lands at y = 0.038 m) and the robot settles (``push_recovered``: no fall, the tilt
    back within its margin for the last second; measured 0.72 s after the push, 1 step). 2 mm:
    under half the measured excursion, over the drift without it."""
    off = run_scenario(load_scenario("walk_forward", [*PUSH, *OFF]), progress=False)
    assert not off.metrics["push_recovered"]
    no_touchdown = "walking.controller.touchdown_unloaded_support=false"
    neither = run_scenario(load_scenario("walk_forward", [*PUSH, *OFF, no_touchdown]), progress=False)
    assert neither.metrics["fell"] and not neither.metrics["push_recovered"]
    recovery = run_scenario(load_scenario("walk_forward", PUSH), progress=False)  # the default
    assert recovery.metrics["push_recovered"] and not recovery.metrics["fell"]
    for run, moved in ((off, False), (recovery, True)):
        logs = run.logs
        k0 = int(np.searchsorted(logs["t"], 4.2))
        k1 = _first_touchdown_after(logs, 4.2)
        assert logs["t"][k1] - 4.2 < 0.6  # the swing under way at the push lands within one step
        left_y = logs["foot_targets"][k0:k1 + 1, 1]
        assert (np.abs(left_y - left_y[0]).max() > 0.002) == moved


# stand_limit (refz 0.30, beyond reach), pushed forward on the torso by 1.75 N s over 0.1 s at
# 2.0 s: above the ankles' bound for both soles (1.59 N s, `experiments.push_limits`).
STAND_PUSH = ["duration=5.0", "stop_on_fall=true", "record.replay=false",
              "disturbances=[{start: 2.0, duration: 0.1, impulse: 1.75, direction_deg: 0.0, frame: heading}]"]


@pytest.mark.slow
def test_a_standing_push_beyond_the_ankles_is_recovered_with_one_step():
    """Without the standing step (threshold 0) the robot takes no step and does not settle
    within the run (measured: no fall, the torso still tipping 1 s before the end). With it (the
    default, 4 cm) the right foot lifts within 0.1 s of the push (measured: first logged swinging
    at 2.1 s), lands ahead
    (measured: 3.6 cm in front of the left), and the robot settles standing on the feet where they
    are (measured 1.05 s after the push, 1 step), no further step. 2 cm: over half the measured
    step, more than the feet's 0 before it."""
    off = run_scenario(load_scenario("stand_limit", [*STAND_PUSH, "walking.controller.standing_step_threshold=0"]),
                       progress=False)
    assert not off.metrics["push_recovered"]
    assert off.logs["stepping_state"][-1, SteppingOutput.steps] == 0
    step = run_scenario(load_scenario("stand_limit", STAND_PUSH), progress=False)
    assert step.metrics["push_recovered"] and not step.metrics["fell"]
    assert step.metrics["push_recovery_steps"] == 1
    logs = step.logs
    swing = logs["stepping_state"][:, SteppingOutput.swing]
    lift = logs["t"][np.flatnonzero(swing > 0.5)[0]]
    assert 2.0 < lift <= 2.1 + 1e-9  # within 0.1 s of the push's start
    feet = logs["foot_targets"][-1]
    assert feet[6] - feet[0] > 0.02  # the right sole frame ahead of the left
    assert logs["stepping_state"][-1, SteppingOutput.steps] == 1
    assert logs["stepping_state"][-1, SteppingOutput.walking] == 0
