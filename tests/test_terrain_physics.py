"""Terrain in physics (docs/terrain.md): the contact flags from the corners' forces, a step down
found by the feet, and the landing that straddles its edge (why the blind step down falls)."""

import numpy as np
import pytest

from drake_limit_walk.experiments.runner import run_scenario
from drake_limit_walk.experiments.scenario import load_scenario
from drake_limit_walk.robot.description import robot_description

pytestmark = pytest.mark.physics


def _corner_heights(result, k: int, side: str) -> np.ndarray:
    """The 4 corner heights of one sole at log sample k, from the logged plant state [m]."""
    plant = result.built.plant
    context = plant.CreateDefaultContext()
    plant.SetPositions(context, result.logs["state"][k, : plant.num_positions()])
    return np.array([plant.GetFrameByName(n).CalcPoseInWorld(context).translation()[2]
                     for n in robot_description(plant).corner_frame_names(side)])


def _touchdowns(result) -> list[int]:
    steps = result.logs["stepping_state"][:, 3]
    return [k for k in range(1, len(steps)) if steps[k] > steps[k - 1]]


@pytest.fixture(scope="module")
def blind_step_down():
    return run_scenario(load_scenario("walk_step_down", ["duration=4.2"]), replay=False, progress=False)


def test_force_flags_are_the_loaded_corners(blind_step_down):
    """With robot.contact_sensing: force the controller's flags are exactly the corners carrying
    more than robot.contact_force (0.5 N), at every logged tick."""
    L = blind_step_down.logs
    assert np.array_equal(L["corner_contact"] > 0.5, L["corner_forces"] > 0.5)
    # Standing flat: all eight loaded from the first step of the plant on (at t = 0 the spheres
    # only touch the floor, unloaded: the controller's S is then every corner, as with none).
    assert not L["corner_contact"][0].any() and L["corner_contact"][1:40].all()


def test_a_blind_landing_across_the_edge_rests_on_its_heel(blind_step_down):
    """Not told the terrain, the 7th landing (the right sole at x = 0.340 m, its toes to 0.396 m
    over the platform's edge at 0.35 m: measured) carries load on its heel corners only over
    the 0.05 s after touchdown, its toes 0 N: the straddle docs/terrain.md explains the fall by.
    Loaded on its heel, the sole rolls over the edge: 25 ms after touchdown its unloaded toes
    hang below its loaded heels (measured: 1.1-1.4 mm), which no corner of a sole on a flat
    floor does (an unloaded corner is above the ground, a loaded one sinks ~0.02 mm)."""
    L = blind_step_down.logs
    k = _touchdowns(blind_step_down)[6]
    feet = L["foot_targets"][k].reshape(2, 6)
    assert 0.35 - 0.0564 < feet[1, 0] < 0.35 + 0.0426  # (the right sole frame; the sole spans -0.0426..+0.0564)
    window = slice(k, k + 10)  # 0.05 s at the 5 ms log period
    toes, heels = L["corner_forces"][window, 4:6], L["corner_forces"][window, 6:8]
    assert toes.max() == 0.0 and heels.sum(axis=1).min() > 1.0
    z = _corner_heights(blind_step_down, k + 5, "right")
    assert z[:2].max() < z[2:].min() - 0.0005


def test_told_the_step_the_landing_is_planned_on_the_lower_floor_but_the_sole_lags():
    """Told the terrain, the landing past the edge is planned at the lower floor (-0.02 m) with
    its whole sole beyond the edge. The sole, kept above the platform until its heel is past the
    edge, then drops 2 cm in the swing's last tenth, faster than the servo follows: 20 ms after
    the planned touchdown its corners are still nearer the platform's height than the floor
    below (within half the 2 cm drop of the platform; measured -1.6 .. +0.9 mm with drake 1.51,
    -0.1 .. +3.5 mm with 1.58), the mechanism of the fall in docs/terrain.md."""
    result = run_scenario(load_scenario("walk_step_down", ["duration=4.2", "terrain.known=true"]),
                          replay=False, progress=False)
    L = result.logs
    for k in _touchdowns(result):
        feet = L["foot_targets"][k].reshape(2, 6)
        j = int(np.argmin(feet[:, 2]))
        if feet[j, 2] < -0.01:
            break
    else:
        pytest.fail("no landing was planned on the lower floor")
    assert feet[j, 2] == pytest.approx(-0.02, abs=1e-9)
    assert feet[j, 0] - 0.0426 > 0.35  # the heel past the edge
    z = _corner_heights(result, min(k + 4, len(L["t"]) - 1), ("left", "right")[j])
    assert np.abs(z).max() < 0.01


@pytest.mark.slow
def test_a_run_stopped_on_a_fall_is_a_fall_even_when_its_logs_end_just_before_it():
    """walk_slope told the terrain (`terrain.known`) topples at about 4.8 s; the simulation stops
    at the end of the 0.1 s chunk in which the torso passed 30°, and its last logged tick was
    still under it (measured 29.1°). The run is a fall, at the stop (before the fix its metrics
    said no fall, and the terrain table said the told slope walked)."""
    from drake_limit_walk.experiments.runner import run_scenario

    r = run_scenario(load_scenario("walk_slope", ["terrain.known=true", "stop_on_fall=true",
                                                  "record.replay=false"]), progress=False)
    assert r.metrics["duration_s"] < 6.0  # stopped, not the 12 s
    assert r.metrics["fell"] and r.metrics["fall_time_s"] == pytest.approx(r.metrics["duration_s"], abs=0.1)
