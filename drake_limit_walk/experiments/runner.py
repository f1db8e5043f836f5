"""Runs a scenario end to end: build, initialise, simulate, measure, write the results folder.

`run_scenario(scenario, out_dir)` is what ``drake-limit-walk run`` calls. The Meshcat used for
the replay is created here only when a replay is wanted and the caller did not pass one; it binds
to localhost.
"""

from __future__ import annotations

import dataclasses as dc
import sys
import time
from pathlib import Path

import numpy as np
from pydrake.common.yaml import yaml_dump_typed
from pydrake.geometry import Meshcat, MeshcatParams
from pydrake.systems.analysis import ApplySimulatorConfig, Simulator, SimulatorConfig

from drake_limit_walk.built_diagram import BuiltDiagram, read_logs
from drake_limit_walk.experiments.leg_clearance import leg_distance_series
from drake_limit_walk.experiments.metrics import (
    FALL_TILT,
    compute_metrics,
    controller_metrics,
    derived_series,
)
from drake_limit_walk.experiments.replay import make_replay_html
from drake_limit_walk.experiments.results import check_writable, write_results
from drake_limit_walk.experiments.touchdowns import touchdown_log, touchdown_metrics, touchdowns_csv
from drake_limit_walk.hold_diagram import MakeHoldDiagram
from drake_limit_walk.scenario import Scenario

# Runs longer than this (simulated seconds) show a progress bar.
PROGRESS_MIN_DURATION = 2.0


@dc.dataclass
class RunResult:
    metrics: dict
    logs: dict[str, np.ndarray]
    series: dict[str, np.ndarray]
    out_dir: Path | None
    built: BuiltDiagram


def make_meshcat(host: str = "localhost") -> Meshcat:
    """A Meshcat server bound to ``host`` (localhost unless the user asks otherwise)."""
    return Meshcat(MeshcatParams(host=host))


def build_diagram(scenario: Scenario, meshcat: Meshcat | None = None):
    """The diagram for the scenario's controller ("hold" or "walking")."""
    if scenario.controller == "hold":
        return MakeHoldDiagram(scenario, meshcat)
    from drake_limit_walk.walking_diagram import MakeWalkingDiagram

    return MakeWalkingDiagram(scenario, meshcat)


def make_simulator(built, simulator_config: SimulatorConfig | None = None) -> Simulator:
    """A Simulator of ``built.diagram`` with ``simulator_config`` applied (None: Drake's defaults)."""
    simulator = Simulator(built.diagram)
    if simulator_config is not None:
        ApplySimulatorConfig(simulator_config, simulator)
    return simulator


def has_fallen(built, context) -> bool:
    """The torso tilts beyond `FALL_TILT` (the fall test of the metrics), from the ``robot``
    sub-diagram's ``state`` (physics or ideal): the floating base's quaternion (w, x, y, z)
    leads q, and the tilt is the angle between its z axis and the world's, cos = 1 - 2(x² + y²)."""
    robot = built.diagram.GetSubsystemByName("robot")
    q = robot.GetOutputPort("state").Eval(robot.GetMyContextFromRoot(context))
    w, x, y, z = q[:4] / np.linalg.norm(q[:4])
    return bool(np.arccos(np.clip(1.0 - 2.0 * (x * x + y * y), -1.0, 1.0)) > FALL_TILT)


def simulate(built, duration: float, *, progress: bool = False, chunk: float = 0.1,
             simulator_config: SimulatorConfig | None = None, stop_on_fall: bool = False):
    """Simulates from the default context (standing); returns (root context, wall time [s]).

    Args:
        built: a `BuiltDiagram`.
        duration: simulated time [s].
        progress: print a progress bar.
        chunk: simulated time between progress updates [s].
        simulator_config: Drake's simulator settings (`Scenario.simulator`), applied with
            ``ApplySimulatorConfig``; None keeps Drake's defaults.
        stop_on_fall: stop after the first chunk that ends with the robot fallen (`has_fallen`).
    """
    simulator = make_simulator(built, simulator_config)
    context = simulator.get_mutable_context()
    simulator.Initialize()
    from tqdm import tqdm  # (the sweeps' bar too: one progress bar in the package)

    bar = tqdm(total=round(duration, 6), unit="sim s", disable=not progress, file=sys.stderr,
               bar_format="{l_bar}{bar}| {n:.2f}/{total:.2f} sim s [{elapsed} wall]")
    start = time.perf_counter()
    t = 0.0
    while t < duration - 1e-12:
        t = min(duration, t + chunk)
        simulator.AdvanceTo(t)
        bar.update(t - bar.n)
        if stop_on_fall and has_fallen(built, context):
            break
    wall = time.perf_counter() - start
    bar.close()
    return context, wall


