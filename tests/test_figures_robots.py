"""The paper's claims on another robot (`experiments.figures.ROBOT_RUNS`, ours): JVRC-1's analog
of each of mighty's runs, and the claims' length thresholds scaled by the robot's size. The runs
themselves: `drake-limit-walk figures --robot jvrc1` (docs/robots.md)."""

import json
from pathlib import Path

import pytest

from drake_limit_walk.experiments.figures import CLAIMS, ROBOT_RUNS, RUNS
from drake_limit_walk.experiments.scenario import load_scenario

DOCS_DATA = Path(__file__).resolve().parents[1] / "docs" / "data"


@pytest.mark.parametrize("name", sorted(RUNS))
def test_each_run_has_a_jvrc1_analog_that_loads(name):
    """Every run the claims read has an analog on JVRC-1: its own built-in with mighty's
    differences, on JVRC-1, the commands scaled (speeds x 1.73, yaw rates / 1.73) and refz on the
    same side of its reach."""
    scenario, overrides = ROBOT_RUNS["jvrc1"][name]
    s = load_scenario(scenario, overrides)
    assert s.robot.name == "jvrc1"
    mighty = load_scenario(name)
    assert s.walking.integrator.mode == mighty.walking.integrator.mode
    assert s.walking.ik.foot_task == mighty.walking.ik.foot_task
    for a, b in zip(s.walking.schedule, mighty.walking.schedule):
        assert (a.start, a.vx, a.vy, a.yaw_rate) == pytest.approx(
            (b.start, 1.73 * b.vx, 1.73 * b.vy, b.yaw_rate / 1.73), abs=5e-3)  # (written to 2 decimals)
        assert (a.refz > 0.883) == (b.refz > 0.2923)  # above the reach where mighty's is
    assert ROBOT_RUNS["mighty"][name] == (name, [])


def test_the_claims_length_thresholds_scale_with_the_robot():
    """A bounded stand's largest gap of 3.7 mm fails mighty's 2 mm and holds at 3x its size; the
    naive gap and the stand-still travel scale the same way."""
    claims = {key: holds for key, _, _, holds, _, _ in CLAIMS}
    c = {"fig3_bounded_max_gap_m": 0.0037, "fig3_naive_gap_m": {"t=5s": 0.039}, "fig3_bounded_fell": False,
         "fig3_bounded_xy_travel_m": 0.010}
    assert not claims["fig3_bounded_stays"](c)
    assert claims["fig3_naive_winds_up"](c) and claims["fig3_bounded_not_still"](c)
    c["length_scale"] = 3.0
    assert claims["fig3_bounded_stays"](c)
    assert not claims["fig3_naive_winds_up"](c) and not claims["fig3_bounded_not_still"](c)


def test_the_crouched_claims_note_names_each_robots_own_height_error_saturation(monkeypatch):
    """The crouched walk's physics note names the saturation the run used: 1 cm on mighty (the
    text its claims data stores), 3 cm on JVRC-1 (0.01 m x lambda 3.007); the paper setting has
    none (its preset turns the saturation off, and the note is only physics')."""
    import drake_limit_walk.experiments.figures as figures

    crouched = next(c for c in CLAIMS if c[0] == "fig9_crouched_walks")
    notes = crouched[5]
    for robot, cm in (("mighty", "1 cm"), ("jvrc1", "3 cm")):
        c = {"walk_crouched_max_height_error_m":
             figures.figure_scenario("walk_crouched", False, "physics", robot).walking.controller.max_height_error}
        assert f"saturated at {cm} (controller.max_height_error)" in notes["physics"](c)
        if robot == "mighty":  # the text mighty's claims data stores
            stored = json.loads((DOCS_DATA / "claims.json").read_text(encoding="utf-8"))["claims"]
            assert notes["physics"](c) == next(r["note"] for r in stored if r["claim"] == "fig9_crouched_walks"
                                               and r["setting"] == "physics")
    assert figures.figure_scenario("walk_crouched", False, "paper", "jvrc1").walking.controller.max_height_error == 0.0
    assert "paper" not in notes
    # claim_table calls a note that is a function (here the crouched claim alone, whose numbers
    # this test gives).
    monkeypatch.setattr(figures, "CLAIMS", [crouched])
    run = {"walk_crouched": 1.0}
    c = {"walk_crouched_max_height_error_m": 0.03, "fell": {"walk_crouched": False},
         "forward_tracking_ratio": run, "sideward_tracking_ratio": run, "yaw_tracking_ratio": run,
         "zmp_outside_support_fraction": {"walk_crouched": 0.0}, "cop_inside_fraction": run,
         "cop_margin_median_m": {"walk_crouched": 0.01}}
    (row,) = figures.claim_table({"physics": c})
    assert "saturated at 3 cm (controller.max_height_error)" in row["note"]


def test_figures_set_overrides_every_run_after_its_own():
    """`figures --set` (ours): the caller's overrides reach every run, after the run's own
    differences and the setting's preset, so they can change either (the duration stays the
    figure's)."""
    from drake_limit_walk.experiments.figures import figure_scenario

    for name in RUNS:
        s = figure_scenario(name, True, "paper", "jvrc1", ["walking.ik.step_tolerance=1e-6"])
        assert s.walking.ik.step_tolerance == 1e-6
        assert s.duration == RUNS[name][1]
    # JVRC-1's crouched run sets its own vx (0.17); a later override wins.
    s = figure_scenario("walk_crouched", False, "physics", "jvrc1", ["walking.schedule[0].vx=0.1"])
    assert s.walking.schedule[0].vx == 0.1
    assert figure_scenario("walk_crouched", False, "physics", "jvrc1").walking.schedule[0].vx == 0.17
