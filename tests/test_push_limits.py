"""The ankle-only push limit from the model (`experiments/push_limits.py`): the capture point's
distance to the edge of the support polygon, times omega and the mass."""

import math

import numpy as np
import pytest

from drake_limit_walk.experiments.push_limits import ankle_push_limits, edge_distance
from drake_limit_walk.math import com_zmp


def test_edge_distance_on_a_square():
    square = com_zmp.convex_hull(np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]))
    centre = np.array([0.5, 0.5])
    assert edge_distance(centre, square, np.array([1.0, 0.0])) == pytest.approx(0.5, abs=1e-12)
    assert edge_distance(centre, square, np.array([0.0, -1.0])) == pytest.approx(0.5, abs=1e-12)
    diagonal = np.array([1.0, 1.0]) / math.sqrt(2.0)
    assert edge_distance(centre, square, diagonal) == pytest.approx(0.5 * math.sqrt(2.0), abs=1e-12)
    assert edge_distance(np.array([0.9, 0.5]), square, np.array([1.0, 0.0])) == pytest.approx(0.1, abs=1e-12)


def test_the_single_support_limit_is_the_sole_s_half_spans():
    """One sole, the COM over its centre: d is half the corners' span along x and y (the sole is a
    rectangle of corners), and J = m omega d with omega = sqrt(g / z)."""
    rows = ankle_push_limits(0.29)
    one = {r["direction"]: r for r in rows if r["support"].startswith("one")}
    assert one["forward"]["d_m"] == pytest.approx(one["backward"]["d_m"], abs=1e-9)
    assert one["left"]["d_m"] == pytest.approx(one["right"]["d_m"], abs=1e-9)
    assert 0.03 < one["left"]["d_m"] < one["forward"]["d_m"] < 0.06  # a sole narrower than long
    r = one["forward"]
    assert r["omega"] == pytest.approx(math.sqrt(9.81 / 0.29), rel=0.01)  # the COM 0.29 m over the soles
    assert r["impulse_ns"] == pytest.approx(r["mass"] * r["omega"] * r["d_m"], rel=1e-12)
    both = {x["direction"]: x for x in rows if x["support"] == "both soles"}
    assert both["left"]["d_m"] > 2 * one["left"]["d_m"]  # both feet: the far sole's edge
