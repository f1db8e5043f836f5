"""The ``drake-limit-walk`` command line.

    drake-limit-walk list
    drake-limit-walk run NAME_OR_YAML [--out DIR] [--duration S] [--set KEY=VALUE ...]
                         [--no-replay] [--meshcat] [--meshcat-host HOST]
    drake-limit-walk compare [SCENARIO ...] [--out DIR] [--duration S] [--set KEY=VALUE ...]
    drake-limit-walk figures [--out DIR] [--short] [--setting both|physics|paper] [--robot mighty|jvrc1]
                             [--set KEY=VALUE ...]
    drake-limit-walk sweep SPEC [--out DIR] [--jobs N | --scheduler ADDRESS [--connect-timeout S]] [--quick]
                           [--timeout S] [--keep-runs] [--retry-failed] [--plot] [--no-progress]
    drake-limit-walk ablate [--out DIR] [the sweep's engine and run options]

Bad input (an unknown scenario, a bad ``--set`` key or value, an unwritable ``--out``) prints one
line starting with ``drake-limit-walk: error:`` and exits with status 2; a failed run exits with
status 1 and leaves no half-written folder (results are written to a temporary folder and moved
into place when complete). Meshcat binds to localhost unless ``--meshcat-host`` says otherwise.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from drake_limit_walk.experiments.scenario import ScenarioError, builtin_scenarios, load_scenario

PROG = "drake-limit-walk"


class _Parser(argparse.ArgumentParser):
    def error(self, message: str):  # one line, exit 2
        sys.stderr.write(f"{PROG}: error: {message}\n")
        sys.exit(2)


def _positive_float(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a number") from None
    if not value > 0 or value == float("inf"):
        raise argparse.ArgumentTypeError(f"{text!r} must be a positive number of seconds")
    return value


def _positive_int(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not an integer") from None
    if value < 1:
        raise argparse.ArgumentTypeError(f"{text!r} must be >= 1")
    return value


def make_parser() -> argparse.ArgumentParser:
    parser = _Parser(prog=PROG, description="Walking at the kinematic limit, in Drake.")
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)
    sub.add_parser("list", help="list the built-in scenarios")
    run = sub.add_parser("run", help="simulate a scenario and write a results folder")
    run.add_argument("scenario", help="a built-in scenario name (see `list`) or a YAML file")
    run.add_argument("--out", default=None, help="results folder (default: results/NAME)")
    run.add_argument("--duration", type=_positive_float, default=None, help="override [s]")
    run.add_argument("--set", dest="overrides", action="append", default=[], metavar="KEY=VALUE",
                     help="override a scenario field, e.g. walking.integrator=naive (repeatable)")
    run.add_argument("--no-replay", action="store_true", help="do not write replay.html")
    run.add_argument("--meshcat", action="store_true", help="draw the robot live in Meshcat")
    run.add_argument("--meshcat-host", default="localhost",
                     help="interface Meshcat listens on (default: localhost)")
    cmp = sub.add_parser("compare", help="proposed vs conventional method, side by side")
    cmp.add_argument("scenarios", nargs="*", help="walking scenarios (default: the five walks)")
    cmp.add_argument("--out", default="results/comparison", help="folder for comparison.md/.json")
    cmp.add_argument("--duration", type=_positive_float, default=None, help="override [s]")
    cmp.add_argument("--set", dest="overrides", action="append", default=[], metavar="KEY=VALUE",
                     help="override a field of every run, e.g. robot.name=jvrc1 (repeatable)")
    fig = sub.add_parser("figures", help="reproduce the paper's figures from fresh runs")
    fig.add_argument("--out", default="results/figures", help="folder for the figures")
    fig.add_argument("--short", action="store_true", help="shorter runs (for tests)")
    fig.add_argument("--setting", choices=("both", "physics", "paper"), default="both",
                     help="physics (proposed), the paper setting (kinematic robot), or both (default)")
    fig.add_argument("--robot", choices=("mighty", "jvrc1"), default="mighty",
                     help="the paper's robot (default), or the same claims on JVRC-1's analog runs")
    fig.add_argument("--set", dest="overrides", action="append", default=[], metavar="KEY=VALUE",
                     help="override a field of every run, after its own, e.g. walking.ik.step_tolerance=1e-6 "
                          "(repeatable; claims.json records them)")
    sw = sub.add_parser("sweep", help="run a parameter sweep (built-in: envelope, directions, pushes, ...)")
    sw.add_argument("spec", help="a built-in sweep name or a sweep YAML file")
    sw.add_argument("--out", default=None, help="results folder (default: results/sweeps/NAME); reused to resume")
    _sweep_options(sw, "only redraw the maps of a finished table")
    ab = sub.add_parser("ablate", help="what each technique buys: the ablation sweep, its table and picture")
    ab.add_argument("--out", default=None, help="results folder (default: results/ablation, "
                    "results/ablation-quick with --quick); reused to resume")
    _sweep_options(ab, "only rewrite the table and picture of a finished sweep")
    return parser


def _sweep_options(parser: argparse.ArgumentParser, plot_help: str) -> None:
    """The engine and run options of ``sweep`` and ``ablate``."""
    engine = parser.add_mutually_exclusive_group()
    engine.add_argument("--jobs", type=_positive_int, default=None,
                        help="local worker processes (default: the number of cores)")
    engine.add_argument("--scheduler", default=None, metavar="ADDRESS",
                        help="run on a Dask scheduler, e.g. tcp://host:8786")
    parser.add_argument("--connect-timeout", type=_positive_float, default=10.0,
                        help="seconds to wait for the Dask scheduler (default 10)")
    parser.add_argument("--quick", action="store_true", help="the sweep's small size (minutes)")
    parser.add_argument("--timeout", type=_positive_float, default=None, help="per-point timeout [s]")
    parser.add_argument("--keep-runs", action="store_true", help="also write each point's results folder")
    parser.add_argument("--retry-failed", action="store_true", help="run failed and timed-out points again")
    parser.add_argument("--plot", action="store_true", help=plot_help)
    parser.add_argument("--no-progress", action="store_true", help="no progress bar")


def _error(message: str) -> int:
    sys.stderr.write(f"{PROG}: error: {message}\n")
    return 2


def _check_out(out: Path) -> int | None:
    from drake_limit_walk.experiments.results import check_writable

    try:
        check_writable(out)
    except OSError as e:
        return _error(str(e))
    return None


def summary(metrics: dict) -> str:
    """A one-screen summary of a run's metrics."""
    def f(key, fmt="{:.4f}"):
        v = metrics.get(key)
        return "-" if v is None else (fmt.format(v) if isinstance(v, float) else str(v))

    fell = f"FELL at {metrics['fall_time_s']:.2f} s" if metrics["fell"] else "no fall"
    lines = [
        f"{metrics.get('scenario', '')}: {fell} over {f('duration_s', '{:.1f}')} s "
        f"(real-time factor {f('real_time_factor', '{:.2f}')})",
        f"  distance x, y     {f('distance_x_m')} m, {f('distance_y_m')} m; yaw {f('yaw_change_rad')} rad",
        f"  mean vx, vy, yaw  {f('mean_velocity_x_mps')} m/s, {f('mean_velocity_y_mps')} m/s, "
        f"{f('mean_yaw_rate_radps')} rad/s",
        "  heading frame     [m/s, rad/s] " + ", ".join(
            f"{axis} {f(f'mean_{axis}_velocity_mps' if axis != 'yaw' else 'tracked_yaw_rate_radps')} of "
            f"{f(f'commanded_{axis}_velocity_mps' if axis != 'yaw' else 'commanded_yaw_rate_radps')} "
            f"(ratio {f(f'{axis}_tracking_ratio', '{:.2f}')})" for axis in ("forward", "sideward", "yaw")),
        f"  COM height        {f('com_height_min_m')} .. {f('com_height_max_m')} m",
        f"  stretched knees   {f('stretched_knee_fraction', '{:.2f}')} of stance ticks "
        f"(min per stance {f('stretched_knee_min_stance_fraction', '{:.2f}')})",
        f"  max COM gap       {f('max_com_gap_m')} m (z {f('max_com_gap_z_m')} m)",
        f"  ZMP outside S     {f('zmp_outside_support_fraction', '{:.3f}')} of ticks; "
        f"steps {f('steps_taken')}",
        f"  IK                {f('ik_solves_per_tick_mean', '{:.2f}')} solves/tick, "
        f"{f('ik_time_per_tick_median_ms', '{:.2f}')} ms median; mitigation acted on "
        f"{f('mitigation_active_fraction', '{:.3f}')} of ticks",
        f"  command           clipped at the robot's reach on {f('command_clipped_fraction', '{:.3f}')} "
        f"of ticks (axes: {f('command_clipped_axes')}), ramping on {f('command_ramping_fraction', '{:.3f}')}",
        f"  joints            peak speed {f('peak_joint_speed_radps', '{:.1f}')} rad/s; a motor at its "
        f"limit on {f('servo_saturation_fraction', '{:.3f}')} of ticks",
    ]
    return "\n".join(lines)