def run_scenario(
    scenario: Scenario,
    out_dir: str | Path | None = None,
    *,
    meshcat: Meshcat | None = None,
    replay: bool | None = None,
    progress: bool | None = None,
) -> RunResult:
    """Runs ``scenario``; writes the results folder if ``out_dir`` is given.

    Args:
        scenario: a validated scenario.
        out_dir: results folder, or None to only return the results.
        meshcat: a Meshcat to draw in (live); one is created for the replay if needed.
        replay: record ``replay.html`` (default: ``scenario.record.replay`` when writing results).
        progress: show a progress bar (default: when the run is longer than a few seconds).
    """
    scenario.validate()
    if out_dir is not None:
        check_writable(out_dir)
    if replay is None:
        replay = scenario.record.replay and out_dir is not None
    # A live Meshcat draws while simulating (physics robot); the replay is made afterwards from
    # the logged positions, so it costs nothing during the simulation.
    built = build_diagram(scenario, meshcat)
    if progress is None:
        progress = scenario.duration > PROGRESS_MIN_DURATION
    context, wall = simulate(built, scenario.duration, progress=progress,
                             simulator_config=scenario.simulator, stop_on_fall=scenario.stop_on_fall)
    logs = read_logs(built, context)
    series = derived_series(built.plant, logs)
    series["leg_distance"] = leg_distance_series(scenario.robot, logs["state"])
    walking = scenario.controller == "walking"
    touchdowns = touchdown_log(built.plant, logs) if walking else []
    stopped = (scenario.stop_on_fall and context.get_time() < scenario.duration - 1e-9
               and has_fallen(built, context))
    metrics = compute_metrics(
        logs, series, evaluation_fraction=scenario.evaluation_fraction, wall_time_s=wall,
        duration_s=context.get_time(), stopped_fallen_at=context.get_time() if stopped else None,
        controller={**controller_metrics(logs), **touchdown_metrics(touchdowns)} if walking else None,
    )
    metrics = {"scenario": scenario.name, **metrics}
    written = None
    if out_dir is not None:
        import matplotlib.pyplot as plt  # (here: importing the package loads no matplotlib)

        from drake_limit_walk.experiments.plots import plot_com_and_corners, plot_height, plot_support_com_zmp_feet

        replay_html = None
        if replay:
            replay_html = make_replay_html(
                scenario.robot, logs["t"], logs["state"], fps=scenario.record.replay_fps,
                meshcat=meshcat or make_meshcat(), terrain=scenario.terrain)
        # The run's own length first: a description may name the scenario file's duration.
        title = f"{scenario.name} ({logs['t'][-1]:.1f} s run): {scenario.description}"
        figures = {"com_and_corners.png": plot_com_and_corners(logs, series, title=title)}
        if scenario.controller == "walking":
            figures["height.png"] = plot_height(logs, title=title)
            figures["support_com_zmp_feet.png"] = plot_support_com_zmp_feet(logs, title=title)
        try:
            written = write_results(
                out_dir,
                metrics=metrics,
                logs={**logs, **series},
                figures=figures,
                replay_html=replay_html,
                extra_files={"scenario.yaml": yaml_dump_typed(scenario),
                             **({"touchdowns.csv": touchdowns_csv(touchdowns)} if walking else {})},
            )
        finally:
            for fig in figures.values():
                plt.close(fig)
    return RunResult(metrics, logs, series, written, built)
