"""The ``drake-limit-walk`` command line.

    drake-limit-walk list
    drake-limit-walk run NAME_OR_YAML [--out DIR] [--duration S] [--no-replay]

Bad input (an unknown scenario, a bad value, an unwritable ``--out``) prints one line starting
with ``drake-limit-walk: error:`` and exits with status 2; a failed simulation exits with 1.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from drake_limit_walk.scenario import ScenarioError, builtin_scenarios, load_scenario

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


def make_parser() -> argparse.ArgumentParser:
    parser = _Parser(prog=PROG, description="Walking at the kinematic limit, in Drake.")
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)
    sub.add_parser("list", help="list the built-in scenarios")
    run = sub.add_parser("run", help="simulate a scenario and write a results folder")
    run.add_argument("scenario", help="a built-in scenario name (see `list`) or a YAML file")
    run.add_argument("--out", default=None, help="results folder (default: results/NAME)")
    run.add_argument("--duration", type=_positive_float, default=None, help="override [s]")
    run.add_argument("--no-replay", action="store_true", help="do not write replay.html")
    return parser


def _error(message: str) -> int:
    sys.stderr.write(f"{PROG}: error: {message}\n")
    return 2


def main(argv: list[str] | None = None) -> int:
    args = make_parser().parse_args(argv)
    if args.command == "list":
        for name in builtin_scenarios():
            scenario = load_scenario(name)
            print(f"{name:28s} {scenario.description}")
        return 0
    try:
        scenario = load_scenario(args.scenario)
        if args.duration is not None:
            scenario.duration = args.duration
        scenario.validate()
    except ScenarioError as e:
        return _error(str(e))
    out = Path(args.out) if args.out else Path("results") / scenario.name
    from drake_limit_walk.results import check_writable
    from drake_limit_walk.runner import run_scenario

    try:
        check_writable(out)
    except OSError as e:
        return _error(str(e))
    try:
        result = run_scenario(scenario, out, replay=not args.no_replay)
    except Exception as e:  # the simulation failed: nothing was written
        sys.stderr.write(f"{PROG}: run failed: {type(e).__name__}: {e}\n")
        return 1
    m = result.metrics
    print(f"{scenario.name}: {'FELL at %.2f s' % m['fall_time_s'] if m['fell'] else 'no fall'}; "
          f"COM height {m['com_height_min_m']:.4f}..{m['com_height_max_m']:.4f} m; "
          f"real-time factor {m['real_time_factor']:.2f}")
    print(f"results in {result.out_dir}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