def _run(args) -> int:
    try:
        overrides = list(args.overrides)
        if args.duration is not None:
            overrides.append(f"duration={args.duration}")
        scenario = load_scenario(args.scenario, overrides)
    except ScenarioError as e:
        return _error(str(e))
    out = Path(args.out) if args.out else Path("results") / scenario.name
    if (code := _check_out(out)) is not None:
        return code
    from drake_limit_walk.experiments.runner import make_meshcat, run_scenario

    meshcat = None
    if args.meshcat:
        meshcat = make_meshcat(args.meshcat_host)
        print(f"Meshcat: {meshcat.web_url()}")
    try:
        result = run_scenario(scenario, out, meshcat=meshcat, replay=not args.no_replay)
    except Exception as e:  # the simulation failed: nothing was written
        sys.stderr.write(f"{PROG}: run failed: {type(e).__name__}: {e}\n")
        return 1
    print(summary(result.metrics))
    print(f"results in {result.out_dir}")
    return 0


def _compare(args) -> int:
    names = args.scenarios or None
    from drake_limit_walk.experiments.compare import DEFAULT_SCENARIOS, comparison_markdown, run_comparison

    names = names or DEFAULT_SCENARIOS
    for name in names:
        try:
            scenario = load_scenario(name, args.overrides)
        except ScenarioError as e:
            return _error(str(e))
        if scenario.controller != "walking":
            return _error(f"scenario {name!r} has controller={scenario.controller!r}; compare needs 'walking'")
    out = Path(args.out)
    if (code := _check_out(out)) is not None:
        return code
    try:
        rows = run_comparison(names, out, duration=args.duration, overrides=args.overrides)
    except Exception as e:
        sys.stderr.write(f"{PROG}: compare failed: {type(e).__name__}: {e}\n")
        return 1
    print(comparison_markdown(rows))
    print(f"comparison in {out}")
    return 0


