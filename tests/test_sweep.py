"""Sweeps: specs checked at the edge, points run through a real process pool and a real Dask
LocalCluster, results that survive a failing, hanging or interrupted point."""

import json
import os
import signal
import subprocess
import sys
import time

import numpy as np
import pandas as pd
import pytest

from drake_limit_walk.experiments.cli import main
from drake_limit_walk.experiments.sweep import (
    TIMING_COLUMNS,
    DaskEngine,
    LocalEngine,
    builtin_sweeps,
    expand,
    load_sweep,
    parse_sweep,
    read_table,
    run_sweep,
    with_quick,
)

SMALL = """
name: small
base: walk_forward
set: [duration=0.3, record.replay=false]
axes:
  method: [proposed, conventional]
  walking.schedule[0].vx: [0.0, 0.1]
"""


def _spec(tmp_path, text, name="spec.yaml"):
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    return path


def _without_timing(table: pd.DataFrame) -> pd.DataFrame:
    return table.drop(columns=[c for c in TIMING_COLUMNS if c in table]).reset_index(drop=True)


def test_every_builtin_sweep_expands_and_has_a_quick_size():
    """Every built-in spec parses; its quick size builds and validates every point (<= 8), and
    its full size is the product of its axes (the envelope's built too: 2 x 8 x 9)."""
    sizes = {}
    for name in builtin_sweeps():
        spec = load_sweep(name)
        sizes[name] = int(np.prod([len(v) for v in spec.axes.values()]))
        assert len(expand(with_quick(spec))) <= 8, name
    assert {"envelope", "envelope_start", "directions", "directions_turn", "pushes"} <= set(sizes)
    assert sizes["envelope"] == sizes["envelope_start"] == 2 * 8 * 9  # "at least 9 x 8 points per method"


def test_points_carry_their_axis_values_into_the_scenario():
    points = expand(parse_sweep(SMALL))
    assert [p.axes for p in points] == [
        {"method": m, "walking.schedule[0].vx": v} for m in ("proposed", "conventional") for v in (0.0, 0.1)]
    assert len({p.id for p in points}) == 4
    conventional = [p for p in points if p.axes["method"] == "conventional"][1]
    assert "mode: naive" in conventional.scenario_yaml and "vx: 0.1" in conventional.scenario_yaml
    assert "duration: 0.3" in conventional.scenario_yaml


def test_a_linked_axis_sets_every_key_it_names_and_random_sampling_is_seeded():
    text = """
name: linked
base: walk_forward
set: ["walking.schedule=[{start: 0.0, vx: 0.0}, {start: 2.0, vx: 0.1}]"]
axes:
  refz: {keys: ["walking.schedule[0].refz", "walking.schedule[1].refz"], values: [0.22, 0.26]}
"""
    points = expand(parse_sweep(text))
    assert [p.axes for p in points] == [{"refz": 0.22}, {"refz": 0.26}]
    assert points[1].scenario_yaml.count("refz: 0.26") == 2
    random = (text.replace("values: [0.22, 0.26]", "values: {low: 0.2, high: 0.3}")
              + "sampling: random\nsamples: 5\nseed: 7\n")
    a, b = expand(parse_sweep(random)), expand(parse_sweep(random))
    assert [p.axes for p in a] == [p.axes for p in b] and len(a) == 5
    assert all(0.2 <= p.axes["refz"] <= 0.3 for p in a)
    assert len({p.axes["refz"] for p in a}) == 5
    other = expand(parse_sweep(random.replace("seed: 7", "seed: 8")))
    assert [p.axes for p in other] != [p.axes for p in a]


@pytest.mark.parametrize("text, words", [
    (SMALL + "colour: red\n", "unknown key 'colour'"),
    (SMALL.replace("[0.0, 0.1]", "[]"), "is empty"),
    (SMALL.replace("[0.0, 0.1]", "0.1"), "must be a list of values"),
    (SMALL.replace("walking.schedule[0].vx", "walking.schedule[0].speed"), "unknown key 'walking.schedule[0].speed'"),
    (SMALL.replace("[0.0, 0.1]", "[0.0, fast]"), "point 1"),
    (SMALL.replace("proposed,", "best,"), "'best' is not a method"),
    (SMALL.replace("base: walk_forward", "base: walk_nowhere"), "unknown scenario 'walk_nowhere'"),
    (SMALL + "sampling: random\n", "needs samples >= 1"),
])
def test_bad_specs_exit_2_with_one_line(tmp_path, capsys, text, words):
    code = main(["sweep", str(_spec(tmp_path, text)), "--out", str(tmp_path / "out")])
    err = capsys.readouterr().err
    assert code == 2
    assert err.count("\n") == 1 and err.startswith("drake-limit-walk: error:"), err
    assert words in err
    assert not (tmp_path / "out").exists()  # nothing started


