"""The command line: a short run writes results; bad input exits 2 with one line."""

import json

import pytest

from drake_limit_walk.experiments.cli import main


@pytest.mark.physics
def test_run_stand_short(tmp_path, capsys):
    out = tmp_path / "stand"
    assert main(["run", "stand", "--duration", "0.3", "--out", str(out), "--no-replay"]) == 0
    metrics = json.loads((out / "metrics.json").read_text())
    assert metrics["duration_s"] == pytest.approx(0.3, abs=1e-9)
    assert not (out / "replay.html").exists()
    assert "no fall" in capsys.readouterr().out


def test_list(capsys):
    assert main(["list"]) == 0
    assert "stand" in capsys.readouterr().out


@pytest.mark.parametrize(
    "argv,message",
    [
        (["run", "no_such_scenario"], "unknown scenario 'no_such_scenario'; built-in scenarios are"),
        (["run", "stand", "--duration", "-1"], "argument --duration: '-1' must be a positive"),
        (["run", "stand", "--duration", "abc"], "argument --duration: 'abc' is not a number"),
        (["run", "missing.yaml"], "scenario file 'missing.yaml' does not exist"),
        (["run", "stand", "--out", "/proc/forbidden"], "--out '/proc/forbidden': cannot write"),
        (["frobnicate"], "invalid choice: 'frobnicate'"),
        (["figures", "--robot", "atlas"], "invalid choice: 'atlas'"),
        (["figures", "--out", "/tmp/dlw_figures_bad_set", "--set", "walking.ik.no_such=1"],
         "unknown key 'walking.ik.no_such'; allowed keys in 'walking.ik' are"),
        (["figures", "--out", "/tmp/dlw_figures_bad_set", "--set", "walking.ik.step_tolerance=-1"],
         "walking.ik.step_tolerance=-1.0 must be a finite number >= 0"),
        (["run", "stand", "--set", "disturbances=[{impulse: -1}]"], "disturbances[0].impulse=-1.0 must be >= 0 [N s]"),
        (["run", "stand", "--set", "disturbances=[{impulse: 1, magnitude: 5}]"], "give impulse=1.0"),
    ],
)
def test_bad_input_exits_2_with_one_line(argv, message, capsys):
    with pytest.raises(SystemExit) as info:
        raise SystemExit(main(argv))
    assert info.value.code == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("drake-limit-walk: error: ")
    assert message in err[0]


def test_bad_yaml_file_exits_2(tmp_path, capsys):
    bad = tmp_path / "bad.yaml"
    bad.write_text("duration: 5\nrobot:\n  plant:\n    time_step: -0.001\n")
    assert main(["run", str(bad)]) == 2
    assert "robot.plant.time_step=-0.001 must be a positive" in capsys.readouterr().err


def test_failed_run_exits_1_and_leaves_nothing(tmp_path, capsys, monkeypatch):
    """A run that fails mid-way exits with status 1, says why in one line, writes no folder."""
    import drake_limit_walk.experiments.runner as runner

    def boom(*args, **kwargs):
        raise RuntimeError("simulated solver failure")

    monkeypatch.setattr(runner, "run_scenario", boom)
    out = tmp_path / "stand"
    assert main(["run", "stand", "--out", str(out)]) == 1
    err = capsys.readouterr().err.strip().splitlines()
    assert err == ["drake-limit-walk: run failed: RuntimeError: simulated solver failure"]
    assert list(tmp_path.iterdir()) == []


def test_a_folder_named_like_a_built_in_does_not_hide_it(tmp_path, monkeypatch):
    """A sweep's results folder in the working directory (``--out terrain_told``) has the built-in's
    name; the next ``sweep terrain_told`` (or ``run stand`` beside a folder ``stand``) still loads
    the built-in, where it was refused as a missing file."""
    from drake_limit_walk.experiments.scenario import load_scenario
    from drake_limit_walk.experiments.sweep_spec import load_sweep

    monkeypatch.chdir(tmp_path)
    (tmp_path / "terrain_told").mkdir()
    (tmp_path / "stand").mkdir()
    assert load_sweep("terrain_told").name == "terrain_told"
    assert load_scenario("stand").name == "stand"
