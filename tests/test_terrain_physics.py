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


def test_told_the_step_the_landing_clears_the_ankle_box_and_the_swing_descends_at_its_rate():
    """Told the terrain (physics, 5 s, refz 0.25 m: the dynamic crossing within reach, docs/terrain.md):
    the swing over the edge lands on the lower floor (-0.02 m) with its ankle box past the edge
    too (the box reaches 5.8 cm behind the sole frame, with an 8 mm margin), and its planned
    height never drops by more than terrain_descent_speed x dt in a tick (before, it dropped
    1.6 cm in one tick when the heel passed the edge). The robot is still up at 5 s."""
    from drake_limit_walk.walking.config import WalkingControllerConfig

    sets = ["duration=5", "terrain.known=true", "walking.schedule=[{start: 0.0, vx: 0.1, refz: 0.25}]",
            "walking.controller.terrain_crossing_mode=dynamic"]  # (the static one lands later than 5 s)
    result = run_scenario(load_scenario("walk_step_down", sets), replay=False, progress=False)
    L = result.logs
    assert not result.metrics["fell"]
    for k in _touchdowns(result):
        feet = L["foot_targets"][k].reshape(2, 6)
        j = int(np.argmin(feet[:, 2]))
        if feet[j, 2] < -0.01:
            break
    else:
        pytest.fail("no landing was planned on the lower floor")
    assert feet[j, 2] == pytest.approx(-0.02, abs=1e-9)
    assert feet[j, 0] - 0.058 - 0.008 >= 0.35 - 1e-9  # the box's back, with its margin, past the edge
    limit = WalkingControllerConfig().terrain_descent_speed * 0.005
    stepping = L["stepping_state"]
    for i in range(1, len(L["t"])):
        if stepping[i, 1] > 0.5 and stepping[i - 1, 1] > 0.5 and stepping[i, 0] == stepping[i - 1, 0]:
            swing = 1 if stepping[i, 0] > 0 else 0  # left supports: the right swings
            drop = L["foot_targets"][i - 1, 6 * swing + 2] - L["foot_targets"][i, 6 * swing + 2]
            assert drop <= limit + 0.1 * 0.005 + 1e-9  # (the late search adds 0.1 m/s after phase 1)


@pytest.mark.slow
def test_a_run_stopped_on_a_fall_is_a_fall_even_when_its_logs_end_just_before_it():
    """A simulation stopped on a fall (``stop_on_fall``) at the end of the 0.1 s chunk in which
    the torso passed 30 deg may log its last tick still under 30 deg (found on walk_slope told
    the terrain, 29.1 deg; before the fix its metrics said no fall). From a real fall
    (walk_slope told with level footholds only, terrain_max_foothold_tilt 0, at about 4.8 s;
    with the footholds on a slope it walks), its logs cut a tick before the first fall criterion
    held (the tilt past 30 deg or a non-sole contact): with the stop given the metrics say a fall
    at the stop; without it, none."""
    from drake_limit_walk.experiments.metrics import CONTACT_FORCE_THRESHOLD, FALL_TILT, compute_metrics
    from drake_limit_walk.experiments.runner import run_scenario

    r = run_scenario(load_scenario("walk_slope", ["terrain.known=true", "stop_on_fall=true", "record.replay=false",
                                                  "walking.controller.terrain_max_foothold_tilt=0"]), progress=False)
    assert r.metrics["fell"] and r.metrics["duration_s"] < 6.0
    fallen = (r.series["torso_tilt"] > FALL_TILT) | (r.logs["non_sole_force"][:, 0] > CONTACT_FORCE_THRESHOLD)
    k = int(np.argmax(fallen))  # the first tick either fall criterion holds
    assert k > 0
    logs = {name: value[:k] for name, value in r.logs.items()}
    series = {name: value[:k] for name, value in r.series.items()}
    stop = float(r.logs["t"][k])
    stopped = compute_metrics(logs, series, evaluation_fraction=0.5, wall_time_s=0.0, stopped_fallen_at=stop)
    assert stopped["fell"] and stopped["fall_time_s"] == stop
    assert not compute_metrics(logs, series, evaluation_fraction=0.5, wall_time_s=0.0)["fell"]