def test_a_bad_scheduler_address_exits_2(tmp_path, capsys):
    spec = str(_spec(tmp_path, SMALL))
    assert main(["sweep", spec, "--scheduler", "localhost"]) == 2
    assert "not a scheduler address" in capsys.readouterr().err
    assert main(["sweep", spec, "--scheduler", "tcp://127.0.0.1:9", "--connect-timeout", "2",
                 "--out", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err
    assert "cannot reach a Dask scheduler within 2 s" in err and err.count("\n") == 1


@pytest.mark.physics
def test_the_local_pool_and_a_dask_local_cluster_give_identical_tables(tmp_path):
    from distributed import LocalCluster

    spec = parse_sweep(SMALL)
    local = run_sweep(spec, tmp_path / "local", engine=LocalEngine(2), progress=False)
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster:
        engine = DaskEngine(cluster)
        try:
            assert "2 worker" in engine.describe()
            dask = run_sweep(spec, tmp_path / "dask", engine=engine, progress=False)
        finally:
            engine.close()
    assert (local.table["status"] == "ok").all() and len(local.table) == 4
    pd.testing.assert_frame_equal(_without_timing(local.table), _without_timing(dask.table))
    # And the table on disk is the one returned (Parquet and CSV).
    pd.testing.assert_frame_equal(read_table(tmp_path / "dask"), dask.table)
    assert len(pd.read_csv(tmp_path / "dask" / "sweep.csv")) == 4
    # Each run got its point's command (the metric is the run's own mean of the logged command).
    assert np.allclose(local.table["commanded_forward_velocity_mps"], local.table["walking.schedule[0].vx"])


FAULTS = """
name: faults
base: walk_forward
set: [record.replay=false, "disturbances=[{start: 0.1, duration: 0.05, magnitude: 1.0}]"]
timeout_s: 30
axes:
  duration: [0.2, 0.25, 600.0]
  disturbances[0].body: [body, nose]
"""


@pytest.mark.physics
@pytest.mark.slow  # a product command's many runs: Python 3.11 only in CI (.ci/run)
def test_a_raising_a_hanging_and_an_interrupted_point_lose_nothing(tmp_path):
    """6 points: 'nose' is no body of the robot (the worker raises at build), 600 s of simulation
    cannot finish in timeout_s = 30 s (killed), the rest are short (~4 s alone; a CI machine
    running both suites beside the sweep's two points took > 12 s for one, hence 30 s). The first run is killed
    (SIGKILL, no clean-up) once a point is recorded; the second finishes the rest; the third
    runs nothing. Rows recorded before the kill are read back, not recomputed."""
    spec_path = _spec(tmp_path, FAULTS)
    out = tmp_path / "out"
    proc = subprocess.Popen([sys.executable, "-m", "drake_limit_walk.experiments.cli", "sweep", str(spec_path),
                             "--out", str(out), "--jobs", "2", "--no-progress"],
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    log = out / "points.jsonl"
    deadline = time.time() + 120
    while time.time() < deadline and not (log.is_file() and log.read_text().count("\n") >= 1):
        time.sleep(0.2)
    os.kill(proc.pid, signal.SIGKILL)
    proc.wait()
    first = [json.loads(line) for line in log.read_text().splitlines()]
    assert 1 <= len(first) < 6
    spec = parse_sweep(FAULTS)
    # What a point killed while writing its folder leaves (results.write_folder's temporary).
    for p in expand(spec):
        if p.id not in {f["point"] for f in first}:
            (out / "runs" / f".{p.index:04d}-{p.id}.tmp-killed").mkdir(parents=True)
    second = run_sweep(spec, out, engine=LocalEngine(2), progress=False, keep_runs=True)
    assert second.reused == len(first) and second.ran == 6 - len(first)
    # --keep-runs: a results folder per point run now and finished (the others have none, and
    # no temporary folder is left).
    kept = {p.name.split("-", 1)[1] for p in (out / "runs").iterdir()} if (out / "runs").exists() else set()
    ran_ok = {r["point"] for r in second.table.to_dict("records")
              if r["status"] == "ok" and r["point"] not in {f["point"] for f in first}}
    assert kept == ran_ok
    for name in ran_ok:
        assert next((out / "runs").glob(f"*-{name}/metrics.json")).is_file()
    table = second.table.set_index(["duration", "disturbances[0].body"])
    for row in first:  # read back verbatim: same start time, same wall time
        kept = second.table[second.table["point"] == row["point"]].iloc[0]
        assert kept["started_at"] == row["started_at"]
        assert kept["point_wall_time_s"] == row["point_wall_time_s"]
    for duration in (0.2, 0.25, 600.0):
        nose = table.loc[(duration, "nose")]
        assert nose["status"] == "failed"
        assert "'nose' is not a body of the robot" in nose["error"]
    assert (table.loc[(0.2, "body"), "status"], table.loc[(0.25, "body"), "status"]) == ("ok", "ok")
    assert table.loc[(0.2, "body"), "push_peak_force_n"] == pytest.approx(1.0)
    slow = table.loc[(600.0, "body")]
    assert slow["status"] == "timeout" and "timeout_s=30" in slow["error"]
    third = run_sweep(spec, out, engine=LocalEngine(2), progress=False)
    assert third.ran == 0 and third.reused == 6
    pd.testing.assert_frame_equal(third.table, second.table)


@pytest.mark.physics
@pytest.mark.slow  # a product command's many runs: Python 3.11 only in CI (.ci/run)
def test_the_quick_envelope_from_the_command_line_writes_table_maps_and_summary(tmp_path, capsys):
    out = tmp_path / "envelope"
    assert main(["sweep", "envelope", "--quick", "--out", str(out), "--jobs", "2", "--no-progress"]) == 0
    printed = capsys.readouterr().out
    assert "points: 8 (8 run now" in printed
    table = read_table(out)
    assert len(table) == 8 and (table["status"] == "ok").all()
    maps = {p.name for p in (out / "maps").iterdir()}
    assert {"fell.png", "forward_tracking_ratio.png", "survival.md"} <= maps
    t = table.set_index(["method", "refz", "vx"])
    # Walking at refz 0.25 (reachable) at 0.1 m/s from 0.5 s: no fall, and over the window
    # (1.2..3 s) the forward speed is more than 60 % of the command (the first steps included).
    walk = t.loc[("proposed", 0.25, 0.1)]
    assert not walk["fell"] and walk["forward_tracking_ratio"] > 0.6
    # Standing at refz 0.30 (above reach) for 3 s: the bounded integrator keeps the gap within
    # 2 mm; the naive one winds up by more than 5 cm (the paper's Fig. 3; 2.5 m after 5 s).
    assert not t.loc[("proposed", 0.30, 0.0), "fell"]
    assert t.loc[("proposed", 0.30, 0.0), "max_com_gap_m"] < 2e-3
    assert t.loc[("conventional", 0.30, 0.0), "max_com_gap_m"] > 0.05
    # --plot redraws from the table alone.
    for path in (out / "maps").iterdir():
        path.unlink()
    assert main(["sweep", "envelope", "--quick", "--out", str(out), "--plot"]) == 0
    assert (out / "maps" / "fell.png").is_file()


def test_a_scenario_axis_and_an_option_axis_build_each_point_from_its_own_base():
    """``scenario`` picks each point's base; an option axis applies its named overrides before
    the plain axes (so a plain axis overrides what the option's preset set)."""
    text = """
name: options
set: [duration=0.5]
axes:
  scenario: [stand_limit, walk_backward]
  setting: {options: {paper: [preset=paper], physics: [preset=proposed]}}
  integrator: {keys: [walking.integrator.mode], values: [naive]}
"""
    points = expand(parse_sweep(text))
    assert [(p.axes["scenario"], p.axes["setting"]) for p in points] == [
        ("stand_limit", "paper"), ("stand_limit", "physics"), ("walk_backward", "paper"), ("walk_backward", "physics")]
    import yaml

    scenarios = [yaml.safe_load(p.scenario_yaml) for p in points]
    assert [s["walking"]["robot"] for s in scenarios] == ["ideal", "physics", "ideal", "physics"]
    # The preset says bounded; the plain axis, applied after it, says naive.
    assert {s["walking"]["integrator"]["mode"] for s in scenarios} == {"naive"}
    assert [s["walking"]["schedule"][0]["vx"] for s in scenarios] == [0.0, 0.0, -0.1, -0.1]
    assert all(s["duration"] == 0.5 for s in scenarios)


@pytest.mark.parametrize("text, words", [
    ("name: x\nbase: stand\naxes: {scenario: [stand, walk_forward]}", "either 'base' or a 'scenario' axis"),
    ("name: x\naxes: {duration: [1.0]}", "'base' is missing"),
    ("name: x\naxes: {scenario: [nonexistent_scenario]}", "nonexistent_scenario"),
    ("name: x\nbase: stand\naxes: {s: {options: [a, b]}}", "an option axis is"),
    ("name: x\nbase: stand\naxes: {s: {options: {a: [walking.nonsense=1]}}}", "nonsense"),
])
def test_bad_scenario_and_option_axes_exit_2_with_one_line(tmp_path, capsys, text, words):
    assert main(["sweep", str(_spec(tmp_path, text)), "--out", str(tmp_path / "out")]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and words in err, err


def test_maps_over_a_mode_axis_label_its_names(tmp_path):
    """A map whose y axis holds names (a mode such as ``touchdown: clock | contact``), not
    numbers: the maps are drawn and the survival table names the modes."""
    from drake_limit_walk.experiments.sweep_plots import survival_markdown, write_maps
    from drake_limit_walk.experiments.sweep_spec import parse_sweep

    spec = parse_sweep("name: modes\nbase: stand\naxes:\n  walking.controller.touchdown: [clock, contact]\n"
                       "  duration: [1.0, 2.0]\nmaps: {x: duration, y: walking.controller.touchdown, "
                       "metrics: [fell]}\n")
    table = pd.DataFrame({"walking.controller.touchdown": ["clock", "clock", "contact", "contact"],
                          "duration": [1.0, 2.0, 1.0, 2.0], "fell": [False, True, False, False],
                          "status": ["ok"] * 4})
    written = write_maps(table, spec, tmp_path)
    assert [p.name for p in written if p.suffix == ".png"] == ["fell.png"]
    text = survival_markdown(table, spec)
    assert "| clock | 1 .. 1 |" in text and "| contact | 1 .. 2 |" in text


def test_maps_over_an_option_axis_of_signed_numbers_order_and_range_them_as_numbers(tmp_path):
    """The terrain sweep's x axis is an option axis named "-3" .. "+3" (strings): the map and the
    survival range order them as numbers, not as text ("+1" < "-1" < "0" as text), and the range
    grows from "0" (the flat floor)."""
    from drake_limit_walk.experiments.sweep_plots import axis_values, survival_markdown, write_maps
    from drake_limit_walk.experiments.sweep_spec import parse_sweep

    options = {name: ["duration=1.0"] for name in ("-2", "-1", "0", "+1", "+2")}
    spec = parse_sweep("name: steps\nbase: stand\naxes:\n  step_cm:\n    options: " + repr(options).replace("'", '"')
                       + "\n  walking.schedule[0].vx: [0.05]\nmaps: {x: step_cm, y: 'walking.schedule[0].vx', "
                       "metrics: [fell]}\n")
    names = ["+2", "-1", "0", "+1", "-2"]  # the table's order is the sweep's, not the axis's
    table = pd.DataFrame({"step_cm": names, "walking.schedule[0].vx": [0.05] * 5,
                          "fell": [True, False, False, False, True], "status": ["ok"] * 5})
    assert axis_values(table["step_cm"]) == ["-2", "-1", "0", "+1", "+2"]
    assert axis_values(["clock", "contact"]) == ["clock", "contact"]  # names keep their order
    assert [p.name for p in write_maps(table, spec, tmp_path) if p.suffix == ".png"] == ["fell.png"]
    # -1 .. +1 walk, -2 and +2 fall: the range is -1 .. +1 (as text it would be broken by "-2" or "+2").
    assert "| 0.05 | -1 .. +1 |" in survival_markdown(table, spec)
