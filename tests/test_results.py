"""Results folders are written completely or not at all."""

import json

import numpy as np
import pytest

from drake_limit_walk.experiments.results import write_results


class _FailingFigure:
    def savefig(self, path, dpi=None):
        raise RuntimeError("disk full (simulated)")


def test_failed_write_leaves_nothing(tmp_path):
    out = tmp_path / "run"
    with pytest.raises(RuntimeError, match="disk full"):
        write_results(out, metrics={"a": 1}, logs={"t": np.zeros(3)}, figures={"x.png": _FailingFigure()})
    assert list(tmp_path.iterdir()) == []


def test_failed_write_keeps_previous_results(tmp_path):
    out = tmp_path / "run"
    write_results(out, metrics={"a": 1}, logs={"t": np.zeros(3)})
    with pytest.raises(RuntimeError):
        write_results(out, metrics={"a": 2}, logs={"t": np.zeros(3)}, figures={"x.png": _FailingFigure()})
    assert json.loads((out / "metrics.json").read_text()) == {"a": 1}
    assert [p.name for p in tmp_path.iterdir()] == ["run"]


def test_replace_and_nan_to_null(tmp_path):
    out = tmp_path / "run"
    write_results(out, metrics={"a": 1}, logs={"t": np.zeros(3)})
    write_results(out, metrics={"a": float("nan"), "b": np.float64(2.5)}, logs={"t": np.ones(2)})
    assert json.loads((out / "metrics.json").read_text()) == {"a": None, "b": 2.5}
    assert [p.name for p in tmp_path.iterdir()] == ["run"]
