"""Standing in physics: the servo alone holds a bent-knee posture on the ground."""

import json

import numpy as np
import pytest

from drake_limit_walk.experiments.metrics import CONTACT_FORCE_THRESHOLD, METRIC_KEYS
from drake_limit_walk.experiments.runner import run_scenario
from drake_limit_walk.experiments.scenario import load_scenario

pytestmark = pytest.mark.physics


@pytest.fixture(scope="module")
def stand_run(tmp_path_factory):
    """The built-in `stand` scenario (COM 0.27 m, 5 s), results written with a replay."""
    out = tmp_path_factory.mktemp("runs") / "stand"
    return run_scenario(load_scenario("stand"), out, progress=False)


def test_stands_still_for_five_seconds(stand_run):
    """COM moves < 5 mm, all 8 corners carry load at every logged tick after the first, no other contact.

    Measured (default contact stiffness 5e5 N/m, kp 400): the COM settles 0.17 mm lower
    (contact penetration 0.03 mm and the servo's static error) and moves 0.56 mm at most.
    """
    logs = stand_run.logs
    assert logs["t"][-1] == pytest.approx(5.0, abs=0.01)
    com = logs["com_position"]
    assert com[0, 2] == pytest.approx(0.27, abs=1e-6)
    assert np.linalg.norm(com - com[0], axis=1).max() < 0.005
    forces = logs["corner_forces"][1:]
    assert (forces > CONTACT_FORCE_THRESHOLD).all(), "a sole corner lost contact"
    assert logs["non_sole_force"].max() == 0.0, "a body other than the sole corners touched the ground"
    m = stand_run.metrics
    assert m["fell"] is False and m["fall_time_s"] is None
    assert m["corners_in_contact_min"] == 8
    # The weight is carried by the corners: sum of normal forces = m g within 1 % at the end.
    assert forces[-1].sum() == pytest.approx(5.531 * 9.81, rel=0.01)


def test_results_folder_is_complete(stand_run):
    out = stand_run.out_dir
    names = {p.name for p in out.iterdir()}
    assert {"metrics.json", "log.npz", "com_and_corners.png", "replay.html", "scenario.yaml"} <= names
    metrics = json.loads((out / "metrics.json").read_text())
    assert set(METRIC_KEYS) <= set(metrics)
    with np.load(out / "log.npz") as log:
        assert log["t"].shape[0] == log["com_position"].shape[0] == log["corner_heights"].shape[0]
    html = (out / "replay.html").read_text()
    assert "<html" in html.lower() and len(html) > 100_000
    # The replay is self-contained: it loads nothing over the network.
    assert "http://" not in html.split("<script", 1)[0]
    # No temporary folders left beside it.
    assert not [p for p in out.parent.iterdir() if p.name.startswith(".")]
