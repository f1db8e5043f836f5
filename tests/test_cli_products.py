"""The product commands: figures (with each figure's claim checked), compare, run polish."""

import json

import pytest

from drake_limit_walk.experiments.cli import main

pytestmark = [pytest.mark.physics, pytest.mark.slow]


@pytest.fixture(scope="module")
def both(tmp_path_factory):
    out = tmp_path_factory.mktemp("figs") / "figures"
    assert main(["figures", "--short", "--out", str(out)]) == 0
    return out, json.loads((out / "claims.json").read_text())


@pytest.fixture(scope="module")
def figures(both):
    """The physics setting's claims (the tests below predate the paper setting)."""
    out, c = both
    return out / "physics", c["settings"]["physics"]


def test_every_figure_file_is_produced_in_both_settings(both):
    out, c = both
    for setting in ("physics", "paper"):
        for name in ("fig3ab_snapshots.png", "fig3cd_height.png", "fig5ab_snapshots.png", "fig6_x.png",
                     "fig7_y.png", "fig8_z.png", "fig9_crouched.png", "walk_backward.png",
                     "walk_sideward.png", "walk_turn.png"):
            path = out / setting / name
            assert path.is_file() and path.stat().st_size > 1000, path
    for name in ("claims.json", "claims.md"):
        assert (out / name).is_file()
    assert set(c["settings"]) == {"physics", "paper"}


def test_the_claims_table_has_every_claim_in_every_setting(both):
    """Each claim once per setting, with a measured number; in the paper setting (kinematic robot,
    short runs) Fig. 3's two claims hold: the naive stand winds up, the bounded one stays within
    2 mm (docs/paper_setting.md gives the full-length numbers)."""
    out, c = both
    rows = {(r["claim"], r["setting"]): r for r in c["claims"]}
    claims = {r["claim"] for r in c["claims"]}
    assert len(claims) >= 9 and len(rows) == 2 * len(claims)
    assert all(r["measured"] for r in rows.values())
    assert rows[("fig3_naive_winds_up", "paper")]["holds"]
    assert rows[("fig3_bounded_stays", "paper")]["holds"]
    paper = c["settings"]["paper"]
    assert rows[("fig3_bounded_stays", "paper")]["holds"] == (paper["fig3_bounded_max_gap_m"] <= 0.002)
    md = (out / "claims.md").read_text()
    assert "paper setting, kinematic robot" in md and "physics, proposed" in md
    # A walk's claim carries its tracking per axis (heading frame) and, in physics, the measured
    # centre of pressure; the kinematic robot has no contact forces, so no CoP.
    for setting in ("physics", "paper"):
        walk = rows[("sideward_walks", setting)]
        assert walk["main_axis"] == "sideward" and set(walk["tracking"]) == {"forward", "sideward", "yaw"}
        assert walk["holds"] == (not walk["fell"] and 0.7 <= walk["tracking"]["sideward"] <= 1.3)
    cop = rows[("fig6_8_cop_in_support", "physics")]
    assert 0.0 <= cop["cop_inside_fraction"] <= 1.0 and cop["cop_margin_median_m"] > 0.0
    assert rows[("fig6_8_cop_in_support", "paper")]["cop_inside_fraction"] is None
    assert rows[("fig6_8_cop_in_support", "paper")]["holds"] is None  # not measurable there
    assert "max_height_error" in rows[("fig9_crouched_walks", "physics")]["note"]
    assert rows[("fig3_bounded_not_still", "paper")]["measured"].startswith("COM travel")


def test_fig3_naive_gap_grows_bounded_stays_within_2_mm(figures):
    _, c = figures
    g = list(c["fig3_naive_gap_m"].values())
    assert g[0] < g[1] < g[2] and g[2] > 0.02
    assert c["fig3_bounded_max_gap_m"] <= 0.002


# (The walks' claims at full length are tested in test_builtin_scenarios.py; here the figures' short
# runs only have to produce every figure and a claims table, checked above.)


def test_compare_writes_a_table(tmp_path, capsys):
    out = tmp_path / "cmp"
    assert main(["compare", "walk_forward", "--duration", "2.5", "--out", str(out)]) == 0
    rows = json.loads((out / "comparison.json").read_text())
    assert [(r["scenario"], r["method"]) for r in rows] == [("walk_forward", "proposed"),
                                                          ("walk_forward", "conventional")]
    md = (out / "comparison.md").read_text()
    assert "| walk_forward | proposed |" in md and "max gap" in md
    # The conventional method winds up even in 2.5 s; the proposed one does not.
    proposed, conventional = (r["metrics"] for r in rows)
    assert proposed["max_com_gap_m"] < 0.002 < conventional["max_com_gap_m"]


def test_compare_sets_the_robot_for_both_methods(tmp_path, capsys):
    """compare --set robot.name=jvrc1 (issue 25): JVRC-1 standing above its reach, on the
    kinematic robot for 2 s, proposed and conventional: the conventional method winds up (the
    gap past 0.02 m and growing, measured 0.039 m at 2 s), the proposed one holds it within 5 mm
    (measured 1.6 mm)."""
    out = tmp_path / "cmp"
    assert main(["compare", "jvrc1_stand_limit", "--duration", "2.0", "--out", str(out),
                 "--set", "robot.name=jvrc1", "--set", "walking.robot=ideal"]) == 0
    proposed, conventional = (r["metrics"] for r in json.loads((out / "comparison.json").read_text()))
    assert proposed["max_com_gap_m"] < 0.005 and conventional["max_com_gap_m"] > 0.02


def test_run_with_set_and_summary(tmp_path, capsys):
    out = tmp_path / "r"
    assert main(["run", "walk_forward", "--duration", "0.5", "--no-replay", "--out", str(out),
                 "--set", "walking.robot=ideal", "--set", "walking.ik.priority=weighted"]) == 0
    text = capsys.readouterr().out
    assert "walk_forward: no fall" in text and "ZMP outside S" in text
    # Per-axis tracking in the heading frame; the kinematic robot has no motors to saturate.
    heading = next(line for line in text.splitlines() if "heading frame" in line)
    assert "forward" in heading and "of 0.1000 (ratio" in heading and "sideward" in heading
    assert "a motor at its limit on - of ticks" in text
    scenario = (out / "scenario.yaml").read_text()
    assert "priority: weighted" in scenario and "robot: ideal" in scenario


@pytest.mark.parametrize(
    "argv,message",
    [
        (["compare", "no_such"], "unknown scenario 'no_such'"),
        (["compare", "stand"], "compare needs 'walking'"),
        (["run", "stand", "--set", "servo.kpp=1"], "unknown key 'servo.kpp'"),
        (["run", "stand", "--set", "servo.kp=abc"], "could not convert string to float: 'abc'"),
        (["run", "stand", "--set", "nonsense"], "expected KEY=VALUE"),
        (["figures", "--out", "/proc/forbidden"], "cannot write"),
    ],
)
def test_bad_product_input_exits_2(argv, message, capsys):
    assert main(argv) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and message in err[0]