def _figures(args) -> int:
    out = Path(args.out)
    if (code := _check_out(out)) is not None:
        return code
    from drake_limit_walk.experiments.figures import RUNS, SETTINGS, claims_markdown, figure_scenario, make_figures
    from drake_limit_walk.ik.posture import FindComHeightLimits
    from drake_limit_walk.robot.plant import MakeRobotPlant, RobotConfig

    settings = SETTINGS if args.setting == "both" else (args.setting,)
    for setting in settings:  # a bad --set is refused before any run
        for name in RUNS:
            try:
                figure_scenario(name, args.short, setting, args.robot, args.overrides)
            except ScenarioError as e:
                return _error(str(e))
    try:
        (z_min, _), (z_max, _) = FindComHeightLimits(MakeRobotPlant(RobotConfig(name=args.robot)))
        # The claims' lengths scale with the robot's COM-height reach (ours; mighty: 1).
        scale = 1.0 if args.robot == "mighty" else z_max / FindComHeightLimits(MakeRobotPlant())[1][0]
        result = make_figures(out, short=args.short, z_min_standing=z_min, settings=settings,
                              robot=args.robot, length_scale=scale, overrides=args.overrides)
    except Exception as e:
        sys.stderr.write(f"{PROG}: figures failed: {type(e).__name__}: {e}\n")
        return 1
    print(claims_markdown(result["claims"], args.short, args.robot, scale, args.overrides))
    print(f"figures in {out}/{{{','.join(settings)}}}")
    return 0


def _write_products(spec, table, out: Path, ablate: bool) -> str:
    """The sweep's maps, or (``ablate``) the ablation table and picture; a line saying where."""
    if ablate:
        from drake_limit_walk.experiments.ablation import write_ablation

        written = write_ablation(table, out)
        return f"{', '.join(p.name for p in written)} in {out}"
    from drake_limit_walk.experiments.sweep_plots import write_maps

    written = write_maps(table, spec, out / "maps")
    return f"{len(written)} map(s) in {out / 'maps'}"


def _sweep(args, ablate: bool = False) -> int:
    from drake_limit_walk.experiments.sweep import (
        DaskEngine,
        LocalEngine,
        SweepError,
        expand,
        load_sweep,
        read_table,
        run_sweep,
        with_quick,
    )

    try:
        spec = load_sweep("ablation" if ablate else args.spec)
        if args.quick:
            spec = with_quick(spec)
        out = Path(args.out) if args.out else Path("results") / ("" if ablate else "sweeps") / spec.name
        if args.plot:
            try:
                print(_write_products(spec, read_table(out), out, ablate))
            except ValueError as e:  # (a table that is not an ablation's)
                return _error(f"{out}: {e}")
            return 0
        if (code := _check_out(out)) is not None:
            return code
        expand(spec)  # every point's scenario checked before anything starts
        engine = (DaskEngine(args.scheduler, connect_timeout=args.connect_timeout) if args.scheduler
                  else LocalEngine(args.jobs))
    except SweepError as e:
        return _error(str(e))
    try:
        outcome = run_sweep(spec, out, engine=engine, keep_runs=args.keep_runs,
                            retry_failed=args.retry_failed, progress=not args.no_progress,
                            timeout_s=args.timeout)
        products = _write_products(spec, outcome.table, out, ablate)
    except KeyboardInterrupt:
        sys.stderr.write(f"{PROG}: sweep interrupted; finished points are in {out / 'points.jsonl'}, "
                         "rerun the same command to go on\n")
        return 130
    finally:
        if hasattr(engine, "close"):
            engine.close()
    print((out / "summary.md").read_text(encoding="utf-8"))
    print(products)
    print(f"sweep in {out}")
    return 0


def main(argv: list[str] | None = None) -> int:
    args = make_parser().parse_args(argv)
    if args.command == "list":
        for name in builtin_scenarios():
            scenario = load_scenario(name)
            print(f"{name:24s} {scenario.description}")
        return 0
    if args.command == "run":
        return _run(args)
    if args.command == "compare":
        return _compare(args)
    if args.command == "sweep":
        return _sweep(args)
    if args.command == "ablate":
        return _sweep(args, ablate=True)
    return _figures(args)


if __name__ == "__main__":
    sys.exit(main())
