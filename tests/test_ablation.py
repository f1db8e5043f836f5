"""The ablation command: a real sweep (worker processes) of technique combinations, its table,
picture and per-technique effects; the outcome classes on the measured numbers."""

import pandas as pd
import pytest

from drake_limit_walk.experiments.ablation import OUTCOMES, WIND_UP_GAP, outcome
from drake_limit_walk.experiments.cli import main


@pytest.mark.physics
@pytest.mark.slow  # a product command's many runs: Python 3.11 only in CI (.ci/run)
def test_the_quick_ablation_measures_what_the_bounded_integrator_and_the_mitigation_buy(tmp_path, capsys):
    """stand_limit (refz 0.30, out of reach) for 1.5 s with the gap mitigation, naive vs bounded,
    in the paper setting and in physics (4 cells). Measured: the naive reference winds up to
    0.167 m in the paper setting and 0.067 m in physics (the package's vertical law saturates the
    height error at 1 cm, so it pushes the naive reference up more gently; 0.167 m without), the
    bounded one stays within 0.2 mm; behind the naive integrator eq. 11 acts on 66 % of the ticks
    (physics: 39 %, the gentler wind-up crosses eps_e later), behind the bounded one never
    (|dp[k] - p[k-1]| = |dv| dt < eps_e: docs/mitigation.md). Bounds: gap > 0.1 m (paper) and
    > 0.05 m (physics) vs < 1 mm, acted > 0.5 (paper) and > 0.25 (physics) vs 0."""
    out = tmp_path / "ablation"
    assert main(["ablate", "--quick", "--out", str(out), "--jobs", "2", "--no-progress"]) == 0
    cells = pd.read_csv(out / "ablation.csv")
    assert len(cells) == 4 and set(cells["setting"]) == {"paper", "physics"}
    naive, bounded = cells[cells["integrator"] == "naive"], cells[cells["integrator"] == "bounded"]
    gap = naive.set_index("setting")["max_com_gap_m"]
    assert gap["paper"] > 0.1 and gap["physics"] > 0.05 and (naive["outcome"] == "wound up").all()
    assert (bounded["max_com_gap_m"] < 1e-3).all() and (bounded["outcome"] == "ok").all()
    acted = cells.set_index(["setting", "integrator"])["mitigation_active_fraction"]
    for setting, least in (("paper", 0.5), ("physics", 0.25)):
        assert acted[setting, "naive"] > least and acted[setting, "bounded"] == 0.0
    # Physics has motors (a saturation fraction); the kinematic robot has none.
    assert cells[cells["setting"] == "physics"]["servo_saturation_fraction"].notna().all()
    assert cells[cells["setting"] == "paper"]["servo_saturation_fraction"].isna().all()
    effects = (out / "effects.md").read_text(encoding="utf-8")
    assert "| integrator | paper | naive vs bounded | 1 | 0 | 0 | 0 | 1 / 0 |" in effects
    assert "| integrator | physics | naive vs bounded | 1 | 0 | 0 | 0 | 1 / 0 |" in effects
    assert (out / "ablation.png").stat().st_size > 10_000
    assert "wound up" in (out / "ablation.md").read_text(encoding="utf-8")
    # --plot rewrites the products from the table alone.
    (out / "ablation.png").unlink()
    assert main(["ablate", "--quick", "--out", str(out), "--plot"]) == 0
    assert (out / "ablation.png").is_file()


def test_outcome_classes_follow_the_stated_thresholds():
    """fell > wound up (gap > WIND_UP_GAP) > off command (main-axis ratio outside 0.7..1.3) > ok;
    a run that did not finish is failed."""
    base = {"status": "ok", "fell": False, "max_com_gap_m": 1e-4, "commanded_forward_velocity_mps": 0.1,
            "commanded_sideward_velocity_mps": 0.0, "commanded_yaw_rate_radps": 0.0, "forward_tracking_ratio": 0.95}
    assert outcome(base) == "ok"
    assert outcome({**base, "forward_tracking_ratio": 0.5}) == "off command"
    assert outcome({**base, "max_com_gap_m": 2 * WIND_UP_GAP}) == "wound up"
    assert outcome({**base, "fell": True, "max_com_gap_m": 2 * WIND_UP_GAP}) == "fell"
    assert outcome({**base, "status": "timeout"}) == "failed"
    # Turning: the yaw axis is the main one, whatever the forward ratio.
    turn = {**base, "commanded_yaw_rate_radps": 0.2, "yaw_tracking_ratio": 1.0, "forward_tracking_ratio": 0.2}
    assert outcome(turn) == "ok"
    assert set(OUTCOMES) == {"ok", "off command", "wound up", "fell", "failed"}
